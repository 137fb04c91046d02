#!/usr/bin/env bash
# `obspace deploy` end to end on every task obspace ships (the four paper
# tasks, Ant's and Strider's task files: MJCF sensors), on spaces with
# history, corruption, clip and scale: a short training, the three files,
# and --verify's parity of the C code (compiled with cc), the ONNX model
# (onnxruntime where importable, else obspace's reader) and obspace's own
# policy, at most 1e-5. Then a search folder, and the one-line errors.
set -u
BIN="$1"; SRC="$2"
. "$(dirname "$0")/cli_lib.sh"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
small=(--steps 400 --set sac.learning_starts=100 --set "sac.hidden=[32,32]" --set eval_freq=0 --set test_episodes=1)

deploy_task() {  # deploy_task NAME TASK SPACE
  local name="$1" task="$2" space="$3" out last
  if ! "$BIN" train --task "$task" --space "$space" "${small[@]}" --run "$tmp/$name" > "$tmp/$name.train.log" 2>&1; then
    echo "FAIL $name: training failed: $(tail -1 "$tmp/$name.train.log")"; fail=1; return
  fi
  out=$("$BIN" deploy "$tmp/$name" --out "$tmp/$name-deploy" --verify --episodes 2 2>&1); rc=$?
  last=$(tail -1 <<<"$out")
  if [ "$rc" != 0 ]; then echo "FAIL $name: deploy --verify exit $rc: $out"; fail=1; return; fi
  if ! grep -qE '^parity: c max\|diff\| [0-9.e+-]+, onnx max\|diff\| [0-9.e+-]+ over [0-9]+ observations$' <<<"$last"; then
    echo "FAIL $name: last line is not the parity line: $last"; fail=1; return
  fi
  # Both differences at most 1e-5 (the command's exit already says so; read them again).
  if ! awk '{c=$4; sub(",", "", c); o=$7; exit !(c + 0 <= 1e-5 && o + 0 <= 1e-5 && $9 + 0 > 0)}' <<<"$last"; then
    echo "FAIL $name: $last"; fail=1; return
  fi
  for f in policy.onnx policy.h policy.c layout.json; do
    [ -s "$tmp/$name-deploy/$f" ] || { echo "FAIL $name: no $f"; fail=1; return; }
  done
  echo "ok   $name ($task, $space): $last; $(grep '^onnx: ' <<<"$out" | cut -c1-40)"
}

deploy_task hopper-history hopper 'ours@h2'
deploy_task walker walker2d ours
deploy_task cheetah half_cheetah 'q_jt,q_jt_dot,theta_dot(noise=0.05;delay=1),prev_action'
deploy_task idp inverted_double_pendulum oai
deploy_task ant ant 'rs@h2'
deploy_task strider-sensors strider 'sensor:enc_hip_f,sensor:enc_knee_f,sensor:imu_acc(clip=20;scale=0.1),sensor:imu_gyro,sensor:imu_quat,z@h3'

# The layout names Strider's sensors as the MJCF has them, with units.
layout="$tmp/strider-sensors-deploy/layout.json"
if grep -q '"source": "MJCF sensor '"'"'imu_acc'"'"' (accelerometer on site '"'"'imu'"'"')"' "$layout" &&
   grep -q '"units": \["m/s^2", "m/s^2", "m/s^2"\]' "$layout" && grep -q '"history": 3' "$layout"; then
  echo "ok   strider-layout"
else
  echo "FAIL strider-layout: $(head -c 600 "$layout")"; fail=1
fi
# The default folder is the run's deploy/; a second deploy replaces it.
check default-out 0 "written: $tmp/idp/deploy/policy.onnx" -- "$BIN" deploy "$tmp/idp"
check default-out-again 0 "written: $tmp/idp/deploy/policy.onnx" -- "$BIN" deploy "$tmp/idp" --name pendulum
grep -q 'void pendulum_act(const float\* obs, float\* action);' "$tmp/idp/deploy/policy.h" && echo "ok   --name" ||
  { echo "FAIL --name: no pendulum_act in policy.h"; fail=1; }

# A search folder: the selected space's trained candidate (no pruning, so
# the selected space is one the search trained).
if "$BIN" search --task inverted_double_pendulum --steps 300 --start 'q_jt' --sac paper --no-prune \
     --set sac.learning_starts=100 --set "sac.hidden=[16,16]" --set test_episodes=1 --out "$tmp/search" \
     > "$tmp/search.log" 2>&1; then
  check search-deploy 0 '^parity: c max' -- "$BIN" deploy "$tmp/search" --out "$tmp/search-deploy" --verify --episodes 1
  sel=$(grep '^selected_space' "$tmp"/search/searches/*/*/seed-0/result.yaml | sed 's/.*: //; s/"//g')
  grep -q "\"observation_space\": \"$sel\"" "$tmp/search-deploy/layout.json" && echo "ok   search-deploys-selected ($sel)" ||
    { echo "FAIL search-deploys-selected: '$sel' not in layout.json"; fail=1; }
else
  echo "FAIL search: $(tail -2 "$tmp/search.log")"; fail=1
fi

check search-default-out 0 "written: $tmp/search/deploy/policy.onnx" -- "$BIN" deploy "$tmp/search"

# Bad input: one line naming it, nothing half-written.
mkdir -p "$tmp/empty" "$tmp/busy" && echo mine > "$tmp/busy/notes.txt"
check missing 1 "'$tmp/nothing' does not exist" -- "$BIN" deploy "$tmp/nothing"
one_line_error missing-one-line "$BIN" deploy "$tmp/nothing"
check not-a-run 1 "is not a folder obspace wrote" -- "$BIN" deploy "$tmp/empty"
cp -r "$tmp/walker" "$tmp/no-policy" && rm -f "$tmp/no-policy"/*.ckpt
check run-without-policy 1 "run folder '$tmp/no-policy' has no policy.ckpt or checkpoint.ckpt" -- "$BIN" deploy "$tmp/no-policy"
check a-file 1 "is a file, not a folder" -- "$BIN" deploy "$tmp/idp/config.yaml"
check busy-out 1 "holds other files" -- "$BIN" deploy "$tmp/idp" --out "$tmp/busy"
[ "$(ls "$tmp/busy")" = notes.txt ] && echo "ok   busy-out-untouched" || { echo "FAIL busy-out touched: $(ls "$tmp/busy")"; fail=1; }
chmod 555 "$tmp/empty"
if [ "$(id -u)" != 0 ]; then
  check unwritable 1 "cannot write" -- "$BIN" deploy "$tmp/idp" --out "$tmp/empty/out"
fi
check unwritable-proc 1 "cannot write" -- "$BIN" deploy "$tmp/idp" --out /proc/obspace-deploy
check experiment-folder 1 "is an experiment folder; deploy one of its trials" -- "$BIN" deploy "$SRC/results/repro/idp"
check bad-episodes 1 "--episodes=0 must be in 1..1000" -- "$BIN" deploy "$tmp/idp" --verify --episodes 0
ls -a "$tmp" | grep -q '\.tmp-' && { echo "FAIL a temporary deployment folder was left: $(ls -a "$tmp")"; fail=1; } || echo "ok   no-temporary-left"
exit $fail
