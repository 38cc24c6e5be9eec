#!/usr/bin/env bash
# End-to-end checks that every command reads its options alike: a bad value
# exits 2 with one line on stderr naming the command, the option and the value;
# --opt=value equals --opt value; an unknown option exits 2; --help exits 0 and
# names every option; kernel and precision names are exact; the JSON and CSV
# files parse with strict readers.
# Usage: cli_options_test.sh FCSTUDY DATA_DIR
set -u
bin=$1
data=$2
source "$(dirname "$0")/cli_check_lib.sh"
good=$data/good.grasps

# refused NAME OPTION VALUE ARGS...: exit 2, exactly one line on stderr, which
# starts with the command (as "fcstudy ...:") and names OPTION and 'VALUE';
# nothing on stdout.
refused() {
  local name=$1 option=$2 value=$3
  shift 3
  run "$@"
  check "$name: status 2" test "$status" -eq 2
  check "$name: one line on stderr" test "$(wc -l <"$tmp/err")" -eq 1
  check "$name: names the command" grep -q "^fcstudy $1[ :]" "$tmp/err"
  check "$name: names $option" grep -qF -- "$option: " "$tmp/err"
  check "$name: names the value '$value'" grep -qF -- "'$value'" "$tmp/err"
  check "$name: nothing on stdout" test ! -s "$tmp/out"
}
# usage_error NAME ARGS...: exit 2, one line on stderr, nothing on stdout.
usage_error() {
  local name=$1
  shift
  run "$@"
  check "$name: status 2" test "$status" -eq 2
  check "$name: one line on stderr" test "$(wc -l <"$tmp/err")" -eq 1
  check "$name: nothing on stdout" test ! -s "$tmp/out"
}

fz=(--kernel ns --precision double --family generic)

# --- The four refusals the option parser exists for. ---
refused "bench --n 5x" --n 5x bench --n 5x
refused "bench --n -1" --n -1 bench --n -1
refused "classify --precision mpfr:abc" --precision mpfr:abc classify --precision mpfr:abc "$good"
refused "fuzz --n 0x" --n 0x fuzz "${fz[@]}" --n 0x -o "$tmp/fz-never"
check "fuzz --n 0x writes nothing" test ! -e "$tmp/fz-never"

