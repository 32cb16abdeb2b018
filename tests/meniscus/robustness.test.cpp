// Robustness of the exact pendular-bridge solver over the range an exact_table generator
// needs: V/R^3 in [1e-4, 0.1], theta in [0, 50] deg, radius ratio 1 and 1.25, sphere-plate,
// gaps from contact to 0.99 of the rupture distance. Reference values are invariants (the
// first integral of the Young-Laplace equation, the volume, the mirror symmetry of a bridge
// between equal spheres with equal angles), the consistency of rupture_distance with solve,
// and two routes to the same root (direct solve vs a warm-started gap sweep).
#include <capillary/constants.hpp>
#include <capillary/meniscus/solver.hpp>

#include "support/approx.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

namespace robustness_test {  // one namespace per file: tests/CMakeLists.txt builds each target as one unit

namespace m = capillary::meniscus;

namespace {
constexpr double deg = capillary::constants<double>::pi / 180;

struct geometry {
  const char* name;
  bool wall;
  double ratio;
  double theta2_factor;  // theta2 = factor * theta1
};
// equal spheres, unequal spheres with unequal angles, sphere-plate
const geometry geometries[] = {{"spheres 1:1", false, 1.0, 1.0}, {"spheres 1:1.25", false, 1.25, 0.5},
                               {"plate", true, 1.0, 1.0}};

m::problem make(const geometry& g, double V, double theta_deg) {
  m::problem p;
  p.wall = g.wall;
  p.radius_ratio = g.ratio;
  p.volume = V;
  p.theta1 = theta_deg * deg;
  p.theta2 = g.theta2_factor * theta_deg * deg;
  return p;
}
}  // namespace

TEST_CASE("meniscus: every grid bridge from contact to 0.99 h_r is solved, consistent and on the stable branch",
          "[meniscus][rupture][sweep]") {
  // Coarse subset of the exact_table range: 4 volumes x 3 angles x 3 geometries, 7 gaps each.
  // Tolerances as in young_laplace.test.cpp: 1e-8 relative for the volume and for the force
  // evaluated at the neck, the contact line on sphere 1 and the contact line on solid 2 (the
  // first integral F = 2 pi r sin(alpha) - pi r^2 H; ODE tolerance 1e-11 per step).
  m::young_laplace_solver solver;
  const std::vector<double> fractions{0, 0.25, 0.5, 0.75, 0.9, 0.95, 0.99};
  for (const geometry& g : geometries)
    for (double V : {1e-4, 1e-3, 1e-2, 0.1})
      for (double th : {0.0, 25.0, 50.0}) {
        m::problem p = make(g, V, th);
        m::status st;
        std::string msg;
        const double hr = solver.rupture_distance(p, &st, &msg);
        CAPTURE(g.name, V, th, hr, msg);
        REQUIRE(st == m::status::success);
        // sanity range only (Lian et al.'s (1 + theta/2) V^(1/3) is within 15 % for equal
        // spheres; unequal angles and radii move it further: 0.69 of it at 1:1.25, 50 deg)
        CHECK(hr > 0.3 * std::cbrt(V));
        CHECK(hr < 2.0 * std::cbrt(V));
        std::vector<double> gaps;
        for (double f : fractions) gaps.push_back(f * hr);
        const std::vector<m::solution> sweep = solver.solve_sweep(p, gaps);
        REQUIRE(sweep.size() == gaps.size());
        double f_prev = INFINITY;
        for (std::size_t i = 0; i < gaps.size(); ++i) {
          p.gap = gaps[i];
          const m::solution s = solver.solve(p);
          CAPTURE(fractions[i], s.message, s.integrations);
          REQUIRE(s.state == m::status::success);
          CHECK_THAT(s.volume, test::within_rel(V, 1e-8));
          CHECK_THAT(s.force, test::within_rel(s.force_contact_line, 1e-8));
          CHECK_THAT(s.force_contact_line2, test::within_rel(s.force_contact_line, 1e-8));
          CHECK(s.force > 0);
          // The same root reached along the branch from contact (warm-started sweep) and by the
          // direct solve: 1e-7 (each converged to 1e-12 in the residual).
          REQUIRE(sweep[i].state == m::status::success);
          CHECK_THAT(sweep[i].force, test::within_rel(s.force, 1e-7));
          CHECK_THAT(sweep[i].psi1, test::within_rel(s.psi1, 1e-7));
          // Equal spheres, equal angles: the stable bridge is mirror-symmetric (psi2 = psi1);
          // for theta >= 40 deg an asymmetric branch bifurcates from it at rupture.
          if (g.ratio == 1.0 && !g.wall) CHECK_THAT(s.psi2, test::within_rel(s.psi1, 1e-7));
          // Perfect wetting between equal spheres: the force decreases monotonically with the
          // gap (Lian et al. 1993; Willett et al. 2000): checked here, not assumed elsewhere.
          if (th == 0 && g.ratio == 1.0 && !g.wall) CHECK(s.force < f_prev);
          f_prev = s.force;
        }
        // At the rupture distance itself the (marginally stable) bridge is returned; just
        // beyond it there is no stable bridge.
        p.gap = hr;
        const m::solution at = solver.solve(p);
        CHECK(at.state == m::status::success);
        CHECK_THAT(at.force, test::within_rel(at.force_contact_line, 1e-8));
        p.gap = 1.001 * hr;
        CHECK(solver.solve(p).state == m::status::no_solution);
      }
}

TEST_CASE("meniscus: the force is continuous along the gap up to rupture", "[meniscus][sweep]") {
  // 60 equally spaced gaps from contact to 0.995 h_r. The force is smooth in h on the stable
  // branch, with a steep start at small volumes and a square-root end at rupture, so
  // neighbouring steps change it by similar amounts (ratio <= 1.6 for sqrt(h_r - h) at this
  // spacing); a jump to another branch is one step much larger than both neighbours. We
  // require every step to be below 3x the larger neighbouring step. For perfect wetting
  // between equal spheres the force must also decrease monotonically.
  m::young_laplace_solver solver;
  for (const geometry& g : geometries)
    for (double V : {1e-4, 1e-2})
      for (double th : {0.0, 50.0}) {
        m::problem p = make(g, V, th);
        m::status st;
        const double hr = solver.rupture_distance(p, &st);
        REQUIRE(st == m::status::success);
        std::vector<double> gaps;
        for (int i = 0; i < 60; ++i) gaps.push_back(0.995 * hr * i / 59);
        const std::vector<m::solution> s = solver.solve_sweep(p, gaps);
        std::vector<double> dF;
        for (std::size_t i = 0; i < s.size(); ++i) {
          CAPTURE(g.name, V, th, i, s[i].message);
          REQUIRE(s[i].state == m::status::success);
          if (i > 0) dF.push_back(std::abs(s[i].force - s[i - 1].force));
          if (i > 0 && th == 0 && g.ratio == 1.0 && !g.wall) CHECK(s[i].force < s[i - 1].force);
        }
        double worst = 0;
        for (std::size_t i = 0; i < dF.size(); ++i) {
          const double left = i > 0 ? dF[i - 1] : 0, right = i + 1 < dF.size() ? dF[i + 1] : 0;
          worst = std::max(worst, dF[i] / std::max({left, right, 1e-12 * s[0].force}));
        }
        std::printf("force continuity: %-15s V/R^3=%.0e theta=%2.0f deg: largest step / larger neighbour %.2f\n",
                    g.name, V, th, worst);
        CAPTURE(g.name, V, th, worst);
        CHECK(worst < 3);
      }
}

TEST_CASE("meniscus: cases that failed before the arc-length formulation", "[meniscus][rupture]") {
  // Reported failures of the shooting solver: no_solution at 0.95 h_r (equal spheres,
  // V/R^3 = 0.1, theta = 0) and no_convergence at 0.99 h_r (V/R^3 = 1e-4, theta = 40 deg).
  m::young_laplace_solver solver;
  for (auto [V, th, f] : {std::array<double, 3>{0.1, 0.0, 0.95}, std::array<double, 3>{1e-4, 40.0, 0.99}}) {
    m::problem p = make(geometries[0], V, th);
    m::status st;
    const double hr = solver.rupture_distance(p, &st);
    REQUIRE(st == m::status::success);
    p.gap = f * hr;
    const m::solution s = solver.solve(p);
    CAPTURE(V, th, f, hr, s.message);
    REQUIRE(s.state == m::status::success);
    CHECK_THAT(s.force, test::within_rel(s.force_contact_line, 1e-8));
    CHECK_THAT(s.volume, test::within_rel(V, 1e-8));
  }
}

TEST_CASE("meniscus: warm-started solve equals the cold solve", "[meniscus][sweep]") {
  // solve(p, previous) follows the branch from a neighbouring solution; it must land on the
  // same root as solve(p): 1e-9 relative on the force, pressure and psi1.
  m::young_laplace_solver solver;
  for (const geometry& g : geometries) {
    m::problem p = make(g, 1e-3, 30);
    m::status st;
    const double hr = solver.rupture_distance(p, &st);
    REQUIRE(st == m::status::success);
    p.gap = 0.6 * hr;
    const m::solution prev = solver.solve(p);
    REQUIRE(prev.state == m::status::success);
    for (double f : {0.0, 0.3, 0.65, 0.9, 0.99}) {
      p.gap = f * hr;
      const m::solution cold = solver.solve(p);
      const m::solution warm = solver.solve(p, prev);
      CAPTURE(g.name, f, cold.message, warm.message);
      REQUIRE(cold.state == m::status::success);
      REQUIRE(warm.state == m::status::success);
      CHECK_THAT(warm.force, test::within_rel(cold.force, 1e-9));
      CHECK_THAT(warm.pressure, test::within_rel(cold.pressure, 1e-9, 1e-9));
      CHECK_THAT(warm.psi1, test::within_rel(cold.psi1, 1e-9));
    }
    p.gap = 1.01 * hr;
    CHECK(solver.solve(p, prev).state == m::status::no_solution);
  }
}

TEST_CASE("meniscus: the symmetric branch point is the limit of the folds of near-symmetric bridges",
          "[meniscus][rupture]") {
  // Equal spheres, equal angles of 50 deg: the stable symmetric branch ends where an
  // asymmetric family bifurcates (det J changes sign while h still grows), located by the
  // sign change alone. With radius ratio 1 + delta the symmetry is broken and the branch ends
  // at an ordinary fold (h maximal). An independent consequence of the branch point being the
  // end of stability: these folds approach it monotonically from below as delta -> 0
  // (imperfect subcritical pitchfork). At delta = 1e-5 the two agree to 1e-4 relative.
  m::young_laplace_solver solver;
  m::problem p = make(geometries[0], 1e-3, 50);
  m::status st;
  const double h_sym = solver.rupture_distance(p, &st);
  REQUIRE(st == m::status::success);
  double prev = 0;
  for (double delta : {1e-2, 1e-3, 1e-4, 1e-5}) {
    p.radius_ratio = 1 + delta;
    const double h = solver.rupture_distance(p, &st);
    CAPTURE(delta, h, h_sym);
    REQUIRE(st == m::status::success);
    CHECK(h > prev);
    CHECK(h < h_sym);
    prev = h;
  }
  CHECK_THAT(prev, test::within_rel(h_sym, 1e-4));
}

TEST_CASE("meniscus: random bridges in the table range (unequal angles, r2/r1 in [0.8, 1.25], plate)",
          "[meniscus][rupture]") {
  // 40 inputs drawn with a fixed seed (std::mt19937, 0 = seed): log-uniform V/R^3 in
  // [1e-4, 0.1], theta1 and theta2 independent in [0, 50] deg, geometry equal spheres /
  // r2/r1 in [1, 1.25] or its inverse / plate. Same requirements as the grid test: success
  // from contact to h_r, the three force evaluations and the volume to 1e-8, no_solution at
  // 1.001 h_r.
  std::mt19937 rng(0);
  const auto u = [&rng] { return double(rng() - rng.min()) / double(rng.max() - rng.min()); };
  m::young_laplace_solver solver;
  for (int k = 0; k < 40; ++k) {
    m::problem p;
    p.volume = std::pow(10.0, -4 + 3 * u());
    p.theta1 = 50 * deg * u();
    p.theta2 = 50 * deg * u();
    const double g = u();
    p.wall = g < 0.25;
    p.radius_ratio = g < 0.5 ? 1.0 : (g < 0.75 ? 1 + 0.25 * u() : 1 / (1 + 0.25 * u()));
    m::status st;
    std::string msg;
    const double hr = solver.rupture_distance(p, &st, &msg);
    CAPTURE(k, p.volume, p.theta1 / deg, p.theta2 / deg, p.radius_ratio, p.wall, hr, msg);
    REQUIRE(st == m::status::success);
    for (double f : {0.0, 0.3, 0.7, 0.95, 0.999, 1.0}) {
      p.gap = f * hr;
      const m::solution s = solver.solve(p);
      CAPTURE(f, s.message);
      REQUIRE(s.state == m::status::success);
      CHECK_THAT(s.volume, test::within_rel(p.volume, 1e-8));
      CHECK_THAT(s.force, test::within_rel(s.force_contact_line, 1e-8));
      CHECK_THAT(s.force_contact_line2, test::within_rel(s.force_contact_line, 1e-8));
    }
    p.gap = 1.001 * hr;
    CHECK(solver.solve(p).state == m::status::no_solution);
  }
}

TEST_CASE("meniscus: agrees with the former shooting solver where that one converged", "[meniscus]") {
  // Reference values from the shooting solver of commit 39b130a (an independent algorithm:
  // inner root on the pressure with event location at solid 2, outer Newton/Brent on psi1;
  // it has since been replaced), printed with 12 digits at gaps where it succeeded. The
  // arc-length Newton must reproduce F, H and psi1 to 1e-9 relative (both converge to
  // 1e-11..1e-12; they agree to ~1e-11).
  struct ref {
    double ratio;
    bool wall;
    double V, theta1_deg, theta2_deg, gap, force, pressure, psi1;
  };
  const ref refs[] = {
      {1, false, 1e-3, 20, 20, 0.1028774844, 0.250482309345, -0.669386529759, 0.0881419064364},
      {1, true, 1e-2, 40, 40, 0.2500723407, 0.426467638174, 3.00863789068, 0.124627487133},
      {1, false, 1e-4, 0, 0, 0.03, 0.271393962546, -37.645777597, 0.0466965215094},
      {1.25, false, 1e-2, 30, 15, 0.1, 1.54082904985, -7.24974179617, 0.18637012193},
      {1, true, 0.1, 10, 10, 0.2, 3.56970209891, -4.04728873051, 0.421387056322},
      {0.8, false, 1e-3, 45, 5, 0.05, 0.703011366211, -16.0351771529, 0.0799239309724},
  };
  m::young_laplace_solver solver;
  for (const ref& r : refs) {
    m::problem p;
    p.radius_ratio = r.ratio;
    p.wall = r.wall;
    p.volume = r.V;
    p.theta1 = r.theta1_deg * deg;
    p.theta2 = r.theta2_deg * deg;
    p.gap = r.gap;
    const m::solution s = solver.solve(p);
    CAPTURE(r.ratio, r.wall, r.V, r.theta1_deg, r.theta2_deg, r.gap, s.message);
    REQUIRE(s.state == m::status::success);
    CHECK_THAT(s.force, test::within_rel(r.force, 1e-9));
    CHECK_THAT(s.pressure, test::within_rel(r.pressure, 1e-9));
    CHECK_THAT(s.psi1, test::within_rel(r.psi1, 1e-9));
  }
}

}  // namespace robustness_test
