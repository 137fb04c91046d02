#!/usr/bin/env bash
# Same-seed check of a refactor: runs fixed-seed trainings (and a small
# search) with one binary into a folder; run it with the binary before and
# after a change and compare the folders with --compare.
#   scripts/same_seed.sh BIN OUT          (e.g. build-repro/<old>/obspace /tmp/before)
#   scripts/same_seed.sh --compare A B    (exit 1 when any curve differs)
# The runs: IDP OAI 30k seed 0 (paper preset, eval every 5000), Hopper Ours
# 3000 steps seed 1 with learning_starts 1000, IDP OAI 8000 seed 3, and a
# search on IDP with K = 3000 from RS.
set -euo pipefail
if [ "${1:-}" = "--compare" ]; then
  a="$2"; b="$3"; status=0
  for f in $(cd "$a" && find . -name episodes.csv -o -name evaluations.csv -o -name scores.yaml -o -name search.journal | sort); do
    if cmp -s "$a/$f" "$b/$f"; then echo "same     $f"; else echo "DIFFERS  $f"; status=1; fi
  done
  exit $status
fi
bin="$1"; out="$2"
[ -x "$bin" ] || { echo "same_seed.sh: no binary '$bin'" >&2; exit 2; }
rm -rf "$out"; mkdir -p "$out"
"$bin" train --task inverted_double_pendulum --space oai --sac paper --steps 30000 --seed 0 \
  --set eval_freq=5000 --run "$out/idp_oai_s0" > "$out/idp_oai_s0.log" 2>&1
"$bin" train --task hopper --space ours --sac paper --steps 3000 --seed 1 \
  --set sac.learning_starts=1000 --set eval_freq=1000 --run "$out/hopper_ours_s1" > "$out/hopper_ours_s1.log" 2>&1
"$bin" train --task inverted_double_pendulum --space oai --sac paper --steps 8000 --seed 3 \
  --set eval_freq=2000 --run "$out/idp_oai_s3" > "$out/idp_oai_s3.log" 2>&1
"$bin" search --task inverted_double_pendulum --steps 3000 --seed 0 --jobs 1 --out "$out/idp_search" > "$out/idp_search.log" 2>&1
echo "same_seed.sh: runs of $bin in $out"