# --- At least one bad value a command (counts, ranges, names, numbers). ---
refused "bench --slow-n 0" --slow-n 0 bench --slow-n 0
refused "bench --seed -3" --seed -3 bench --seed -3
refused "bench --n=+5" --n +5 bench --n=+5
refused "bench --n 2^64" --n 18446744073709551616 bench --n 18446744073709551616
refused "bench --json ''" --json "" bench --json ""
refused "classify --kernel NS (names are exact)" --kernel NS classify --kernel NS "$good"
refused "classify --precision Double" --precision Double classify --precision Double "$good"
refused "classify --epsilon 0" --epsilon 0 classify --kernel zc --precision double --epsilon 0 "$good"
refused "classify --epsilon abc" --epsilon abc classify --kernel zc --precision double --epsilon abc "$good"
refused "reproduce --n 2" --n 2 reproduce --n 2
refused "reproduce --threads 1025" --threads 1025 reproduce --threads 1025
refused "reproduce --repeat 0" --repeat 0 reproduce --repeat 0
refused "reproduce --mu 0" --mu 0 reproduce --mu 3/4,0
refused "reproduce --objects nope" --objects nope reproduce --objects i,nope
refused "reproduce --kernels NS" --kernels NS reproduce --kernels NS
refused "corpus sample --n 0" --n 0 corpus sample --object b --n 0
refused "corpus sample --mu abc" --mu abc corpus sample --object b --mu abc
refused "corpus sample --object nope" --object nope corpus sample --object nope
refused "corpus triples --n 2" --n 2 corpus triples --object b --n 2
refused "corpus gen --n 0x" --n 0x corpus gen --family generic --n 0x
refused "corpus gen --family nope" --family nope corpus gen --family nope
refused "fuzz --threads -1" --threads -1 fuzz "${fz[@]}" --threads -1
refused "fuzz --shard 3/3" --shard 3/3 fuzz "${fz[@]}" --shard 3/3
refused "fuzz --shrink-budget x" --shrink-budget x fuzz "${fz[@]}" --shrink-budget x
refused "fuzz --precision DOUBLE" --precision DOUBLE fuzz --kernel ns --precision DOUBLE --family generic
refused "fuzz --reference nope" --reference nope fuzz "${fz[@]}" --reference nope
refused "fuzz merge -o ''" -o "" fuzz merge -o "" "$tmp/a"
refused "fuzz report --n 0" --n 0 fuzz report --n 0
refused "fuzz report --precisions mpfr:64" --precisions mpfr:64 fuzz report --precisions double,mpfr:64
refused "fuzz report --kernels NS" --kernels NS fuzz report --kernels NS
refused "sweep --step 0x" --step 0x sweep --step 0x
refused "sweep --bits 8..x" --bits 8..x sweep --bits 8..x
refused "sweep --threads 5x" --threads 5x sweep --threads 5x
# A missing value, a missing required option, mutually exclusive options.
usage_error "bench --n without a value" bench --n
check "missing value names the option" grep -qF -- "--n" "$tmp/err"
usage_error "corpus sample without --object" corpus sample
check "missing --object is named" grep -qF -- "--object" "$tmp/err"
usage_error "corpus gen without --family" corpus gen
usage_error "fuzz merge without -o" fuzz merge "$tmp/a"
usage_error "fuzz --no-shrink --shrink-budget" fuzz "${fz[@]}" --no-shrink --shrink-budget 5
usage_error "reproduce --cache --no-cache" reproduce --cache "$tmp/c" --no-cache
usage_error "corpus alone" corpus
check "corpus alone lists its subcommands" grep -q "objects, sample, triples, families, gen" "$tmp/err"

# --- Unknown options and stray arguments: exit 2 on every command. ---
for cmd in classify kernels bench reproduce sweep "corpus objects" "corpus sample" "corpus triples" \
           "corpus families" "corpus gen" fuzz "fuzz merge" "fuzz report"; do
  # shellcheck disable=SC2086
  usage_error "$cmd --frobnicate" $cmd --frobnicate
  check "$cmd --frobnicate: says unknown option" grep -q "^fcstudy $cmd: unknown option '--frobnicate'" "$tmp/err"
done
usage_error "corpus objects stray argument" corpus objects extra
check "stray argument named" grep -q "unexpected argument 'extra'" "$tmp/err"
usage_error "unknown command" frobnicate

# --- --help: exit 0 on every command, every option named. ---
help_names() {  # help_names CMD... -- OPTION...
  local cmd=()
  while [ "$1" != -- ]; do cmd+=("$1"); shift; done
  shift
  run "${cmd[@]}" --help
  check "${cmd[*]} --help: status 0" test "$status" -eq 0
  check "${cmd[*]} --help: nothing on stderr" test ! -s "$tmp/err"
  for o in --help "$@"; do
    check "${cmd[*]} --help mentions $o" grep -qE -- "(^|[ ,])$o([ ,=]|$)" "$tmp/out"
  done
}
help_names classify -- --kernel --precision --stats --keep-going --epsilon FILE
help_names kernels -- --csv
help_names bench -- --n --slow-n --seed --json --csv
help_names reproduce -- --quick --out --objects --mu --n --seed --kernels --threads --cache --no-cache --repeat \
  --no-figures
help_names corpus -- objects sample triples families gen
help_names corpus objects --
help_names corpus sample -- --object --n --seed --mu -o --output
help_names corpus triples -- --object --n --seed --mu -o --output
help_names corpus families --
help_names corpus gen -- --family --n --seed --expected -o --output
help_names fuzz -- --kernel --precision --family --n --seed --threads --shard --checkpoint -o --output --reference \
  --shrink-budget --no-shrink --epsilon --expect-none merge report
