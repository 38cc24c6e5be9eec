#!/usr/bin/env bash
# End-to-end checks of `fcstudy` as a script would use it: outputs, exit
# statuses, all-or-nothing reading, --keep-going, --stats, refusals.
# Usage: cli_test.sh FCSTUDY DATA_DIR
set -u
bin=$1
data=$2
source "$(dirname "$0")/cli_check_lib.sh"

expected=$(grep -v '^#' "$data/good.grasps" | awk 'NF {print $NF}')
for kernel in ns ns-hom; do
  for precision in double interval exact filtered mpfr:64; do
    run classify --kernel "$kernel" --precision "$precision" "$data/good.grasps"
    check "classify $kernel $precision status" test "$status" -eq 0
    check "classify $kernel $precision verdicts" test "$out" = "$expected"
  done
done
run classify --kernel hull-exact --precision exact "$data/good.grasps"
check "hull-exact verdicts" test "$out" = "$expected"
# The comparison methods agree on these three plain grasps, in every precision they list.
for kernel in bm llc gjk; do
  for precision in double exact filtered; do
    run classify --kernel "$kernel" --precision "$precision" "$data/good.grasps"
    check "classify $kernel $precision verdicts" test "$out" = "$expected"
  done
done
for kernel in liu zc zw ccd; do
  run classify --kernel "$kernel" --precision double "$data/good.grasps"
  check "classify $kernel verdicts" test "$out" = "$expected"
  run classify --kernel "$kernel" --precision exact "$data/good.grasps"
  check "classify $kernel refuses exact" test "$status" -eq 2
done
run classify --kernel zc --precision double --epsilon 1e-3 "$data/good.grasps"
check "zc epsilon" test "$out" = "$expected"
run classify --kernel zc --precision double --epsilon -1 "$data/good.grasps"
check "zc bad epsilon" test "$status" -eq 2
run classify --kernel ns --epsilon 1e-3 "$data/good.grasps"
check "epsilon on another kernel" test "$status" -eq 2
run classify --kernel qhull --precision double "$data/good.grasps"
check "qhull runs" test "$status" -eq 0

# Default kernel and precision, standard input.
out=$("$bin" classify - <"$data/good.grasps")
check "stdin" test "$out" = "$expected"

# A bad line anywhere: exit 2, file:line: reason on stderr, and no verdicts at all.
run classify "$data/good.grasps" "$data/bad.grasps"
check "bad input status 2" test "$status" -eq 2
check "bad input prints nothing" test -z "$out"
check "bad input names file:line" grep -q "bad.grasps:2:" "$tmp/err"
check "bad input names NaN line" grep -q "bad.grasps:3:" "$tmp/err"
check "bad input names zero normal" grep -q "bad.grasps:4:" "$tmp/err"

# --keep-going: a verdict or '!' for every line, in order, still status 2.
run classify --keep-going "$data/bad.grasps"
check "keep-going status" test "$status" -eq 2
check "keep-going markers" test "$(echo "$out" | tr '\n' ' ')" = "1 ! ! ! "

# --stats on stderr, key=value.
run classify --stats --precision filtered "$data/good.grasps"
check "stats grasps" grep -q '^grasps=3$' "$tmp/err"
check "stats force closure" grep -q '^force_closure=2$' "$tmp/err"
check "stats fallbacks" grep -q '^filter_fallbacks=' "$tmp/err"

# Refusals: unknown kernel, unsupported precision, unknown option, missing file, empty file.
run classify --kernel nope "$data/good.grasps"
check "unknown kernel status" test "$status" -eq 2
check "unknown kernel message" grep -q "unknown kernel 'nope'" "$tmp/err"
run classify --kernel hull-exact --precision double "$data/good.grasps"
check "unsupported precision status" test "$status" -eq 2
check "unsupported precision message" grep -q "does not run in precision 'double'" "$tmp/err"
run classify --precision mpfr:1 "$data/good.grasps"
check "bad mpfr bits" test "$status" -eq 2
run classify --frobnicate "$data/good.grasps"
check "unknown option" test "$status" -eq 2
run classify "$tmp/does-not-exist.grasps"
check "missing file status" test "$status" -eq 2
: >"$tmp/empty.grasps"
run classify "$tmp/empty.grasps"
check "empty file status" test "$status" -eq 2
check "empty file message" grep -q "no grasps" "$tmp/err"
run classify
check "no input status" test "$status" -eq 2

