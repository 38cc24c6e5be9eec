#!/usr/bin/env bash
# End-to-end checks of `fcstudy sweep`: refusals with exit status 2 and a
# one-line message, --help, the report on stdout, the four files of -o DIR.
# Usage: cli_sweep_test.sh FCSTUDY
set -u
bin=$1
source "$(dirname "$0")/cli_check_lib.sh"
refused() {  # refused NAME ARGS...: exit 2, one line on stderr naming the command, nothing on stdout
  local name=$1
  shift
  run sweep "$@"
  check "$name: status 2" test "$status" -eq 2
  check "$name: one-line message" test "$(wc -l <"$tmp/err")" -eq 1
  check "$name: message names the command" grep -q '^fcstudy sweep: ' "$tmp/err"
  check "$name: nothing on stdout" test ! -s "$tmp/out"
}

refused "kernel without mpfr" --kernel liu --n 5
check "kernel without mpfr: says why" grep -q 'no MPFR build' "$tmp/err"
refused "unknown kernel" --kernel nope --n 5
refused "lo below 2" --bits 1..10 --n 5
refused "hi above 100000" --bits 8..100001 --n 5
refused "lo above hi" --bits 20..10 --n 5
refused "range not numbers" --bits 8..x --n 5
refused "step 0" --step 0 --n 5
refused "unknown family" --family collinear,nope --n 5
check "unknown family: names it" grep -q "nope" "$tmp/err"
refused "bad near:K" --family near:0 --n 5
refused "family twice" --family generic,generic --n 5
refused "n 0" --n 0
refused "unknown option" --frobnicate
refused "missing value" --n

run sweep --help
check "help: status 0" test "$status" -eq 0
for word in --kernel --bits --step --family --n --seed --threads -o false_force_closure missed_force_closure \
            exact_inputs error_rate; do
  check "help mentions $word" grep -q -- "$word" "$tmp/out"
done

# A small run: 50 grasps of two families at 8, 16, 24 bits.
run sweep --n 50 --bits 8..24 --step 8 --family near:16,collinear --threads 2 -o "$tmp/dir/sub"
check "small run: status 0" test "$status" -eq 0
check "small run: table on stdout" grep -q '^| bits | near:16 | collinear |$' "$tmp/out"
for b in 8 16 24; do
  check "small run: row for $b bits" grep -q "^| $b |" "$tmp/out"
done
for f in sweep.md sweep.csv sweep.json sweep.svg; do
  check "small run: $f written" test -s "$tmp/dir/sub/$f"
done
check "csv header" test "$(head -n 1 "$tmp/dir/sub/sweep.csv")" = \
  "kernel,family,bits,grasps,exact_force_closure,errors,error_rate,false_force_closure,missed_force_closure,no_verdict,exact_inputs,errors_exact_inputs,kernel_us_per_grasp"
check "csv rows: 2 families x 3 precisions" test "$(wc -l <"$tmp/dir/sub/sweep.csv")" -eq 7
check "csv grasps column" test "$(awk -F, 'NR > 1 && $4 != 50' "$tmp/dir/sub/sweep.csv" | wc -l)" -eq 0
check "svg: one polyline a family" test "$(grep -c '<polyline' "$tmp/dir/sub/sweep.svg")" -eq 2
check "md file = stdout" cmp -s "$tmp/out" "$tmp/dir/sub/sweep.md"
# Same seed, same counts (the time columns aside), whatever the thread count.
run sweep --n 50 --bits 8..24 --step 8 --family near:16,collinear --threads 1 -o "$tmp/one"
check "threads 1: status 0" test "$status" -eq 0
check "counts independent of threads" cmp -s <(cut -d, -f1-12 "$tmp/dir/sub/sweep.csv") <(cut -d, -f1-12 "$tmp/one/sweep.csv")
# An output directory that cannot be created: exit 1.
: >"$tmp/file"
run sweep --n 5 --bits 8 --family generic -o "$tmp/file/sub"
check "unwritable -o: status 1" test "$status" -eq 1

finish cli_sweep