help_names fuzz merge -- -o --output SHARD_DIR
help_names fuzz report -- --kernels --precisions --family --n --seed --threads --no-timing -o --output
help_names sweep -- --kernel --bits --step --family --families --n --seed --threads -o --output
run --help
check "--help: status 0" test "$status" -eq 0
for cmd in reproduce classify corpus fuzz sweep kernels bench; do
  check "--help lists $cmd" grep -q "^  $cmd " "$tmp/out"
done
run -h
check "-h: status 0" test "$status" -eq 0
run --version
check "--version: status 0" test "$status" -eq 0
check "--version names fcstudy" grep -q "^fcstudy " "$tmp/out"
run
check "no command: status 2" test "$status" -eq 2
# Defaults are stated (a sample of them).
run bench --help
check "bench --help states the default of --n" grep -q "default 1000000" "$tmp/out"
run sweep --help
check "sweep --help states the default of --threads" grep -q "0 = every core (default 0" "$tmp/out"

# --- --opt=value works, and means the same as --opt value, on every command. ---
run classify --kernel=ns --precision=exact "$good"
check "classify --opt=value" test "$status" -eq 0
spaced=$out
run classify --kernel ns --precision exact "$good"
check "classify: --opt=value = --opt value" test "$out" = "$spaced"
run classify --kernel=zc --precision=double --epsilon=1e-3 "$good"
check "classify --epsilon=E" test "$status" -eq 0
run kernels --csv
check "kernels --csv" test "$status" -eq 0
run bench --n=60 --slow-n=10 --seed=2 --json="$tmp/bench.json" --csv="$tmp/bench.csv"
check "bench --opt=value" test "$status" -eq 0
check "bench --n=60 honoured" grep -q "^NS benchmark: 60 generic grasps" "$tmp/out"
run reproduce --objects=i --n=5 --mu=3/4 --out="$tmp/study" --threads=1 --no-cache --no-figures
check "reproduce --opt=value" test "$status" -eq 0
check "reproduce --out=DIR honoured" test -s "$tmp/study/tables.md"
refused "reproduce3d --contacts 2" --contacts 2 reproduce3d --contacts 2
refused "reproduce3d --mu 0" --mu 0 reproduce3d --mu 0
refused "reproduce3d --objects nope" --objects nope reproduce3d --objects box,nope
run reproduce3d --objects=box --contacts=6 --triples=40 --crosscheck=10 --qhull-subsample=5 --out="$tmp/study3d" \
  --threads=1 --no-cache --no-figures
check "reproduce3d --opt=value" test "$status" -eq 0
check "reproduce3d --out=DIR honoured" test -s "$tmp/study3d/tables3d.md"
run corpus sample --object=b --n=5 --seed=3 --mu=3/4 --output="$tmp/s1"
check "corpus sample --opt=value" test "$status" -eq 0
run corpus sample --object b --n 5 --seed 3 --mu 3/4 -o "$tmp/s2"
check "corpus sample: --opt=value = --opt value" cmp -s "$tmp/s1" "$tmp/s2"
run corpus triples --object=b --n=4 --mu=3/4 --output="$tmp/t1"
check "corpus triples --opt=value" test "$(grep -vc '^#' "$tmp/t1")" -eq 4
run corpus gen --family=boundary --n=3 --seed=2 --output=-
check "corpus gen --opt=value, -o - is stdout" test "$(echo "$out" | grep -vc '^#')" -eq 3
spaced=$out
run corpus gen --family boundary --n 3 --seed 2
check "corpus gen: --opt=value = --opt value" test "$out" = "$spaced"
run fuzz --kernel=ns --precision=double --family=generic --n=40 --seed=2 --no-shrink --output="$tmp/fz"
check "fuzz --opt=value" test "$status" -eq 0
check "fuzz --output=DIR honoured" test -s "$tmp/fz/summary.json"
run fuzz --kernel=ns --precision=double --family=generic --n=40 --seed=2 --shard=0/1 --output="$tmp/fz0"
run fuzz merge --output="$tmp/fzm" "$tmp/fz0"
check "fuzz merge --output=DIR" test "$status" -eq 0
run fuzz report --kernels=ns --precisions=double --family=generic --n=20 --threads=1 --no-timing
check "fuzz report --opt=value" test "$status" -eq 0
run sweep --n=5 --bits=8..9 --step=1 --families=generic --threads=1
check "sweep --opt=value" test "$status" -eq 0
check "sweep --families=F honoured" grep -q '^| bits | generic |$' "$tmp/out"

