#!/usr/bin/env bash
# Hardening checks (issue 13), end to end on the obspace binary: one writer
# per folder, full disks, torn checkpoints, resume that refuses a changed
# run, nothing written before validation, and bounded inputs. Each case is
# one clear line and a non-zero exit (or, for a torn checkpoint, a restart
# with a line), and nothing finished is lost.
set -u
BIN="$1"; SRC="$2"
. "$(dirname "$0")/cli_lib.sh"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
idp=inverted_double_pendulum
small=(--task $idp --sac paper --set eval_freq=0 --set test_episodes=1 --set log_interval=500)

# Bounded inputs: one line naming the value and the valid range.
check history-bound-train 1 "history=100000000 is invalid: must be in 0..64" -- "$BIN" train --task $idp --set history=100000000 --run "$tmp/h"
check history-bound-space 1 "history=65 must be in 0..64" -- "$BIN" space --task hopper --history 65
check history-zero-is-as-in-space 0 "history 1" -- "$BIN" space --task hopper --history 0
check empty-steps 1 "steps='' needs a value" -- "$BIN" train --task $idp --steps "" --run "$tmp/e"
one_line_error empty-steps "$BIN" train --task $idp --steps "" --run "$tmp/e"
[ ! -e "$tmp/e" ] && echo "ok   empty-steps wrote nothing" || { echo "FAIL empty-steps made $tmp/e"; fail=1; }
check run-jobs-zero 1 "jobs=0 must be in 1..1024" -- "$BIN" run "$SRC/experiments/quick.yaml" --jobs 0 --out "$tmp/j"
check search-jobs-zero 1 "jobs=0 must be in 1..1024" -- "$BIN" search --jobs 0 --out "$tmp/j"
check search-threshold-inf 1 "threshold=inf must be a finite number" -- "$BIN" search --threshold inf --out "$tmp/j"
printf 'tasks: [%s]\nspaces: [rs]\nseeds: 1\nsteps: 1000\nseeds: 2\n' $idp > "$tmp/dup.yaml"
check duplicate-key 1 "key 'seeds' is given twice \(lines 3 and 5\)" -- "$BIN" run "$tmp/dup.yaml" --dry-run
printf 'tasks: [%s]\nsearches:\n  main: {steps: 1000, dropout: abc}\nspaces: ["search:main"]\nseeds: 1\nsteps: 1000\n' $idp > "$tmp/nested.yaml"
check nested-bad-number 1 "searches.main.dropout=abc must be in \[0, 1\) \(line 3\)" -- "$BIN" run "$tmp/nested.yaml" --dry-run
one_line_error nested-bad-number "$BIN" run "$tmp/nested.yaml" --dry-run
printf 'task: hopper\nsac:\n  tau: 0.1\n  tau: 0.2\n' > "$tmp/cfg.yaml"
check config-duplicate-key 1 "key 'sac.tau' is given twice \(lines 3 and 4\)" -- "$BIN" train --config "$tmp/cfg.yaml" --run "$tmp/c"
# A run's config.yaml retrains that run: an openblas run's file leaves
# sac.gemm out (ids of older runs), and --config puts it back, saying so;
# a file of a few keys keeps today's default (onednn), and --set wins.
"$BIN" train "${small[@]}" --steps 300 --set sac.gemm=openblas --run "$tmp/ob" >/dev/null 2>&1
if [ ! -f "$tmp/ob/config.yaml" ]; then echo "FAIL config-yaml-omits-openblas: the openblas run wrote no config.yaml"; fail=1
elif grep -q gemm "$tmp/ob/config.yaml"; then echo "FAIL config-yaml-omits-openblas: $(grep gemm "$tmp/ob/config.yaml")"; fail=1
else echo "ok   config-yaml-omits-openblas"; fi
check config-file-keeps-kernel 0 "leaves out sac.gemm \(openblas in that run\): training with it as that run did" -- "$BIN" train --config "$tmp/ob/config.yaml" --run "$tmp/ob2"
check config-file-kernel-used 0 "matmuls: openblas fp32" -- "$BIN" train --config "$tmp/ob/config.yaml" --set total_steps=400 --run "$tmp/ob3"
cmp -s "$tmp/ob/episodes.csv" "$tmp/ob2/episodes.csv" && echo "ok   config-file-same-run" || { echo "FAIL config-file-same-run: $tmp/ob2's episodes differ from the run its config.yaml came from"; fail=1; }
printf 'task: %s\nsac_preset: paper\ntotal_steps: 300\neval_freq: 0\n' $idp > "$tmp/few.yaml"
check config-few-keys-default 0 "matmuls: onednn fp32" -- "$BIN" train --config "$tmp/few.yaml" --run "$tmp/few"
out=$("$BIN" train --config "$tmp/few.yaml" --run "$tmp/few2" 2>&1); rc=$?
if [ "$rc" = 0 ] && ! grep -q "leaves out" <<<"$out"; then echo "ok   config-few-keys-no-note"; else echo "FAIL config-few-keys-no-note: exit $rc: $out"; fail=1; fi
"$BIN" train "${small[@]}" --steps 300 --run "$tmp/dn" >/dev/null 2>&1
out=$("$BIN" train --config "$tmp/dn/config.yaml" --run "$tmp/dn2" 2>&1); rc=$?
if [ "$rc" = 0 ] && grep -q "matmuls: onednn fp32" <<<"$out" && ! grep -q "leaves out" <<<"$out"; then echo "ok   config-file-onednn-no-note"; else echo "FAIL config-file-onednn-no-note: exit $rc: $out"; fail=1; fi
out=$("$BIN" train --config "$tmp/ob/config.yaml" --set sac.gemm=onednn --run "$tmp/ob4" 2>&1)
if grep -q "matmuls: onednn fp32" <<<"$out" && ! grep -q "leaves out" <<<"$out"; then echo "ok   config-file-set-wins"; else echo "FAIL config-file-set-wins: $out"; fail=1; fi
check search-set-twice 1 "set sac.tau is given twice" -- "$BIN" search --set sac.tau=0.01 --set sac.tau=0.02 --dry-run --out "$tmp/j"
check search-group-twice 1 "group vel is given twice" -- "$BIN" search --task hopper --group vel=z --group vel=c1_dot --dry-run --out "$tmp/j"
check model-of-another-robot 1 "task 'half_cheetah' needs joint 'bthigh'" -- "$BIN" rollout --task half_cheetah --model "$SRC/models/hopper.xml"
check model-other-actuators 1 "task 'hopper' needs 3 actuators in its model, which has 6" -- "$BIN" rollout --task hopper --model "$SRC/models/walker2d.xml"

