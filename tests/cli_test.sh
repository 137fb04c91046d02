#!/usr/bin/env bash
# CLI checks: listings, exit codes, and one-line errors naming the bad value.
set -u
BIN="$1"; SRC="$2"
fail=0
check() {  # check NAME EXPECTED_RC PATTERN -- CMD...
  local name="$1" want_rc="$2" pattern="$3"; shift 4
  local out rc
  out=$("$@" 2>&1); rc=$?
  if [ "$rc" != "$want_rc" ]; then echo "FAIL $name: exit $rc, wanted $want_rc; output: $out"; fail=1; return; fi
  if ! grep -qE -- "$pattern" <<<"$out"; then echo "FAIL $name: output lacks /$pattern/: $out"; fail=1; return; fi
  echo "ok   $name"
}
one_line_error() {  # errors are exactly one line on stderr
  local name="$1"; shift
  local err; err=$("$@" 2>&1 >/dev/null)
  if [ "$(printf '%s\n' "$err" | wc -l)" != 1 ]; then echo "FAIL $name: error is not one line: $err"; fail=1; else echo "ok   $name (one line)"; fi
}

check tasks-lists-all 0 'hopper .*Hopper-v4 +11 +3' -- "$BIN" tasks
for t in walker2d half_cheetah inverted_double_pendulum; do
  check "tasks-has-$t" 0 "^$t " -- "$BIN" tasks
done
check tasks-dims 0 'inverted_double_pendulum +InvertedDoublePendulum-v4 +11 +1 ' -- "$BIN" tasks
check rollout-one 0 '^hopper +2 ' -- "$BIN" rollout --task Hopper-v4 --episodes 2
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
rm -rf "$tmp"
exit $fail
