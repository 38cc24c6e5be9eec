#!/usr/bin/env bash
# `mpirun -n 2 fcstudy fuzz`, `... reproduce` and `... reproduce3d` against one
# process: the campaign directory holds the same files with the same
# content (only the measured seconds differ), also after a rank is killed
# mid-run and the command rerun; the studies' counts are the same.
# Usage: FCSTUDY MPIEXEC [MPIEXEC_FLAGS...]
set -u
bin=$1
shift
mpirun=("$@" -n 2)
here=$(cd "$(dirname "$0")" && pwd)
. "$here/cli_check_lib.sh"

# The files of a campaign directory, with the measured seconds taken out.
normalized() {  # DIR
  (cd "$1" && ls && for f in $(ls); do echo "== $f"; sed -E '/^seconds /d; /s of work$/d; /"seconds":/d' "$f"; done)
}

campaign=(fuzz --kernel ns --precision double --family all --n 300 --seed 11 --threads 1)
"$bin" "${campaign[@]}" -o "$tmp/one" >"$tmp/one.out" 2>/dev/null
check "one process runs" test $? -eq 0
"${mpirun[@]}" "$bin" "${campaign[@]}" -o "$tmp/two" >"$tmp/two.out" 2>"$tmp/two.err"
check "two ranks run" test $? -eq 0
check "two ranks: the same files and content" diff <(normalized "$tmp/one") <(normalized "$tmp/two")
check "findings are not empty (the test compares something)" test -s "$tmp/one/disagreements.grasps"
check "the shards are gone after the merge" test ! -e "$tmp/two.shards"
check "rank 0 alone prints the table" test "$(grep -c '^total' "$tmp/two.out")" -eq 1
check "a merged campaign rerun is complete" "${mpirun[@]}" "$bin" "${campaign[@]}" -o "$tmp/two" >/dev/null 2>&1
check "... and unchanged" diff <(normalized "$tmp/one") <(normalized "$tmp/two")
check "--shard with MPI is refused" bash -c '! "$@" >/dev/null 2>&1' _ "${mpirun[@]}" "$bin" "${campaign[@]}" \
  --shard 0/2 -o "$tmp/three"

# A rank killed mid-run leaves its shard's checkpoint; the rerun resumes it.
long=(fuzz --kernel ns --precision double --family all --n 1000 --seed 11 --threads 1)
"$bin" "${long[@]}" -o "$tmp/long1" >/dev/null 2>&1
"${mpirun[@]}" "$bin" "${long[@]}" -o "$tmp/long2" >/dev/null 2>&1 &
job=$!
sleep 2
for p in $(ps -o pid= --ppid "$job"); do kill -KILL "$p" 2>/dev/null; break; done
wait "$job"
killed=$?
if [ -e "$tmp/long2.shards" ]; then
  check "a killed run leaves a shard checkpoint" bash -c 'ls "$1"/*/checkpoint >/dev/null 2>&1' _ "$tmp/long2.shards"
else
  echo "note: the run finished before the kill (status $killed); the resume is not exercised"
fi
"${mpirun[@]}" "$bin" "${long[@]}" -o "$tmp/long2" >"$tmp/long2.out" 2>/dev/null
check "the rerun completes" test $? -eq 0
check "the resumed campaign equals one process" diff <(normalized "$tmp/long1") <(normalized "$tmp/long2")

# The study: two ranks, the same counts as one process.
study=(reproduce --n 12 --objects a,b,c --kernels ns,gjk,zc --no-figures --no-cache --threads 1)
"$bin" "${study[@]}" --out "$tmp/s1" >"$tmp/s1.out" 2>/dev/null
check "one-process study runs" test $? -eq 0
"${mpirun[@]}" "$bin" "${study[@]}" --out "$tmp/s2" >"$tmp/s2.out" 2>/dev/null
check "two-rank study runs" test $? -eq 0
counts() {  # the results.csv without its time columns
  python3 - "$1" <<'PY'
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1], newline="")))
for r in rows:
    print({k: v for k, v in r.items() if "time" not in k and "pct" not in k and "ratio" not in k})
