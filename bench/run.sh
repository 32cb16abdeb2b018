#!/usr/bin/env bash
# Build the force-law benchmarks in Release, run them with repetitions, and regenerate the
# laws section of docs/performance.md from the JSON results.
#
#   bench/run.sh [--no-doc]
#
# Environment (defaults in brackets):
#   CAPILLARY_BENCH_BUILD        build directory               [/tmp/build-bench]
#   CAPILLARY_BENCH_REPETITIONS  repetitions per benchmark     [7]
#   CAPILLARY_BENCH_MIN_TIME     seconds per repetition        [0.2]
#   CAPILLARY_BENCH_FILTER       --benchmark_filter regex      [.]
#   CAPILLARY_BENCH_OUT          where the JSON files go       [bench/results/<machine kind>]
# The portable build always runs; the -mavx2 -mfma build runs when the CPU has AVX2 and FMA;
# the -march=native build runs when the compiler accepts -march=native. The CPU model, the
# machine kind, the commit and each variant's compiler flags are printed here and recorded in
# the JSON context, and the report writes them above the tables of this machine kind.
# The machine may be shared: repetitions are interleaved at random and the report uses the
# medians of CPU-time throughput, so that load drift hits every variant alike.
set -euo pipefail

here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
src=$(dirname "$here")
build=${CAPILLARY_BENCH_BUILD:-/tmp/build-bench}
reps=${CAPILLARY_BENCH_REPETITIONS:-7}
min_time=${CAPILLARY_BENCH_MIN_TIME:-0.2}
filter=${CAPILLARY_BENCH_FILTER:-.}
# The machine kind (one table per kind in docs/performance.md): the widest vector ISA.
if grep -qw avx512f /proc/cpuinfo; then kind=x86-64-avx512
elif grep -qw avx2 /proc/cpuinfo; then kind=x86-64-avx2
else kind=$(uname -m); fi
out=${CAPILLARY_BENCH_OUT:-$here/results/$kind}
write_doc=1
[[ "${1:-}" == "--no-doc" ]] && write_doc=0

cmake -S "$src" -B "$build" -DCMAKE_BUILD_TYPE=Release -DCAPILLARY_BUILD_BENCH=ON >/dev/null
variants=(portable)
targets=(capillary_bench)
known_targets=$(cmake --build "$build" --target help)  # (not piped into grep -q: pipefail)
if grep -qw avx2 /proc/cpuinfo && grep -qw fma /proc/cpuinfo &&
   [[ $known_targets == *capillary_bench_avx2* ]]; then
  variants+=(avx2)
  targets+=(capillary_bench_avx2)
fi
if [[ $known_targets == *capillary_bench_native* ]]; then
  variants+=(native)
  targets+=(capillary_bench_native)
fi
cmake --build "$build" --target "${targets[@]}" -j2

commit=$(git -C "$src" rev-parse --short HEAD 2>/dev/null || echo unknown)
if ! git -C "$src" diff --quiet HEAD -- include bench 2>/dev/null; then commit="$commit+changes"; fi
echo "run.sh: CPU: $(grep -m1 '^model name' /proc/cpuinfo | cut -d: -f2- | sed 's/^ //'); commit $commit"
echo "run.sh: load at start: $(uptime)"

mkdir -p "$out"
args=(--benchmark_repetitions="$reps" --benchmark_report_aggregates_only=true
      --benchmark_enable_random_interleaving=true --benchmark_min_time="$min_time"
      --benchmark_filter="$filter" --benchmark_context=commit="$commit")
jsons=()
for i in "${!variants[@]}"; do
  json="$out/laws-${variants[$i]}.json"
  flags=$(sed -n 's/^#define CAPILLARY_BENCH_FLAGS "\(.*\)"$/\1/p' \
          "$build/bench/${targets[$i]}_config/bench_config.hpp")
  echo "run.sh: variant ${variants[$i]} (${targets[$i]}), flags: $flags"
  "$build/bench/${targets[$i]}" "${args[@]}" --benchmark_out="$json" --benchmark_out_format=json
  # The results are committed: the executable's path on this machine becomes its name.
  /usr/bin/python3 - "$json" <<'PY'
import json, os, sys
p = sys.argv[1]
d = json.load(open(p))
d["context"]["executable"] = os.path.basename(d["context"].get("executable", ""))
json.dump(d, open(p, "w"), indent=2)
PY
  jsons+=("$json")
done
echo "run.sh: load at end: $(uptime)"

command="bench/run.sh  # = capillary_bench[_avx2|_native] ${args[*]}"
if [[ $write_doc == 1 ]]; then
  /usr/bin/python3 "$here/report.py" --command "$command" --write "$src/docs/performance.md" "${jsons[@]}"
  echo "run.sh: docs/performance.md updated from ${jsons[*]}"
else
  /usr/bin/python3 "$here/report.py" --command "$command" "${jsons[@]}"
fi
