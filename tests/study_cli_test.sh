#!/usr/bin/env bash
# End-to-end checks of `obspace run`: dry run, kill -9 mid-run and resume
# (nothing finished is lost or rerun; unfinished trials resume from their
# checkpoints), MPI with 3 ranks on localhost, report and export, bad stores.
set -u
BIN="$1"
fail=0
ok() { echo "ok   $1"; }
bad() { echo "FAIL $1"; fail=1; }
# Two exported experiment folders have the same evaluations (trial id, step, returns).
same_evals() { diff <(cut -d, -f1,5- "$1/csv/evaluations.csv" | sort) <(cut -d, -f1,5- "$2/csv/evaluations.csv" | sort) > /dev/null; }
tmp=$(mktemp -d)
trap 'pkill -9 -f "exp-dir $tmp" 2>/dev/null; pkill -9 -f "dir $tmp" 2>/dev/null; rm -rf "$tmp"' EXIT

cat > "$tmp/exp.yaml" <<'YAML'
name: killtest
tasks: [inverted_double_pendulum]
spaces: [oai, rs]
seeds: 2
steps: 2400
sac_preset: paper
eval_freq: 600
eval_episodes: 2
test_episodes: 2
log_interval: 600
checkpoint_freq: 300
report_at: [1200, 2400, 3000]
YAML

out=$("$BIN" run "$tmp/exp.yaml" --dry-run --out "$tmp/k" 2>&1)
[ "$(grep -c inverted_double_pendulum <<<"$out")" = 4 ] && ok dry-run-lists-4 || bad "dry-run: $out"
ids1=$(grep inverted <<<"$out" | awk '{print $1}' | sort)
ids2=$("$BIN" run "$tmp/exp.yaml" --dry-run --out "$tmp/k" 2>&1 | grep inverted | awk '{print $1}' | sort)
[ "$ids1" = "$ids2" ] && ok stable-ids || bad stable-ids

# Start, wait until one trial is done and a running one has a checkpoint, kill -9 the pool.
"$BIN" run "$tmp/exp.yaml" --out "$tmp/k" --jobs 2 --no-report > "$tmp/run1.log" 2>&1 &
pool=$!
for _ in $(seq 1 600); do
  done_n=$(grep -c "^done " "$tmp/run1.log" 2>/dev/null)
  # A trial still running (no outcome yet) that already has a checkpoint.
  ck=0
  for d in "$tmp"/k/trials/*/; do
    [ -f "$d/checkpoint.ckpt" ] && [ ! -f "$d/outcome.txt" ] && ck=$((ck + 1))
  done
  [ "$done_n" -ge 1 ] && [ "$ck" -ge 1 ] && break
  sleep 0.2
done
kill -9 $pool 2>/dev/null; wait $pool 2>/dev/null
sleep 1
if pgrep -f "exp-dir $tmp/k" >/dev/null; then bad "children survived the killed pool"; else ok children-die-with-pool; fi
first_done=$(grep "^done " "$tmp/run1.log" | head -1 | awk '{print $2}')
[ -n "$first_done" ] && ok "one-trial-done-before-kill ($first_done)" || bad "no trial finished before the kill: $(cat "$tmp/run1.log")"

"$BIN" run "$tmp/exp.yaml" --out "$tmp/k" --jobs 2 > "$tmp/run2.log" 2>&1
rc=$?
[ $rc = 0 ] && ok resume-run-exit-0 || bad "resume run exit $rc: $(tail -5 "$tmp/run2.log")"
grep -q "already done" "$tmp/run2.log" && ! grep -q "^done $first_done" "$tmp/run2.log" && ok finished-trial-not-rerun || bad "finished trial rerun: $(cat "$tmp/run2.log")"
grep -qs "resuming from checkpoint" "$tmp"/k/trials/*/trial.log && ok unfinished-trial-resumed-from-checkpoint || bad "no trial resumed from a checkpoint"
"$BIN" export "$tmp/k" --csv > /dev/null 2>&1 && ok export || bad export
n_done=$(grep -c ",done," "$tmp/k/csv/trials.csv" 2>/dev/null)
[ "$n_done" = 4 ] && ok all-4-trials-done || bad "trials.csv: $(cat "$tmp/k/csv/trials.csv" 2>/dev/null)"
[ -f "$tmp/k/report/report.html" ] && ok report-written || bad "no report: $(tail -3 "$tmp/run2.log")"
# report_at: each space's return at 1200 and 2400 steps over its 2 seeds;
# none trained 3000 steps.
grep -q "^## Return at fixed steps on inverted_double_pendulum" "$tmp/k/report/table.md" \
  && grep -q "| space | seeds | return at 1200 steps | return at 2400 steps | return at 3000 steps |" "$tmp/k/report/table.md" \
  && [ "$(sed -n '/^## Return at fixed steps/,/^## [^R]/p' "$tmp/k/report/table.md" \
          | grep -cE '^\| (oai|rs) \| 2 \| -?[0-9.]+ \[-?[0-9.]+, -?[0-9.]+\] \| -?[0-9.]+ \[-?[0-9.]+, -?[0-9.]+\] \| - \|$')" = 2 ] \
  && ok report-returns-at-steps || bad "no returns-at-steps table: $(grep -A5 'Return at' "$tmp/k/report/table.md")"