# Help and version answer and succeed.
run --help
check "help" grep -q "classify" "$tmp/out"
run classify --help
check "classify help" grep -q -- "--keep-going" "$tmp/out"
run kernels
check "kernels lists ns" grep -q "^ns " "$tmp/out"
for kernel in bm llc gjk liu zc zw hull-exact qhull ccd; do
  check "kernels lists $kernel" grep -q "^$kernel " "$tmp/out"
done
run kernels --csv
check "kernels csv header" test "$(head -n1 "$tmp/out")" = "name,precisions,source,summary,blind_spot,command,contacts"
run --version
check "version" grep -q "fcstudy" "$tmp/out"
run bench --n 2000 --slow-n 200 --json "$tmp/bench.json"
check "bench runs" test "$status" -eq 0
check "bench prints ratio" grep -q "x NS double" "$tmp/out"
check "bench json" grep -q '"ratio_to_ns_double"' "$tmp/bench.json"
# The study, tiny: one object, 8 contacts (56 triples), one mu; tables, data and figures written.
run reproduce --objects i --n 8 --mu 3/4 --out "$tmp/study" --threads 1
check "reproduce status" test "$status" -eq 0
check "reproduce table" grep -q "Table II. Number of errors" "$tmp/study/tables.md"
check "reproduce csv" test -s "$tmp/study/results.csv"
check "reproduce json" grep -q '"records"' "$tmp/study/results.json"
check "reproduce figures" test -s "$tmp/study/figures/objects.svg"
run reproduce --objects nope
check "reproduce unknown object" test "$status" -eq 2
run corpus objects
check "corpus objects" grep -q "h-hexagon" "$tmp/out"
run corpus sample --object b --n 5 --seed 3 -o "$tmp/b.contacts"
check "corpus sample" test "$(grep -vc '^#' "$tmp/b.contacts")" -eq 5
run corpus triples --object b --n 5 --seed 3 --mu 3/4 -o "$tmp/b.grasps"
check "corpus triples" test "$(grep -vc '^#' "$tmp/b.grasps")" -eq 10
run classify --precision exact "$tmp/b.grasps"
check "triples classify" test "$(echo "$out" | wc -l)" -eq 10

# Degenerate corpora and fuzz campaigns.
run corpus families
check "corpus families lists near" grep -q "^near " "$tmp/out"
run corpus gen --family boundary,scaled --n 7 --seed 2 --expected -o "$tmp/gen.grasps"
check "corpus gen status" test "$status" -eq 0
check "corpus gen count" test "$(grep -vc '^#' "$tmp/gen.grasps")" -eq 14
run classify --kernel hull-exact --precision exact "$tmp/gen.grasps"
check "corpus gen expected verdicts are the reference's" test "$out" = "$(grep -v '^#' "$tmp/gen.grasps" | awk '{print $NF}')"
run corpus gen --family boundary --n 7 --seed 2
first=$out
run corpus gen --family boundary --n 7 --seed 2
check "corpus gen deterministic" test "$out" = "$first"
run corpus gen --family nope --n 3
check "corpus gen unknown family" test "$status" -eq 2
check "corpus gen names the families" grep -q "known: infinity" "$tmp/err"
run corpus gen --n 3
check "corpus gen needs a family" test "$status" -eq 2
run fuzz --help
check "fuzz help" grep -q -- "--shard i/n" "$tmp/out"
run fuzz --precision double --family generic
check "fuzz needs a kernel" test "$status" -eq 2
run fuzz --kernel zw --precision exact --family generic -o "$tmp/fz-bad"
check "fuzz refuses a precision the kernel lacks" test "$status" -eq 2
check "fuzz refusal writes nothing" test ! -e "$tmp/fz-bad"
run fuzz --kernel ns --precision double --family generic --shard 3/3
check "fuzz bad shard" test "$status" -eq 2
run fuzz --kernel ns --precision double --family near:0
check "fuzz bad near exponent" test "$status" -eq 2
run fuzz --kernel ns --precision double --family copunctual,scaled --n 400 --seed 5 -o "$tmp/fz"
check "fuzz status" test "$status" -eq 0
for f in checkpoint disagreements.grasps shrunk.grasps summary.json summary.txt; do
  check "fuzz writes $f" test -s "$tmp/fz/$f"
