#!/usr/bin/env bash
# docs/performance.md's learning-parity table is what scripts/parity_stats.py
# computes from the committed CSV exports (results/repro/parity*), and so is
# docs/reproduction.md's table of SB3 beside obspace (results/repro/sb3_*).
set -u
ROOT="$1"
out=$(python3 "$ROOT/scripts/parity_stats.py" --check 2>&1) || { echo "FAIL parity_stats.py --check: $out"; exit 1; }
grep -q "parity_stats: checks passed" <<<"$out" && echo "ok   parity-rule-checks" || { echo "FAIL no checks line"; exit 1; }
table=$(python3 "$ROOT/scripts/parity_stats.py" --engines) || { echo "FAIL parity_stats.py: $table"; exit 1; }
doc=$(sed -n '/^#### Learning parity, from the stores/,/^The rule:/p' "$ROOT/docs/performance.md" | grep '^|')
[ -n "$doc" ] && [ "$doc" = "$table" ] && echo "ok   docs-parity-table" || { echo "FAIL docs/performance.md's parity table differs from scripts/parity_stats.py (rerun it and paste its table)"; diff <(echo "$doc") <(echo "$table") | head; exit 1; }
# docs/reproduction.md's table of SB3's SAC beside obspace's (issue 38).
table=$(python3 "$ROOT/scripts/parity_stats.py" --sb3) || { echo "FAIL parity_stats.py --sb3: $table"; exit 1; }
doc=$(sed -n '/^### Against Stable-Baselines3 on this machine/,/^## /p' "$ROOT/docs/reproduction.md" | grep '^|')
[ -n "$doc" ] && [ "$doc" = "$table" ] && echo "ok   docs-sb3-parity-table" || { echo "FAIL docs/reproduction.md's SB3 table differs from scripts/parity_stats.py --update-doc"; diff <(echo "$doc") <(echo "$table") | head; exit 1; }
