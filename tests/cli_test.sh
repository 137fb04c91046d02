#!/usr/bin/env bash
# CLI checks: listings, exit codes, and one-line errors naming the bad value.
set -u
BIN="$1"; SRC="$2"
. "$(dirname "$0")/cli_lib.sh"

check tasks-lists-all 0 'hopper .*Hopper-v4 +11 +3' -- "$BIN" tasks
for t in walker2d half_cheetah inverted_double_pendulum; do
  check "tasks-has-$t" 0 "^$t " -- "$BIN" tasks
done
check tasks-dims 0 'inverted_double_pendulum +InvertedDoublePendulum-v4 +11 +1 ' -- "$BIN" tasks
check rollout-one 0 '^hopper +11 +2 ' -- "$BIN" rollout --task Hopper-v4 --episodes 2
check rollout-space 0 '^walker2d +132 +1 ' -- "$BIN" rollout --task walker2d --space mc --history 2 --episodes 1
check unknown-task 1 "unknown task 'nosuch'.*hopper, walker2d, half_cheetah, inverted_double_pendulum" -- "$BIN" rollout --task nosuch
one_line_error unknown-task "$BIN" rollout --task nosuch
check missing-model 1 "'/no/such/file.xml'.*does not exist" -- "$BIN" rollout --task hopper --model /no/such/file.xml
tmp=$(mktemp -d)
printf '<mujoco><worldbody><body><geom type="sphere"/></body></worldbody>' > "$tmp/broken.xml"
check broken-model 1 "$tmp/broken.xml" -- "$BIN" rollout --task hopper --model "$tmp/broken.xml"
one_line_error broken-model "$BIN" rollout --task hopper --model "$tmp/broken.xml"
check user-model-file 0 '^hopper ' -- "$BIN" rollout --task hopper --model "$SRC/models/hopper.xml" --episodes 1
check bad-episodes 1 'episodes=0' -- "$BIN" rollout --episodes 0
check bad-flag 109 'nosuchflag' -- "$BIN" rollout --nosuchflag
check channels-table 0 'c1_ddot +C_1 ddot +imu +- +3 yes +acceleration' -- "$BIN" channels --task hopper
check channels-contact 0 'contact +c_i +contact +contact +4 ' -- "$BIN" channels --task walker2d
check space-ours 0 "space 'ours' = q_jt,q_jt_dot,theta,theta_dot,c1_ddot,z,c1_dot on hopper: 19 dims" -- "$BIN" space --task hopper --space ours
check space-history 0 'action_history +1 +40 +3' -- "$BIN" space --task hopper --space ours+x --history 2
check space-rollout 0 '^o\[3\]' -- "$BIN" space --task half_cheetah --space q_jt,z --rollout 3
check space-bad-channel 1 "unknown channel or preset 'q_bogus'.*channels: q_jt" -- "$BIN" space --task hopper --space q_jt,q_bogus
check space-bad-channel-sensor-family 1 "noise, sensor:<name of the model's <sensor>>, oai" -- "$BIN" space --task hopper --space q_bogus
one_line_error space-bad-channel "$BIN" space --task hopper --space q_jt,q_bogus
check space-no-contact 1 "channel 'contact' has no dimensions" -- "$BIN" space --task inverted_double_pendulum --space q_jt,contact
check space-bad-history 1 "history 'x' must be" -- "$BIN" space --task hopper --space ours@hx
printf 'space:\n  preset: rs\n  add: [z, {name: noise, dim: 3}]\n  history: 2\n' > "$tmp/space.yaml"
check space-yaml 0 'noise +0 +16 +3' -- "$BIN" space --task hopper --space-file "$tmp/space.yaml"
printf 'space:\n  preset: rs\n  colour: blue\n' > "$tmp/bad.yaml"
check space-yaml-bad-key 1 "unknown key 'colour'" -- "$BIN" space --task hopper --space-file "$tmp/bad.yaml"
# obspace search: flag errors name the flag and the value.
check search-bad-metric 1 "--metric=.best. must be all, half or test" -- "$BIN" search --metric best --out "$tmp/s"
check search-bad-grouping 1 "--grouping=.odd. must be semantic or random" -- "$BIN" search --grouping odd --out "$tmp/s"
check search-bad-dropout 1 "--dropout=1.5 must be in \[0, 1\)" -- "$BIN" search --dropout 1.5 --out "$tmp/s"
check search-bad-steps 1 "steps='abc'" -- "$BIN" search --steps abc --out "$tmp/s"
check search-bad-seeds 1 "seeds=0" -- "$BIN" search --seeds 0 --out "$tmp/s"
one_line_error search-bad-steps "$BIN" search --steps abc --out "$tmp/s"
check search-bad-start 1 "--start 'q_bogus': unknown channel or preset 'q_bogus'" -- "$BIN" search --start q_bogus --out "$tmp/s"
check space-bad-corruption 1 "channel 'q_jt': dropout=1.5 is invalid: must be in \[0, 1\)" -- "$BIN" space --task hopper --space "q_jt(dropout=1.5)"
one_line_error space-bad-corruption "$BIN" space --task hopper --space "q_jt(dropout=1.5)"
check run-bad-lockstep 1 "lockstep=0 must be in 1..64" -- "$BIN" run "$SRC/experiments/search_idp.yaml" --lockstep 0 --dry-run
one_line_error run-bad-lockstep "$BIN" run "$SRC/experiments/search_idp.yaml" --lockstep 0 --dry-run
# The default binary has no LibTorch; obspace-torch (beside it) has the torch backend.
if ldd "$BIN" | grep -qi torch; then echo "FAIL default-binary-without-libtorch: $(ldd "$BIN" | grep -i torch | head -2)"; fail=1; else echo "ok   default-binary-without-libtorch ($(ldd "$BIN" | wc -l) libraries)"; fi
check torch-needs-obspace-torch 1 "sac.backend=torch: the LibTorch backend is not in this program; run obspace-torch" -- "$BIN" train --task inverted_double_pendulum --backend torch --run "$tmp/t"
[ ! -e "$tmp/t" ] && echo "ok   torch refusal wrote nothing" || { echo "FAIL torch refusal made $tmp/t"; fail=1; }
check obspace-torch-trains 0 "$tmp/t2: 300 steps" -- "$(dirname "$BIN")/obspace-torch" train --task inverted_double_pendulum --backend torch --sac paper --steps 300 --set eval_freq=0 --set test_episodes=1 --run "$tmp/t2"
check probe-writes-heatmap 0 "heatmap: $tmp/pb/heatmap.png" -- "$BIN" probe --task inverted_double_pendulum --space "oai,noise(dim=2)" --dropout 0.1,0.05 --steps 300 --set sac.learning_starts=100 --episodes 2 --out "$tmp/pb"
[ -s "$tmp/pb/heatmap.png" ] && [ -s "$tmp/pb/heatmap.svg" ] && grep -q "^dimension,noise" "$tmp/pb/importance.csv" && grep -q "^steps: " "$tmp/pb/settings.yaml" && echo "ok   probe-heatmap-files" || { echo "FAIL probe heatmap files: $(ls "$tmp/pb")"; fail=1; }
check play-torch-policy-without-libtorch 0 "mean return" -- "$BIN" play --run "$tmp/t2" --episodes 1
# docs/sac.md's key table is obspace config --markdown, verbatim.
doc_table=$(sed -n '/<!-- obspace config --markdown: begin -->/,/<!-- obspace config --markdown: end -->/p' "$SRC/docs/sac.md" | sed '1d;$d')
if [ -n "$doc_table" ] && [ "$doc_table" = "$("$BIN" config --markdown)" ]; then echo "ok   docs-config-table"; else echo "FAIL docs/sac.md's key table differs from obspace config --markdown"; fail=1; fi
# docs/search.md's settings table is obspace config --search --markdown, verbatim.
doc_table=$(sed -n '/<!-- obspace config --search --markdown: begin -->/,/<!-- obspace config --search --markdown: end -->/p' "$SRC/docs/search.md" | sed '1d;$d')
if [ -n "$doc_table" ] && [ "$doc_table" = "$("$BIN" config --search --markdown)" ]; then echo "ok   docs-search-table"; else echo "FAIL docs/search.md's settings table differs from obspace config --search --markdown"; fail=1; fi
# ... and its probe settings table obspace config --probe --markdown.
doc_table=$(sed -n '/<!-- obspace config --probe --markdown: begin -->/,/<!-- obspace config --probe --markdown: end -->/p' "$SRC/docs/search.md" | sed '1d;$d')
if [ -n "$doc_table" ] && [ "$doc_table" = "$("$BIN" config --probe --markdown)" ]; then echo "ok   docs-probe-table"; else echo "FAIL docs/search.md's probe settings table differs from obspace config --probe --markdown"; fail=1; fi
# docs/experiments.md's table of top-level keys is obspace config --experiment --markdown.
doc_table=$(sed -n '/<!-- obspace config --experiment --markdown: begin -->/,/<!-- obspace config --experiment --markdown: end -->/p' "$SRC/docs/experiments.md" | sed '1d;$d')
if [ -n "$doc_table" ] && [ "$doc_table" = "$("$BIN" config --experiment --markdown)" ]; then echo "ok   docs-experiment-table"; else echo "FAIL docs/experiments.md's key table differs from obspace config --experiment --markdown"; fail=1; fi
# docs/observations.md's robustness settings table is obspace config --robustness --markdown.
doc_table=$(sed -n '/<!-- obspace config --robustness --markdown: begin -->/,/<!-- obspace config --robustness --markdown: end -->/p' "$SRC/docs/observations.md" | sed '1d;$d')
if [ -n "$doc_table" ] && [ "$doc_table" = "$("$BIN" config --robustness --markdown)" ]; then echo "ok   docs-robustness-table"; else echo "FAIL docs/observations.md's robustness settings table differs from obspace config --robustness --markdown"; fail=1; fi
# A probe setting's error names its flag and what is valid, from the same declaration.
check probe-bad-rate 1 "^obspace: error: --dropout=1.5 must be rates in \[0, 1\)" -- "$BIN" probe --task inverted_double_pendulum --space rs --dropout 0.1,1.5 --dry-run
check probe-bad-episodes 1 "^obspace: error: --episodes=0 must be in 1..100000" -- "$BIN" probe --task inverted_double_pendulum --space rs --episodes 0 --dry-run
check probe-bad-threshold 1 "^obspace: error: --threshold=nan must be a finite number" -- "$BIN" probe --task inverted_double_pendulum --space rs --threshold nan --dry-run
check probe-bad-corruption 1 "^obspace: error: --corruption 'noise=x'" -- "$BIN" probe --task inverted_double_pendulum --space rs --corruption noise=x --dry-run
check probe-default-rate 0 "1 dropout rate\(s\)" -- "$BIN" probe --task inverted_double_pendulum --space rs --steps 1000 --dry-run
doc_table=$(sed -n '/<!-- obspace channels --markdown: begin -->/,/<!-- obspace channels --markdown: end -->/p' "$SRC/docs/observations.md" | sed '1d;$d')
if [ -n "$doc_table" ] && [ "$doc_table" = "$("$BIN" channels --markdown)" ]; then echo "ok   docs-channel-table"; else echo "FAIL docs/observations.md's channel table differs from obspace channels --markdown"; fail=1; fi
check config-lists-keys 0 'sac.learning_rate +number +default 0.0003 +valid: in \(0, 1\]' -- "$BIN" config
# Dry runs say what they cost (the rates are calibrated here, so only the shape is checked).
check dry-run-cost 0 '^cost: 12 trainings, 120000 env steps, about [0-9.]+ core-(minutes|hours): [0-9.]+ (min|h) on 2 jobs' -- "$BIN" run "$SRC/experiments/quick.yaml" --dry-run --jobs 2
# --set is read by one function for train, search and probe.
check train-bad-set 1 "--set 'nokey' must be key=value \(e.g. sac.learning_rate=1e-3\)" -- "$BIN" train --set nokey --run "$(mktemp -u)"
for cmd in search probe; do
  check "$cmd-bad-set" 1 "--set 'nokey' must be key=value \(e.g. sac.learning_rate=1e-3\)" -- "$BIN" $cmd --set nokey --dry-run
