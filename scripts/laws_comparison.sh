#!/usr/bin/env bash
# Regenerate docs/laws-comparison.md and docs/figures/laws-*.png: build and run
# examples/laws_comparison (every law against the exact Young-Laplace bridge, CSV), run the
# force-law benchmark through bench/run.sh (force/<law>/double and batch only, JSON), then
# scripts/plot_laws_comparison.py (figures + page).
#
#   scripts/laws_comparison.sh [--plot-only] [--no-bench] [-- ARGS for laws_comparison]
#
#   --plot-only  reuse the CSV and bench JSON of a previous run in $out (no build, no solves)
#   --no-bench   reuse $out/bench/laws-portable.json (or $CAPILLARY_COMPARE_BENCH_JSON)
#   ARGS         e.g. --per-decade 2 --thetas 0,20,40 --quick (see examples/laws_comparison.cpp)
#
# Environment (defaults in brackets):
#   CAPILLARY_COMPARE_BUILD      build directory (Release)            [/tmp/build-compare]
#   CAPILLARY_COMPARE_OUT        CSV and bench JSON directory          [$build/laws-comparison]
#   CAPILLARY_COMPARE_JOBS       solver threads                        [2]
#   CAPILLARY_BENCH_REPETITIONS  passed on to bench/run.sh             [5]
# Needs GSL (capillary::meniscus), Google Benchmark, Debian's /usr/bin/python3 with matplotlib.
set -euo pipefail

here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
src=$(dirname "$here")
build=${CAPILLARY_COMPARE_BUILD:-/tmp/build-compare}
out=${CAPILLARY_COMPARE_OUT:-$build/laws-comparison}
jobs=${CAPILLARY_COMPARE_JOBS:-2}
plot_only=0
bench=1
while [[ $# -gt 0 ]]; do
  case "$1" in
    --plot-only) plot_only=1; shift ;;
    --no-bench) bench=0; shift ;;
    --) shift; break ;;
    *) echo "laws_comparison.sh: unknown option $1" >&2; exit 2 ;;
  esac
done
prog_args=("$@")

# Provenance: the commit, plus whether the sources that determine the figures differ from it.
commit=$(git -C "$src" rev-parse --short HEAD 2>/dev/null || echo unknown)
if ! git -C "$src" diff --quiet HEAD -- include examples/laws_comparison.cpp scripts/plot_laws_comparison.py \
     bench 2>/dev/null; then
  commit="$commit (with uncommitted changes in include/, bench/ or the comparison sources)"
fi

mkdir -p "$out"
if [[ $plot_only == 0 ]]; then
  cmake -S "$src" -B "$build" -DCMAKE_BUILD_TYPE=Release >/dev/null
  cmake --build "$build" --target laws_comparison capillary_cli -j2
  "$build/examples/laws_comparison" --out "$out" --jobs "$jobs" "${prog_args[@]}"
  "$build/examples/cli/capillary" laws > "$out/laws.json"  # the registered laws, for the plot script
  echo "$commit" > "$out/commit.txt"
  echo "scripts/laws_comparison.sh${prog_args[*]:+ -- ${prog_args[*]}}" > "$out/command.txt"
  if [[ $bench == 1 ]]; then
    CAPILLARY_BENCH_BUILD=$build CAPILLARY_BENCH_OUT=$out/bench \
      CAPILLARY_BENCH_REPETITIONS=${CAPILLARY_BENCH_REPETITIONS:-5} \
      CAPILLARY_BENCH_FILTER='^force/.*/(double|batch)$' "$src/bench/run.sh" --no-doc
  fi
fi
[[ -f "$out/commit.txt" ]] && commit=$(cat "$out/commit.txt")
bench_json=${CAPILLARY_COMPARE_BENCH_JSON:-$out/bench/laws-portable.json}
command="scripts/laws_comparison.sh${prog_args[*]:+ -- ${prog_args[*]}}"
[[ -f "$out/command.txt" ]] && command=$(cat "$out/command.txt")
plot_args=()
# An interrupted run (no run.csv): use only the contact angles whose cases are all computed.
[[ -f "$out/run.csv" ]] || plot_args+=(--complete-only)
[[ -f "$out/laws.json" ]] || "$build/examples/cli/capillary" laws > "$out/laws.json"
/usr/bin/python3 "$here/plot_laws_comparison.py" --data "$out" --bench "$bench_json" --laws-json "$out/laws.json" \
  "${plot_args[@]}" \
  --figures "$src/docs/figures" --page "$src/docs/laws-comparison.md" --command "$command" --commit "$commit"
