#!/usr/bin/env bash
# The 3D commands end to end: classify3d's verdicts on grasps whose verdict
# follows from their construction, for every kernel; bad lines, all or
# nothing and --keep-going; one-line refusals of bad option values;
# corpus gen3d --expected read back by classify3d; bench3d's files parse.
# Usage: cli3d_test.sh FCSTUDY
set -u
bin=$1
source "$(dirname "$0")/cli_check_lib.sh"

# Verdicts by construction:
# 1. three contacts 120 degrees apart on the unit circle z = 0 with inward
#    normals and mu = 1: force closure (each cone crosses the plane z = 0,
#    and the planar grasp of the slices, three concurrent normals with
#    friction, positively spans);
# 2. three collinear contacts: no force has a torque about their line: 0;
# 3. the same triangle with mu = 1/2 but every normal along +z: the cones
#    miss the contact plane z = 0 (D < 0): 0;
# 4. a frictionless contact (edges 1): its forces lie on one side of the
#    contact plane, so the wrenches cannot span R^6: 0.
cat >"$tmp/g.grasps3" <<'G'
# verdicts 1 0 0 0
1 0 0 -1 0 0   -1/2 866/1000 0 1/2 -866/1000 0   -1/2 -866/1000 0 1/2 866/1000 0   1
0 0 0 0 0 1   1 0 0 0 1 0   2 0 0 0 0 -1   1/2
1 0 0 0 0 1   -1/2 866/1000 0 0 0 1   -1/2 -866/1000 0 0 0 1   1/2
edges 1  1 0 0 -1 0 1/2   -1/2 866/1000 0 1/2 -866/1000 1/2   -1/2 -866/1000 0 1/2 866/1000 -1/2
G
expected=$'1\n0\n0\n0'
for p in double interval exact filtered mpfr:100; do
  for k in ns ns-hom; do
    run classify3d --kernel "$k" --precision "$p" "$tmp/g.grasps3"
    check "classify3d $k $p: verdicts by construction" test "$status" -eq 0 -a "$out" = "$expected"
  done
done
run classify3d --kernel hull-exact --precision exact "$tmp/g.grasps3"
check "classify3d hull-exact: verdicts by construction" test "$status" -eq 0 -a "$out" = "$expected"
for k in gjk zc zw qhull lp; do
  run classify3d --kernel "$k" --precision double "$tmp/g.grasps3"
  check "classify3d $k: verdicts by construction" test "$status" -eq 0 -a "$out" = "$expected"
done
run classify3d --kernel hull-exact --precision double "$tmp/g.grasps3"
check "hull-exact refuses double" test "$status" -eq 2
run classify3d --stats --precision exact "$tmp/g.grasps3"
check "classify3d --stats" grep -q "^force_closure=1$" "$tmp/err"

# Bad lines: named by file and line, nothing printed, unless --keep-going.
cat >"$tmp/bad.grasps3" <<'G'
1 0 0 -1 0 0   -1/2 866/1000 0 1/2 -866/1000 0   -1/2 -866/1000 0 1/2 866/1000 0   1
0 0 0 0 0 0   1 0 0 0 1 0   2 0 0 0 0 -1   1/2
edges 65  0 0 0
1 0 0 -1 0 0   -1/2 866/1000 0 1/2 -866/1000 0   -1/2 -866/1000 0 1/2 866/1000 0   0
G
run classify3d "$tmp/bad.grasps3"
check "bad lines: exit 2" test "$status" -eq 2
check "bad lines: nothing on stdout" test ! -s "$tmp/out"
check "bad lines: line 2 named" grep -q "bad.grasps3:2: " "$tmp/err"
check "bad lines: line 3 named" grep -q "bad.grasps3:3: " "$tmp/err"
check "bad lines: line 4 named" grep -q "bad.grasps3:4: " "$tmp/err"
check "bad lines: three messages" test "$(wc -l <"$tmp/err")" -eq 3
run classify3d --keep-going "$tmp/bad.grasps3"
check "--keep-going: exit 2" test "$status" -eq 2
check "--keep-going: a verdict or ! a line" test "$out" = $'1\n!\n!\n!'

# Option values: exit 2, one line naming the option.
for args in "classify3d --facets 2 $tmp/g.grasps3" "classify3d --kernel NS $tmp/g.grasps3" \
            "classify3d --precision mpfr:abc $tmp/g.grasps3" "bench3d --n 5x" "bench3d --slow-seconds 0" \
            "corpus gen3d --family nope --n 3" "corpus gen3d --family generic --n 0"; do
  run $args
  check "$args: exit 2" test "$status" -eq 2
  check "$args: one line" test "$(wc -l <"$tmp/err")" -eq 1
done
run classify3d --kernel gjk --precision exact "$tmp/g.grasps3"
check "gjk refuses exact" test "$status" -eq 2

# gen3d --expected: the reference's verdicts, which classify3d (ns, exact and
# filtered) must reproduce line by line.
run corpus gen3d --family all --n 4 --seed 7 --expected -o "$tmp/f.grasps3"
check "gen3d: exit 0" test "$status" -eq 0
grep -v '^#' "$tmp/f.grasps3" | awk '{print $NF}' >"$tmp/expected"
check "gen3d: every line has a verdict" test "$(grep -cvE '^[01]$' "$tmp/expected")" -eq 0
for p in exact filtered; do
  run classify3d --precision "$p" "$tmp/f.grasps3"
  check "gen3d corpus: ns $p equals hull-exact" test "$out" = "$(cat "$tmp/expected")"
done
run corpus families3
check "families3 lists tangent" grep -q "^tangent " "$tmp/out"

# bench3d on a few grasps: the table and two files a strict reader takes.
# 13 rows (the two filtered rows also without their static stage) and the
# stage table's two rows (ns, ns-hom on the sphere grasps), whose shares sum
# to the grasps.
run bench3d --n 300 --slow-seconds 0.05 --json "$tmp/b.json" --csv "$tmp/b.csv" --stages-csv "$tmp/s.csv"
check "bench3d: exit 0" test "$status" -eq 0
check "bench3d: every kernel" test "$(grep -cE '^(ns|ns-hom|hull-exact|gjk|zc|zw|qhull|lp) ' "$tmp/out")" -eq 15
check "bench3d files parse" python3 -c '
import csv, json, sys
doc = json.load(open(sys.argv[1]))
rows = doc["rows"]
table = list(csv.DictReader(open(sys.argv[2], newline="")))
assert len(rows) == len(table) == 13, (len(rows), len(table))
assert rows[0]["kernel"] == "ns" and rows[0]["precision"] == "double" and rows[0]["ratio_to_ns_double"] == 1
stages = list(csv.DictReader(open(sys.argv[3], newline="")))
assert [s["kernel"] for s in stages] == ["ns", "ns-hom"], stages
for s in stages:
    assert sum(int(v) for k, v in s.items() if k.startswith("decided_")) == 300, s
    assert int(s["decided_static"]) > 0, s
assert [f["kernel"] for f in doc["families"]] == ["ns", "ns-hom"]
' "$tmp/b.json" "$tmp/b.csv" "$tmp/s.csv"
run kernels --csv
check "kernels lists the 3D lp" grep -q "^lp,.*,classify3d,3$" "$tmp/out"

finish cli3d