done
# The search's and the probe's dry runs: how many trainings and how long, nothing written.
drytmp=$(mktemp -d)
check search-dry-run 0 'seed 0: start rs \+ 2 candidate groups \(feet, previous_action\); between 3 and 4 trainings of K = 30000, plus up to 2 Algorithm 2 policies' -- "$BIN" search --task strider --steps 30000 --hardware-only --dry-run --out "$drytmp/s"
check search-dry-run-cost 0 '^cost, if every round accepts one: 180000 env steps, about [0-9.]+ core-(minutes|hours): [0-9.]+ (min|h) on 2 jobs' -- "$BIN" search --task strider --steps 30000 --hardware-only --dry-run --jobs 2 --out "$drytmp/s"
check probe-dry-run 0 '^cost: 400000 env steps, about [0-9.]+ core-(minutes|hours)' -- "$BIN" probe --task hopper --space ours --dropout 0.1,0.3 --dry-run --out "$drytmp/p"
[ -z "$(ls -A "$drytmp")" ] && echo "ok   dry-runs-write-nothing" || { echo "FAIL a dry run wrote: $(ls -A "$drytmp")"; fail=1; }
rm -rf "$drytmp"
check dry-run-lists-probes 0 '^probe hopper ours\+x .* 4 trainings of 200000 steps' -- "$BIN" run "$SRC/experiments/paper/fig3.yaml" --dry-run
# --hardware-only: the candidate groups keep only channels hardware measures.
check hardware-only-start 1 'hardware_only: the start space ours has channels real hardware does not measure directly: z, c1_dot' -- "$BIN" search --task hopper --steps 300 --hardware-only --start ours --out "$tmp/hw-bad"
check hardware-only-search 0 'selected space' -- "$BIN" search --task "$SRC/models/tasks/strider.yaml" --steps 300 --hardware-only --no-prune --out "$tmp/hw" --set sac.learning_starts=100 --jobs 2
groups=$(grep -h '^groups:' "$tmp"/hw/searches/*/*/seed-0/search_job.txt 2>/dev/null)
if grep -q 'previous_action=prev_action' <<<"$groups" && ! grep -qE 'c1_dot|=z( |$)' <<<"$groups"; then echo "ok   hardware-only-groups"; else echo "FAIL hardware-only groups: $groups"; fail=1; fi
# A task given as a file path shows in the report under the file's own name.
if [ -f "$tmp/hw/report/curves_strider.png" ] && grep -q 'search:search on strider, seed 0' "$tmp/hw/report/report.html" &&
   ! grep -q "on $SRC/models" "$tmp/hw/report/report.html"; then echo "ok   report-task-file-name"; else echo "FAIL the report names the task file by its path: $(ls "$tmp/hw/report")"; fail=1; fi
# Parse errors in obspace's shape: the bad value, what is valid, a near miss named.
check near-miss-flag 109 "unknown flag '--step'; did you mean --steps\?" -- "$BIN" train --step 100
check near-miss-flag-rollout 109 "did you mean --episodes\?" -- "$BIN" rollout --episode 3
check bad-integer 104 "--episodes 'abc' is not valid \(valid: an integer\)" -- "$BIN" rollout --episodes abc
check bad-steps 1 "--steps='abc' must be a whole number of steps" -- "$BIN" train --steps abc
check missing-run-folder 1 "run folder '$tmp/none' does not exist" -- "$BIN" play --run "$tmp/none"
one_line_error near-miss-one-line "$BIN" train --step 100
rm -rf "$tmp"
exit $fail