# The report says which kernels trained the runs (their provenance): here
# one process's, 4 runs; a store whose runs name two kernels lists both.
numerics() { sed -n '/^## Numerics: the kernels that trained/,/^## /p' "$1" | grep '^| inverted_double_pendulum | trials | '; }
[ "$(numerics "$tmp/k/report/table.md" | grep -c '| 4 |$')" = 1 ] && [ "$(numerics "$tmp/k/report/table.md" | wc -l)" = 1 ] \
  && ok report-names-kernels || bad "numerics table: $(numerics "$tmp/k/report/table.md")"
mkdir -p "$tmp/kn" && cp "$tmp/k/store.sqlite" "$tmp/k/run.yaml" "$tmp/k/experiment.yaml" "$tmp/kn/" 2>/dev/null
sqlite3 "$tmp/kn/store.sqlite" "UPDATE trial_provenance SET provenance = 'obspace 0.1.0 (0000000); MuJoCo 2.2.2; OtherBLAS 1.0' WHERE trial_id = (SELECT trial_id FROM trial_provenance ORDER BY trial_id LIMIT 1)"
if "$BIN" report "$tmp/kn" > "$tmp/kn.log" 2>&1 && numerics "$tmp/kn/report/table.md" | grep -q '| OtherBLAS 1.0 | 1 |$' \
   && [ "$(numerics "$tmp/kn/report/table.md" | grep -c '| 3 |$')" = 1 ]; then
  ok report-names-two-kernels
else
  bad "numerics with two kernels: $(tail -2 "$tmp/kn.log") $(numerics "$tmp/kn/report/table.md" 2>/dev/null)"
fi
n_eval=$(grep -c "^[0-9a-f]\{16\}," "$tmp/k/csv/evaluations.csv" 2>/dev/null)
[ "$n_eval" = 16 ] && ok "evaluations-complete (16 rows)" || bad "evaluations.csv has $n_eval rows, want 16"
"$BIN" run "$tmp/exp.yaml" --out "$tmp/k" --no-report > "$tmp/run3.log" 2>&1
grep -q "4 already done, 0 completed now" "$tmp/run3.log" && ok third-run-does-nothing || bad "third run: $(cat "$tmp/run3.log")"

# Lockstep: all 4 trials in one process on one slot, killed -9 once every
# member has a checkpoint, then resumed: the local pool's results.
"$BIN" run "$tmp/exp.yaml" --out "$tmp/l" --jobs 1 --lockstep 4 --no-report > "$tmp/lock0.log" 2>&1 &
pool=$!
for _ in $(seq 1 600); do
  [ "$(ls "$tmp"/l/trials/*/checkpoint.ckpt 2>/dev/null | wc -l)" = 4 ] && break
  sleep 0.1
