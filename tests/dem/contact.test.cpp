// SPDX-License-Identifier: MIT
// Contact-model tests of capillary::dem::system: normal restitution, sliding and rolling
// thresholds, rolling to rest, energy and momentum conservation, unstable dt and parameters
// out of range refused.
#include <capillary/constants.hpp>
#include <capillary/dem/system.hpp>

#include "dem/support.hpp"
#include "support/approx.hpp"

#include <catch2/catch.hpp>

#include <cmath>

namespace contact_test {  // one namespace per file: tests/CMakeLists.txt builds each target as one unit

using capillary::dem::contact_params;
using capillary::dem::dashpot_mode;
using capillary::dem::liquid_params;
using capillary::dem::run_params;
using capillary::dem::wall;
using sys_d = capillary::dem::system<double>;
using vec = sys_d::vec;

namespace {
constexpr double pi = capillary::constants<double>::pi;
constexpr double R = 1.0e-3, rho = 2500.0;
const double m = 4.0 / 3.0 * pi * R * R * R * rho;  // 1.0472e-5 kg

run_params no_gravity(double dt) {
  run_params r;
  r.dt = dt;
  r.gz = 0;
  return r;
}

/// Two equal spheres approaching head-on at +-v; returns the restitution coefficient.
double restitution(double beta, dashpot_mode mode, double dt) {
  contact_params c;
  c.dp_nratio = beta;
  c.dp_sratio = beta;
  c.dp_mode = mode;
  sys_d s(c, {}, no_gravity(dt));
  const double v = 0.05;
  s.add_particle(vec(-R - 1e-6, 0, 0), R, rho, vec(v, 0, 0));
  s.add_particle(vec(R + 1e-6, 0, 0), R, rho, vec(-v, 0, 0));
  bool touched = false;
  for (int k = 0; k < 200000; ++k) {
    s.step();
    if (s.contacts() > 0) touched = true;
    if (touched && s.contacts() == 0) break;
  }
  REQUIRE(touched);
  const double v1 = s.velocity_of(0)[0], v2 = s.velocity_of(1)[0];
  return (v2 - v1) / (2 * v);  // separation speed / approach speed
}
}  // namespace

TEST_CASE("normal impact: restitution from the damping ratio", "[dem][contact]") {
  // Linear spring-dashpot (dp_mode 0, full dashpot): e = exp(-pi beta / sqrt(1 - beta^2))
  // (closed form of the damped oscillator, docs/dem-model.md §4; beta = 0.2 gives 0.527).
  // dt = 1e-6 s is ~1/190 of the contact time; the velocity-Verlet error in e is O(dt/t_c),
  // so 1 % relative tolerance.
  for (const double beta : {0.05, 0.2, 0.5}) {
    CAPTURE(beta);
    const double e_exact = std::exp(-pi * beta / std::sqrt(1 - beta * beta));
    CHECK_THAT(restitution(beta, dashpot_mode::full, 1e-6), test::within_rel(e_exact, 0.01));
  }
  // No damping: elastic, e = 1.
  CHECK_THAT(restitution(0.0, dashpot_mode::full, 1e-6), test::within_rel(1.0, 1e-3));
  // No-tension mode cannot dissipate more than the full dashpot (it only removes the pull
  // at the end of the contact): e >= the analytic value.
  CHECK(restitution(0.2, dashpot_mode::no_tension, 1e-6) >= 0.99 * std::exp(-pi * 0.2 / std::sqrt(1 - 0.04)));
}

namespace {
/// A sphere at rest on the plane z = 0 with gravity tilted by `slope_deg` about y.
/// Returns the mean acceleration along the slope and the final angular speed after t.
struct incline_result {
  double accel, omega, v;
};
incline_result incline(double slope_deg, double mu, double mu_r, double t) {
  contact_params c;
  c.fric = mu;
  c.rr_fric = mu_r;
  run_params r;
  r.dt = 1e-5;
  const double th = slope_deg * pi / 180.0;
  r.gx = 9.81 * std::sin(th);
  r.gz = -9.81 * std::cos(th);
  sys_d s(c, {}, r);
  s.add_wall(wall<double>::floor(0.0));
  // start at the static overlap m g cos / kn (kn = pi E* R for a wall), at rest
  const double delta0 = m * 9.81 * std::cos(th) / (pi * 1e6 * R);
  s.add_particle(vec(0, 0, R - delta0), R, rho);
  // settle the contact for 0.02 s, then measure
  s.run(2000);
  const double x0 = s.position_of(0)[0], v0 = s.velocity_of(0)[0];
  const int n = int(t / r.dt);
  s.run(std::uint64_t(n));
  const double x1 = s.position_of(0)[0], v1 = s.velocity_of(0)[0];
  // x1 - x0 = v0 t + a t^2 / 2
  const double a = 2 * (x1 - x0 - v0 * t) / (t * t);
  (void)v1;
  return {a, std::abs(s.angular_velocity_of(0)[1]), s.velocity_of(0)[0]};
}
}  // namespace

TEST_CASE("shear slip threshold on an incline (rolling blocked)", "[dem][contact]") {
  // mu_r = 1 > tan(slope) blocks rolling (docs/dem-model.md §3, rolling threshold), so the sphere behaves as
  // a block: it sticks for tan(slope) < mu and slides with a = g (sin - mu cos) above.
  // mu = 0.25: threshold atan(0.25) = 14.04 deg.
  const incline_result below = incline(13.5, 0.25, 1.0, 0.2);
  CHECK(std::abs(below.v) < 1e-5);
  const incline_result above = incline(16.0, 0.25, 1.0, 0.2);
  const double th = 16.0 * pi / 180;
  const double a_exact = 9.81 * (std::sin(th) - 0.25 * std::cos(th));  // 0.346 m/s^2
  // 2 %: the shear spring's elastic creep and the dashpot add a transient of ~1e-4 s.
  CHECK_THAT(above.accel, test::within_rel(a_exact, 0.02));
  // slides without rolling: rrlinear has no rolling dashpot, so the sphere keeps a small
  // undamped rocking oscillation on its rolling spring, but omega R << v
  CHECK(above.omega * R < 1e-2 * std::abs(above.v));
}

TEST_CASE("a sphere on an incline starts rolling at tan(slope) = mu_r", "[dem][contact][rolling]") {
  // rrlinear: a ball on a plane (Rbar = R) starts to roll when tan(slope) > mu_r
  // (docs/dem-model.md §3, rolling threshold): 13.50 deg for mu_r = 0.24. mu = 1 prevents sliding.
  const incline_result below = incline(13.3, 1.0, 0.24, 0.3);
  CHECK(std::abs(below.v) < 1e-5);
  CHECK(below.omega < 1e-2);
  const incline_result above = incline(14.0, 1.0, 0.24, 0.3);
  // Rolling against the limiting moment M = mu_r R m g cos: (m + I/R^2) a = m g (sin - mu_r cos),
  // a = (5/7) g (sin - mu_r cos) = 0.0633 m/s^2 at 14 deg. 3 %: the lever arm is R - delta/2 and
  // the rolling spring needs a few steps to reach its limit.
  const double th = 14.0 * pi / 180;
  const double a_exact = 5.0 / 7.0 * 9.81 * (std::sin(th) - 0.24 * std::cos(th));
  CHECK_THAT(above.accel, test::within_rel(a_exact, 0.03));
  // rolling, not sliding: v = omega R
  CHECK_THAT(above.omega * R, test::within_rel(above.v, 0.01));
}

TEST_CASE("a rolling sphere comes to rest", "[dem][contact][rolling]") {
  // Flat floor, initial rolling v0 = 0.05 m/s, w = v0/R. The rolling moment at its limit
  // mu_r R m g decelerates at a = (5/7) mu_r g = 1.682 m/s^2; it stops after
  // s = v0^2 / (2 a) = 0.743 mm. 3 %: the initial contact transient.
  contact_params c;
  sys_d s(c, {}, run_params{});
  s.add_wall(wall<double>::floor(0.0));
  const double v0 = 0.05;
  const double delta0 = m * 9.81 / (pi * 1e6 * R);
  s.add_particle(vec(0, 0, R - delta0), R, rho, vec(v0, 0, 0), vec(0, v0 / R, 0));
  s.run(20000);  // 0.2 s, stops at ~0.03 s
  const double a = 5.0 / 7.0 * 0.24 * 9.81;
  CHECK_THAT(s.position_of(0)[0], test::within_rel(v0 * v0 / (2 * a), 0.03));
  CHECK(std::abs(s.velocity_of(0)[0]) < 1e-5);
  CHECK(std::abs(s.angular_velocity_of(0)[1]) < 1e-2);
  // after stopping the rolling spring holds it: no creep over the next 0.1 s
  const double x = s.position_of(0)[0];
  s.run(10000);
  CHECK(std::abs(s.position_of(0)[0] - x) < 1e-7);
}

TEST_CASE("energy is conserved without damping", "[dem][conservation]") {
  // 30 spheres in a closed box (6 planes), no gravity, no friction, no dashpots: purely
  // elastic normal springs. Velocity Verlet is symplectic, so the kinetic energy whenever no
  // contact is active returns to E0 up to an O((omega dt)^2) bounded error; with
  // dt = 0.05 sqrt(m/kn) that is ~1e-3. Drift bound checked: 0.5 % after ~0.3 s.
  contact_params c;
  c.fric = 0;
  c.rr_fric = 0;
  c.dp_nratio = 0;
  c.dp_sratio = 0;
  c.dp_mode = dashpot_mode::full;
  sys_d probe(c, {}, no_gravity(1e-6));
  probe.add_particle(vec(0, 0, 0), 1.25e-3, rho);
  probe.add_particle(vec(1, 0, 0), 1.0e-3, rho);
  const double dt = 0.05 * probe.critical_dt();
  sys_d s(c, {}, no_gravity(dt));
  const double L = 8e-3;  // box [-L, L]^2 x [0, 2L]
  s.add_wall(wall<double>::plane(0, 0, 0, 0, 0, 1));
  s.add_wall(wall<double>::plane(0, 0, 2 * L, 0, 0, -1));
  s.add_wall(wall<double>::plane(-L, 0, 0, 1, 0, 0));
  s.add_wall(wall<double>::plane(L, 0, 0, -1, 0, 0));
  s.add_wall(wall<double>::plane(0, -L, 0, 0, 1, 0));
  s.add_wall(wall<double>::plane(0, L, 0, 0, -1, 0));
  std::mt19937_64 g(7);
  for (int k = 0; k < 30; ++k) {
    const int ix = k % 5, iy = (k / 5) % 3, iz = k / 15;
    const vec p(-L + 2e-3 + ix * 3.0e-3, -L + 2e-3 + iy * 4.0e-3, 3e-3 + iz * 6e-3);
    const vec v(demtest::uniform(g, -0.3, 0.3), demtest::uniform(g, -0.3, 0.3), demtest::uniform(g, -0.3, 0.3));
    s.add_particle(p, demtest::uniform(g, 1.0e-3, 1.25e-3), rho, v);
  }
  s.prepare();
  const double e0 = s.kinetic_energy();
  const double t_end = 0.3;
  int checks = 0;
  double worst = 0;
  while (s.time() < t_end) {
    s.run(200);
    if (s.contacts() == 0 && s.wall_contacts() == 0) {
      worst = std::max(worst, std::abs(s.kinetic_energy() - e0) / e0);
      ++checks;
    }
  }
  CAPTURE(checks, worst);
  REQUIRE(checks > 20);
  CHECK(worst < 5e-3);
}

TEST_CASE("linear momentum is conserved (friction, rolling, dashpots, bridges)", "[dem][conservation]") {
  // No walls, no gravity: every pair force is equal and opposite, so sum m v is constant up
  // to round-off (relative 1e-12 of sum m |v|).
  liquid_params l;
  l.w = 0.01;
  sys_d s(contact_params{}, l, no_gravity(1e-5));
  demtest::lattice_in_cylinder(s, 150, 1.0e-3, 1.25e-3, 6e-3, 0.2, 11);
  // squeeze them: all move towards the axis
  for (std::uint32_t i = 0; i < s.size(); ++i) {
    const vec p = s.position_of(i);
    s.set_velocity(i, s.velocity_of(i) - 10.0 * vec(p[0], p[1], p[2] - 6e-3));
  }
  double scale = 0;
  for (std::uint32_t i = 0; i < s.size(); ++i) scale += s.mass()[i] * s.velocity_of(i).norm();
  const Eigen::Vector3d p0 = s.momentum();
  s.run(3000);
  CHECK(s.contacts() > 0);
  CHECK(s.bridges() > 0);
  const Eigen::Vector3d p1 = s.momentum();
  CHECK((p1 - p0).norm() < 1e-12 * scale);
}

TEST_CASE("an unstable time step is refused", "[dem][dt]") {
  sys_d s;
  s.add_particle(vec(0, 0, 0), R, rho);
  const double dtc = s.critical_dt();
  // sqrt(m_min / (pi E* r_max)) = sqrt(1.0472e-5 / (pi 1e6 1e-3)) = 5.774e-5 s
  CHECK_THAT(dtc, test::within_rel(std::sqrt(m / (pi * 1e6 * R)), 1e-12));
  run_params r;
  r.dt = 0.6 * dtc;
  s.set_run(r);
  try {
    s.step();
    FAIL("dt = 0.6 dt_crit accepted");
  } catch (const capillary::invalid_argument& e) {
    CHECK(e.parameter() == "dt");
    CHECK(e.value() == r.dt);
    CHECK(std::string(e.what()).find("valid range") != std::string::npos);
  }
  r.dt = 0.4 * dtc;
  s.set_run(r);
  CHECK_NOTHROW(s.step());
  r.dt = -1e-6;
  s.set_run(r);
  CHECK_THROWS_AS(s.step(), capillary::invalid_argument);
}

TEST_CASE("parameters are checked without a system, as the system checks them", "[dem][params]") {
  using capillary::dem::validate_params;
  contact_params c;
  liquid_params l;
  run_params r;
  CHECK_NOTHROW(validate_params(c, l, r));
  c.dp_nratio = 1.5;  // a critical-damping ratio must lie in [0, 1)
  CHECK_THROWS_WITH(validate_params(c, l, r), Catch::Contains("dp_nratio"));
  CHECK_THROWS_WITH(sys_d(c, l, r), Catch::Contains("dp_nratio"));
  sys_d s;
  CHECK_THROWS_WITH(s.set_contact(c), Catch::Contains("dp_nratio"));
  CHECK(s.contact().dp_nratio == contact_params{}.dp_nratio);  // refused: the old value stays
  c = {};
  l.w = 1.5;  // water content in [0, 1]
  CHECK_THROWS_WITH(validate_params(c, l, r), Catch::Contains("water content w"));
  CHECK_THROWS_WITH(s.set_liquid(l), Catch::Contains("water content w"));
  l = {};
  r.gz = std::nan("");
  CHECK_THROWS_WITH(validate_params(c, l, r), Catch::Contains("gz"));
  CHECK_THROWS_WITH(s.set_run(r), Catch::Contains("gz"));
}

TEST_CASE("cylinder wall: contact exactly when the gap is negative, also next to the radius", "[dem][contact][wall]") {
  // The force pass tests rho^2 against (R - r)^2 with a 64-eps margin before taking the
  // square root. Expected here: the exact criterion (R - rho) - r < 0 computed in
  // the test, for gaps from -1e-6 r to +1e-4 r, i.e. inside and outside that margin.
  const double Rc = 4e-3;
  for (const double rel : {-1e-6, -1e-12, -1e-15, 0.0, 1e-15, 1e-12, 1e-9, 1e-6, 1e-4}) {
    const double x = (Rc - R) * (1 + rel), y = 0.3 * R;
    const double px = std::sqrt(x * x - y * y);  // rho = x
    sys_d s(contact_params{}, {}, no_gravity(1e-7));
    s.add_wall(wall<double>::cylinder(0.0, 0.0, Rc, -1.0, 1.0));
    s.add_particle(vec(px, y, 0.0), R, rho);
    s.prepare();
    const double rho_c = std::sqrt(px * px + y * y);
    const bool expect = (Rc - rho_c) - R < 0;
    INFO("relative offset " << rel << ", gap " << (Rc - rho_c) - R);
    CHECK(s.wall_contact(0, 0) == expect);
  }
}

TEST_CASE("wall history: cleared when a sphere leaves the wall, fresh when it comes back", "[dem][contact][wall]") {
  // A sphere pushed sideways along the floor builds a shear spring; lifted clear it must have
  // no wall record left (the force pass then skips it by a one-byte flag); put back, its
  // first contact starts from a zero spring, as a sphere that never touched: the same
  // tangential force after one step (exact: the same operations on the same state).
  // both enter the push from a step at z = 2 R (no force stored for the first half kick)
  auto first_push = [](sys_d& s) {
    s.set_position(0, vec(0.0, 0.0, R - 1e-7));
    s.set_velocity(0, vec(0.01, 0.0, 0.0));
    s.set_angular_velocity(0, vec(0.0, 0.0, 0.0));
    s.step();
    return vec(s.force(0)[0], s.force(1)[0], s.force(2)[0]);
  };
  sys_d fresh(contact_params{}, {}, no_gravity(1e-6));
  fresh.add_wall(wall<double>::floor(0.0));
  fresh.add_particle(vec(0.0, 0.0, 2 * R), R, rho);
  fresh.step();
  const vec f_fresh = first_push(fresh);
  REQUIRE(fresh.wall_contact(0, 0));
  REQUIRE(f_fresh[0] != 0.0);  // a tangential force to compare

  sys_d s(contact_params{}, {}, no_gravity(1e-6));
  s.add_wall(wall<double>::floor(0.0));
  s.add_particle(vec(0.0, 0.0, R - 1e-7), R, rho);
  for (int k = 0; k < 50; ++k) {
    s.set_velocity(0, vec(0.01, 0.0, 0.0));
    s.step();
  }
  REQUIRE(s.wall_contact(0, 0));
  s.set_position(0, vec(0.0, 0.0, 2 * R));
  s.set_velocity(0, vec(0.0, 0.0, 0.0));
  s.step();
  CHECK_FALSE(s.wall_contact(0, 0));
  CHECK(s.wall_contacts() == 0);
  const vec f_back = first_push(s);
  CHECK(f_back[0] == f_fresh[0]);
  CHECK(f_back[1] == f_fresh[1]);
  CHECK(f_back[2] == f_fresh[2]);
}

}  // namespace contact_test