# report / export never create a store or an output folder.
mkdir -p "$tmp/nostore"
check report-no-run 1 "not an experiment folder" -- "$BIN" report "$tmp/nostore"
printf 'name: x\nscale: 1\n' > "$tmp/nostore/run.yaml"
check report-no-store 1 "no results store at '$tmp/nostore/store.sqlite'" -- "$BIN" report "$tmp/nostore"
check export-no-store 1 "no results store at" -- "$BIN" export "$tmp/nostore" --out "$tmp/nostore/csv"
[ "$(ls -A "$tmp/nostore")" = "run.yaml" ] && echo "ok   report/export created nothing" || { echo "FAIL report/export left: $(ls -A "$tmp/nostore")"; fail=1; }

# A small experiment: one IDP trial with checkpoints.
cat > "$tmp/exp.yaml" <<EOT
name: hard
tasks: [$idp]
spaces: [oai]
seeds: 1
steps: 6000
sac_preset: paper
eval_freq: 2000
eval_episodes: 2
test_episodes: 2
log_interval: 500
checkpoint_freq: 500
EOT
# A zero-byte store is refused and left as it is.
mkdir -p "$tmp/zero" && : > "$tmp/zero/store.sqlite"
check zero-byte-store 1 "empty \(0 bytes\), not an obspace store" -- "$BIN" run "$tmp/exp.yaml" --out "$tmp/zero" --no-report
[ ! -s "$tmp/zero/store.sqlite" ] && echo "ok   zero-byte store untouched" || { echo "FAIL zero-byte store was rewritten"; fail=1; }

# Two processes on one folder: the second is refused naming the holder's pid.
"$BIN" run "$tmp/exp.yaml" --out "$tmp/two" --jobs 1 --no-report >"$tmp/first.log" 2>&1 &
first=$!
for _ in $(seq 100); do [ -s "$tmp/two/.obspace.lock" ] && break; sleep 0.1; done
check second-writer 1 "folder '$tmp/two' is in use by another obspace process \(pid $first\)" -- "$BIN" run "$tmp/exp.yaml" --out "$tmp/two" --jobs 1 --no-report
one_line_error second-writer "$BIN" run "$tmp/exp.yaml" --out "$tmp/two" --jobs 1 --no-report
check second-writer-waits 0 "1 already done, 0 completed now" -- "$BIN" run "$tmp/exp.yaml" --out "$tmp/two" --jobs 1 --no-report --wait
wait "$first" && echo "ok   first writer finished" || { echo "FAIL first writer: $(cat "$tmp/first.log")"; fail=1; }

# A queued train --wait checks the folder once it holds it: the run the
# first one finished is not trained again.
"$BIN" train "${small[@]}" --steps 3000 --run "$tmp/tw" >/dev/null 2>&1 &
first=$!
for _ in $(seq 100); do [ -s "$tmp/tw/.obspace.lock" ] && break; sleep 0.1; done
check train-wait-sees-the-finished-run 1 "run folder '$tmp/tw' already has a checkpoint" -- "$BIN" train "${small[@]}" --steps 3000 --run "$tmp/tw" --wait
wait "$first"

