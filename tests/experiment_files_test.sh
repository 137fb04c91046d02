#!/usr/bin/env bash
# Every committed experiment file (experiments/*.yaml, experiments/*/*.yaml)
# still reads and expands: `obspace run FILE --dry-run` exits 0, so a key
# renamed or a check tightened cannot leave a committed experiment that only
# fails when someone runs it.
set -u
BIN="$1"
ROOT="$2"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
rc=0
n=0
for f in "$ROOT"/experiments/*.yaml "$ROOT"/experiments/*/*.yaml; do
  n=$((n + 1))
  if out=$("$BIN" run "$f" --dry-run --out "$tmp/x" 2>&1); then
    :
  else
    echo "FAIL ${f#"$ROOT"/}: $(echo "$out" | tail -1)"
    rc=1
  fi
done
[ "$n" -gt 20 ] || { echo "FAIL only $n experiment files found under $ROOT/experiments"; rc=1; }
[ "$rc" = 0 ] && echo "ok   $n experiment files read and expand"
exit $rc
