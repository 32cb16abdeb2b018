// SPDX-License-Identifier: MIT
// Cost of the exact bridge solver (include/capillary/meniscus/): the direct solve at a given
// gap for sphere-sphere and sphere-plate (counter `integrations`: profile integrations per
// solve), a solve near rupture, a warm-started gap sweep (per gap) and the rupture distance.
// The solver object is reused (as a caller doing many solves would).
// Built with -DCAPILLARY_MENISCUS_BENCH_LEGACY only the direct solves are compiled (for a
// before/after comparison against an older header that lacks the sweep API).
#include <capillary/constants.hpp>
#include <capillary/meniscus/solver.hpp>

#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

namespace m = capillary::meniscus;

namespace {
m::problem make(bool wall, double V, double theta_deg, double gap_frac) {
  m::problem p;
  p.wall = wall;
  p.volume = V;
  p.theta1 = p.theta2 = theta_deg * capillary::constants<double>::pi / 180;
  p.gap = gap_frac * std::cbrt(V);
  return p;
}

/// The timed loop shared by the direct-solve cases: one solve of p per iteration.
void time_solves(benchmark::State& st, m::young_laplace_solver& solver, const m::problem& p) {
  int integrations = 0;
  for (auto _ : st) {
    const m::solution s = solver.solve(p);
    benchmark::DoNotOptimize(s.force);
    integrations = s.integrations;
    if (s.state != m::status::success) st.SkipWithError("solve failed");
  }
  st.counters["integrations"] = integrations;
}

void bm_solve(benchmark::State& st, bool wall, double V, double theta, double gap_frac) {
  m::options o;
  o.keep_profile = false;
  m::young_laplace_solver solver(o);
  const m::problem p = make(wall, V, theta, gap_frac);
  time_solves(st, solver, p);
}

#ifndef CAPILLARY_MENISCUS_BENCH_LEGACY
/// Direct solve at a fraction of the rupture distance (computed once, outside the timing).
void bm_solve_near_rupture(benchmark::State& st, bool wall, double V, double theta, double frac) {
  m::options o;
  o.keep_profile = false;
  m::young_laplace_solver solver(o);
  m::problem p = make(wall, V, theta, 0);
  const double hr = solver.rupture_distance(p);
  p.gap = frac * hr;
  time_solves(st, solver, p);
}

/// solve_sweep over 50 gaps from contact to 0.99 h_r: time per sweep, integrations per gap.
void bm_sweep(benchmark::State& st, bool wall, double V, double theta) {
  m::options o;
  o.keep_profile = false;
  m::young_laplace_solver solver(o);
  m::problem p = make(wall, V, theta, 0);
  const double hr = solver.rupture_distance(p);
  std::vector<double> gaps;
  for (int i = 0; i < 50; ++i) gaps.push_back(0.99 * hr * i / 49);
  double integrations = 0;
  for (auto _ : st) {
    const std::vector<m::solution> s = solver.solve_sweep(p, gaps);
    integrations = 0;
    for (const m::solution& x : s) {
      integrations += x.integrations;
      if (x.state != m::status::success) st.SkipWithError("sweep failed");
    }
    benchmark::DoNotOptimize(s.back().force);
  }
  st.counters["integrations"] = integrations / double(gaps.size());  // per gap; time is per sweep
}

void bm_rupture(benchmark::State& st, bool wall, double ratio, double V, double theta) {
  m::young_laplace_solver solver;
  m::problem p = make(wall, V, theta, 0);
  p.radius_ratio = ratio;
  int integrations = 0;
  for (auto _ : st) {
    m::status s;
    const double hr = solver.rupture_distance(p, &s);
    benchmark::DoNotOptimize(hr);
    integrations = solver.integrations();
    if (s != m::status::success) st.SkipWithError("rupture failed");
  }
  st.counters["integrations"] = integrations;
}
#endif
}  // namespace

BENCHMARK_CAPTURE(bm_solve, spheres_V1e-3_t0_h0, false, 1e-3, 0.0, 0.0)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(bm_solve, spheres_V1e-3_t20_h0.2, false, 1e-3, 20.0, 0.2)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(bm_solve, spheres_V1e-2_t40_h0.3, false, 1e-2, 40.0, 0.3)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(bm_solve, plate_V1e-3_t20_h0.2, true, 1e-3, 20.0, 0.2)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(bm_solve, plate_V1e-4_t0_h0, true, 1e-4, 0.0, 0.0)->Unit(benchmark::kMicrosecond);
#ifndef CAPILLARY_MENISCUS_BENCH_LEGACY
BENCHMARK_CAPTURE(bm_solve_near_rupture, spheres_V1e-3_t20_0.9hr, false, 1e-3, 20.0, 0.9)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(bm_solve_near_rupture, plate_V1e-2_t40_0.99hr, true, 1e-2, 40.0, 0.99)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(bm_sweep, spheres_V1e-3_t20_50gaps, false, 1e-3, 20.0)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(bm_rupture, spheres_V1e-4_t0, false, 1.0, 1e-4, 0.0)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(bm_rupture, spheres_V1e-4_t40, false, 1.0, 1e-4, 40.0)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(bm_rupture, spheres1.25_V1e-2_t50, false, 1.25, 1e-2, 50.0)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(bm_rupture, plate_V0.1_t40, true, 1.0, 0.1, 40.0)->Unit(benchmark::kMillisecond);
#endif

BENCHMARK_MAIN();
