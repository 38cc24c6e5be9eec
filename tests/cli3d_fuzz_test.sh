#!/usr/bin/env bash
# Spatial fuzz campaigns end to end (fcstudy fuzz --dim 3): a campaign writes
# its .grasps3 findings and summaries, which strict readers take, and every
# finding's exact verdict is hull-exact's; run again it resumes; shards merged
# equal one run; fuzz report --dim 3 writes its tables; names of the other
# dimension, and bad --dim or --facets values, are refused with exit 2.
# Usage: cli3d_fuzz_test.sh FCSTUDY
set -u
bin=$1
source "$(dirname "$0")/cli_check_lib.sh"

fz=(fuzz --dim 3 --kernel ns --precision double --family scaled,tangent/circular --n 150 --seed 4 --shrink-budget 20)
run "${fz[@]}" -o "$tmp/whole"
check "fuzz --dim 3: exit 0" test "$status" -eq 0
check "fuzz --dim 3: the table names the families" grep -q "^tangent/circular " "$tmp/out"
check "fuzz --dim 3: spatial findings" test -f "$tmp/whole/disagreements.grasps3" -a -f "$tmp/whole/shrunk.grasps3"
check "fuzz --dim 3: no planar findings" test ! -e "$tmp/whole/disagreements.grasps"
check "summary.json parses, names the dimension" python3 -c '
import json, sys
s = json.load(open(sys.argv[1]))
assert s["campaign"]["dimension"] == 3 and s["campaign"]["facets"] == 16, s["campaign"]
names = [f["family"] for f in s["families"]]
assert names == ["scaled", "tangent/circular"], names
t = s["total"]
assert t["tested"] == 300 and t["disagreements"] > 0, t
assert all("reference_undecided" in f for f in s["families"])
' "$tmp/whole/summary.json"
# The findings are .grasps3 lines: hull-exact 3D gives each its stated verdict.
grep -v '^#' "$tmp/whole/disagreements.grasps3" | sed 's/  #.*$//' | awk '{print $NF}' >"$tmp/expected"
run classify3d --kernel hull-exact --precision exact "$tmp/whole/disagreements.grasps3"
check "findings: hull-exact confirms every exact verdict" test "$out" = "$(cat "$tmp/expected")"
run classify3d --kernel ns --precision double "$tmp/whole/disagreements.grasps3"
check "findings: double ns still disagrees on each" test "$(paste -d' ' - "$tmp/expected" <<<"$out" | awk '$1 == $2' | wc -l)" -eq 0

run "${fz[@]}" -o "$tmp/whole"
check "fuzz --dim 3 again: resumes" grep -q "resumed from" "$tmp/err"
for i in 0 1; do
  run "${fz[@]}" --shard $i/2 -o "$tmp/s$i"
  check "shard $i/2: exit 0" test "$status" -eq 0
done
run fuzz merge -o "$tmp/merged" "$tmp/s1" "$tmp/s0"
check "fuzz merge of spatial shards: exit 0" test "$status" -eq 0
for f in disagreements.grasps3 shrunk.grasps3 checkpoint summary.json summary.txt; do
  check "merged $f equals one run's" diff <(grep -v seconds "$tmp/whole/$f" | grep -v ' s of work') \
    <(grep -v seconds "$tmp/merged/$f" | grep -v ' s of work')
done
run fuzz --dim 3 --kernel ns --precision double --family scaled,tangent/circular --n 150 --seed 5 -o "$tmp/whole"
check "another seed in the same directory: exit 1" test "$status" -eq 1

run fuzz --dim 3 --kernel ns-hom --precision filtered --family all --n 8 --expect-none --no-shrink -o "$tmp/f"
check "ns-hom filtered --expect-none on every 3D family: exit 0" test "$status" -eq 0
run fuzz --dim 3 --kernel lp --precision double --family box --n 20 --facets 8 --no-shrink -o "$tmp/lp"
check "a 6D peer under test, --facets 8: exit 0" test "$status" -eq 0
check "--facets recorded" grep -q "^facets 8$" "$tmp/lp/checkpoint"

# fuzz report --dim 3.
run fuzz report --dim 3 --kernels ns,lp --precisions double,filtered --family tangent,generic --n 12 -o "$tmp/r"
check "fuzz report --dim 3: exit 0" test "$status" -eq 0
check "fuzz report --dim 3: the filtered cost row" grep -q "| ns filtered/double |" "$tmp/out"
check "fuzz report --dim 3: reference undecided row" grep -q "reference undecided" "$tmp/out"
check "fuzz report --dim 3 files parse" python3 -c '
import csv, json, sys
r = json.load(open(sys.argv[1]))
assert r["dimension"] == 3
cells = {(c["kernel"], c["precision"], c["family"]) for c in r["cells"]}
assert cells == {(k, p, f) for k, p in [("ns", "double"), ("ns", "filtered"), ("lp", "double")]
                 for f in ["tangent", "generic"]}, cells
rows = list(csv.DictReader(open(sys.argv[2], newline="")))
assert len(rows) == 6
' "$tmp/r/fuzz_report.json" "$tmp/r/fuzz_report.csv"

# Refusals: one line, exit 2, nothing written.
for args in "fuzz --dim 4 --kernel ns --precision double --family generic" \
            "fuzz --dim 3 --kernel ns --precision double --family infinity" \
            "fuzz --kernel lp --precision double --family generic" \
            "fuzz --dim 3 --kernel bm --precision double --family generic" \
            "fuzz --dim 3 --kernel gjk --precision exact --family generic" \
            "fuzz --kernel ns --precision double --family generic --facets 8" \
            "fuzz --dim 3 --kernel ns --precision double --family generic --facets 2" \
            "fuzz --dim 3 --kernel ns --precision double --family nope" \
            "fuzz report --dim 3 --kernels bm" "fuzz report --family tangent/circular"; do
  run $args -o "$tmp/never"
  check "$args: exit 2" test "$status" -eq 2
  check "$args: one line" test "$(wc -l <"$tmp/err")" -eq 1
  check "$args: writes nothing" test ! -e "$tmp/never"
done
run fuzz --help
check "fuzz --help: --dim" grep -q -- "--dim D" "$tmp/out"

finish cli3d_fuzz
