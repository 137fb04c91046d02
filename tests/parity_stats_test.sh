#!/usr/bin/env bash
# docs/performance.md's learning-parity table is what scripts/parity_stats.py
# computes from the committed CSV exports (results/repro/parity*).
set -u
ROOT="$1"
table=$(python3 "$ROOT/scripts/parity_stats.py") || { echo "FAIL parity_stats.py: $table"; exit 1; }
doc=$(sed -n '/^#### Learning parity, from the stores/,/^The rule:/p' "$ROOT/docs/performance.md" | grep '^|')
[ -n "$doc" ] && [ "$doc" = "$table" ] && echo "ok   docs-parity-table" || { echo "FAIL docs/performance.md's parity table differs from scripts/parity_stats.py (rerun it and paste its table)"; diff <(echo "$doc") <(echo "$table") | head; exit 1; }
