#!/usr/bin/env bash
# N-contact fuzz campaigns end to end (fcstudy fuzz --dim n): a campaign
# writes `n` lines as its findings, which `fcstudy classify` reads, and every
# finding's exact verdict is hull-exact's; run again it resumes; shards
# merged equal one run; --expect-none holds for filtered ns-n; fuzz report
# --dim n writes its tables; names of the other dimensions, a bad --family
# or --contacts are refused with exit 2.
# Usage: cli_n_fuzz_test.sh FCSTUDY
set -u
bin=$1
source "$(dirname "$0")/cli_check_lib.sh"

fz=(fuzz --dim n --kernel ns-n --precision double --family n-scaled,n-line --contacts 3,10 --n 120 --seed 4
    --shrink-budget 20)
run "${fz[@]}" -o "$tmp/whole"
check "fuzz --dim n: exit 0" test "$status" -eq 0
check "fuzz --dim n: the table names the families" grep -q "^n-scaled " "$tmp/out"
check "fuzz --dim n: the table names the range" grep -q "(N contacts, 3,10)" "$tmp/out"
check "fuzz --dim n: .grasps findings" test -f "$tmp/whole/disagreements.grasps" -a -f "$tmp/whole/shrunk.grasps"
check "checkpoint: dimension n and the range" grep -q "^contacts 3,10$" "$tmp/whole/checkpoint"
check "checkpoint: dimension n" grep -q "^dimension n$" "$tmp/whole/checkpoint"
check "summary.json parses, names the dimension" python3 -c '
import json, sys
s = json.load(open(sys.argv[1]))
assert s["campaign"]["dimension"] == "n" and s["campaign"]["contacts"] == [3, 10], s["campaign"]
names = [f["family"] for f in s["families"]]
assert names == ["n-scaled", "n-line"], names
t = s["total"]
assert t["tested"] == 240 and t["disagreements"] > 0, t
assert s["families"][1]["disagreements"] == 0, s["families"][1]
' "$tmp/whole/summary.json"
check "findings are n lines" test "$(grep -v '^#' "$tmp/whole/disagreements.grasps" | grep -cv '^n ')" -eq 0
# hull-exact gives each finding its stated verdict; double ns-n still disagrees.
for f in disagreements shrunk; do
  grep -v '^#' "$tmp/whole/$f.grasps" | sed 's/  #.*$//' | awk '{print $NF}' >"$tmp/expected"
  run classify --kernel hull-exact --precision exact "$tmp/whole/$f.grasps"
  check "$f: hull-exact confirms every exact verdict" test "$out" = "$(cat "$tmp/expected")"
  run classify --kernel ns-n --precision double "$tmp/whole/$f.grasps"
  check "$f: double ns-n still disagrees on each" \
    test "$(paste -d' ' - "$tmp/expected" <<<"$out" | awk '$1 == $2' | wc -l)" -eq 0
done

run "${fz[@]}" -o "$tmp/whole"
check "fuzz --dim n again: resumes" grep -q "resumed from" "$tmp/err"
for i in 0 1; do
  run "${fz[@]}" --shard $i/2 -o "$tmp/s$i"
  check "shard $i/2: exit 0" test "$status" -eq 0
done
run fuzz merge -o "$tmp/merged" "$tmp/s1" "$tmp/s0"
check "fuzz merge of N-contact shards: exit 0" test "$status" -eq 0
for f in disagreements.grasps shrunk.grasps checkpoint summary.json summary.txt; do
  check "merged $f equals one run's" diff <(grep -v seconds "$tmp/whole/$f" | grep -v ' s of work') \
    <(grep -v seconds "$tmp/merged/$f" | grep -v ' s of work')
done
run fuzz --dim n --kernel ns-n --precision double --family n-scaled,n-line --contacts 3,11 --n 120 --seed 4 \
  -o "$tmp/whole"
check "another N range in the same directory: exit 1" test "$status" -eq 1
check "another N range: named" grep -q "contacts 3,11 != 3,10" "$tmp/err"

run fuzz --dim n --kernel ns-n --precision filtered --family all --n 10 --contacts 3,24 --expect-none -o "$tmp/f"
check "ns-n filtered --expect-none on every N family: exit 0" test "$status" -eq 0
run fuzz --dim n --kernel ns-n --precision double --family n-scaled --n 60 --contacts 3,10 --no-shrink \
  --expect-none -o "$tmp/e"
check "ns-n double --expect-none on n-scaled: exit 1" test "$status" -eq 1
check "--expect-none: says why" grep -q "disagreements with the exact reference (--expect-none)" "$tmp/err"
(cd "$tmp" && "$bin" fuzz --dim n --kernel lp --precision double --family n-generic --n 20 --no-shrink >/dev/null)
check "default directory fuzzn-KERNEL-PRECISION" test -f "$tmp/fuzzn-lp-double/checkpoint"

# fuzz report --dim n.
run fuzz report --dim n --kernels ns-n,qhull --precisions double,filtered --family n-scaled,n-line --n 12 \
  --contacts 3,8 -o "$tmp/r"
check "fuzz report --dim n: exit 0" test "$status" -eq 0
check "fuzz report --dim n: the filtered cost row" grep -q "| ns-n filtered/double |" "$tmp/out"
check "fuzz report --dim n files parse" python3 -c '
import csv, json, sys
r = json.load(open(sys.argv[1]))
assert r["dimension"] == "n" and r["contacts"] == [3, 8], r
cells = {(c["kernel"], c["precision"], c["family"]) for c in r["cells"]}
assert cells == {(k, p, f) for k, p in [("ns-n", "double"), ("ns-n", "filtered"), ("qhull", "double")]
                 for f in ["n-scaled", "n-line"]}, cells
rows = list(csv.DictReader(open(sys.argv[2], newline="")))
assert len(rows) == 6
' "$tmp/r/fuzz_report.json" "$tmp/r/fuzz_report.csv"

# Refusals: one line, exit 2, nothing written.
for args in "fuzz --dim n --kernel ns-n --precision double --family generic" \
            "fuzz --dim n --kernel ns-n --precision double --family n-nope" \
            "fuzz --dim n --kernel ns-n --precision double --family n-line,n-line" \
            "fuzz --dim n --kernel ns-n --precision double --family n-line --contacts 9,4" \
            "fuzz --dim n --kernel ns-n --precision double --family n-line --contacts 0,4" \
            "fuzz --dim n --kernel ns-n --precision double --family n-line --contacts 3" \
            "fuzz --dim n --kernel ns-n --precision double --family n-line --contacts 3,100001" \
            "fuzz --kernel ns --precision double --family generic --contacts 3,8" \
            "fuzz --dim n --kernel ns --precision double --family n-line" \
            "fuzz --dim n --kernel qhull --precision exact --family n-line" \
            "fuzz --dim n --kernel ns-n --precision double --family n-line --facets 8" \
            "fuzz --kernel ns-n --precision double --family generic" \
            "fuzz report --dim n --kernels bm" "fuzz report --dim n --family generic" \
            "fuzz report --contacts 3,8"; do
  run $args -o "$tmp/never"
  check "$args: exit 2" test "$status" -eq 2
  check "$args: one line" test "$(wc -l <"$tmp/err")" -eq 1
  check "$args: writes nothing" test ! -e "$tmp/never"
done
run fuzz --help
check "fuzz --help: --dim n" grep -q -- "n: planar grasps of N contacts" "$tmp/out"
check "fuzz --help: --contacts" grep -q -- "--contacts LO,HI" "$tmp/out"

finish cli_n_fuzz
