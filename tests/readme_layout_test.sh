#!/usr/bin/env bash
# README's Layout section names folders that exist, every folder under
# src/obspace/, and every top-level folder of the tree (bench/ and the like
# may be named inside another line).
# Usage: readme_layout_test.sh PROJECT_ROOT
set -u
ROOT="$1"
fail=0
layout=$(sed -n '/^## Layout/,/^## [^L]/p' "$ROOT/README.md" | grep '^    ')
[ -n "$layout" ] || { echo "FAIL README.md has no Layout section"; exit 1; }
# The first word of each entry is a path (continuation lines start with spaces).
while read -r path _; do
  [ -n "$path" ] || continue
  if [ ! -e "$ROOT/$path" ]; then echo "FAIL README Layout names '$path', which does not exist"; fail=1; fi
done < <(printf '%s\n' "$layout" | grep -E '^    [^ ]')
for d in "$ROOT"/src/obspace/*/; do
  name="src/obspace/$(basename "$d")"
  printf '%s\n' "$layout" | grep -qE "^    $name( |$)" || { echo "FAIL README Layout misses $name"; fail=1; }
done
# Top-level folders: the tracked ones (a checkout), else those on disk but
# the build, run and environment folders.
if [ -e "$ROOT/.git" ]; then
  tops=$(git -c safe.directory='*' -C "$ROOT" ls-files | grep / | cut -d/ -f1 | sort -u)
else
  tops=$(cd "$ROOT" && ls -d */ .ci 2>/dev/null | tr -d / | grep -vE '^(build.*|runs|\.venv)$')
fi
for t in $tops; do
  printf '%s\n' "$layout" | grep -qE "(^| )$t(/| )" || { echo "FAIL README Layout misses the folder $t/"; fail=1; }
done
[ $fail = 0 ] && echo "ok   readme-layout"
exit $fail
