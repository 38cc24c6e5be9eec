#!/usr/bin/env bash
# The mesh commands end to end: corpus3d objects (table and JSON), sample on
# a built-in object and on a user's mesh (the same file for the same seed,
# another for another seed), bad meshes refused with `file: reason` and exit
# status 2, triples (random and all) read back by classify3d, and the
# contacts file read back exactly by triples.
# Usage: cli_mesh_test.sh FCSTUDY
set -u
bin=$1
source "$(dirname "$0")/cli_check_lib.sh"

for c in "corpus3d" "corpus3d objects" "corpus3d sample" "corpus3d triples"; do
  run $c --help
  check "$c --help answers" test "$status" -eq 0 -a -n "$out"
done

run corpus3d objects
check "objects lists six objects" test "$status" -eq 0 -a "$(printf '%s\n' "$out" | wc -l)" -eq 7
check "objects names the elephant" grep -q "^elephant " "$tmp/out"
run corpus3d objects --json
printf '%s\n' "$out" >"$tmp/o.json"
check "objects --json parses, six objects with faces" python3 -c '
import json, sys
d = json.load(open(sys.argv[1]))["objects"]
assert len(d) == 6 and all(o["triangles"] > 0 and o["vertices"] > 0 and o["why"] for o in d)
' "$tmp/o.json"

run corpus3d sample --object fandisk --n 50 --seed 3 -o "$tmp/a.contacts3"
check "sample fandisk" test "$status" -eq 0
run corpus3d sample --object fandisk --n 50 --seed 3 -o "$tmp/b.contacts3"
check "same seed, same file" cmp -s "$tmp/a.contacts3" "$tmp/b.contacts3"
run corpus3d sample --object fandisk --n 50 --seed 4 -o "$tmp/c.contacts3"
check "other seed, other file" test "$(tail -n 50 "$tmp/a.contacts3")" != "$(tail -n 50 "$tmp/c.contacts3")"
check "header names object, n and seed" grep -q "^# fcstudy corpus3d sample: object fandisk, n 50, seed 3" "$tmp/a.contacts3"
check "50 contact lines of 6 tokens" test "$(grep -v '^#' "$tmp/a.contacts3" | awk 'NF == 6' | wc -l)" -eq 50

# A user's mesh: a tetrahedron written inward-wound, with a decimal 0.1.
cat >"$tmp/tet.off" <<'M'
OFF
4 4 0
0 0 0
0.1 0 0
0 0.1 0
0 0 0.1
3 0 1 2
3 0 3 1
3 0 2 3
3 1 3 2
M
run corpus3d sample --mesh "$tmp/tet.off" --n 5 --seed 1
check "sample a user's mesh" test "$status" -eq 0 -a "$(printf '%s\n' "$out" | grep -vc '^#')" -eq 5
head -n 9 "$tmp/tet.off" | sed 's/^4 4 0$/4 3 0/' >"$tmp/open.off"
run corpus3d sample --mesh "$tmp/open.off" --n 5
check "open mesh: exit 2, file: reason" test "$status" -eq 2 -a "$err" != "${err#*open.off: not closed}"
printf 'OFF\n4 4 0\n0 0 0\n1 0 zz\n' >"$tmp/num.off"
run corpus3d sample --mesh "$tmp/num.off" --n 5
check "bad number: exit 2, file:line: reason" test "$status" -eq 2 -a "$err" != "${err#*num.off:4: bad z}"
run corpus3d sample --mesh "$tmp/none.off" --n 5
check "missing mesh: exit 2" test "$status" -eq 2
run corpus3d sample --object teapot --n 5
check "unknown object: exit 2, names the known ones" test "$status" -eq 2 -a "$err" != "${err#*known: elephant}"
run corpus3d sample --object hand --mesh "$tmp/tet.off" --n 5
check "--object and --mesh together refused" test "$status" -eq 2
FCSTUDY_MESH_DIR="$tmp/nowhere" "$bin" corpus3d sample --object hand --n 5 >/dev/null 2>"$tmp/err"
check "missing built-in mesh names the package" test "$?" -eq 2 -a -n "$(grep libcgal-demo "$tmp/err")"

run corpus3d triples --contacts "$tmp/a.contacts3" --mu 1/2 --n 30 --seed 9 -o "$tmp/r.grasps3"
check "random triples" test "$status" -eq 0 -a "$(grep -vc '^#' "$tmp/r.grasps3")" -eq 30
run corpus3d triples --contacts "$tmp/a.contacts3" --mu 1/2 --n 30 --seed 9 -o "$tmp/r2.grasps3"
check "random triples: same seed, same file" cmp -s "$tmp/r.grasps3" "$tmp/r2.grasps3"
head -n 12 "$tmp/a.contacts3" >"$tmp/ten.contacts3"
run corpus3d triples --contacts "$tmp/ten.contacts3" --all -o "$tmp/all.grasps3"
check "all triples of 10 contacts: 120" test "$status" -eq 0 -a "$(grep -vc '^#' "$tmp/all.grasps3")" -eq 120
run classify3d --kernel ns --precision exact "$tmp/all.grasps3"
check "classify3d reads every triple" test "$status" -eq 0 -a "$(printf '%s\n' "$out" | wc -l)" -eq 120
# Round trip: the first grasp's first contact is the file's first contact, token for token.
first=$(grep -v '^#' "$tmp/ten.contacts3" | head -n 1)
grasp=$(grep -v '^#' "$tmp/all.grasps3" | head -n 1 | cut -d' ' -f1-6)
check "contacts round trip into grasps exactly" test "$first" = "$grasp"
run corpus3d triples --contacts "$tmp/a.contacts3" --n 5 --all
check "--n and --all together refused" test "$status" -eq 2
printf '0 0 0 0 0 0\n' >"$tmp/bad.contacts3"
run corpus3d triples --contacts "$tmp/bad.contacts3" --all
check "bad contacts: exit 2, file:line: reason" test "$status" -eq 2 -a "$err" != "${err#*bad.contacts3:1: zero normal}"

# reproduce3d on a user's own mesh (--mesh), and a bad one refused.
printf 'OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n' >"$tmp/tet.off"
run reproduce3d --mesh "$tmp/tet.off" --contacts 12 --triples 300 --crosscheck 50 --slow-subsample 50 \
  --qhull-subsample 3 --no-cache --no-figures --out "$tmp/r3"
check "reproduce3d --mesh: exit 0" test "$status" -eq 0
check "reproduce3d --mesh: the object is named after the file" grep -q "^| tet " "$tmp/r3/tables3d.md"
check "reproduce3d --mesh: only that object" test "$(grep -c '^| elephant ' "$tmp/r3/tables3d.md")" -eq 0
printf 'OFF\n4 2 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 1 2\n3 0 1 3\n' >"$tmp/open.off"
run reproduce3d --quick --mesh "$tmp/open.off" --out "$tmp/r3bad"
check "reproduce3d --mesh open mesh: exit 2 naming the file" test "$status" -eq 2 -a "$err" != "${err#*open.off: }"
run reproduce3d --objects elephant,nosuch --out "$tmp/r3bad"
check "reproduce3d unknown object: exit 2" test "$status" -eq 2 -a "$err" != "${err#*nosuch}"

finish cli_mesh