# --- --threads 0 is every core, wherever there is --threads. ---
run sweep --n 5 --bits 8 --family generic --threads 0
check "sweep --threads 0" test "$status" -eq 0
run fuzz report --kernels ns --precisions double --family generic --n 10 --threads 0 --no-timing
check "fuzz report --threads 0" test "$status" -eq 0
run fuzz --kernel ns --precision double --family generic --n 20 --threads 0 --no-shrink -o "$tmp/fzt"
check "fuzz --threads 0" test "$status" -eq 0
run reproduce --objects i --n 5 --mu 3/4 --out "$tmp/study0" --threads 0 --no-cache --no-figures
check "reproduce --threads 0" test "$status" -eq 0

# --- The files: strict JSON, RFC 4180 CSV. ---
check "bench json parses strictly" python3 -c '
import json, sys
d = json.load(open(sys.argv[1]))
assert d["grasps"] == 60 and d["seed"] == 2, d
keys = ["kernel", "precision", "grasps", "ns_per_test", "ratio_to_ns_double", "force_closure", "fallbacks",
        "family", "mode"]
assert d["rows"] and all(list(r) == keys for r in d["rows"]), d["rows"]
assert {r["mode"] for r in d["rows"]} == {"one-grasp", "batch"}
assert d["rows"][0]["kernel"] == "ns" and d["rows"][0]["precision"] == "double"
' "$tmp/bench.json"
check "bench csv and json have the same rows" python3 -c '
import csv, json, sys
rows = list(csv.reader(open(sys.argv[1], newline="")))
d = json.load(open(sys.argv[2]))
assert rows[0] == ["kernel", "precision", "grasps", "ns_per_test", "ratio_to_ns_double", "force_closure", "fallbacks",
                   "family", "mode"]
assert [(r[0], r[1], int(r[2]), int(r[5]), r[7], r[8]) for r in rows[1:]] == \
       [(r["kernel"], r["precision"], r["grasps"], r["force_closure"], r["family"], r["mode"]) for r in d["rows"]]
' "$tmp/bench.csv" "$tmp/bench.json"
"$bin" kernels >"$tmp/kernels.txt"
"$bin" kernels --csv >"$tmp/kernels.csv"
check "kernels csv: one row a kernel, seven fields, names as listed" python3 -c '
import csv, sys
rows = list(csv.reader(open(sys.argv[1], newline="")))
names = [l.split()[0] for l in open(sys.argv[2]) if l[0] not in " \n" and not l.startswith(("Planar ", "Spatial "))]
assert rows[0] == ["name", "precisions", "source", "summary", "blind_spot", "command", "contacts"], rows[0]
assert all(len(r) == 7 for r in rows), [r for r in rows if len(r) != 7]
assert {r[5] for r in rows[1:]} == {"classify", "classify3d"}
assert {r[6] for r in rows[1:]} == {"3", "N"} and ["ns-n", "classify", "N"] in [[r[0], r[5], r[6]] for r in rows]
assert len({(r[0], r[5], r[6]) for r in rows[1:]}) == len(rows) - 1  # name, command, contacts name a row
assert [r[0] for r in rows[1:]] == names, ([r[0] for r in rows[1:]], names)
assert any("," in r[1] for r in rows[1:])  # a quoted field with a comma read back whole
' "$tmp/kernels.csv" "$tmp/kernels.txt"

finish cli_options
