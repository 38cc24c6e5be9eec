#!/usr/bin/env bash
# Builds the libFuzzer harnesses (fuzz/harnesses/, clang with ASan and UBSan)
# and runs each for a bounded time on a scratch copy of its seed corpus. CI
# runs it briefly (scripts/run-tests.sh); fuzz/harnesses/README.md says how to
# run for hours. Exits nonzero if any harness finds a crash, a timeout, a leak
# or an out-of-memory input, and prints where the input is.
set -euo pipefail

usage() {
  cat <<'EOF'
usage: scripts/run-fuzzers.sh [--seconds N] [--jobs N] [--harness NAME] [--no-build]

Configures and builds the fuzz build (clang++-14, -DFC_FUZZ=ON, RelWithDebInfo;
only the harness targets), then runs every harness for N seconds on a scratch
copy of corpus/fuzz_seeds/<harness>/ with corpus/fuzz_seeds/grasps.dict
(grasps3.dict for verdict3_agreement).

  --seconds N     time per harness (default 30)
  --jobs N        parallel fuzzing processes per harness (libFuzzer -jobs=N
                  -workers=N; default 1). The machine has 2 cores.
  --harness NAME  run only this harness (grasps_reader, verdict_agreement
                  or verdict3_agreement)
  --no-build      use the harnesses already built
  -h, --help      this text

Environment:
  FC_FUZZ_BUILD_DIR  build directory (default: build-fuzz in the repository)
  FC_FUZZ_WORK_DIR   where corpora, logs and crash inputs go (default:
                     FC_FUZZ_BUILD_DIR/fuzz-run); wiped per harness each run.
                     The seed corpora in corpus/ are never written.
  FC_FUZZ_BUILD_JOBS parallel compile jobs (default 2)
  CXX                the clang++ to use (default clang++-14)
EOF
}

seconds=30
jobs=1
only=""
build=1
while [ $# -gt 0 ]; do
  case "$1" in
    --seconds) seconds="${2:?--seconds needs a value}"; shift 2 ;;
    --jobs) jobs="${2:?--jobs needs a value}"; shift 2 ;;
    --harness) only="${2:?--harness needs a value}"; shift 2 ;;
    --no-build) build=0; shift ;;
    -h|--help) usage; exit 0 ;;
    *) echo "run-fuzzers: unknown argument '$1' (see --help)" >&2; exit 2 ;;
  esac
done
for v in "$seconds" "$jobs"; do
  case "$v" in ''|*[!0-9]*|0) echo "run-fuzzers: --seconds and --jobs take a positive integer, not '$v'" >&2; exit 2 ;; esac
done

root="$(cd "$(dirname "$0")/.." && pwd)"
build_dir="${FC_FUZZ_BUILD_DIR:-$root/build-fuzz}"
work_dir="${FC_FUZZ_WORK_DIR:-$build_dir/fuzz-run}"
cxx="${CXX:-clang++-14}"
harnesses=(grasps_reader verdict_agreement verdict3_agreement)
if [ -n "$only" ]; then
  case " ${harnesses[*]} " in *" $only "*) harnesses=("$only") ;;
    *) echo "run-fuzzers: no harness '$only' (there are: ${harnesses[*]})" >&2; exit 2 ;; esac
fi

if [ "$build" -eq 1 ]; then
  start=$(date +%s)
  mkdir -p "$build_dir"
  cmake -S "$root" -B "$build_dir" -DCMAKE_CXX_COMPILER="$cxx" -DFC_FUZZ=ON -DFC_BUILD_TESTS=OFF \
        -DCMAKE_BUILD_TYPE=RelWithDebInfo >"$build_dir/configure.log" 2>&1 \
    || { cat "$build_dir/configure.log" >&2; echo "run-fuzzers: configure failed" >&2; exit 1; }
  targets=()
  for h in "${harnesses[@]}"; do targets+=("${h}_fuzzer"); done
  cmake --build "$build_dir" --target "${targets[@]}" -j "${FC_FUZZ_BUILD_JOBS:-2}"
  echo "run-fuzzers: built ${targets[*]} in $(( $(date +%s) - start )) s"
fi

# UBSan already aborts (-fno-sanitize-recover); make its report carry a stack.
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"

