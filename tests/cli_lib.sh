# Shared helpers of the CLI test scripts (sourced): each check prints ok/FAIL
# and sets fail=1 on a failure; the script exits with $fail.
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