done
check "fuzz summary names the families" grep -q '"family": "scaled"' "$tmp/fz/summary.json"
run classify --kernel hull-exact --precision exact "$tmp/fz/disagreements.grasps"
check "fuzz findings carry the exact verdict" test "$out" = "$(grep -v '^#' "$tmp/fz/disagreements.grasps" | sed 's/ *#.*//' | awk '{print $NF}')"
run fuzz --kernel ns --precision double --family copunctual,scaled --n 400 --seed 5 -o "$tmp/fz"
check "fuzz rerun resumes" grep -q "resumed from" "$tmp/err"
run fuzz --kernel ns --precision double --family copunctual,scaled --n 400 --seed 6 -o "$tmp/fz"
check "fuzz refuses another campaign's directory" test "$status" -eq 1
check "fuzz says which setting differs" grep -q "seed" "$tmp/err"
run fuzz --kernel ns --precision double --family scaled --n 300 --expect-none --no-shrink -o "$tmp/fz-strict"
check "fuzz --expect-none fails on a disagreement" test "$status" -eq 1
run fuzz --kernel ns-hom --precision filtered --family scaled --n 300 --expect-none --no-shrink -o "$tmp/fz-filtered"
check "fuzz --expect-none passes for filtered" test "$status" -eq 0
run fuzz --kernel ns-hom --precision filtered --family near,boundary --n 300 --reference span --recheck-share 10 --expect-none -o "$tmp/fz-span"
check "fuzz against span passes for filtered" test "$status" -eq 0
check "fuzz against span counts its rechecks" grep -q '"hull_exact_rechecks"' "$tmp/fz-span/summary.json"
check "fuzz against span: span never wrong" grep -q "of which 0" "$tmp/fz-span/summary.txt"
check "fuzz against span: the checkpoint keeps the share" grep -q "^recheck_share 10$" "$tmp/fz-span/checkpoint"
run fuzz --kernel ns --precision double --family generic --n 10 --recheck-share 5 -o "$tmp/fz-share"
check "fuzz --recheck-share needs --reference span" test "$status" -eq 2
# Killed (SIGKILL) part way and run again: the files of one uninterrupted run.
kill_args=(fuzz --kernel ns --precision double --family copunctual,scaled --n 4000 --seed 8 --threads 1)
"$bin" "${kill_args[@]}" -o "$tmp/killed" >/dev/null 2>&1 &
pid=$!
sleep 0.7
kill -9 "$pid" 2>/dev/null
wait "$pid" 2>/dev/null
run "${kill_args[@]}" -o "$tmp/killed"
check "fuzz resumed after SIGKILL" test "$status" -eq 0
run "${kill_args[@]}" -o "$tmp/unkilled"
for f in checkpoint disagreements.grasps shrunk.grasps; do
  check "fuzz after SIGKILL: same $f" cmp -s <(grep -v seconds "$tmp/killed/$f") <(grep -v seconds "$tmp/unkilled/$f")
done
for i in 0 1; do
  run fuzz --kernel ns --precision double --family copunctual,scaled --n 400 --seed 5 --shard $i/2 -o "$tmp/sh$i"
done
run fuzz merge -o "$tmp/merged" "$tmp/sh1" "$tmp/sh0"
check "fuzz merge status" test "$status" -eq 0
check "fuzz merge equals one run" cmp -s "$tmp/merged/disagreements.grasps" "$tmp/fz/disagreements.grasps"
run fuzz merge -o "$tmp/merged2" "$tmp/sh0"
check "fuzz merge missing shard" test "$status" -eq 1
check "fuzz merge names the missing shard" grep -q "shard 1/2 is missing" "$tmp/err"
run fuzz merge "$tmp/sh0"
check "fuzz merge needs -o" test "$status" -eq 2
run fuzz report --kernels ns,bm --precisions double,filtered --family copunctual,generic --n 50 -o "$tmp/rep"
check "fuzz report status" test "$status" -eq 0
check "fuzz report csv rows" test "$(wc -l < "$tmp/rep/fuzz_report.csv")" -eq 9
check "fuzz report svg" grep -q "<svg" "$tmp/rep/fuzz_report.svg"
check "fuzz report markdown" grep -q "filtered/double" "$tmp/out"
run fuzz report --kernels nope
check "fuzz report unknown kernel" test "$status" -eq 2

run frobnicate
check "unknown command" test "$status" -eq 2

# corpus gen writes each N-contact family once: --n grasp lines a family.
run corpus gen --n-family n-generic,n-line --n 7 --seed 3 --contacts 3,9 -o "$tmp/n.grasps"
check "corpus gen --n-family" test "$status" -eq 0
check "corpus gen --n-family: n lines a family" test "$(grep -c '^n ' "$tmp/n.grasps")" -eq 14
run classify --kernel ns-n --precision exact "$tmp/n.grasps"
check "classify ns-n on generated N-contact lines" test "$(printf '%s\n' "$out" | grep -c '^[01]$')" -eq 14

finish cli
