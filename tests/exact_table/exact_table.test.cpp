// laws::exact_table and laws::exact_rupture against the exact solver they tabulate.
//
// Reference: capillary::meniscus (the Young-Laplace solver, docs/meniscus.md), run here, at test
// time, at points chosen *between* the table's nodes: a fixed pseudo-random set (a 64-bit LCG,
// fixed seed, so the set is the same on every machine) uniform in log10 V*, theta and the radius
// ratio, plus the plate, at gaps h = s h_r with h_r the solver's rupture distance and s from 0
// to 0.99. The table never sees these points.
// Range of the accuracy claim: the table's V* and radius-ratio range, theta in [0, 50] deg (the
// table goes on to 60 deg, where the force near contact for V* > ~0.05 is accurate to ~0.3 %
// only: docs/laws/exact_table.md).
// Tolerance: 0.2 % on the force and on the rupture distance, the accuracy the issue asks of
// the kernel (docs/laws/exact_table.md gives the measured maximum, ~0.13 %). The solver itself
// is accurate to ~1e-8 (first-integral check in tests/meniscus), so the tolerance is the table's.
#include <capillary/constants.hpp>
#include <capillary/laws/exact_table.hpp>
#include <capillary/meniscus/solver.hpp>

#include "support/approx.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

namespace exact_table_test {  // one namespace per file: tests/CMakeLists.txt builds each target as one unit

using capillary::fluid;
using capillary::pair_geometry;
using capillary::raw;
namespace laws = capillary::laws;
namespace m = capillary::meniscus;

namespace {

constexpr double pi = capillary::constants<double>::pi;
constexpr double tolerance = 2e-3;           // the 0.2 %
constexpr double theta_accuracy_max = 50 * pi / 180;  // the accuracy claim's angle range

/// Deterministic uniform numbers in [0, 1) (Knuth's MMIX LCG, top 53 bits).
struct lcg {
  std::uint64_t s;
  double next() {
    s = s * 6364136223846793005ULL + 1442695040888963407ULL;
    return double(s >> 11) * 0x1.0p-53;
  }
};

struct case_t {
  bool wall;
  double ratio;  // r2 / r1 (r1 = 1 mm)
  double vstar;  // V / R^3 (R harmonic for spheres, r1 for the plate)
  double theta;  // rad
};

/// n cases uniform over the table's range: a quarter on the plate, the rest spheres with
/// r2/r1 in [1/ratio_max, ratio_max] (both orders, so the symmetry is exercised too).
std::vector<case_t> off_node_cases(int n, std::uint64_t seed) {
  const auto r = laws::exact_table::range();
  lcg g{seed};
  std::vector<case_t> out;
  for (int k = 0; k < n; ++k) {
    case_t c;
    c.wall = k % 4 == 3;
    const double lq = std::log(r.ratio_max);
    c.ratio = c.wall ? 1.0 : std::exp(lq * (2 * g.next() - 1));
    c.vstar = std::exp(std::log(r.vstar_min) + (std::log(r.vstar_max) - std::log(r.vstar_min)) * g.next());
    c.theta = std::min(r.theta_max, theta_accuracy_max) * g.next();
    out.push_back(c);
  }
  return out;
}

m::bridge_input input(const case_t& c) {
  m::bridge_input in;
  in.r1 = 1e-3;
  in.r2 = c.wall ? 1e-3 : c.ratio * 1e-3;
  in.wall = c.wall;
  const double R = c.wall ? in.r1 : 2 * in.r1 * in.r2 / (in.r1 + in.r2);
  in.volume = c.vstar * R * R * R;
  in.theta1 = in.theta2 = c.theta;
  in.surface_tension = 0.072;
  return in;
}

pair_geometry<raw<double>> geometry(const m::bridge_input& in, double h) {
  return in.wall ? pair_geometry<raw<double>>::sphere_wall(in.r1, h)
                 : pair_geometry<raw<double>>::spheres(in.r1, in.r2, h);
}

}  // namespace

TEST_CASE("exact_table: force within 0.2 % of direct solves between the nodes", "[exact_table][reference]") {
  m::options o;
  o.keep_profile = false;
  m::young_laplace_solver solver(o);
  const laws::exact_table law{};
  double worst = 0;
  int compared = 0, skipped = 0;
  for (const case_t& c : off_node_cases(48, 20261213)) {
    m::bridge_input in = input(c);
    m::status st;
    const double h_r = m::rupture_distance(solver, in, &st);
    CAPTURE(c.wall, c.ratio, c.vstar, c.theta * 180 / pi, h_r);
    REQUIRE(st == m::status::success);
    const fluid<raw<double>> f{in.surface_tension, c.theta};
    for (double s : {0.0, 0.02, 0.1, 0.25, 0.5, 0.75, 0.9, 0.97, 0.99}) {
      in.gap = s * h_r;
      const m::bridge b = m::solve(solver, in);
      if (b.state != m::status::success) {  // the solver's own failures are not the table's
        ++skipped;
        continue;
      }
      const double F = law.force(geometry(in, in.gap), f, in.volume);
      CAPTURE(s, F, b.force);
      CHECK_THAT(F, test::within_rel(b.force, tolerance));
      worst = std::max(worst, std::abs(F / b.force - 1));
      ++compared;
    }
  }
  std::printf("exact_table force: max relative error %.3g over %d off-node points (%d solver failures skipped)\n",
              worst, compared, skipped);
  CHECK(skipped <= compared / 20);  // the comparison must cover the set
}

TEST_CASE("exact_rupture: within 0.2 % of the solver's rupture distance between the nodes",
          "[exact_table][rupture][reference]") {
  m::young_laplace_solver solver;
  double worst = 0;
  for (const case_t& c : off_node_cases(48, 7)) {
    const m::bridge_input in = input(c);
    m::status st;
    const double h_r = m::rupture_distance(solver, in, &st);
    CAPTURE(c.wall, c.ratio, c.vstar, c.theta * 180 / pi);
    REQUIRE(st == m::status::success);
    const double d = laws::exact_rupture{}.distance(geometry(in, 0), fluid<raw<double>>{0.072, c.theta}, in.volume);
    CHECK_THAT(d, test::within_rel(h_r, tolerance));
    worst = std::max(worst, std::abs(d / h_r - 1));
  }
  std::printf("exact_rupture: max relative error %.3g over 48 off-node points\n", worst);
}

TEST_CASE("exact_table: contact, beyond rupture, zero volume, NaN", "[exact_table]") {
  const laws::exact_table law{};
  const fluid<raw<double>> f{0.072, 0.3};
  const double V = 1e-11;
  for (bool wall : {false, true}) {
    const auto g = [&](double h) {
      return wall ? pair_geometry<raw<double>>::sphere_wall(1e-3, h) : pair_geometry<raw<double>>::spheres(1e-3, 1.2e-3, h);
    };
    const double h_r = laws::exact_rupture{}.distance(g(0), f, V);
    CAPTURE(wall, h_r);
    REQUIRE(h_r > 0);
    // Overlap reads the contact value; beyond rupture the force stays the rupture value
    // (the bridge "as if it exists"; rupture is the criterion's job).
    CHECK(law.force(g(-1e-5), f, V) == law.force(g(0), f, V));
    const double F_r = law.force(g(h_r), f, V);
    CHECK(F_r > 0);
    CHECK(law.force(g(2 * h_r), f, V) == F_r);
    CHECK(law.force(g(INFINITY), f, V) == F_r);
    CHECK(law.force(g(0.999 * h_r), f, V) > F_r);
    // No liquid, no force; a NaN gap is not silently turned into a number.
    CHECK(law.force(g(1e-5), f, 0.0) == 0.0);
    CHECK(std::isnan(law.force(g(NAN), f, V)));
    CHECK(std::isnan(law.force(g(1e-5), fluid<raw<double>>{0.072, NAN}, V)));
  }
}

TEST_CASE("exact_table: outside the range the inputs are clamped, in_range and check say so", "[exact_table][range]") {
  const laws::exact_table law{};
  const auto r = laws::exact_table::range();
  const double r1 = 1e-3;
  const auto spheres = [&](double ratio, double h) { return pair_geometry<raw<double>>::spheres(r1, ratio * r1, h); };
  const fluid<raw<double>> f{0.072, 0.5 * r.theta_max};
  const double V_in = std::sqrt(r.vstar_min * r.vstar_max) * r1 * r1 * r1;
  CHECK(laws::exact_table::in_range(spheres(1.0, 0), f, V_in));
  CHECK_NOTHROW(laws::exact_table::check(spheres(1.0, 0), f, V_in));

  // Volume below and above the range.
  for (double factor : {0.1, 10.0}) {
    const double V = (factor < 1 ? r.vstar_min : r.vstar_max) * factor * r1 * r1 * r1;
    CAPTURE(factor);
    CHECK_FALSE(laws::exact_table::in_range(spheres(1.0, 0), f, V));
    CHECK_THROWS_AS(laws::exact_table::check(spheres(1.0, 0), f, V), capillary::invalid_argument);
    CHECK_THROWS_WITH(laws::exact_table::check(spheres(1.0, 0), f, V), Catch::Contains("V/R^3"));
    const double F = law.force(spheres(1.0, 0.1 * std::cbrt(V)), f, V);
    CHECK(std::isfinite(F));
    CHECK(F > 0);
  }
  // Contact angle above the range: clamped to theta_max (same force as at theta_max).
  const fluid<raw<double>> steep{0.072, r.theta_max + 0.2};
  CHECK_THROWS_WITH(laws::exact_table::check(spheres(1.0, 0), steep, V_in), Catch::Contains("theta"));
  CHECK(law.force(spheres(1.0, 1e-5), steep, V_in) ==
        law.force(spheres(1.0, 1e-5), fluid<raw<double>>{0.072, r.theta_max}, V_in));
  // Radius ratio beyond the range: clamped (same force as at the edge ratio, same R).
  const double big = 2 * r.ratio_max;
  CHECK_THROWS_WITH(laws::exact_table::check(spheres(big, 0), f, V_in), Catch::Contains("r_large/r_small"));
  CHECK(std::isfinite(law.force(spheres(big, 1e-5), f, V_in)));
  // The plate has no ratio.
  CHECK(laws::exact_table::in_range(pair_geometry<raw<double>>::sphere_wall(r1, 0), f, V_in));
}

}  // namespace exact_table_test