done
kill -9 $pool 2>/dev/null; wait $pool 2>/dev/null
sleep 1
[ "$(ls "$tmp"/l/trials/*/outcome.txt 2>/dev/null | wc -l)" = 0 ] && ok lockstep-killed-mid-run || bad "lockstep group finished before the kill"
"$BIN" run "$tmp/exp.yaml" --out "$tmp/l" --jobs 1 --lockstep 4 --no-report > "$tmp/lock.log" 2>&1
rc=$?
[ "$(cat "$tmp"/l/trials/*/trial.log | grep -c "resuming from checkpoint")" = 4 ] && ok lockstep-members-resumed || bad "lockstep members did not resume: $(cat "$tmp"/l/trials/*/trial.log | head -5)"
[ $rc = 0 ] && ok lockstep-exit-0 || bad "lockstep run exit $rc: $(tail -5 "$tmp/lock.log")"
n_logs=$(ls "$tmp"/l/trials/*/trial.log 2>/dev/null | wc -l)
[ "$n_logs" = 1 ] && ok "lockstep-one-process (1 trial.log)" || bad "lockstep ran $n_logs processes"
"$BIN" export "$tmp/l" --csv > /dev/null 2>&1
[ "$(grep -c ",done," "$tmp/l/csv/trials.csv" 2>/dev/null)" = 4 ] && ok lockstep-all-done || bad "lockstep trials: $(cat "$tmp/l/csv/trials.csv" 2>/dev/null)"
same_evals "$tmp/k" "$tmp/l" && ok lockstep-equals-local-pool || bad "lockstep evaluations differ from the local pool's"

# MPI: 3 ranks (1 scheduler + 2 workers) on localhost.
if command -v mpirun >/dev/null; then
  export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
  mpirun --oversubscribe -n 3 "$BIN" run "$tmp/exp.yaml" --out "$tmp/m" --no-report > "$tmp/mpi.log" 2>&1
  rc=$?
  [ $rc = 0 ] && ok mpi-exit-0 || bad "mpirun exit $rc: $(tail -5 "$tmp/mpi.log")"
  grep -q "rank 1 done" "$tmp/mpi.log" && grep -q "rank 2 done" "$tmp/mpi.log" && ok mpi-both-workers-ran || bad "mpi: $(cat "$tmp/mpi.log")"
  "$BIN" export "$tmp/m" --csv > /dev/null 2>&1
  [ "$(grep -c ",done," "$tmp/m/csv/trials.csv" 2>/dev/null)" = 4 ] && ok mpi-all-done || bad "mpi trials: $(cat "$tmp/m/csv/trials.csv" 2>/dev/null)"
  # Same seeds, same configs: MPI and the local pool give identical evaluations.
  same_evals "$tmp/k" "$tmp/m" && ok mpi-equals-local-pool || bad "MPI evaluations differ from the local pool's"
else
  bad "mpirun not installed"
fi

# Search and probe stages: candidates through the store and the pool, kill -9
# and resume, Table 3 / Figure 3 / panels in the report, MPI.
cat > "$tmp/search.yaml" <<'YAML'
name: stagetest
tasks: [inverted_double_pendulum]
searches:
  s: {steps: 1500, probe_episodes: 2}
spaces: [rs, "search:s"]
figures:
  - {title: "selected vs rs", spaces: [rs, "search:s"]}
probes:
  - {task: inverted_double_pendulum, space: "oai,noise", dropout: [0.1], steps: 1500, episodes: 2}
seeds: 1
steps: 1500
sac_preset: paper
eval_freq: 500
eval_episodes: 2
test_episodes: 2
log_interval: 500
checkpoint_freq: 0
YAML
"$BIN" run "$tmp/search.yaml" --out "$tmp/sa" --jobs 2 > "$tmp/sa.log" 2>&1
rc=$?
sel_a=$(grep -o 'selected_space: .*' "$tmp/sa/searches/s/inverted_double_pendulum/seed-0/result.yaml" 2>/dev/null)
[ $rc = 0 ] && [ -n "$sel_a" ] && ok "search-stage-runs ($sel_a)" || bad "search stage: rc $rc: $(tail -5 "$tmp/sa.log")"
grep -q "Table 3, search:s" "$tmp/sa/report/table.md" 2>/dev/null && ok report-has-table3 || bad "no Table 3 in the report"
grep -q "Figure 3, " "$tmp/sa/report/report.html" 2>/dev/null && [ -f "$tmp/sa/report/importance_inverted_double_pendulum_oai_noise.png" ] \
  && [ -z "$(ls "$tmp/sa/report" | grep -v '\.\(png\|svg\|html\|md\|csv\)$' | grep -vx clips)" ] \
  && ok report-has-figure3 || bad "no Figure 3 in the report: $(ls "$tmp/sa/report" 2>/dev/null)"
[ -f "$tmp/sa/report/curves_inverted_double_pendulum_selected_vs_rs.png" ] && ok report-has-panel || bad "no panel figure"
# Before the trial stage makes the store (a folder of probes alone, still
# running), the report shows the probes finished so far.
mkdir -p "$tmp/po" && cp "$tmp/sa/run.yaml" "$tmp/sa/experiment.yaml" "$tmp/po/" && cp -r "$tmp/sa/probes" "$tmp/po/"
"$BIN" report "$tmp/po" > "$tmp/po.log" 2>&1 && grep -q "Figure 3, " "$tmp/po/report/table.md" \
  && ! grep -q "Aggregate across tasks" "$tmp/po/report/table.md" && [ ! -e "$tmp/po/store.sqlite" ] \
  && ok report-of-probes-without-store || bad "report of probes without a store: $(tail -2 "$tmp/po.log")"
grep -q "search:s" "$tmp/sa/report/table.md" && ok search-space-in-grid || bad "search:s not in the grid table"
grep -q "Search decisions, search:s on inverted_double_pendulum, seed 0" "$tmp/sa/report/table.md" \
  && grep -q "| 0 | (start) | rs | " "$tmp/sa/report/table.md" && ok report-has-search-decisions || bad "no decision table"
# The paper's search and its fast mode in one experiment: a run both need is
# trained once (the raced twin that was not stopped, the selected space's
# 200k-step trial) and the numbers are those of the paper's search alone.
# The fast mode races under a margin of twice the incumbent's running All
# (0.5:2): on IDP, whose returns are positive, no candidate can stop, so
# every raced candidate is its paper twin and both searches select the same
# space on any CPU (which space does not matter). The search `o` starts
# from oai@h2 with its one group already in it (no candidate): it selects
# oai@h2, a space the search from RS (history 1) can never select, so its
# trial is not search:s's (its numbers differ): both branches, whatever the
# kernels' numbers.
sed 's/^  s: {steps: 1500, probe_episodes: 2}$/&\n  f: {steps: 1500, probe_episodes: 2, race: "0.5:2"}\n  o: {steps: 1500, probe_episodes: 2, start: "oai@h2", grouping: custom, groups: {inside: [oai]}, prune: false}/; s/^spaces: \[rs, "search:s"\]$/spaces: [rs, "search:s", "search:f", "search:o"]/; /^probes:/,/^  - {task/d' \
  "$tmp/search.yaml" > "$tmp/twin.yaml"
"$BIN" run "$tmp/twin.yaml" --out "$tmp/tw" --jobs 2 --no-report > "$tmp/tw.log" 2>&1; rc=$?
"$BIN" export "$tmp/tw" --csv > /dev/null 2>&1; "$BIN" export "$tmp/sa" --csv > /dev/null 2>&1
evals_of() { awk -F, -v s="$2" '$3 == s {print $5","$6","$7","$8}' "$1/csv/evaluations.csv"; }
[ $rc = 0 ] && grep -q '^  f: ' "$tmp/twin.yaml" \
  && cmp -s "$tmp/sa/searches/s/inverted_double_pendulum/seed-0/search.journal" "$tmp/tw/searches/s/inverted_double_pendulum/seed-0/search.journal" \
  && [ -n "$(evals_of "$tmp/sa" search:s)" ] && [ "$(evals_of "$tmp/sa" search:s)" = "$(evals_of "$tmp/tw" search:s)" ] \
  && ok "paper-and-fast-search-same-numbers" || bad "paper and fast search together: rc $rc: $(tail -3 "$tmp/tw.log")"
sel_f=$(grep -o 'selected_space: .*' "$tmp/tw/searches/f/inverted_double_pendulum/seed-0/result.yaml" 2>/dev/null)
[ -n "$sel_f" ] && [ "$sel_f" = "$sel_a" ] && ok "fast-search-never-stopped-same-selection" || bad "search:f selected '$sel_f', search:s '$sel_a'"
grep -qE "search:f seed 0\)(:| is) the same run as trial" "$tmp/tw.log" && [ "$(evals_of "$tmp/tw" search:f)" = "$(evals_of "$tmp/sa" search:s)" ] \
  && [ -f "$(ls -d "$tmp"/tw/trials/*/same_run.txt | head -1)" ] && ok same-selection-trained-once \
  || bad "search:f not taken from search:s: $(grep 'same run' "$tmp/tw.log" | head -3)"
