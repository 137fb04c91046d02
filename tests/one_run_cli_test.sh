#!/usr/bin/env bash
# `obspace search --method masked | saliency | gates` end to end on
# InvertedDoublePendulum, CI-sized: the records (result.yaml with the
# method, the selector run and its steps; search.csv; the per-group table),
# a rerun that trains nothing, the report, the dry run, and one-line errors.
# Nothing here depends on what the runs learn (their numbers change with the
# CPU's kernels).
set -u
BIN="$1"
. "$(dirname "$0")/cli_lib.sh"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
small=(--steps 1500 --set sac.learning_starts=200 --set "sac.hidden=[16,16]" --jobs 1)
job=searches/search/inverted_double_pendulum/seed-0

for m in masked saliency gates; do
  out=$("$BIN" search --method "$m" "${small[@]}" --out "$tmp/$m" 2>&1); rc=$?
  r="$tmp/$m/$job/result.yaml"
  if [ $rc != 0 ] || [ ! -f "$r" ]; then echo "FAIL $m: rc $rc: $(tail -3 <<<"$out")"; fail=1; continue; fi
  grep -q "^method: $m$" "$r" && grep -q "^selector_steps: 1500$" "$r" && grep -q "^selector_trial: [0-9a-f]\{16\}$" "$r" \
    && grep -q '^selected_space: ' "$r" && ok=1 || ok=0
  rows=$(($(wc -l < "$tmp/$m/$job/search.csv") - 1))
  # The start and at least one candidate per group (IDP: C_1, C_1 dot, cartesian, previous action).
  [ "$ok" = 1 ] && [ "$rows" -ge 5 ] && echo "ok   $m records ($rows steps)" || { echo "FAIL $m records: $rows steps; $(cat "$r")"; fail=1; }
  grep -q "1 search(es): 0 done before, 1 now, 0 failed; 1 candidates trained" <<<"$out" && echo "ok   $m trains one run" \
    || { echo "FAIL $m: not one training: $(tail -2 <<<"$out")"; fail=1; }
  [ -f "$tmp/$m/report/report.html" ] && echo "ok   $m report" || { echo "FAIL $m: no report"; fail=1; }
  check "$m-rerun" 0 "1 done before, 0 now, 0 failed; 0 candidates trained" -- "$BIN" search --method "$m" "${small[@]}" --out "$tmp/$m"
done
# The masked method's evaluations are counted; the others evaluate nothing.
grep -Eq "^evaluation_steps: [1-9][0-9]*$" "$tmp/masked/$job/result.yaml" && echo "ok   masked evaluation steps" \
  || { echo "FAIL masked evaluation steps: $(cat "$tmp/masked/$job/result.yaml")"; fail=1; }
for m in masked saliency gates; do
  grep -Eq "^evaluation_seconds: [0-9]+\.[0-9]{3}$" "$tmp/$m/$job/result.yaml" && echo "ok   $m evaluation seconds" \
    || { echo "FAIL $m evaluation seconds: $(cat "$tmp/$m/$job/result.yaml")"; fail=1; }
done
# A masked search cut short (its journal holds two steps, no result) scores
# every step again on the selector: the same decisions, and its evaluation
# steps count the whole search, not the steps after the cut.
cp -r "$tmp/masked" "$tmp/masked-cut"
head -2 "$tmp/masked/$job/search.journal" > "$tmp/masked-cut/$job/search.journal"
rm "$tmp/masked-cut/$job/result.yaml"
out=$("$BIN" search --method masked "${small[@]}" --out "$tmp/masked-cut" 2>&1)
grep -q "scoring the 2 journal steps again on the selector run" <<<"$out" \
  && cmp -s "$tmp/masked/$job/search.csv" "$tmp/masked-cut/$job/search.csv" \
  && [ "$(grep ^evaluation_steps "$tmp/masked/$job/result.yaml")" = "$(grep ^evaluation_steps "$tmp/masked-cut/$job/result.yaml")" ] \
  && echo "ok   masked resume scores again" || { echo "FAIL masked resume: $(tail -3 <<<"$out"); $(cat "$tmp/masked-cut/$job/result.yaml")"; fail=1; }
for m in saliency gates; do
  t="$tmp/$m/$job/$m.csv"
  [ -f "$t" ] && [ "$(head -1 "$t")" = "group,dims,actor,critic,relative_actor,relative_critic,selected" ] \
    && [ "$(wc -l < "$t")" = 6 ] && echo "ok   $m.csv" || { echo "FAIL $m.csv: $(cat "$t" 2>&1)"; fail=1; }
done
# saliency_states (declared once in study/search_settings.cc): its flag,
# range check and records. At its default it stays out of search_job.txt
# (folders from before it keep their text); set, it is there and in
# result.yaml, and the gradients average over that many buffer states.
grep -q "^saliency_states" "$tmp/saliency/$job/search_job.txt" && { echo "FAIL saliency_states at its default in search_job.txt"; fail=1; } \
  || echo "ok   saliency_states left out at its default"
grep -q "^saliency_states: 4096$" "$tmp/saliency/$job/result.yaml" && echo "ok   saliency_states default in result.yaml" \
  || { echo "FAIL saliency_states default: $(cat "$tmp/saliency/$job/result.yaml")"; fail=1; }
