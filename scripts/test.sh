#!/usr/bin/env bash
# Builds everything and runs every test: a warnings-as-errors Release build (all tests,
# packaging and must-not-compile cases included), then the same tests under ASan + UBSan.
#   ./scripts/test.sh                 # both builds
#   ./scripts/test.sh --no-sanitize   # the Release build only
set -euo pipefail
cd "$(dirname "$0")/.."
sanitize=1
[ "${1:-}" = "--no-sanitize" ] && sanitize=0
jobs=$(nproc 2>/dev/null || echo 2)

./scripts/install-deps.sh

echo "== Release build (-Wall -Wextra -Wpedantic -Werror)"
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DCAPILLARY_WERROR=ON >/dev/null
cmake --build build -j"$jobs"
ctest --test-dir build --output-on-failure -j"$jobs"

if [ "$sanitize" = 1 ]; then
  echo "== ASan + UBSan build"
  echo "   (the Python module and tests/python are not part of it: an ASan extension needs libasan"
  echo "    preloaded into python3, whose own allocations then swamp LeakSanitizer; see python/CMakeLists.txt)"
  # Clang (installed by install-deps.sh) compiles this build in less time than GCC
  # (docs/performance.md, "Build and test time"), and a second compiler's warnings come with it;
  # the Release build above stays GCC. CAPILLARY_SANITIZE_CXX=g++ picks another compiler.
  san_cxx=${CAPILLARY_SANITIZE_CXX:-clang++}
  command -v "$san_cxx" >/dev/null || { echo "   ($san_cxx not found: the default compiler)"; san_cxx=c++; }
  echo "   compiler: $("$san_cxx" --version | head -n 1)"
  # -O1 -g1 instead of RelWithDebInfo's -O2 -g: -O1 is what AddressSanitizer's documentation
  # asks for (the checks are the same at every level), -g1 keeps the line tables that the
  # stack traces need. It compiles in less time (docs/performance.md, "Build and test time").
  # Every test runs here too except the build-system cases listed below.
  # CAPILLARY_REPOSE_LAWS=toroidal: the CLI's repose (and the study through it) compiled for
  # the default law only. Every repose test runs that law, except cli_conventions:
  # repose_runs_every_law, which runs each of the other eight laws in the Release build above
  # and here skips them, saying so: a large instantiation per law compiled for one short run.
  cmake -S . -B build-sanitize -DCMAKE_CXX_COMPILER="$san_cxx" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
        -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" -DCAPILLARY_REPOSE_LAWS=toroidal \
        -DCAPILLARY_SANITIZE=ON -DCAPILLARY_WERROR=ON -DCAPILLARY_BUILD_BENCH=OFF >/dev/null
  cmake --build build-sanitize -j"$jobs"
  # Each Catch2 executable is one ctest entry here (<name>:all, every case in one process; its
  # output names a failing case), except dem_scenario_tests, whose long cases run side by side
  # (tests/CMakeLists.txt, PER_CASE): the Release run above keeps one entry per case.
  # Left out here, run once above: the cases that test the build system, not code running:
  # packaging (package:, package_consumers: configure and compile consumer projects against the
  # install tree with their own flags), must-not-compile (fail:) and the C++14 refusal of every
  # public header (cxx17_required: a compile that must stop at one #error), and the scan of the
  # tracked files (standalone:). None of them runs code of ours that the sanitizers could check.
  ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
    ctest --test-dir build-sanitize --output-on-failure -j"$jobs" \
          -E '^(package|package_consumers|fail|cxx17_required|standalone):'
fi
