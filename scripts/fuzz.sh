#!/usr/bin/env bash
# Runs the libFuzzer harnesses of tests/fuzz for SECONDS each (default 600), one after the
# other, each on a scratch copy of its seed corpus (the committed corpus is never changed), and
# prints per harness the inputs executed and the findings.
#   ./scripts/fuzz.sh                  # every harness, 10 minutes each
#   ./scripts/fuzz.sh 60 csv quantity  # 60 s each, these two only
# Build directory build-fuzz/ (Clang, its own configuration). Findings (crash-*, leak-*,
# timeout-*, oom-* inputs) are copied to build-fuzz/fuzz-findings/<name>/; reproduce one with
#   build-fuzz/tests/fuzz/fuzz_<name> build-fuzz/fuzz-findings/<name>/crash-...
# Environment: CXX (default clang++), JOBS (build jobs, default 2), NICE (default 10),
# FUZZ_ARGS (extra libFuzzer options, e.g. FUZZ_ARGS=-jobs=2).
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-600}
shift || true
case "$seconds" in ''|*[!0-9]*) echo "usage: $0 [SECONDS] [NAME...]" >&2; exit 2 ;; esac
all=(quantity csv lammps_data checkpoint)
names=("$@")
[ ${#names[@]} -gt 0 ] || names=("${all[@]}")
cxx=${CXX:-clang++}
command -v "$cxx" >/dev/null || { echo "fuzz.sh: $cxx not found (Debian: apt-get install clang)" >&2; exit 2; }
nice_cmd=(nice -n "${NICE:-10}")
build="build-fuzz"

"${nice_cmd[@]}" cmake -S . -B "$build" -DCMAKE_CXX_COMPILER="$cxx" -DCMAKE_BUILD_TYPE=Release -DCAPILLARY_FUZZ=ON \
  -DCAPILLARY_BUILD_BENCH=OFF -DCAPILLARY_BUILD_PYTHON=OFF -DCAPILLARY_BUILD_EXAMPLES=OFF >/dev/null
targets=()
for n in "${names[@]}"; do
  [ -d "tests/fuzz/corpus/$n" ] || { echo "fuzz.sh: no harness '$n' (harnesses: ${all[*]})" >&2; exit 2; }
  targets+=("fuzz_$n")
  [ "$n" = checkpoint ] && targets+=(fuzz_make_checkpoint_seeds)
done
"${nice_cmd[@]}" cmake --build "$build" -j"${JOBS:-2}" --target "${targets[@]}"

scratch=$(mktemp -d -t capillary_fuzz.XXXXXX)
trap 'rm -rf "$scratch"' EXIT
declare -A execs found
failed=0
for n in "${names[@]}"; do
  work=$scratch/$n
  mkdir -p "$work/corpus" "$work/artifacts"
  cp tests/fuzz/corpus/"$n"/* "$work/corpus/"
  # checkpoints of this build (native layout), besides the committed ones
  [ "$n" = checkpoint ] && "$build/tests/fuzz/fuzz_make_checkpoint_seeds" "$work/corpus" >/dev/null
  echo "== fuzz_$n: $seconds s on $(find "$work/corpus" -type f | wc -l) seed(s)"
  set +e
  # shellcheck disable=SC2086
  OMP_NUM_THREADS=1 "${nice_cmd[@]}" "$build/tests/fuzz/fuzz_$n" -max_total_time="$seconds" -rss_limit_mb=2048 \
    -timeout=20 -print_final_stats=1 -artifact_prefix="$work/artifacts/" ${FUZZ_ARGS:-} "$work/corpus" \
    > "$work/log" 2>&1
  rc=$?
  set -e
  execs[$n]=$(grep -h 'stat::number_of_executed_units' "$work"/log* 2>/dev/null | awk '{s += $2} END {print s + 0}')
  found[$n]=$(find "$work/artifacts" -type f | wc -l)
  if [ "${found[$n]}" -gt 0 ] || [ $rc -ne 0 ]; then
    failed=1
    mkdir -p "$build/fuzz-findings/$n"
    cp "$work"/artifacts/* "$build/fuzz-findings/$n/" 2>/dev/null || true
    cp "$work/log" "$build/fuzz-findings/$n/log"
    grep -m1 -E 'ERROR: (AddressSanitizer|libFuzzer|LeakSanitizer)|runtime error' "$work/log" || true
    echo "   exit code $rc; inputs and log in $build/fuzz-findings/$n/"
  fi
  echo "   executions ${execs[$n]}, corpus grew to $(find "$work/corpus" -type f | wc -l), findings ${found[$n]}"
done

echo
printf '%-12s %12s %9s\n' harness executions findings
for n in "${names[@]}"; do printf '%-12s %12s %9s\n' "$n" "${execs[$n]}" "${found[$n]}"; done
exit $failed