PY
}
check "two ranks: the same results.csv counts" diff <(counts "$tmp/s1/results.csv") <(counts "$tmp/s2/results.csv")
check "the study's csv has rows" test "$(counts "$tmp/s1/results.csv" | wc -l)" -ge 6

# The 3D study (reproduce3d --quick): two ranks, the same rows as one process.
# Table V on 40 triples, every peer on all of them: which peers --quick
# subsamples depends on their measured speed, so the counts would too.
study3=(reproduce3d --quick --triples 40 --slow-subsample 40 --qhull-subsample 40 --no-figures --no-cache --threads 1)
"$bin" "${study3[@]}" --out "$tmp/t1" >"$tmp/t1.out" 2>/dev/null
check "one-process 3D study runs" test $? -eq 0
"${mpirun[@]}" "$bin" "${study3[@]}" --out "$tmp/t2" >"$tmp/t2.out" 2>/dev/null
check "two-rank 3D study runs" test $? -eq 0
untimed() {  # a CSV or study3d.json of the 3D study without its measured times
  python3 - "$1" <<'PY'
import csv, json, sys
timed = lambda k: "time" in k or "_s" in k or "ratio" in k or k in ("threads", "wall_s")
def strip(v):
    if isinstance(v, dict):
        return {k: strip(x) for k, x in v.items() if not timed(k)}
    return [strip(x) for x in v] if isinstance(v, list) else v
path = sys.argv[1]
if path.endswith(".json"):
    print(json.dumps(strip(json.load(open(path))), indent=1, sort_keys=True))
else:
    for r in csv.DictReader(open(path, newline="")):
        print({k: v for k, v in r.items() if not timed(k)})
PY
}
for f in table5.csv table6.csv study3d.json; do
  check "two ranks: the same $f (times aside)" diff <(untimed "$tmp/t1/$f") <(untimed "$tmp/t2/$f")
done
check "the 3D study's table5.csv has a row a method and object" test "$(untimed "$tmp/t1/table5.csv" | wc -l)" -ge 12
check "two ranks: the same files written" diff <(cd "$tmp/t1" && ls) <(cd "$tmp/t2" && ls)
check "rank 0 alone prints the 3D tables" test "$(grep -c '^## ' "$tmp/t2.out")" -eq "$(grep -c '^## ' "$tmp/t1.out")"
# An N-contact campaign (--dim n): two ranks, the same files as one process.
ncampaign=(fuzz --dim n --kernel ns-n --precision double --family all --n 40 --contacts 3,12 --seed 5 --threads 1)
"$bin" "${ncampaign[@]}" -o "$tmp/n1" >/dev/null 2>&1
check "one-process N-contact campaign runs" test $? -eq 0
"${mpirun[@]}" "$bin" "${ncampaign[@]}" -o "$tmp/n2" >/dev/null 2>&1
check "two-rank N-contact campaign runs" test $? -eq 0
check "two ranks, N contacts: the same files and content" diff <(normalized "$tmp/n1") <(normalized "$tmp/n2")
check "the N-contact findings are not empty" test -s "$tmp/n1/disagreements.grasps"

# Without --threads each rank takes its share of the node's cores, not all.
cores=$(nproc)
share=$((cores / 2 > 0 ? cores / 2 : 1))
"${mpirun[@]}" "$bin" reproduce3d --quick --triples 40 --slow-subsample 40 --qhull-subsample 40 --objects knot \
  --no-figures --no-cache --out "$tmp/t3" >/dev/null 2>&1
check "two ranks without --threads run" test $? -eq 0
check "each rank's threads are its share of the node's $cores cores ($share)" \
  python3 -c 'import json, sys; sys.exit(json.load(open(sys.argv[1]))["study"]["threads"] != int(sys.argv[2]))' \
  "$tmp/t3/study3d.json" "$share"
finish "mpi"