sel_o=$(grep -o 'selected_space: .*' "$tmp/tw/searches/o/inverted_double_pendulum/seed-0/result.yaml" 2>/dev/null)
{ [ "$sel_o" = 'selected_space: "oai@h2"' ] || [ "$sel_o" = 'selected_space: oai@h2' ]; } \
  && [ -n "$(evals_of "$tmp/tw" search:o)" ] && [ "$(evals_of "$tmp/tw" search:o)" != "$(evals_of "$tmp/tw" search:s)" ] \
  && ok other-selection-not-taken-from-search-s || bad "search:o ('$sel_o'): $(grep 'search:o' "$tmp/tw.log" | tail -3)"
grep -q "candidate .*: the same run as trial .* (its record taken)" "$tmp/tw.log" \
  && ok raced-twin-trained-once || bad "no candidate took its twin's run: $(grep -c candidate "$tmp/tw.log") candidate lines"
# obspace search ends with a report of its folder: candidates' curves, decisions, selected space.
"$BIN" search --task inverted_double_pendulum --steps 600 --set sac.learning_starts=100 --no-prune --out "$tmp/ss" > "$tmp/ss.log" 2>&1
rc=$?
grep -q "^report: $tmp/ss/report/report.html" "$tmp/ss.log" && [ $rc = 0 ] && ok search-prints-report || bad "search report: rc $rc $(tail -3 "$tmp/ss.log")"
sel_s=$(grep -o 'selected_space: .*' "$tmp/ss/searches/search/inverted_double_pendulum/seed-0/result.yaml" | sed 's/selected_space: //; s/"//g')
grep -q "Selected space: $sel_s " "$tmp/ss/report/table.md" && grep -q "training episode return" "$tmp/ss/report/report.html" \
  && [ -f "$tmp/ss/report/curves_inverted_double_pendulum.png" ] && ok search-report-contents || bad "search report contents: $(head -20 "$tmp/ss/report/table.md")"