"$BIN" search --method saliency --saliency-states 64 "${small[@]}" --out "$tmp/sal64" > /dev/null 2>&1
grep -q "^saliency_states: 64$" "$tmp/sal64/$job/search_job.txt" && grep -q "^saliency_states: 64$" "$tmp/sal64/$job/result.yaml" \
  && grep -q "^saliency_samples: 64$" "$tmp/sal64/$job/result.yaml" && echo "ok   saliency_states 64 recorded and used" \
  || { echo "FAIL saliency_states 64: $(cat "$tmp/sal64/$job/result.yaml" "$tmp/sal64/$job/search_job.txt" 2>&1 | head -30)"; fail=1; }
"$BIN" search --method saliency --saliency-reference strongest "${small[@]}" --out "$tmp/salmax" > /dev/null 2>&1
grep -q "^saliency_reference: strongest$" "$tmp/salmax/$job/search_job.txt" && grep -q "^saliency_reference: strongest$" "$tmp/salmax/$job/result.yaml" \
  && awk -F, 'NR > 1 && ($5 > 1.0000001 || $6 > 1.0000001) { bad = 1 } END { exit bad }' "$tmp/salmax/$job/saliency.csv" \
  && echo "ok   saliency_reference strongest: recorded, every relative score <= 1" \
  || { echo "FAIL saliency_reference strongest: $(cat "$tmp/salmax/$job/saliency.csv" "$tmp/salmax/$job/result.yaml" 2>&1 | head -20)"; fail=1; }
check saliency-reference 1 "--saliency-reference='max' must be start or strongest" -- "$BIN" search --method saliency --saliency-reference max "${small[@]}" --out "$tmp/e11"
check saliency-states 1 "--saliency-states=0 must be in 1..1000000" -- "$BIN" search --method saliency --saliency-states 0 "${small[@]}" --out "$tmp/e8"
check saliency-states-yaml 1 "searches.s.saliency_states=2.5 must be in 1..1000000" -- "$BIN" run /dev/stdin --out "$tmp/e9" <<<'{name: x, tasks: [inverted_double_pendulum], seeds: 1, steps: 1000, searches: {s: {steps: 1000, method: saliency, saliency_states: 2.5}}, spaces: ["search:s"]}'
check saliency-states-other 1 "--saliency-states is a setting of method saliency" -- "$BIN" search --method gates --saliency-states 64 "${small[@]}" --out "$tmp/e10"
# A masked selector's policy reads visibility inputs: deploy refuses it in one line.
sel=$(sed -n 's/^selector_trial: //p' "$tmp/masked/$job/result.yaml")
check deploy-masked-selector 1 "trained with mask groups" -- "$BIN" deploy "$tmp/masked/trials/$sel" --out "$tmp/dep"
[ ! -e "$tmp/dep" ] && echo "ok   deploy-masked-selector wrote nothing" || { echo "FAIL deploy wrote $tmp/dep"; fail=1; }
# play and the robustness sweep act on it with every group visible.
check play-masked-selector 0 "^episode 0" -- "$BIN" play --run "$tmp/masked/trials/$sel" --episodes 1

check dry-run 0 "one gates selector run of K = 1500" -- "$BIN" search --method gates "${small[@]}" --out "$tmp/dry" --dry-run
[ ! -e "$tmp/dry" ] && echo "ok   dry-run wrote nothing" || { echo "FAIL dry run wrote $tmp/dry"; fail=1; }
check bad-method 1 "method 'lasso' is not a search method; valid: paper, masked, saliency, gates" -- "$BIN" search --method lasso "${small[@]}" --out "$tmp/e1"
one_line_error bad-method "$BIN" search --method lasso "${small[@]}" --out "$tmp/e1"
check method-fast 1 "race is the paper search's fast mode" -- "$BIN" search --method masked --fast "${small[@]}" --out "$tmp/e2"
check mask-rate 1 "--mask-rate=1.5 must be in \(0, 1\)" -- "$BIN" search --method masked --mask-rate 1.5 "${small[@]}" --out "$tmp/e3"
check mask-rate-other 1 "--mask-rate is a setting of method masked" -- "$BIN" search --method saliency --mask-rate 0.3 "${small[@]}" --out "$tmp/e4"
check gate-penalty 1 "--gate-penalty=-1 must be a finite number > 0" -- "$BIN" search --method gates --gate-penalty -1 "${small[@]}" --out "$tmp/e5"
check critic-space 1 "critic_space is for method paper" -- "$BIN" run /dev/stdin --out "$tmp/e6" <<<'{name: x, tasks: [inverted_double_pendulum], seeds: 1, steps: 1000, searches: {s: {steps: 1000, method: saliency, critic_space: gc}}, spaces: ["search:s"]}'
for e in e1 e2 e3 e4 e5 e6 e8 e9 e10 e11; do [ -e "$tmp/$e" ] && { echo "FAIL $e: an error wrote $tmp/$e"; fail=1; }; done
check set-lasso-torch 1 "lasso_groups=.* is invalid" -- "$BIN" train --task inverted_double_pendulum --space rs,c1_dot --steps 300 --set lasso_groups=v=c1_dot --set sac.backend=torch --run "$tmp/e7"
exit $fail
