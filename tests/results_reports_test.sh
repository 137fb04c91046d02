#!/usr/bin/env bash
# The committed results regenerate: for every results folder with a store
# (results/*/, results/repro/*/), `obspace report` run on the committed files
# alone (no trial folders, checkpoints or running experiment) writes the
# report that is committed beside them: the same files, the same tables
# (table.md, table.csv) byte for byte, and the same figures and page byte for
# byte when this gnuplot is the one that drew the committed ones (another
# gnuplot draws the same data with other coordinates). docs/reproduction.md
# and docs/search.md quote these reports, so a change to the report code
# that moves a committed number fails here.
# Usage: results_reports_test.sh OBSPACE_BINARY PROJECT_ROOT
set -u -o pipefail
BIN="$1"
ROOT="$2"
fail=0
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

# What is committed: HEAD's files (a running experiment may be changing the
# working tree's stores). A tree without .git (an unpacked archive) is what
# was committed and is copied as it is, without run folders.
if [ -e "$ROOT/.git" ]; then
  # safe.directory: CI runs as root on a checkout another user may own.
  if ! err=$(git -c safe.directory='*' -C "$ROOT" archive HEAD results 2>&1 >"$tmp/results.tar"); then
    echo "FAIL git archive HEAD results in $ROOT: $err"; exit 1
  fi
  tar -x -C "$tmp" -f "$tmp/results.tar" || { echo "FAIL cannot unpack the committed results"; exit 1; }
else
  (cd "$ROOT" && tar -c --exclude=trials --exclude=run results) | tar -x -C "$tmp" \
    || { echo "FAIL cannot copy $ROOT/results"; exit 1; }
fi

gnuplot_of() { grep -o -m1 "Produced by GNUPLOT[^<]*" "$1" 2>/dev/null; }

n=0
# Folders with a store, and folders of probes alone (no store until their
# trial stage runs) that have a committed report.
for dir in "$tmp"/results/*/ "$tmp"/results/repro/*/; do
  dir=${dir%/}
  [ -f "$dir/store.sqlite" ] || { [ -d "$dir/report" ] && [ -d "$dir/probes" ]; } || continue
  name=${dir#"$tmp"/}
  n=$((n + 1))
  if [ ! -d "$dir/report" ]; then echo "FAIL $name: has a store but no committed report/"; fail=1; continue; fi
  old="$tmp/committed/$name/report"
  mkdir -p "$(dirname "$old")"
  mv "$dir/report" "$old"
  if ! out=$("$BIN" report "$dir" 2>&1); then
    echo "FAIL $name: obspace report failed: $out"; fail=1; continue
  fi
  new="$dir/report"
  bad_here=""
  if [ "$(cd "$old" && ls | sort)" != "$(cd "$new" && ls | sort)" ]; then
    bad_here="other files: committed [$(cd "$old" && ls | tr '\n' ' ')] regenerated [$(cd "$new" && ls | tr '\n' ' ')]"
  else
    for f in table.md table.csv; do
      [ -f "$old/$f" ] && ! cmp -s "$old/$f" "$new/$f" && bad_here+=" $f differs:$(diff "$old/$f" "$new/$f" | head -6 | tr '\n' ' ')"
    done
    svg=$(cd "$old" && ls *.svg 2>/dev/null | head -1)
    if [ -n "$svg" ] && [ "$(gnuplot_of "$old/$svg")" = "$(gnuplot_of "$new/$svg")" ]; then
      for f in $(cd "$old" && ls *.svg *.png report.html 2>/dev/null); do
        cmp -s "$old/$f" "$new/$f" || bad_here+=" $f differs (same gnuplot)"
      done
      how="tables, figures and page byte for byte"
    else
      how="tables byte for byte; figures drawn by another gnuplot ($(gnuplot_of "$old/$svg") committed), not compared"
    fi
  fi
  if [ -z "$bad_here" ]; then
    echo "ok   $name: report regenerates ($(ls "$new" | wc -l) files; $how)"
  else
    echo "FAIL $name: the regenerated report differs from the committed one (scripts/repro.sh --snapshot NAME, or obspace report DIR, then commit):$bad_here"
    fail=1
  fi
done
if [ "$n" = 0 ]; then echo "FAIL no results folder with a store or a report under $ROOT/results"; fail=1; fi
[ "$fail" = 0 ] && echo "ok   $n results folders checked" || echo "FAIL among $n results folders checked"
exit $fail