rm -rf "$tmp/ss/report"
"$BIN" report "$tmp/ss" > /dev/null 2>&1 && [ -f "$tmp/ss/report/report.html" ] && ok report-of-a-search-folder || bad "obspace report on a search folder"
# Kill the stage after its first finished candidate, then resume: the same
# result, finished candidates reused, not retrained.
"$BIN" run "$tmp/search.yaml" --out "$tmp/sb" --jobs 2 --no-report > "$tmp/sb1.log" 2>&1 &
pool=$!
for _ in $(seq 1 600); do
  grep -q "step 1:" "$tmp/sb1.log" 2>/dev/null && break
  sleep 0.2
done
kill -9 $pool 2>/dev/null; wait $pool 2>/dev/null
sleep 1
"$BIN" run "$tmp/search.yaml" --out "$tmp/sb" --jobs 2 --no-report > "$tmp/sb2.log" 2>&1
sel_b=$(grep -o 'selected_space: .*' "$tmp/sb/searches/s/inverted_double_pendulum/seed-0/result.yaml" 2>/dev/null)
[ -n "$sel_b" ] && [ "$sel_a" = "$sel_b" ] && ok "search-resume-same-result" || bad "resumed search: '$sel_b' vs '$sel_a': $(tail -5 "$tmp/sb2.log")"
grep -q "resuming with" "$tmp/sb2.log" && ok search-resumed-from-journal || bad "no journal resume: $(head -5 "$tmp/sb2.log")"
[ "$(grep -c "step 0:" "$tmp/sb2.log")" = 0 ] && ok finished-candidates-not-rerun || bad "the start space was retrained after resume"
# MPI: rank 0 runs the stages, the grid goes to the workers.
if command -v mpirun >/dev/null; then
  mpirun --oversubscribe -n 3 "$BIN" run "$tmp/search.yaml" --out "$tmp/sm" --no-report > "$tmp/sm.log" 2>&1
  rc=$?
  sel_m=$(grep -o 'selected_space: .*' "$tmp/sm/searches/s/inverted_double_pendulum/seed-0/result.yaml" 2>/dev/null)
  [ $rc = 0 ] && [ "$sel_m" = "$sel_a" ] && ok mpi-search-stage || bad "mpi search stage: rc $rc '$sel_m': $(tail -5 "$tmp/sm.log")"
fi
printf 'tasks: [hopper]\nspaces: ["search:x"]\n' > "$tmp/bad3.yaml"
err=$("$BIN" run "$tmp/bad3.yaml" --dry-run 2>&1); rc=$?
[ $rc != 0 ] && grep -q "search:x" <<<"$err" && [ "$(wc -l <<<"$err")" = 1 ] && ok unknown-search-error || bad "unknown search: $err"

