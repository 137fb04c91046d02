#!/usr/bin/env bash
# Hardening, round two (issue 29), end to end on the obspace binary: names
# from files never become paths out of the folder the user named, symlinks
# in a results folder are not written through, every number a task file or
# flag takes is finite and bounded (the range in the error), a task file's
# own presets work wherever a preset name does, nothing is created before
# the input is validated, and seeds are integers in 0..2^53 - 1. Each
# refusal is one line and a non-zero exit (1; a bad flag value: CLI11's
# code, 105 for a value its check refuses). No check here depends on
# training numbers.
set -u
BIN="$1"; SRC="$2"
. "$(dirname "$0")/cli_lib.sh"
ok() { echo "ok   $1"; }
bad() { echo "FAIL $1"; fail=1; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cd "$tmp" || exit 1
idp=inverted_double_pendulum
nothing_made() {  # nothing_made NAME PATH...: none of the paths exists
  local name="$1"; shift
  for p in "$@"; do [ -e "$p" ] && { bad "$name: made $p"; return; }; done
  ok "$name wrote nothing"
}

# The robot of the task-file tests, with a preset of its own ("imu") beside
# its redefined RS.
mkdir -p robot/mjcf
cp "$SRC/models/strider.xml" robot/mjcf/strider.xml
sed 's#model: ../strider.xml#model: mjcf/strider.xml#; s#^name: strider#name: myrobot#' "$SRC/models/tasks/strider.yaml" > robot/robot.yaml
printf '  imu: [sensor:imu_gyro, sensor:imu_acc]\n' > robot/imu.txt
sed -i '/^presets:/r robot/imu.txt' robot/robot.yaml
task="$tmp/robot/robot.yaml"
grep -q '^  imu: ' "$task" && ok robot-with-own-preset || bad "no imu preset in $task"

# 1. Names from files never reach paths.
printf 'name: ../escape\ntasks: [%s]\nspaces: [rs]\nseeds: 1\nsteps: 300\n' $idp > esc.yaml
check experiment-name-dotdot 1 "name '../escape' holds a path separator" -- "$BIN" run esc.yaml --no-report
one_line_error experiment-name-dotdot "$BIN" run esc.yaml --no-report
nothing_made experiment-name-dotdot ../escape runs
printf 'name: a..b\ntasks: [%s]\nspaces: [rs]\n' $idp > dots.yaml
check experiment-name-dots 1 "name 'a..b' holds '..'" -- "$BIN" run dots.yaml --dry-run
printf 'tasks: [%s]\nsearches:\n  "x/../../up": {steps: 600}\nspaces: ["search:x/../../up"]\n' $idp > sname.yaml
check search-name-separator 1 "search name 'x/../../up' holds a path separator" -- "$BIN" run sname.yaml --out "$tmp/s"
nothing_made search-name-separator "$tmp/s" "$tmp/up"
printf 'tasks: [%s]\nprobes:\n  - {task: %s, space: rs, name: "../p", steps: 300}\n' $idp $idp > pname.yaml
check probe-name-dotdot 1 "probes: name '../p' holds a path separator" -- "$BIN" run pname.yaml --out "$tmp/p"
sed 's#^name: myrobot#name: ../outside#' "$task" > robot/escape.yaml
check task-name-dotdot 1 "robot/escape.yaml': name: the task's name '../outside' holds a path separator" -- "$BIN" search --task robot/escape.yaml --steps 300 --out "$tmp/sd"
one_line_error task-name-dotdot "$BIN" search --task robot/escape.yaml --steps 300 --out "$tmp/sd"
nothing_made task-name-dotdot "$tmp/sd" "$tmp/outside"
sed 's#^  imu: #  "../imu": #' "$task" > robot/badpreset.yaml
check preset-name-dotdot 1 "presets.../imu: the name '../imu' holds a path separator" -- "$BIN" channels --task robot/badpreset.yaml
# A symlink inside a results folder that leads out of it is not written through.
mkdir -p outside ex
ln -s "$tmp/outside" ex/trials
printf 'name: sym\ntasks: [%s]\nspaces: [rs]\nseeds: 1\nsteps: 300\nsac_preset: paper\neval_freq: 0\ntest_episodes: 1\nlog_interval: 100\ncheckpoint_freq: 0\nset: {sac.learning_starts: 100}\n' $idp > sym.yaml
"$BIN" run sym.yaml --out ex --no-report > sym.log 2>&1; rc=$?
[ $rc != 0 ] && [ -z "$(ls -A outside)" ] && grep -q "leads outside" sym.log && ok symlink-not-followed \
  || bad "symlinked trials/: rc $rc, outside holds '$(ls -A outside)': $(tail -2 sym.log)"
# The CSV export's default folder: not written through a symlink out of it.
mkdir -p outside3 && cp -r ex exc 2>/dev/null; rm -rf exc/trials exc/csv
if [ -f exc/store.sqlite ]; then
  ln -s "$tmp/outside3" exc/csv
  "$BIN" export exc --csv > exc.log 2>&1; rc=$?
  [ $rc != 0 ] && [ -z "$(ls -A outside3)" ] && grep -q "leads outside" exc.log && ok export-symlink-not-followed \
    || bad "symlinked csv/: rc $rc, outside3 holds '$(ls -A outside3)': $(tail -1 exc.log)"
else
  bad "no store in the refused symlink run to export"
fi
# The same for a search folder whose searches/ leads out of it.
mkdir -p outside2 sf
ln -s "$tmp/outside2" sf/searches
"$BIN" search --task $idp --steps 300 --set sac.learning_starts=100 --no-prune --out sf > sf.log 2>&1; rc=$?
[ $rc != 0 ] && [ -z "$(ls -A outside2)" ] && grep -q "leads outside" sf.log && ok search-symlink-not-followed \
  || bad "symlinked searches/: rc $rc, outside2 holds '$(ls -A outside2)': $(tail -2 sf.log)"
"$BIN" train --task $idp --steps 300 --set sac.learning_starts=100 --set eval_freq=0 --set test_episodes=1 --run tr > /dev/null 2>&1 \
  && ok small-train || bad "small train failed"

# 2. Numbers are finite and bounded, with the range in the error.
sed 's#{term: healthy, weight: 1}#{term: healthy, weight: .inf}#' "$task" > robot/infw.yaml
check reward-weight-inf 1 "reward\[1\].weight: .inf is outside \[-1e\+06, 1e\+06\]" -- "$BIN" rollout --task robot/infw.yaml --episodes 1
one_line_error reward-weight-inf "$BIN" rollout --task robot/infw.yaml --episodes 1
sed 's#^frame_skip: 5 .*#frame_skip: 1000000000#' "$task" > robot/fs.yaml
check frame-skip-bound 1 "frame_skip: 1000000000 is outside \[1, 1000\]" -- timeout 20 "$BIN" rollout --task robot/fs.yaml --episodes 1
sed 's#^frame_skip: 5 .*#frame_skip: 2.5#' "$task" > robot/fs2.yaml
check frame-skip-integer 1 "frame_skip: 2.5 is not an integer in 1..1000" -- "$BIN" rollout --task robot/fs2.yaml --episodes 1
sed 's#^max_episode_steps: 1000#max_episode_steps: 1e12#' "$task" > robot/len.yaml
check episode-length-bound 1 "max_episode_steps: 1e12 is outside \[1, 1e\+07\]" -- "$BIN" rollout --task robot/len.yaml --episodes 1
sed 's#qpos_noise: {uniform: 0.01}#qpos_noise: {uniform: 1e9}#' "$task" > robot/noise.yaml
check reset-noise-bound 1 "reset.qpos_noise.uniform: 1e9 is outside \[0, 1000\]" -- "$BIN" rollout --task robot/noise.yaml --episodes 1
check steps-bound 1 "total_steps=100000000000 is invalid: must be in 1..10000000000" -- "$BIN" train --task $idp --steps 1e11 --run "$tmp/big"
check episodes-int-overflow 1 "eval_episodes=4294967297 is invalid: must be in 1..100000" -- "$BIN" train --task $idp --set eval_episodes=4294967297 --run "$tmp/big"
check rollout-episodes-bound 1 "--episodes=0 must be in 1..100000" -- "$BIN" rollout --task $idp --episodes 0
check jobs-bound 1 "--jobs=5000 must be in 1..1024" -- "$BIN" run "$SRC/experiments/quick.yaml" --jobs 5000 --out "$tmp/j"
check race-margin-bound 1 "margin in '0.5:11' is outside \[0, 10\]" -- "$BIN" search --race 0.5:11 --out "$tmp/j"
nothing_made bounds "$tmp/big" "$tmp/j"

# 3. A task file's own preset works wherever a preset name does.
check own-preset-channels 0 'imu +sensor:imu_gyro,sensor:imu_acc \(6 dims\)' -- "$BIN" channels --task "$task"
check own-preset-rollout 0 '^myrobot +6 +1 ' -- "$BIN" rollout --task "$task" --space imu --episodes 1
check own-preset-space 0 "on myrobot: 7 dims" -- "$BIN" space --task "$task" --space imu,z
check own-preset-unknown 1 "unknown channel or preset 'imux'.*task 'myrobot' presets: imu, rs" -- "$BIN" space --task "$task" --space imux
"$BIN" train --task "$task" --space imu --steps 300 --set sac.learning_starts=100 --set eval_freq=0 --set test_episodes=1 --run own > own.log 2>&1; rc=$?
[ $rc = 0 ] && grep -q "space: sensor:imu_gyro,sensor:imu_acc" own/config.yaml && ok own-preset-train || bad "train --space imu: rc $rc $(tail -2 own.log)"
"$BIN" play --run own --episodes 1 > ownplay.log 2>&1 && ok own-preset-play || bad "play of the imu run: $(tail -2 ownplay.log)"
printf 'name: own\ntasks: [%s]\nspaces: [imu, "imu,z"]\nsearches:\n  s: {steps: 300, start: imu, grouping: custom, groups: {h: [z]}, prune: false}\nseeds: 1\nsteps: 300\n' "$task" > own.yaml
check own-preset-experiment 0 "sensor:imu_gyro,sensor:imu_acc,z " -- "$BIN" run own.yaml --dry-run
check own-preset-search-start 0 "search s +.*robot.yaml seed +0 +K +300" -- "$BIN" run own.yaml --dry-run

# 4. Nothing is created before every check has passed.
sed 's#{term: healthy, weight: 1}#{term: happiness, weight: 1}#' "$task" > robot/term.yaml
check unknown-term-train 1 "reward\[1\].term: unknown term 'happiness'" -- "$BIN" train --task robot/term.yaml --steps 300 --run "$tmp/tt"
one_line_error unknown-term-train "$BIN" train --task robot/term.yaml --steps 300 --run "$tmp/tt"
check unknown-term-search 1 "unknown term 'happiness'" -- "$BIN" search --task robot/term.yaml --steps 300 --out "$tmp/ts"
printf 'tasks: [%s]\nspaces: [rs]\nseeds: 1\nsteps: 300\n' robot/term.yaml > term.yaml
check unknown-term-run 1 "unknown term 'happiness'" -- "$BIN" run term.yaml --out "$tmp/trun"
check race-one-step 1 "race '0.25:0.1,0.5:0.05' has two checks at step 1 with K = 2" -- "$BIN" search --task $idp --steps 2 --fast --out "$tmp/race"
one_line_error race-one-step "$BIN" search --task $idp --steps 2 --fast --out "$tmp/race"
check train-bad-space 1 "unknown channel or preset 'nope'" -- "$BIN" train --task $idp --space nope --run "$tmp/bs"
nothing_made validate-first "$tmp/tt" "$tmp/ts" "$tmp/trun" "$tmp/race" "$tmp/bs"

# 5. Seeds: integers in 0..2^53 - 1, never wrapped.
check train-seed-negative 1 "seed='-1' is invalid: a seed is an integer in 0..9007199254740991" -- "$BIN" train --task $idp --seed -1 --run "$tmp/sn"
one_line_error train-seed-negative "$BIN" train --task $idp --seed -1 --run "$tmp/sn"
check play-seed-negative 105 "seed='-3' is invalid" -- "$BIN" play --run tr --seed -3
one_line_error play-seed-negative "$BIN" play --run tr --seed -3
check rollout-seed-big 105 "seed='9007199254740992' is invalid" -- "$BIN" rollout --task $idp --seed 9007199254740992
check rollout-seed-max 0 "inverted_double_pendulum" -- "$BIN" rollout --task $idp --episodes 1 --seed 9007199254740991
printf 'tasks: [%s]\nspaces: [rs]\nseeds: [0, -1]\nsteps: 300\n' $idp > seeds.yaml
check experiment-seed-negative 1 "seeds='-1' is invalid" -- "$BIN" run seeds.yaml --out "$tmp/se"
"$BIN" train --task $idp --seed 9007199254740991 --steps 200 --set sac.learning_starts=100 --set eval_freq=0 --set test_episodes=1 --run smax > /dev/null 2>&1 \
  && grep -q "^seed: 9007199254740991" smax/config.yaml && "$BIN" play --run smax --episodes 1 > /dev/null 2>&1 \
  && "$BIN" train --task $idp --seed 9007199254740991 --steps 300 --set sac.learning_starts=100 --set eval_freq=0 --set test_episodes=1 --run smax --resume > /dev/null 2>&1 \
  && ok seed-max-train-play-resume || bad "the largest seed: $(cat smax/config.yaml 2>/dev/null | grep seed)"
ret() { "$BIN" rollout --task hopper --episodes 1 --seed "$1" | tail -1 | awk '{$NF = ""; print}'; }  # without steps/s
a=$(ret 010); b=$(ret 10); c=$(ret 2e1); d=$(ret 20)
[ -n "$a" ] && [ "$a" = "$b" ] && [ "$c" = "$d" ] && [ "$a" != "$c" ] && ok "seed-text-as-parsed (010 is 10, 2e1 is 20)" || bad "seed text: '$a' vs '$b', '$c' vs '$d'"
nothing_made seeds "$tmp/sn" "$tmp/se"

# 6. The engine's GEMM kernel (issue 30): onednn fp32 by default, named in
# the run's provenance and config (whatever kernel oneDNN picks on this CPU:
# brg:avx512_core with AVX-512, gemm:jit on an AVX2-only AMD EPYC); bf16 where the CPU has bf16 units and
# refused in one line elsewhere (OBSPACE_HIDE_BF16=1 stands in for such a
# CPU); a run resumed under another kernel is refused.
small=(--task $idp --set sac.learning_starts=100 --set eval_freq=0 --set test_episodes=1)
"$BIN" train "${small[@]}" --steps 300 --run eng > eng.log 2>&1; rc=$?
[ $rc = 0 ] && grep -q "gemm: onednn" eng/config.yaml && grep -aEq "; GEMM onednn fp32 [a-z_0-9]+:[a-z_0-9:]+ \(oneDNN " eng/policy.ckpt \
  && ok engine-default-onednn || bad "default engine: rc $rc: $(grep -i gemm eng/config.yaml eng/scores.yaml 2>&1 | head -3)"
check engine-resume-other-kernel 1 "sac.gemm: onednn -> openblas" -- "$BIN" train "${small[@]}" --steps 400 --set sac.gemm=openblas --run eng --resume
"$BIN" train "${small[@]}" --steps 300 --set sac.gemm=openblas --run engob > /dev/null 2>&1 \
  && ! grep -q "gemm" engob/config.yaml && ! grep -aq "GEMM" engob/policy.ckpt \
  && ok engine-openblas-as-before || bad "openblas run: $(grep -i gemm engob/config.yaml engob/scores.yaml 2>&1 | head -3)"
check engine-bf16-openblas 1 "sac.precision=bf16 is invalid: must be fp32, or bf16 with sac.backend=fused and sac.gemm=onednn" -- "$BIN" train "${small[@]}" --set sac.precision=bf16 --set sac.gemm=openblas --run "$tmp/b1"
check engine-bf16-hidden 1 "sac.precision=bf16 needs a CPU with AMX-BF16 or AVX512-BF16; this one has " -- env OBSPACE_HIDE_BF16=1 "$BIN" train "${small[@]}" --set sac.precision=bf16 --run "$tmp/b2"
one_line_error engine-bf16-hidden env OBSPACE_HIDE_BF16=1 "$BIN" train "${small[@]}" --set sac.precision=bf16 --run "$tmp/b2"
nothing_made engine-refusals "$tmp/b1" "$tmp/b2"
# A search folder made before oneDNN became the default (its search.yaml
# names no sac.gemm) keeps OpenBLAS on every rerun, not only the first.
# (made here on OpenBLAS, then its search.yaml stripped of the key, as
# such folders were written).
"$BIN" search --task $idp --steps 300 --set sac.learning_starts=100 --set sac.gemm=openblas --no-prune --out so > /dev/null 2>&1
sed -i '/sac.gemm/d' so/search.yaml
"$BIN" search --task $idp --steps 300 --set sac.learning_starts=100 --no-prune --out so > so1.log 2>&1; r1=$?
"$BIN" search --task $idp --steps 300 --set sac.learning_starts=100 --no-prune --out so > so2.log 2>&1; r2=$?
[ $r1 = 0 ] && [ $r2 = 0 ] && grep -q "sac.gemm: openblas" so/search.yaml && ok old-search-folder-keeps-openblas \
  || bad "old search folder: rc $r1 $r2, $(grep gemm so/search.yaml): $(tail -1 so2.log)"
if grep -qwE "avx512_bf16|amx_bf16" /proc/cpuinfo; then
  "$BIN" train "${small[@]}" --steps 300 --set sac.precision=bf16 --run engbf > /dev/null 2>&1 \
    && grep -q "precision: bf16" engbf/config.yaml && grep -aq "; GEMM onednn bf16 [^\"]*bf16" engbf/policy.ckpt \
    && ok engine-bf16-trains || bad "bf16 run: $(grep -i 'gemm\|precision' engbf/config.yaml engbf/scores.yaml 2>&1 | head -3)"
else
  echo "skip engine-bf16-trains: this CPU has no AVX512-BF16 or AMX (lscpu)"
fi
exit $fail