# Another experiment into that folder is refused before anything is written.
cp "$tmp/two/run.yaml" "$tmp/run.before"; cp "$tmp/two/experiment.yaml" "$tmp/exp.before"
check other-experiment 1 "folder '$tmp/two' holds experiment 'hard' \(scale 1\); .* is experiment 'quick'" -- "$BIN" run "$SRC/experiments/quick.yaml" --out "$tmp/two"
cmp -s "$tmp/run.before" "$tmp/two/run.yaml" && cmp -s "$tmp/exp.before" "$tmp/two/experiment.yaml" \
  && echo "ok   other-experiment left run.yaml and experiment.yaml" || { echo "FAIL other-experiment rewrote the folder's records"; fail=1; }
check report-after-refusal 0 "report: " -- "$BIN" report "$tmp/two"

# A torn checkpoint of an unfinished trial: moved aside, the trial restarts.
"$BIN" run "$tmp/exp.yaml" --out "$tmp/torn" --jobs 1 --no-report >/dev/null 2>&1 &
pool=$!
ckpt=""
for _ in $(seq 300); do ckpt=$(ls "$tmp"/torn/trials/*/checkpoint.ckpt 2>/dev/null | head -1); [ -n "$ckpt" ] && break; sleep 0.1; done
kill -9 "$pool"; wait "$pool" 2>/dev/null
if [ -n "$ckpt" ]; then
  truncate -s 3000 "$ckpt"
  check torn-checkpoint-restarts 0 "1 completed now, 0 failed" -- "$BIN" run "$tmp/exp.yaml" --out "$tmp/torn" --jobs 1 --no-report
  grep -q "is not a readable obspace archive.*moved it to .*unreadable-.* restarting from step 0" "$(dirname "$ckpt")/trial.log" \
    && echo "ok   torn-checkpoint line in trial.log" || { echo "FAIL no restart line: $(cat "$(dirname "$ckpt")/trial.log")"; fail=1; }
  ls "$ckpt".unreadable-* >/dev/null 2>&1 && echo "ok   torn checkpoint kept aside" || { echo "FAIL torn checkpoint not kept"; fail=1; }
else
  echo "FAIL torn-checkpoint: no checkpoint appeared"; fail=1
fi

# Resume refuses a changed run and extends a longer one.
"$BIN" train "${small[@]}" --steps 1500 --run "$tmp/r" >/dev/null 2>&1
check resume-changed-seed 1 "would change the run it continues \(seed: 0 -> 7\)" -- "$BIN" train "${small[@]}" --steps 1500 --seed 7 --run "$tmp/r" --resume
check resume-changed-key 1 "sac.batch_size: 256 -> 64" -- "$BIN" train "${small[@]}" --run "$tmp/r" --resume --set sac.batch_size=64
check resume-shorter 1 "steps=1000 is shorter than the run's 1500" -- "$BIN" train "${small[@]}" --steps 1000 --run "$tmp/r" --resume
grep -q "total_steps: 1500" "$tmp/r/config.yaml" && echo "ok   refused resumes left config.yaml" || { echo "FAIL config.yaml changed"; fail=1; }
check resume-longer 0 "extending $tmp/r from 1500 to 2000 steps" -- "$BIN" train "${small[@]}" --steps 2000 --run "$tmp/r" --resume
grep -q "total_steps: 2000" "$tmp/r/config.yaml" && grep -q "steps: 2000" "$tmp/r/scores.yaml" \
  && echo "ok   resume-longer recorded" || { echo "FAIL resume-longer records"; fail=1; }

# A full disk: one line naming the file and the cause, no crash, the last
# good checkpoint kept. Injected (OBSPACE_INJECT_ENOSPC, always), and on a
# real small tmpfs where mounting is permitted.
"$BIN" train "${small[@]}" --steps 1000 --set checkpoint_freq=500 --run "$tmp/full" >/dev/null 2>&1
check full-disk-injected 1 "^obspace: error: cannot write '$tmp/full/checkpoint.ckpt': No space left on device$" -- env OBSPACE_INJECT_ENOSPC=/checkpoint.ckpt "$BIN" train "${small[@]}" --steps 2000 --set checkpoint_freq=500 --run "$tmp/full" --resume
ls "$tmp"/full/*.tmp* >/dev/null 2>&1 && { echo "FAIL full-disk left a temporary file"; fail=1; } || echo "ok   full-disk left no temporary file"
"$BIN" play --run "$tmp/full" --episodes 1 >/dev/null 2>&1 && echo "ok   last good checkpoint still loads" || { echo "FAIL checkpoint lost"; fail=1; }
mkdir -p "$tmp/mnt"
if mount -t tmpfs -o size=300k tmpfs "$tmp/mnt" 2>/dev/null; then
  check full-disk-tmpfs 1 "cannot write '$tmp/mnt/r/[a-z.]+': No space left on device" -- "$BIN" train "${small[@]}" --steps 3000 --set checkpoint_freq=500 --run "$tmp/mnt/r"
  one_line_error full-disk-tmpfs "$BIN" train "${small[@]}" --steps 3000 --set checkpoint_freq=500 --run "$tmp/mnt/r2"
  umount "$tmp/mnt"
else
  echo "skip full-disk-tmpfs: mounting a tmpfs is not permitted here (the /dev/full case above covers the write path)"
fi
exit $fail
