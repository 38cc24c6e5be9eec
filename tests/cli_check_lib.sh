# Shared by the command-line test scripts (sourced, not run): a scratch
# directory $tmp removed on exit, `check NAME CONDITION...` counting passes
# and failures, `run ARGS...` running $bin into $out, $err and $status, and
# `finish NAME` printing the tally and failing if anything failed.
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
failures=0
passes=0
check() {  # check NAME CONDITION...
  local name=$1
  shift
  if "$@"; then passes=$((passes + 1)); else echo "FAIL: $name" >&2; failures=$((failures + 1)); fi
}
run() {  # run ARGS...: sets out, err, status
  "$bin" "$@" >"$tmp/out" 2>"$tmp/err"
  status=$?
  out=$(cat "$tmp/out")
  err=$(cat "$tmp/err")
}
finish() {  # finish NAME
  echo "$1: $passes passed, $failures failed"
  test "$failures" -eq 0
}