# Per harness: the longest useful input, and the time one input may take. A
# reader token like 1e99999 (a 330000-bit integer) costs about 50 ms in this
# build, mostly the round trip through its 100000 digits, so 2 KB of them
# take some 12 s; a verdict input is at most about 200 bytes and well under
# a second. A 3D verdict input (an `edges 4` line of Mixed numbers) is at most
# about 420 bytes; its Text mode takes tokens like 1e99999 too.
max_len() { case "$1" in grasps_reader) echo 2048 ;; verdict_agreement) echo 256 ;; verdict3_agreement) echo 512 ;; esac; }
timeout_s() { case "$1" in grasps_reader) echo 60 ;; verdict_agreement) echo 10 ;; verdict3_agreement) echo 20 ;; esac; }
dict() { case "$1" in verdict3_agreement) echo grasps3.dict ;; *) echo grasps.dict ;; esac; }

failed=()
summary=()
for h in "${harnesses[@]}"; do
  exe="$build_dir/fuzz/harnesses/${h}_fuzzer"
  [ -x "$exe" ] || { echo "run-fuzzers: $exe is not built (drop --no-build)" >&2; exit 1; }
  dir="$work_dir/$h"
  rm -rf "$dir"
  mkdir -p "$dir/corpus" "$dir/artifacts"
  cp "$root/corpus/fuzz_seeds/$h/"* "$dir/corpus/"
  log="$dir/fuzz.log"
  echo "run-fuzzers: $h for ${seconds} s x $jobs job(s); log $log"
  # A unit slower than libFuzzer's default 10 s but under the harness's
  # timeout is not a finding (exact arithmetic on large inputs, a loaded
  # machine): it would leave a slow-unit artifact and fail the run, so the
  # slow-unit report starts at the timeout, where the timeout itself fails.
  args=(-max_total_time="$seconds" -timeout="$(timeout_s "$h")" -report_slow_units="$(timeout_s "$h")" -rss_limit_mb=2048
        -max_len="$(max_len "$h")" -dict="$root/corpus/fuzz_seeds/$(dict "$h")"
        -artifact_prefix="$dir/artifacts/" -print_final_stats=1)
  status=0
  if [ "$jobs" -gt 1 ]; then
    # Each job writes fuzz-<n>.log in the current directory; libFuzzer
    # copies a job's log into its own output when the job ends.
    (cd "$dir" && "$exe" "${args[@]}" -jobs="$jobs" -workers="$jobs" corpus >"$log" 2>&1) || status=$?
  else
    # In the scratch directory too: a file a library writes into the working
    # directory (CORE's Core_Diagnostics) lands there, not in the caller's.
    (cd "$dir" && "$exe" "${args[@]}" corpus >"$log" 2>&1) || status=$?
  fi
  found=$(find "$dir/artifacts" -type f | sort)
  last=$(grep -E '^#[0-9]+' "$log" | grep -E 'cov:' | tail -1 || true)
  rate=$(grep -E 'stat::average_exec_per_sec' "$log" | awk '{s+=$2} END {if (NR) print s}' || true)
  summary+=("$h: ${last:-no status line} | exec/s: ${rate:-?}")
  if [ "$status" -ne 0 ] || [ -n "$found" ]; then
    failed+=("$h")
    echo "run-fuzzers: $h FAILED (exit status $status). What it reported:" >&2
    # The Base64 line is the input itself, for when the artifact is gone (CI).
    grep -E '^\*\*\* [a-z]|ERROR: |SUMMARY: |runtime error|^Base64: ' "$log" | head -20 | cut -c1-2000 >&2 || true
    if [ -n "$found" ]; then
      echo "run-fuzzers: input(s) to reproduce it with:" >&2
      for f in $found; do echo "  $exe $f" >&2; done
    fi
    echo "run-fuzzers: full log: $log" >&2
  fi
done

echo "run-fuzzers: summary"
for line in "${summary[@]}"; do echo "  $line"; done
if [ ${#failed[@]} -gt 0 ]; then
  echo "run-fuzzers: FAILED: ${failed[*]}" >&2
  exit 1
fi
echo "run-fuzzers: all harnesses ran ${seconds} s without a finding"
