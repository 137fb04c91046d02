#!/usr/bin/env bash
# docs/search.md's one-run benchmark tables (selections, Table 3, cost,
# learning and the target) are what scripts/one_run_benchmark.py computes
# from the committed records: results/one-run-idp, and results/one-run-hopper
# against the reproduction's paper search (results/repro/hopper); and the
# scaling summary is scripts/search_scaling.py's (results/one-run-scaling).
set -u -o pipefail
BIN="$1"
ROOT="$2"
check() {  # name, doc section start, doc section end, script arguments...
  local name="$1" from="$2" to="$3"
  shift 3
  local table doc
  table=$(python3 "$ROOT/scripts/one_run_benchmark.py" --bin "$BIN" "$@" | grep '^|') ||
    { echo "FAIL one_run_benchmark.py $*"; return 1; }
  doc=$(sed -n "/^$from/,/^$to/p" "$ROOT/docs/search.md" | grep '^|')
  if [ -n "$doc" ] && [ "$doc" = "$table" ]; then
    echo "ok   $name"
  else
    echo "FAIL docs/search.md's $name tables differ from scripts/one_run_benchmark.py $* (rerun it and paste its tables)"
    diff <(echo "$doc") <(echo "$table") | head
    return 1
  fi
}
rc=0
cd "$ROOT" || exit 1
check one-run-idp "### Measured: InvertedDoublePendulum" "### Hopper (3 seeds" results/one-run-idp || rc=1
check one-run-hopper "### Hopper (3 seeds" "### The target, on both tasks" \
  results/one-run-hopper --paper results/repro/hopper || rc=1
table=$(python3 "$ROOT/scripts/search_scaling.py" results/one-run-scaling | sed -n '/^| G | method | seeds |/,/^$/p' | grep '^|')
doc=$(sed -n '/search_scaling.py summary: begin/,/search_scaling.py summary: end/p' "$ROOT/docs/search.md" | grep '^|')
if [ -n "$doc" ] && [ "$doc" = "$table" ]; then echo "ok   one-run-scaling"; else
  echo "FAIL docs/search.md's scaling summary differs from scripts/search_scaling.py results/one-run-scaling"
  diff <(echo "$doc") <(echo "$table") | head; rc=1; fi
exit $rc