# The fast search mode for real (IDP, K = 1500): the search record has the
# race's columns and says how many candidates stopped early as the log does
# (how many stop depends on the CPU's numbers: race_test.cc drives stops
# with scripted curves), a rerun is done
# before, a paper-mode folder is not taken for it, and a bad rule is one line.
"$BIN" search --task inverted_double_pendulum --steps 1500 --fast --no-prune --jobs 2 --out "$tmp/fast" > "$tmp/fast1.log" 2>&1; rc=$?
fcsv="$tmp/fast/searches/search/inverted_double_pendulum/seed-0/search.csv"
stopped=$(tail -n +2 "$fcsv" 2>/dev/null | awk -F, '$(NF-2) > 0' | wc -l)
[ $rc = 0 ] && head -1 "$fcsv" | grep -q "stopped_at,race_score,race_limit" \
  && grep -q "candidate_steps" "$tmp/fast/searches/search/inverted_double_pendulum/seed-0/result.yaml" \
  && grep -q "fast mode: $stopped of [0-9]* candidates stopped early" "$tmp/fast1.log" \
  && grep -q "| stopped at | running All there / limit |" "$tmp/fast/report/table.md" \
  && ok "fast-search ($stopped stopped early)" || bad "fast search: rc $rc, $stopped stopped: $(tail -5 "$tmp/fast1.log")"
"$BIN" search --task inverted_double_pendulum --steps 1500 --fast --no-prune --jobs 2 --out "$tmp/fast" > "$tmp/fast2.log" 2>&1
grep -q "1 done before" "$tmp/fast2.log" && ok fast-search-rerun-done || bad "fast rerun: $(tail -3 "$tmp/fast2.log")"
cp "$tmp/fast/search.yaml" "$tmp/fast-search.yaml"
err=$("$BIN" search --task inverted_double_pendulum --steps 2000 --fast --no-prune --jobs 2 --out "$tmp/fast" 2>&1 >/dev/null); rc=$?
[ $rc != 0 ] && grep -q "'K: 1500' -> 'K: 2000'" <<<"$err" && [ "$(wc -l <<<"$err")" = 1 ] \
  && cmp -s "$tmp/fast/search.yaml" "$tmp/fast-search.yaml" && ok search-folder-of-other-K-refused \
  || bad "another K in a search folder: rc $rc: $err"
err=$("$BIN" search --task inverted_double_pendulum --steps 1500 --no-prune --jobs 2 --out "$tmp/fast" 2>&1 >/dev/null); rc=$?
[ $rc != 0 ] && grep -q "race" <<<"$err" && ok fast-folder-not-reused-by-paper-mode || bad "paper mode in a fast folder: rc $rc: $err"
err=$("$BIN" search --task inverted_double_pendulum --race 0.5:-1 --out "$tmp/fast3" 2>&1); rc=$?
[ $rc != 0 ] && grep -q "0.5:-1" <<<"$err" && [ "$(wc -l <<<"$err")" = 1 ] && ok bad-race-error || bad "bad race: $err"

# An experiment's dry run names each search's mode (the fast rule, a fixed critic).
cat > "$tmp/fastexp.yaml" <<'YAML'
name: fastexp
tasks: [inverted_double_pendulum]
searches:
  paper: {steps: 1500}
  fast: {steps: 1500, race: default, critic_space: gc}
seeds: 1
YAML
out=$("$BIN" run "$tmp/fastexp.yaml" --dry-run --out "$tmp/fastexp" 2>&1)
grep "search paper" <<<"$out" | grep -vq race && grep "search fast" <<<"$out" | grep -q "race 0.25:0.1,0.5:0.05, critic gc" \
  && ok dry-run-names-search-mode || bad "dry-run search lines: $out"

