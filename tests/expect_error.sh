#!/usr/bin/env bash
# expect_error.sh [--exit N] REGEX [REGEX ...] -- COMMAND [ARGS ...]
#
# Runs COMMAND and passes when it fails cleanly with a useful message:
#   - the exit code is not 0 (with --exit N: exactly N; --exit 0 checks a successful run),
#   - it did not crash: no signal exit (128 + n, e.g. 134 abort, 139 segfault), no 124 (timeout),
#   - the combined stdout + stderr matches every REGEX (grep -E),
#   - the output has no sign of a crash or an unhandled exception ("terminate called",
#     a stack trace, a sanitizer report, MPI_ABORT).
# Prints the command's output and what was wrong; exits 0 on pass, 1 on failure.
set -u

expected_exit=""
regexes=()
while [ $# -gt 0 ]; do
  case "$1" in
    --exit) expected_exit="$2"; shift 2 ;;
    --) shift; break ;;
    *) regexes+=("$1"); shift ;;
  esac
done
if [ $# -eq 0 ] || [ ${#regexes[@]} -eq 0 ]; then
  echo "usage: expect_error.sh [--exit N] REGEX [REGEX ...] -- COMMAND [ARGS ...]" >&2
  exit 2
fi

out=$(mktemp)
trap 'rm -f "$out"' EXIT
"$@" >"$out" 2>&1
rc=$?

echo "command: $*"
echo "exit code: $rc"
echo "---- output ----"
cat "$out"
echo "----------------"

fail=0
problem() { echo "expect_error.sh: FAIL: $*"; fail=1; }

if [ -n "$expected_exit" ]; then
  [ "$rc" -eq "$expected_exit" ] || problem "exit code $rc, expected $expected_exit"
elif [ "$rc" -eq 0 ]; then
  problem "the command succeeded (exit code 0), expected it to fail"
fi
if [ "$rc" -gt 128 ]; then
  problem "exit code $rc: killed by signal $((rc - 128)) (a crash or an abort)"
elif [ "$rc" -eq 124 ] || [ "$rc" -eq 127 ] || [ "$rc" -eq 126 ]; then
  problem "exit code $rc: timed out or could not be run"
fi
for re in "${regexes[@]}"; do
  grep -Eq -- "$re" "$out" || problem "the output does not match the regex: $re"
done
crash='terminate called|Stack trace|stack trace|Backtrace|backtrace|Segmentation fault|Aborted|core dumped|AddressSanitizer|UndefinedBehaviorSanitizer|runtime error:|MPI_ABORT|MPI_Abort|Traceback \(most recent call last\)'
if grep -Eq -- "$crash" "$out"; then
  problem "the output shows a crash or an unhandled error: $(grep -Em1 -- "$crash" "$out")"
fi

[ "$fail" -eq 0 ] && echo "expect_error.sh: PASS"
exit "$fail"
