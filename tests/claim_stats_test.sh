#!/usr/bin/env bash
# docs/reproduction.md's table of tests behind the verdicts is what
# scripts/claim_stats.py computes from the committed CSV exports, and the
# script's statistics pass their hand-computed checks.
set -u
ROOT="$1"
out=$(python3 "$ROOT/scripts/claim_stats.py" --check) || { echo "FAIL claim_stats.py: $out"; exit 1; }
grep -q "claim_stats: checks passed" <<<"$out" && echo "ok   claim-stats-checks" || { echo "FAIL no checks line"; exit 1; }
table=$(grep -v "checks passed" <<<"$out")
doc=$(sed -n '/^## Tests behind the verdicts/,/^IDP rows are/p' "$ROOT/docs/reproduction.md" | grep '^|')
[ -n "$doc" ] && [ "$doc" = "$table" ] && echo "ok   docs-claim-table" || { echo "FAIL docs/reproduction.md's verdict table differs from scripts/claim_stats.py"; diff <(echo "$doc") <(echo "$table") | head; exit 1; }