# An asymmetric critic and the robustness stage: both critics train, each
# finished trial gets a robustness file, a rerun evaluates nothing again, and
# the report has the robustness tables and sweep figures.
cat > "$tmp/rob.yaml" <<'YAML'
name: robtest
tasks: [inverted_double_pendulum]
spaces: ["rs@realistic"]
critic_spaces: [same, gc]
seeds: 1
steps: 600
sac_preset: paper
eval_freq: 300
eval_episodes: 1
test_episodes: 1
log_interval: 300
robustness: {corruptions: [dropout=0.5, "noise=0.1;delay=1"], episodes: 2}
YAML
"$BIN" run "$tmp/rob.yaml" --out "$tmp/rob" --jobs 2 > "$tmp/rob1.log" 2>&1; rc=$?
n_rob=$(ls "$tmp/rob/robustness/"*.yaml 2>/dev/null | wc -l)
[ $rc = 0 ] && [ "$n_rob" = 2 ] && grep -q "robustness of 2 trials now" "$tmp/rob1.log" && ok robustness-stage || bad "robustness stage: rc $rc, $n_rob files: $(tail -5 "$tmp/rob1.log")"
grep -qs "critic_space: gc" "$tmp"/rob/trials/*/config.yaml && ok critic-space-trial || bad "no trial trained with critic_space gc"
"$BIN" run "$tmp/rob.yaml" --out "$tmp/rob" --jobs 2 > "$tmp/rob2.log" 2>&1
grep -q "robustness of 0 trials now, 2 before" "$tmp/rob2.log" && ok robustness-resumes || bad "robustness rerun: $(tail -3 "$tmp/rob2.log")"
grep -q "rs@realistic (critic gc)" "$tmp/rob/report/table.md" && grep -q "Robustness on inverted_double_pendulum" "$tmp/rob/report/table.md" \
  && [ -f "$tmp/rob/report/robustness_inverted_double_pendulum_noise.svg" ] && ok robustness-report || bad "robustness report: $(grep -c Robustness "$tmp/rob/report/table.md" 2>/dev/null)"
# As on a fresh clone (no trials/: policies are not committed) with other
# robustness options: the committed files stay and are reported as kept.
cp -r "$tmp/rob" "$tmp/rob-clone" && rm -rf "$tmp/rob-clone/trials"
sed 's/episodes: 2}/episodes: 3}/' "$tmp/rob.yaml" > "$tmp/rob3.yaml"
"$BIN" run "$tmp/rob3.yaml" --out "$tmp/rob-clone" --jobs 2 --no-report > "$tmp/rob3.log" 2>&1; rc=$?
[ $rc = 0 ] && grep -q "2 robustness files are of other or unrecorded options" "$tmp/rob3.log" \
  && [ "$(ls "$tmp/rob-clone/robustness/"*.yaml | wc -l)" = 2 ] && ok robustness-kept-without-policies \
  || bad "robustness without policies: rc $rc: $(tail -3 "$tmp/rob3.log")"
printf 'tasks: [hopper]\nspaces: [rs]\nrobustness: {corruptions: [warp=1]}\n' > "$tmp/bad4.yaml"
err=$("$BIN" run "$tmp/bad4.yaml" --dry-run 2>&1); rc=$?
[ $rc != 0 ] && grep -q "warp" <<<"$err" && [ "$(wc -l <<<"$err")" = 1 ] && ok bad-robustness-error || bad "bad robustness: $err"

# Bad inputs: one-line errors, non-zero exit.
mkdir -p "$tmp/bad"; printf 'name: x\n' > "$tmp/bad/run.yaml"; echo "not a database" > "$tmp/bad/store.sqlite"
err=$("$BIN" report "$tmp/bad" 2>&1 >/dev/null); rc=$?
[ $rc != 0 ] && grep -q "store.sqlite" <<<"$err" && [ "$(wc -l <<<"$err")" = 1 ] && ok corrupt-store-error || bad "corrupt store: rc $rc: $err"
printf 'tasks: [hopper]\nspaces: [rs]\nsteps: abc\n' > "$tmp/bad.yaml"
err=$("$BIN" run "$tmp/bad.yaml" --dry-run 2>&1); rc=$?
[ $rc != 0 ] && grep -q "abc" <<<"$err" && ok bad-steps-error || bad "bad steps: $err"
printf 'tasks: [hopper]\nspaces: [rs]\ncolour: red\n' > "$tmp/bad2.yaml"
err=$("$BIN" run "$tmp/bad2.yaml" --dry-run 2>&1); rc=$?
[ $rc != 0 ] && grep -q "colour" <<<"$err" && ok unknown-key-error || bad "unknown key: $err"
err=$("$BIN" run "$tmp/exp.yaml" --scale 2 --dry-run 2>&1); rc=$?
[ $rc != 0 ] && grep -q "scale" <<<"$err" && ok bad-scale-error || bad "bad scale: $err"
exit $fail
