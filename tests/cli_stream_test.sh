#!/usr/bin/env bash
# classify on a large generated file, end to end: the streaming reader keeps
# the all-or-nothing rule (a bad line far down, after many chunks of good
# lines were already classified, still means no verdict at all and exit 2),
# and --keep-going prints '!' exactly at the bad line's place among the
# verdicts of the clean file. The same for classify3d.
# Usage: cli_stream_test.sh FCSTUDY
set -u
bin=$1
source "$(dirname "$0")/cli_check_lib.sh"

# 60,000 generic grasps: three 16,384-line chunks before the bad line.
run corpus gen --family generic --n 60000 --seed 7 -o "$tmp/big.grasps"
check "gen status" test "$status" -eq 0
run classify "$tmp/big.grasps"
check "clean status" test "$status" -eq 0
cp "$tmp/out" "$tmp/clean.out"
check "clean: a verdict a grasp" test "$(wc -l <"$tmp/clean.out")" -eq 60000
check "clean: verdicts only" test -z "$(grep -v '^[01]$' "$tmp/clean.out")"

# The bad line goes after the 50,000th grasp line (comments are not grasps).
bad='0 0 1 0  1 0 -1 0  0 1 0 -1  nan'
awk -v bad="$bad" '{print} !/^#/ && NF {n++; if (n == 50000) print bad}' "$tmp/big.grasps" >"$tmp/bad.grasps"
line=$(grep -n -F -x -- "$bad" "$tmp/bad.grasps" | cut -d: -f1)
run classify "$tmp/bad.grasps"
check "bad line far down: status 2" test "$status" -eq 2
check "bad line far down: nothing printed" test ! -s "$tmp/out"
check "bad line far down: file:line" grep -q "bad.grasps:$line: bad number in token 13" "$tmp/err"
check "bad line far down: one message" test "$(wc -l <"$tmp/err")" -eq 1

run classify --keep-going "$tmp/bad.grasps"
check "keep-going: status 2" test "$status" -eq 2
awk '{print} NR == 50000 {print "!"}' "$tmp/clean.out" >"$tmp/expected.out"
check "keep-going: '!' at the bad line, every other verdict as clean" cmp -s "$tmp/out" "$tmp/expected.out"

# Two files: the bad line in the second still silences the first.
run classify "$tmp/big.grasps" "$tmp/bad.grasps"
check "two files: status 2" test "$status" -eq 2
check "two files: nothing printed" test ! -s "$tmp/out"

# classify3d shares the loop.
run corpus gen3d --family generic --n 20000 --seed 7 -o "$tmp/big.grasps3"
check "gen3d status" test "$status" -eq 0
run classify3d "$tmp/big.grasps3"
check "3d clean status" test "$status" -eq 0
cp "$tmp/out" "$tmp/clean3.out"
bad3='0 0 0 1 0 0  1 0 0 -1 0 0  0 1 0 0 -1 0  0'
awk -v bad="$bad3" '{print} !/^#/ && NF {n++; if (n == 18000) print bad}' "$tmp/big.grasps3" >"$tmp/bad.grasps3"
run classify3d "$tmp/bad.grasps3"
check "3d bad line: status 2" test "$status" -eq 2
check "3d bad line: nothing printed" test ! -s "$tmp/out"
check "3d bad line: reason" grep -q "bad.grasps3:[0-9]*: mu must be > 0" "$tmp/err"
run classify3d --keep-going "$tmp/bad.grasps3"
awk '{print} NR == 18000 {print "!"}' "$tmp/clean3.out" >"$tmp/expected3.out"
check "3d keep-going: '!' in place" cmp -s "$tmp/out" "$tmp/expected3.out"

finish cli_stream
