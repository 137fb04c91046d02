#!/usr/bin/env bash
# Task files end to end through the CLI: a robot that exists only as files in
# a temporary folder is listed, checked for dead channels, trained, and
# searched (a short real search: Algorithm 1 and 2 with tiny K); bad task
# files fail with one line naming the file, the key and the value.
set -u
BIN="$1"; SRC="$2"
. "$(dirname "$0")/cli_lib.sh"
ok() { echo "ok   $1"; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

# The robot: the shipped Strider's files copied to a folder of the user's.
mkdir -p "$tmp/robot/mjcf"
cp "$SRC/models/strider.xml" "$tmp/robot/mjcf/strider.xml"
sed 's#model: ../strider.xml#model: mjcf/strider.xml#; s#^name: strider#name: myrobot#' "$SRC/models/tasks/strider.yaml" > "$tmp/robot/robot.yaml"
task="$tmp/robot/robot.yaml"

check tasks-lists-shipped 0 '^ant +Ant-v4 +27 +8 +15 +14 +5 ' -- "$BIN" tasks
check tasks-lists-strider 0 '^strider +\(task file\) ' -- "$BIN" tasks
check file-channels-sensors 0 'sensor:imu_gyro +s +sensor .* 3 yes +forward .*gyro, noise 0.01 under @realistic only' -- "$BIN" channels --task "$task"
check file-channels-own-rs 0 'rs +sensor:enc_hip_f,.*sensor:imu_quat \(18 dims\) +\[the task.s own\]' -- "$BIN" channels --task "$task"
check file-channels-ours 0 'ours +sensor:enc_hip_f,.*,z,c1_dot \(22 dims\)' -- "$BIN" channels --task "$task"
check file-check 0 'dead-channel check on myrobot: 300 random-action steps' -- "$BIN" channels --task "$task" --check --steps 300
# Gym's InvertedDoublePendulum has dead entries in its own observation.
check idp-dead-qfrc 0 'qfrc_constraint\[hinge\] +constant 0' -- "$BIN" channels --task inverted_double_pendulum --check --steps 300
# What matters first: the presets' and search groups' channels, then the rest;
# float32 pi on a [-pi, pi] channel is not "outside".
order=$("$BIN" channels --task inverted_double_pendulum --check --steps 300 2>&1 | grep -nE '^(channels of the presets|other channels)' | cut -d: -f2 | cut -c1-5 | tr '\n' ' ')
if [ "$order" = "chann other " ]; then echo "ok   check-order"; else echo "FAIL check-order: headings '$order'"; fail=1; fi
check check-summary 0 'dimensions flagged, [0-9]+ of them in a preset or search group' -- "$BIN" channels --task hopper --check --steps 300
out=$("$BIN" channels --task "$SRC/models/tasks/strider.yaml" --check --steps 2000 2>&1)
if grep -q 'seen \[0, 3.14159\]' <<<"$out"; then echo "FAIL check flags a value at its bound: $(grep 'seen \[0, 3.14159' <<<"$out" | head -1)"; fail=1; else echo "ok   check-bound-rounding"; fi
check file-rollout 0 '^myrobot +18 +2 ' -- "$BIN" rollout --task "$task" --space rs --episodes 2
# The registered task and its file on disk roll out the same episodes (returns, lengths).
a=$("$BIN" rollout --task hopper --episodes 3 | grep '^hopper' | awk '{print $2,$3,$4,$6,$7,$8}')
b=$("$BIN" rollout --task "$SRC/models/tasks/hopper.yaml" --episodes 3 | grep '^hopper' | awk '{print $2,$3,$4,$6,$7,$8}')
[ -n "$a" ] && [ "$a" = "$b" ] && ok "file-rollout-equals-builtin ($a)" || { echo "FAIL file-rollout-equals-builtin: '$a' vs '$b'"; fail=1; }
check ant-by-name 0 '^ant +27 +1 ' -- "$BIN" rollout --task ant --episodes 1
check file-space-history 0 "space 'ours@h2' = .* on myrobot: 48 dims" -- "$BIN" space --task "$task" --space ours@h2

# Training and a short real search on the file-only robot.
"$BIN" train --task "$task" --space rs --steps 400 --set sac.learning_starts=100 --set eval_freq=0 \
  --set test_episodes=1 --run "$tmp/train" > "$tmp/train.log" 2>&1
rc=$?
[ $rc = 0 ] && grep -q "task: $task" "$tmp/train/config.yaml" && ok file-train || { echo "FAIL file-train: rc $rc $(tail -3 "$tmp/train.log")"; fail=1; }
# The trained policy under failing sensors: a row per channel, and the CSV.
check play-robustness 0 'sensor:imu_gyro +-?[0-9.]+ \( *[0-9-]+%\) ' -- "$BIN" play --run "$tmp/train" --episodes 1 --robustness --corruption dropout=0.5 --corruption 'noise=0.1;delay=1'
[ -s "$tmp/train/robustness_noise.png" ] && [ -s "$tmp/train/robustness_delay.svg" ] && [ "$(wc -l < "$tmp/train/robustness_levels.csv")" = 15 ] \
  && ok play-robustness-figures || { echo "FAIL play-robustness-figures: $(ls "$tmp/train")"; fail=1; }
[ "$(wc -l < "$tmp/train/robustness.csv")" = $((1 + 2 * 12)) ] && ok play-robustness-csv || { echo "FAIL play-robustness-csv: $(head -3 "$tmp/train/robustness.csv")"; fail=1; }
check play-bad-corruption 1 "--corruption 'delay=x': bad value 'x' for option 'delay'" -- "$BIN" play --run "$tmp/train" --robustness --corruption delay=x
# The robustness settings' flags (study/robustness_settings.cc): the all-channels row alone, no sweeps.
check play-robustness-settings 0 "written: $tmp/train/robustness.csv$" -- "$BIN" play --run "$tmp/train" --episodes 1 --robustness --corruption dropout=0.5 --no-per-channel --no-levels
[ "$(wc -l < "$tmp/train/robustness.csv")" = 2 ] && ok play-no-per-channel-csv || { echo "FAIL play-no-per-channel-csv: $(cat "$tmp/train/robustness.csv")"; fail=1; }
check play-setting-needs-robustness 1 "^obspace: error: --no-levels is a setting of --robustness" -- "$BIN" play --run "$tmp/train" --no-levels
"$BIN" search --task "$task" --steps 500 --set sac.learning_starts=100 --probe-steps 500 --out "$tmp/search" \
  > "$tmp/search.log" 2>&1
rc=$?
result="$tmp/search/searches/search/myrobot/seed-0/result.yaml"
sel=$(grep -o 'selected_space: .*' "$result" 2>/dev/null)
if [ $rc = 0 ] && [ -n "$sel" ] && grep -q "seed 0: selected space" "$tmp/search.log"; then
  ok "file-search ($sel)"
else
  echo "FAIL file-search: rc $rc $(tail -5 "$tmp/search.log")"; fail=1
fi
# The search proposed the task file's own groups, starting from its sensor RS.
csv="$tmp/search/searches/search/myrobot/seed-0/search.csv"
grep -q 'feet' "$csv" 2>/dev/null && grep -q 'root_velocity' "$csv" && ok file-search-own-groups \
  || { echo "FAIL file-search-own-groups: $(head -5 "$csv" 2>/dev/null)"; fail=1; }
# A rerun continues from the folder: nothing is retrained.
"$BIN" search --task "$task" --steps 500 --set sac.learning_starts=100 --probe-steps 500 --out "$tmp/search" \
  > "$tmp/search2.log" 2>&1
[ "$(grep -o 'selected_space: .*' "$result")" = "$sel" ] && ! grep -q "step 0:" "$tmp/search2.log" \
  && ok file-search-resumes || { echo "FAIL file-search-resumes: $(tail -5 "$tmp/search2.log")"; fail=1; }

# Editing the robot changes its trial ids (the identity hashes the files).
printf 'name: ids\ntasks: [%s]\nspaces: [rs]\nseeds: 1\nsteps: 1000\n' "$task" > "$tmp/ids.yaml"
"$BIN" run "$tmp/ids.yaml" --dry-run --out "$tmp/d1" > "$tmp/d1.log" 2>&1
sed -i 's/gear="25"/gear="26"/' "$tmp/robot/mjcf/strider.xml"
"$BIN" run "$tmp/ids.yaml" --dry-run --out "$tmp/d2" > "$tmp/d2.log" 2>&1
id1=$(grep -oE '\b[0-9a-f]{16}\b' "$tmp/d1.log" | head -1); id2=$(grep -oE '\b[0-9a-f]{16}\b' "$tmp/d2.log" | head -1)
[ -n "$id1" ] && [ -n "$id2" ] && [ "$id1" != "$id2" ] && ok edited-robot-new-ids || { echo "FAIL edited-robot-new-ids: '$id1' '$id2' $(cat "$tmp/d1.log")"; fail=1; }

# Bad task files: one line naming the file, the key and the value.
printf 'model: mjcf/strider.xml\nreward:\n  - {term: forward_velocity}\n  - {term: speed_bonus}\n' > "$tmp/robot/bad_term.yaml"
check bad-term 1 "task file '$tmp/robot/bad_term.yaml': reward\[1\].term: unknown term 'speed_bonus'; valid terms: forward_velocity" -- "$BIN" rollout --task "$tmp/robot/bad_term.yaml"
one_line_error bad-term "$BIN" rollout --task "$tmp/robot/bad_term.yaml"
printf 'model: mjcf/strider.xml\nreward: [{term: upright, body: torsoo}]\n' > "$tmp/robot/bad_body.yaml"
check bad-body 1 "reward\[0\].body: no body 'torsoo' in the model; its bodys: world, torso" -- "$BIN" train --task "$tmp/robot/bad_body.yaml" --steps 10 --run "$tmp/x"
printf 'model: mjcf/strider.xml\nreward: [{term: alive}]\npresets: {rs: [sensor:lidar]}\n' > "$tmp/robot/bad_sensor.yaml"
check bad-sensor 1 "presets.rs\[0\]: no sensor 'lidar' in the model; its sensors: imu_acc, imu_gyro" -- "$BIN" channels --task "$tmp/robot/bad_sensor.yaml"
printf 'model: nowhere.xml\nreward: [{term: alive}]\n' > "$tmp/robot/bad_model.yaml"
check missing-model 1 "model: 'nowhere.xml' does not exist" -- "$BIN" search --task "$tmp/robot/bad_model.yaml" --out "$tmp/y"
one_line_error missing-model "$BIN" search --task "$tmp/robot/bad_model.yaml" --out "$tmp/y"
check missing-task-file 1 "task file '$tmp/none.yaml' does not exist" -- "$BIN" rollout --task "$tmp/none.yaml"
check bad-sensor-channel 1 "no sensor 'imu_gyr' in this model; its sensor channels: sensor:imu_acc" -- "$BIN" space --task "$task" --space sensor:imu_gyr
exit $fail
