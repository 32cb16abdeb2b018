// Tests of the exact pendular-bridge solver (include/capillary/meniscus/). Reference values
// are closed-form limits (zero-gap small-volume force, the catenoid), independent
// computations (GSL quadrature of the profile), or invariants (scaling, r1 <-> r2 symmetry).
#include <capillary/constants.hpp>
#include <capillary/laws/toroidal.hpp>
#include <capillary/meniscus/solver.hpp>

#include "support/approx.hpp"

#include <cmath>
#include <cstdio>

namespace young_laplace_test {  // one namespace per file: tests/CMakeLists.txt builds each target as one unit

namespace m = capillary::meniscus;

namespace {
constexpr double pi = capillary::constants<double>::pi;
constexpr double deg = pi / 180;

m::problem spheres(double ratio, double gap, double V, double t1, double t2) {
  m::problem p;
  p.radius_ratio = ratio;
  p.gap = gap;
  p.volume = V;
  p.theta1 = t1;
  p.theta2 = t2;
  return p;
}
m::problem plate(double gap, double V, double t1, double t2) {
  m::problem p = spheres(1, gap, V, t1, t2);
  p.wall = true;
  return p;
}
// A sample of well-posed bridges: V/R^3 in [1e-4, 0.1], theta in [0, 50] deg, gaps up to
// 0.3 V^(1/3) (well inside rupture), ratio 1 and 1.25, and the plate.
std::vector<m::problem> samples() {
  std::vector<m::problem> out;
  for (double V : {1e-4, 1e-3, 1e-2, 0.1})
    for (double th : {0.0, 20.0, 50.0})
      for (double g : {0.0, 0.1, 0.3}) {
        const double h = g * std::cbrt(V);
        out.push_back(spheres(1, h, V, th * deg, th * deg));
        out.push_back(spheres(1.25, h, V, th * deg, (th / 2) * deg));
        out.push_back(plate(h, V, th * deg, th * deg));
      }
  return out;
}
}  // namespace

TEST_CASE("meniscus: volume by GSL quadrature equals the requested volume", "[meniscus]") {
  m::young_laplace_solver solver;
  for (const m::problem& p : samples()) {
    const m::solution s = solver.solve(p);
    CAPTURE(p.radius_ratio, p.wall, p.gap, p.volume, p.theta1, p.theta2, s.message);
    REQUIRE(s.state == m::status::success);
    // The integrator's own volume and an independent Gauss-Legendre quadrature of pi r^2 dz
    // over the same profile (minus the caps): 1e-8 relative (ODE tolerance 1e-11 per step,
    // root tolerances 1e-11 on psi1).
    CHECK_THAT(s.volume, test::within_rel(p.volume, 1e-8));
    CHECK_THAT(solver.quadrature_volume(p, s), test::within_rel(p.volume, 1e-8));
  }
}

TEST_CASE("meniscus: force at the neck equals force at the contact line", "[meniscus]") {
  // F = 2 pi r sin(alpha) - pi r^2 H is a first integral of the Young-Laplace equation; the
  // neck value comes from the integrated profile, the contact-line value from the boundary
  // data only, so their difference is the integration error. Tolerance 1e-8 relative.
  m::young_laplace_solver solver;
  for (const m::problem& p : samples()) {
    const m::solution s = solver.solve(p);
    CAPTURE(p.radius_ratio, p.wall, p.gap, p.volume, p.theta1, p.theta2);
    REQUIRE(s.state == m::status::success);
    CHECK_THAT(s.force, test::within_rel(s.force_contact_line, 1e-8));
    CHECK_THAT(s.force_contact_line2, test::within_rel(s.force_contact_line, 1e-8));
    CHECK(s.force > 0);
  }
}

TEST_CASE("meniscus: dimensionless scaling F/(gamma R) = f(V/R^3, h/R, theta)", "[meniscus]") {
  m::bridge_input a;
  a.r1 = 1e-3;
  a.r2 = 1.2e-3;
  a.gap = 2e-5;
  a.volume = 3e-12;
  a.theta1 = 0.3;
  a.theta2 = 0.2;
  a.surface_tension = 0.072;
  m::bridge_input b = a;
  const double k = 37.0;
  b.r1 *= k;
  b.r2 *= k;
  b.gap *= k;
  b.volume *= k * k * k;
  b.surface_tension = 0.0213;
  const m::bridge A = m::solve(a), B = m::solve(b);
  REQUIRE(A.state == m::status::success);
  REQUIRE(B.state == m::status::success);
  // Same dimensionless problem: equal to the solver's tolerance (1e-9).
  CHECK_THAT(B.force / (b.surface_tension * b.r1), test::within_rel(A.force / (a.surface_tension * a.r1), 1e-9));
  CHECK_THAT(B.pressure * b.r1 / b.surface_tension, test::within_rel(A.pressure * a.r1 / a.surface_tension, 1e-9));
  CHECK_THAT(B.half_filling_angle1, test::within_rel(A.half_filling_angle1, 1e-9));
}

TEST_CASE("meniscus: symmetric under r1 <-> r2 with the contact angles swapped", "[meniscus]") {
  // Solved from the other sphere (different internal scaling and shooting direction): the
  // force, the pressure and the half-filling angles must agree; 1e-7 relative.
  for (double V : {1e-4, 1e-2}) {
    m::bridge_input a;
    a.r1 = 1e-3;
    a.r2 = 1.25e-3;
    a.gap = 0.2 * std::cbrt(V) * 1e-3;
    a.volume = V * 1e-9;
    a.theta1 = 10 * deg;
    a.theta2 = 35 * deg;
    a.surface_tension = 0.072;
    m::bridge_input b = a;
    std::swap(b.r1, b.r2);
    std::swap(b.theta1, b.theta2);
    const m::bridge A = m::solve(a), B = m::solve(b);
    REQUIRE(A.state == m::status::success);
    REQUIRE(B.state == m::status::success);
    CAPTURE(V);
    CHECK_THAT(B.force, test::within_rel(A.force, 1e-7));
    CHECK_THAT(B.pressure, test::within_rel(A.pressure, 1e-7));
    CHECK_THAT(B.half_filling_angle1, test::within_rel(A.half_filling_angle2, 1e-7));
    CHECK_THAT(B.half_filling_angle2, test::within_rel(A.half_filling_angle1, 1e-7));
    CHECK_THAT(B.neck_radius, test::within_rel(A.neck_radius, 1e-7));
  }
}

TEST_CASE("meniscus: zero-gap small-volume limits 2 pi R gamma cos(theta) and 4 pi R gamma cos(theta)",
          "[meniscus]") {
  // Closed-form limit V -> 0 at h = 0 (Derjaguin / Orr et al. 1975): sphere-sphere of equal
  // radii R: F -> 2 pi R gamma cos(theta); sphere-plate: 4 pi R gamma cos(theta). The
  // deviation shrinks like O(psi1) ~ V^(1/4); at V/R^3 = 1e-8 (psi1 ~ 0.01) we require 2 %,
  // and that it decreases with V.
  m::young_laplace_solver solver;
  for (double th : {0.0, 30.0, 60.0}) {
    double prev_s = 1, prev_w = 1;
    for (double V : {1e-5, 1e-6, 1e-7, 1e-8}) {
      const m::solution s = solver.solve(spheres(1, 0, V, th * deg, th * deg));
      const m::solution w = solver.solve(plate(0, V, th * deg, th * deg));
      REQUIRE(s.state == m::status::success);
      REQUIRE(w.state == m::status::success);
      const double es = std::abs(s.force / (2 * pi * std::cos(th * deg)) - 1);
      const double ew = std::abs(w.force / (4 * pi * std::cos(th * deg)) - 1);
      CAPTURE(th, V, es, ew);
      CHECK(es < prev_s);
      CHECK(ew < prev_w);
      prev_s = es;
      prev_w = ew;
    }
    CHECK(prev_s < 0.02);
    CHECK(prev_w < 0.02);
  }
}

TEST_CASE("meniscus: zero pressure gives the catenoid r = c cosh((z - z0)/c)", "[meniscus]") {
  // With H = 0 the Young-Laplace equation has the closed-form solution r = c cosh(u),
  // u = (z - z0)/c; c and z0 follow from the start point on sphere 1 (r = sin psi1,
  // z = -(1 - cos psi1), alpha = pi - psi1 - theta1): c = r sin(alpha), z0 = z - c asinh(cot alpha).
  const auto catenoid_start = [](double psi, double theta1, double& c, double& z0, double& u0) {
    const double r = std::sin(psi), z = -(1 - std::cos(psi)), alpha = pi - psi - theta1;
    c = r * std::sin(alpha);
    u0 = std::asinh(std::cos(alpha) / std::sin(alpha));
    z0 = z - c * u0;
  };
  // The profile integrated with H = 0 to the arc length of u = 0.5 (past the neck at u = 0;
  // along the catenoid s = c (sinh u - sinh u0)): every integrator node on the catenoid
  // (1e-9 relative, the ODE tolerance 1e-11 per step), the force 2 pi c and the neck radius c.
  m::young_laplace_solver solver;
  for (double psi : {0.2, 0.4}) {
    const m::problem p = spheres(1, 0.05, 0.01, 20 * deg, 20 * deg);
    double c, z0, u0;
    catenoid_start(psi, p.theta1, c, z0, u0);
    const m::solution s = solver.profile_at(p, psi, 0.0, c * (std::sinh(0.5) - std::sinh(u0)));
    REQUIRE(s.state == m::status::success);
    REQUIRE(s.profile.size() > 10);
    for (const m::profile_point& q : s.profile) {
      CAPTURE(psi, q.s, q.r, q.z);
      CHECK_THAT(q.r, test::within_rel(c * std::cosh((q.z - z0) / c), 1e-9));
    }
    CHECK(s.has_neck);
    CHECK_THAT(s.force, test::within_rel(2 * pi * c, 1e-9));
    CHECK_THAT(s.neck_radius, test::within_rel(c, 1e-9));
  }
  // Full solve against a bridge known in closed form: the catenoid from psi1 meets a plate at
  // angle theta2 where alpha = theta2, i.e. sinh u2 = cot theta2; put the plate there
  // (h = z0 + c u2) and give the catenoid's volume, pi c^3 [u/2 + sinh(2u)/4] from u0 to u2
  // minus the cap of sphere 1 above the contact line, pi a^2 (3 - a)/3 with a = 1 - cos psi1.
  // Solving that problem must recover H = 0 and psi1 (these catenoids are on the stable
  // branch; 1e-7 on H, 1e-8 on psi1 and on the force 2 pi c: the solver's tolerances).
  for (double psi : {0.2, 0.3, 0.45}) {
    m::problem p = plate(0, 0, 20 * deg, 20 * deg);
    double c, z0, u0;
    catenoid_start(psi, p.theta1, c, z0, u0);
    const double u2 = std::asinh(std::cos(p.theta2) / std::sin(p.theta2));
    const auto prim = [](double u) { return u / 2 + std::sinh(2 * u) / 4; };
    const double a = 1 - std::cos(psi);
    p.gap = z0 + c * u2;
    p.volume = pi * c * c * c * (prim(u2) - prim(u0)) - pi * a * a * (3 - a) / 3;
    const m::solution s = solver.solve(p);
    CAPTURE(psi, p.gap, p.volume, s.message);
    REQUIRE(s.state == m::status::success);
    CHECK(std::abs(s.pressure) < 1e-7);
    CHECK_THAT(s.psi1, test::within_rel(psi, 1e-8));
    CHECK_THAT(s.force, test::within_rel(2 * pi * c, 1e-8));
  }
}

TEST_CASE("meniscus: invalid input and gaps beyond rupture", "[meniscus]") {
  m::young_laplace_solver solver;
  CHECK(solver.solve(spheres(1, -0.01, 1e-3, 0, 0)).state == m::status::invalid_input);
  CHECK(solver.solve(spheres(1, 0.01, -1e-3, 0, 0)).state == m::status::invalid_input);
  CHECK(solver.solve(spheres(0, 0.01, 1e-3, 0, 0)).state == m::status::invalid_input);
  CHECK(solver.solve(spheres(1, 0.01, 1e-3, 95 * deg, 0)).state == m::status::invalid_input);
  CHECK(solver.solve(spheres(1, NAN, 1e-3, 0, 0)).state == m::status::invalid_input);
  m::bridge_input in;
  in.r1 = 1e-3;
  in.r2 = 1e-3;
  in.volume = 1e-12;
  in.surface_tension = -1;
  CHECK(m::solve(in).state == m::status::invalid_input);
  // Far beyond the rupture distance (3x Lian's estimate): no bridge.
  for (double V : {1e-4, 1e-2}) {
    const m::solution s = solver.solve(spheres(1, 3 * std::cbrt(V), V, 0, 0));
    CAPTURE(V, s.message);
    CHECK(s.state == m::status::no_solution);
    CHECK(std::isnan(s.force));
  }
}

TEST_CASE("meniscus: toroidal law (lambda = 0) against the exact bridge (recorded)", "[meniscus][toroidal]") {
  // Not an accuracy claim of the toroidal law: prints the relative difference at a few points
  // (sphere-sphere equal radii and sphere-plate, both readings of the sphere-plate formula) and checks only that
  // it stays below 50 %. The numbers are quoted in docs/meniscus.md.
  m::young_laplace_solver solver;
  const double R = 1e-3, gamma = 0.072;
  for (double th : {0.0, 30.0})
    for (double V : {1e-4, 1e-3, 1e-2})
      for (double g : {0.0, 0.1, 0.3}) {
        const double h = g * std::cbrt(V);
        const m::solution ss = solver.solve(spheres(1, h, V, th * deg, th * deg));
        const m::solution sw = solver.solve(plate(h, V, th * deg, th * deg));
        REQUIRE(ss.state == m::status::success);
        REQUIRE(sw.state == m::status::success);
        capillary::laws::toroidal tor;
        tor.lambda = 0;
        const capillary::fluid<capillary::raw<double>> f{gamma, th * deg};
        const double Fs = tor.force(capillary::pair_geometry<capillary::raw<double>>::spheres(R, R, h * R), f,
                                    V * R * R * R);
        const double Fh = tor.force(capillary::pair_geometry<capillary::raw<double>>::sphere_wall(R, h * R), f,
                                    V * R * R * R);
        tor.wall = capillary::laws::wall_reading::printed;
        const double Fp = tor.force(capillary::pair_geometry<capillary::raw<double>>::sphere_wall(R, h * R), f,
                                    V * R * R * R);
        const double Es = ss.force * gamma * R, Ew = sw.force * gamma * R;
        std::printf("toroidal vs exact: theta=%4.0f deg V/R^3=%.0e h/V^(1/3)=%.1f  sphere-sphere %+7.2f %%"
                    "  wall harmonic %+7.2f %%  wall printed %+7.2f %%\n",
                    th, V, g, 100 * (Fs / Es - 1), 100 * (Fh / Ew - 1), 100 * (Fp / Ew - 1));
        CHECK(std::abs(Fs / Es - 1) < 0.5);
      }
}

TEST_CASE("meniscus: rupture distance separates solvable from unsolvable gaps", "[meniscus][rupture]") {
  // Consistency of rupture_distance with solve(): a bridge exists at 0.98 h_r and not at
  // 1.02 h_r. Lian et al. (1993) fitted (1 + theta/2) V^(1/3) to exact solutions; we require
  // agreement within 15 % (their fit's scatter) for equal spheres and the plate.
  m::young_laplace_solver solver;
  for (int wall = 0; wall < 2; ++wall) {
    m::problem p = wall ? plate(0, 1e-3, 0, 0) : spheres(1, 0, 1e-4, 0, 0);
    m::status st;
    const double hr = solver.rupture_distance(p, &st);
    REQUIRE(st == m::status::success);
    const double lian = std::cbrt(p.volume);
    CAPTURE(wall, hr, lian);
    CHECK_THAT(hr, test::within_rel(lian, 0.15));
    p.gap = 0.98 * hr;
    CHECK(solver.solve(p).state == m::status::success);
    p.gap = 1.02 * hr;
    CHECK(solver.solve(p).state == m::status::no_solution);
  }
}

}  // namespace young_laplace_test
