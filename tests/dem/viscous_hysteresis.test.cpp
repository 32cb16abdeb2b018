// SPDX-License-Identifier: MIT
// The viscous bridge force and contact-angle hysteresis in capillary::dem::system
// (viscous_pair.hpp, interactions.hpp): two spheres separating and approaching again in a
// bridge against the closed-form lubrication solution, the tangential force and its torques
// against Goldman et al.'s expression, the refusal of a dt beyond the viscous bound (at the
// bound derived in docs/viscous-bridge.md), a stretched bridge rupturing at the receding
// angle's Lian distance, the force switching between the two angles with the sign of dh/dt,
// and the same bits for 1 and 2 threads and for a resumed run with both on.
#include <capillary/dem/system.hpp>
#include <capillary/laws/lian_rupture.hpp>
#include <capillary/laws/toroidal.hpp>

#include "dem/support.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>
#include <sstream>
#include <vector>

#if defined(_OPENMP)
#  include <omp.h>
#endif

namespace viscous_hysteresis_test {  // one namespace per file: tests/CMakeLists.txt builds each target as one unit

using capillary::dem::contact_params;
using capillary::dem::liquid_params;
using capillary::dem::run_params;
using capillary::dem::wall;
using sys_t = capillary::dem::system<double>;
using vec = sys_t::vec;

namespace {

constexpr double pi = 3.14159265358979323846;
constexpr double r = 1.0e-3, rho = 2500.0;  // the paper's beads

/// Two equal beads on the x axis, surfaces touching exactly (gap 0: the Eq. 5 bridge forms at
/// the first force evaluation, and rrlinear, which acts only in overlap, exerts nothing),
/// no gravity, bead 1 moving at u0 along +x.
sys_t touching_pair(const liquid_params& l, double dt, double u0) {
  run_params run;
  run.dt = dt;
  run.gz = 0;
  sys_t s(contact_params{}, l, run);
  s.add_particle(vec(0, 0, 0), r, rho);
  s.add_particle(vec(2 * r, 0, 0), r, rho, vec(u0, 0, 0));
  return s;
}

/// A wet liquid (w = 1 %) of the given viscosity and no surface tension (no capillary force:
/// the toroidal force is proportional to gamma), so that lubrication acts alone.
liquid_params lubrication_only(double eta) {
  liquid_params l;
  l.w = 0.01;
  l.surface_tension = 0;
  l.viscosity = eta;
  return l;
}

/// Closed form of the normal lubrication for a bridge of volume V between the beads: the
/// relative speed u(h) of two spheres separating from h = 0 at u0 under
/// m* du/dt = -c X(h_e)^2 u / h_e, h_e = max(h, h_min), c = 6 pi eta R*^2 (viscous.hpp,
/// Pitois et al. 2000). With dh = u dt: du/dh = -(c/m*) X(h_e)^2 / h_e, so
///   u(h) = u0 - (c/m*) [X(h_min)^2 min(h, h_min)/h_min + G(h) - G(h_min) (for h > h_min)],
/// G(s) = ln s - 2 asinh(s/b) + ln(s^2 + b^2)/2 the antiderivative of X^2/s for
/// X = 1 - s/sqrt(s^2 + b^2), b^2 = V/(pi R*) (as in tests/core/viscous.test.cpp).
struct separation_solution {
  double u0, c_over_m, h_min, b;
  double X(double h) const { return 1 - h / std::sqrt(h * h + b * b); }
  double G(double s) const { return std::log(s) - 2 * std::asinh(s / b) + 0.5 * std::log(s * s + b * b); }
  /// The integral of X(h_e)^2 / h_e from 0 to h.
  double F(double h) const {
    const double below = X(h_min) * X(h_min) * std::min(h, h_min) / h_min;
    return below + (h > h_min ? G(h) - G(h_min) : 0.0);
  }
  double speed(double h) const { return u0 - c_over_m * F(h); }
  /// Approaching from h1 at u1 < 0: the same du/dh, so u(h) = u1 + (c/m*) (F(h1) - F(h)).
  double approach_speed(double h1, double u1, double h) const { return u1 + c_over_m * (F(h1) - F(h)); }
};

/// The largest errors of lubrication_error(): while separating, and while approaching again.
struct lubrication_errors {
  double separation, approach;
};

/// The largest |u_DEM(h) - u(h)| over a separation from 0 to h_end, relative to the speed lost;
/// then the beads are sent back towards each other at u0 and the same over the approach from
/// h_end down to contact (h > 0: the surfaces do not touch, so no contact force acts).
lubrication_errors lubrication_error(double dt, double* lost = nullptr) {
  const double eta = 1e-3, u0 = 0.01, h_end = 20e-6;
  liquid_params l = lubrication_only(eta);
  sys_t s = touching_pair(l, dt, u0);
  s.prepare();
  REQUIRE(s.bridges() == 1);
  const double m = s.mass()[0], m_star = m / 2, R_star = r / 2;
  const double V = 2 * s.liquid_per_particle_volume()[0];  // Eq. 5 with N_i = N_j = 1
  const separation_solution ref{u0, 6 * pi * eta * R_star * R_star / m_star, 1e-3 * R_star,
                                std::sqrt(V / (pi * R_star))};
  double worst = 0;
  while (true) {
    s.step();
    const double h = s.position_of(1).x() - s.position_of(0).x() - 2 * r;
    if (h > h_end) break;
    REQUIRE(s.bridges() == 1);
    const double u = s.velocity_of(1).x() - s.velocity_of(0).x();
    worst = std::max(worst, std::abs(u - ref.speed(h)));
  }
  const double loss = u0 - ref.speed(h_end);
  if (lost) *lost = loss / u0;
  // the approach: bead 1 sent back at -u0, bead 0 at rest (the bridge of the separation kept)
  s.set_velocity(0, vec(0, 0, 0));
  s.set_velocity(1, vec(-u0, 0, 0));
  const double h1 = s.position_of(1).x() - s.position_of(0).x() - 2 * r;
  double worst_back = 0;
  while (true) {
    s.step();
    const double h = s.position_of(1).x() - s.position_of(0).x() - 2 * r;
    if (h <= 0) break;
    REQUIRE(s.bridges() == 1);
    const double u = s.velocity_of(1).x() - s.velocity_of(0).x();
    worst_back = std::max(worst_back, std::abs(u - ref.approach_speed(h1, -u0, h)));
  }
  // the speed it loses on the way in is about the same (c/m*) F(h1)
  return {worst / loss, worst_back / (ref.approach_speed(h1, -u0, 0) + u0)};
}

/// A heap of 400 beads (above the threads' minimum) in a lifted cylinder on a floor, wet, with
/// the given viscosity and angles.
sys_t viscous_heap(double eta, double theta_a, double theta_r) {
  liquid_params l;
  l.w = 0.01;
  l.viscosity = eta;
  l.contact_angle = theta_a;
  l.receding_contact_angle = theta_r;
  sys_t s(contact_params{}, l, run_params{});
  s.add_wall(wall<double>::floor(0.0));
  s.add_wall(wall<double>::cylinder(0.0, 0.0, 8e-3, 0.0, 0.1));
  s.walls()[1].vz = 0.02;
  demtest::lattice_in_cylinder(s, 400, 1.0e-3, 1.25e-3, 8e-3, 0.05, 42, 2500.0, 1.96);
  return s;
}

bool same_bits(const sys_t& a, const sys_t& b) {
  const auto eq = [](const std::vector<double>& x, const std::vector<double>& y) {
    return x.size() == y.size() && std::memcmp(x.data(), y.data(), x.size() * sizeof(double)) == 0;
  };
  for (int d = 0; d < 3; ++d)
    if (!eq(a.position(d), b.position(d)) || !eq(a.velocity(d), b.velocity(d)) ||
        !eq(a.angular_velocity(d), b.angular_velocity(d)) || !eq(a.force(d), b.force(d)) ||
        !eq(a.torque(d), b.torque(d)))
      return false;
  return a.bridges() == b.bridges() && a.wall_bridges() == b.wall_bridges() && a.contacts() == b.contacts() &&
         a.steps() == b.steps();
}

constexpr double deg = pi / 180;

/// Force and torque of particle i (the system's arrays are per component).
vec force_of(const sys_t& s, int i) { return vec(s.force(0)[i], s.force(1)[i], s.force(2)[i]); }
vec torque_of(const sys_t& s, int i) { return vec(s.torque(0)[i], s.torque(1)[i], s.torque(2)[i]); }

/// A run whose steps only probe the forces at the state set before them: dt = 1e-12 s moves a
/// bead at 2 cm/s by 2e-14 m, no gravity. With no force before the step (nothing acts at
/// gap 0 without surface tension, or the probe's test resets the velocities) the half-step
/// velocities the forces see are the ones set.
run_params probe_run() {
  run_params run;
  run.dt = 1e-12;
  run.gz = 0;
  return run;
}

/// Two beads of radius r whose bridge formed at contact, then moved apart to gap h (the list
/// keeps the pair), under probe_run().
sys_t bridged_pair_at_gap(const liquid_params& l, double h) {
  sys_t s(contact_params{}, l, probe_run());
  s.add_particle(vec(0, 0, 0), r, rho);
  s.add_particle(vec(2 * r, 0, 0), r, rho);
  s.prepare();
  REQUIRE(s.bridges() == 1);
  s.set_position(1, vec(2 * r + h, 0, 0));
  return s;
}

}  // namespace

TEST_CASE("viscous: two beads separating and approaching in a bridge follow the closed-form lubrication solution",
          "[dem][viscous]") {
  // The integrator's error in u(h) is first order in dt here: the kick of each step uses the
  // damping at the end of the step's drift, a one-sided sum of -(c/m*) X^2/h dh with steps
  // dh = u dt, whose error is about (c/m*) (dh/2) (1/h_min) (the largest slope, at h_min):
  // with u0 = 1 cm/s, dt = 1e-7 s, h_min = 0.5 um that is 1e-3 of (c/m*), against a loss of
  // about 4 (c/m*) (1 + ln(20 um / h_min)): below 3e-4 of the loss, the tolerance. Halving dt
  // must halve the error (first order), which shows the DEM converges to the closed form
  // rather than agreeing by chance.
  // The approach back to contact has the same error bound (the same sum, the other way).
  double lost = 0;
  const lubrication_errors e1 = lubrication_error(1e-7, &lost);
  const lubrication_errors e2 = lubrication_error(0.5e-7);
  CAPTURE(e1.separation, e2.separation, e1.approach, e2.approach, lost);
  CHECK(lost > 0.3);   // the lubrication takes a third of the speed: a real test of it
  CHECK(lost < 0.7);
  CHECK(e1.separation < 3e-4);
  CHECK(e1.separation / e2.separation > 1.6);
  CHECK(e1.separation / e2.separation < 2.4);
  CHECK(e1.approach < 3e-4);
  CHECK(e1.approach / e2.approach > 1.6);
  CHECK(e1.approach / e2.approach < 2.4);
}

TEST_CASE("viscous: the tangential force and its torques are Goldman et al.'s at the mid-gap point",
          "[dem][viscous]") {
  const double eta = 1e-3, h = 10e-6, vt = 0.02, w1 = 3.0;
  liquid_params l = lubrication_only(eta);
  sys_t s = bridged_pair_at_gap(l, h);
  // bead 1 slides along +y at vt, bead 0 spins about z at w1: the relative velocity at the
  // mid-gap point x_c = a1 e_x (a1 = r + h/2) is vt - w1 a1 along y (w x a1 e_x = w1 a1 e_y)
  s.set_velocity(1, vec(0, vt, 0));
  s.set_angular_velocity(0, vec(0, 0, w1));
  s.step();  // the forces at this state (probe_run())
  REQUIRE(s.bridges() == 1);
  const double a = r + h / 2, R_star = r / 2;
  const double v_rel = vt - w1 * a;
  // Goldman, Cox & Brenner (1967): F_t = -6 pi eta R* v_t ((8/15) ln(R*/h) + 0.9588)
  const double Ft = -6 * pi * eta * R_star * v_rel * (8.0 / 15.0 * std::log(R_star / h) + 0.9588);
  CHECK(force_of(s, 1)[1] == Approx(Ft).epsilon(1e-12));
  CHECK(force_of(s, 1)[0] == Approx(0).margin(1e-15));  // no normal motion (to 1e-11 of it), no surface tension
  CHECK(force_of(s, 0)[1] == Approx(-Ft).epsilon(1e-12));
  // torques: T = (x_c - x_centre) x F: bead 0 gets -Ft e_y at +a e_x, bead 1 Ft e_y at -a e_x
  CHECK(torque_of(s, 0)[2] == Approx(-a * Ft).epsilon(1e-12));
  CHECK(torque_of(s, 1)[2] == Approx(-a * Ft).epsilon(1e-12));
  // bridge_list() reports the same viscous force on bead 1 (from the velocities after the step,
  // changed by dt F/m ~ 1e-13 of v_t), and no capillary force (gamma = 0)
  const auto bl = capillary::dem::bridge_list(s);
  REQUIRE(bl.size() == 1);
  CHECK(bl[0].viscous[1] == Approx(Ft).epsilon(1e-9));
  CHECK(bl[0].viscous[0] == Approx(0).margin(1e-15));
  CHECK(bl[0].force == 0);
}

TEST_CASE("viscous: the tangential force acts on a bead bridged to a wall", "[dem][viscous]") {
  const double eta = 1e-3, h = 5e-6, vt = 0.01;
  liquid_params l = lubrication_only(eta);
  sys_t s(contact_params{}, l, probe_run());
  s.add_wall(wall<double>::floor(0.0));
  s.add_particle(vec(0, 0, r), r, rho);
  s.prepare();
  REQUIRE(s.wall_bridges() == 1);
  s.set_position(0, vec(0, 0, r + h));
  s.set_velocity(0, vec(vt, 0, 0));
  s.step();
  REQUIRE(s.wall_bridges() == 1);
  // a wall: R* = r (viscous.hpp); the force on the bead opposes its sliding
  const double Ft_wall = -6 * pi * eta * r * (-vt) * (8.0 / 15.0 * std::log(r / h) + 0.9588);  // on the wall
  CHECK(force_of(s, 0)[0] == Approx(-Ft_wall).epsilon(1e-12));
  // the bead's torque: (x_c - x) x F = (-a e_z) x (-Ft_wall e_x) = a Ft_wall e_y, a = r + h/2
  CHECK(torque_of(s, 0)[1] == Approx((r + h / 2) * Ft_wall).epsilon(1e-12));
  // bridge_list(): the viscous force on the bead
  const auto bl = capillary::dem::bridge_list(s);
  REQUIRE(bl.size() == 1);
  REQUIRE(bl[0].wall);
  CHECK(bl[0].viscous[0] == Approx(-Ft_wall).epsilon(1e-9));
}

TEST_CASE("viscous: a dt beyond the explicit bound is refused, naming dt and the viscosity", "[dem][viscous]") {
  // docs/viscous-bridge.md: dt 6 pi eta R*^2 / (h_min m*) <= 0.1 for every bridge; with
  // h_min = 1e-3 R* and m*/R* >= m/r of the lightest bead per radius (equal beads: m*/R* = m/r),
  // dt_max = 0.1 * 1e-3 (m/r) / (6 pi eta) (the normal term dominates the tangential one,
  // 3.5 ((8/15) ln 1000 + 0.9588) = 16 < 1000).
  const double eta = 0.1;
  const double m = 4.0 / 3.0 * pi * r * r * r * rho;
  const double dt_max = 0.1 * 1e-3 * (m / r) / (6 * pi * eta);
  liquid_params l = lubrication_only(eta);
  SECTION("just below the bound: runs") {
    sys_t s = touching_pair(l, dt_max * (1 - 1e-9), 0.0);
    CHECK_NOTHROW(s.step());
  }
  SECTION("just above: refused") {
    sys_t s = touching_pair(l, dt_max * (1 + 1e-9), 0.0);
    CHECK_THROWS_AS(s.step(), capillary::invalid_argument);
    CHECK_THROWS_WITH(s.step(), Catch::Contains("invalid dt") && Catch::Contains("viscosity = 0.1 Pa s"));
  }
  SECTION("the paper's 1e-5 s with 100 mPa s: refused; with water: runs") {
    sys_t s = touching_pair(l, 1e-5, 0.0);
    CHECK_THROWS_WITH(s.step(), Catch::Contains("viscosity"));
    sys_t w = touching_pair(lubrication_only(1e-3), 1e-5, 0.0);
    CHECK_NOTHROW(w.step());
  }
  SECTION("bad parameters are refused by name") {
    liquid_params bad = l;
    bad.viscosity = -1;
    CHECK_THROWS_WITH(sys_t(contact_params{}, bad), Catch::Contains("invalid viscosity"));
    bad = l;
    bad.viscous_min_gap_ratio = 1.5;
    CHECK_THROWS_WITH(sys_t(contact_params{}, bad), Catch::Contains("invalid viscous_min_gap_ratio"));
    bad = l;
    bad.contact_angle = 20 * deg;
    bad.receding_contact_angle = 30 * deg;
    CHECK_THROWS_WITH(sys_t(contact_params{}, bad), Catch::Contains("invalid receding_contact_angle"));
  }
}

TEST_CASE("hysteresis: a stretched bridge ruptures at the receding angle's distance", "[dem][hysteresis]") {
  const double theta_a = 40 * deg, theta_r = 15 * deg, u = 0.05, dt = 1e-6;
  liquid_params l;
  l.w = 0.01;
  l.contact_angle = theta_a;
  l.receding_contact_angle = theta_r;
  run_params run;
  run.gz = 0;
  run.dt = dt;
  sys_t s(contact_params{}, l, run);
  s.add_particle(vec(0, 0, 0), r, rho);
  s.add_particle(vec(2 * r, 0, 0), r, rho);
  s.prepare();
  REQUIRE(s.bridges() == 1);
  // Eq. 7 (Lian et al. 1993) evaluated here: L_r = (1 + theta/2) V^(1/3), V = V_1 + V_2 (Eq. 5)
  const double V = 2 * s.liquid_per_particle_volume()[0];
  const double L_receding = (1 + theta_r / 2) * std::cbrt(V), L_advancing = (1 + theta_a / 2) * std::cbrt(V);
  REQUIRE(L_advancing - L_receding > 100 * u * dt);
  // pulled apart at a fixed speed (reset before each step, so the bridge's pull does not stop it)
  double last_bridged = -1, ruptured_at = -1;
  for (int k = 0; k < 1000000 && ruptured_at < 0; ++k) {
    s.set_velocity(0, vec(-u / 2, 0, 0));
    s.set_velocity(1, vec(u / 2, 0, 0));
    s.step();
    const double h = s.position_of(1).x() - s.position_of(0).x() - 2 * r;
    if (s.bridges() == 1) last_bridged = h;
    else ruptured_at = h;
  }
  CAPTURE(L_receding, L_advancing, last_bridged, ruptured_at);
  CHECK(last_bridged <= L_receding);
  CHECK(ruptured_at > L_receding);
  CHECK(ruptured_at - last_bridged < 2 * u * dt);  // one step (the pull changes the speed a little)
  // the list margin follows the receding distance (no bridge is longer)
  CHECK(s.list_margin() == Approx(capillary::laws::lian_rupture{}.distance(
                                      capillary::pair_geometry<capillary::raw<double>>::spheres(r, r, 0.0),
                                      capillary::fluid<capillary::raw<double>>{0.072, theta_r},
                                      2 * s.liquid_per_particle_volume()[0]) +
                                  run.skin)
                                  .epsilon(1e-12));
}

TEST_CASE("hysteresis: the bridge pulls with theta_r while stretched, theta_a while approached or at rest",
          "[dem][hysteresis]") {
  const double theta_a = 40 * deg, theta_r = 15 * deg, h = 20e-6;
  liquid_params l;
  l.w = 0.01;
  l.contact_angle = theta_a;
  l.receding_contact_angle = theta_r;
  sys_t s = bridged_pair_at_gap(l, h);
  const double V = 2 * s.liquid_per_particle_volume()[0];
  using U = capillary::raw<double>;
  const auto g = capillary::pair_geometry<U>::spheres(r, r, h);
  const double F_a = capillary::laws::toroidal{}.force(g, capillary::fluid<U>{0.072, theta_a}, V);
  const double F_r = capillary::laws::toroidal{}.force(g, capillary::fluid<U>{0.072, theta_r}, V);
  REQUIRE(F_r > F_a * 1.1);  // cos 15 / cos 40 = 1.26: the two are told apart
  // u = 0: the beads at rest; the step's first half kick with the bridge's own pull starts an
  // approach (dh/dt < 0, of order dt F/m), so the advancing angle holds
  for (const double u : {0.01, 0.0, -0.01, 0.01}) {
    CAPTURE(u);
    s.set_velocity(0, vec(0, 0, 0));
    s.set_velocity(1, vec(u, 0, 0));
    s.step();
    REQUIRE(s.bridges() == 1);
    // the force on bead 1 is the attraction -F along +x (no viscosity, no contact); the gap
    // moved by u dt = 1e-14 m in the step: 1e-9 relative covers it
    CHECK(-force_of(s, 1)[0] == Approx(u > 0 ? F_r : F_a).epsilon(1e-9));
    // bridge_list() picks the same angle (from the velocities after the step: the same sign
    // of dh/dt for u != 0) and reports the same force
    if (u != 0) {
      const auto bl = capillary::dem::bridge_list(s);
      REQUIRE(bl.size() == 1);
      CHECK(bl[0].receding == (u > 0));
      CHECK(bl[0].force == Approx(u > 0 ? F_r : F_a).epsilon(1e-9));
    }
  }
}

TEST_CASE("viscous + hysteresis: the same bits for 1 and 2 threads", "[dem][viscous][hysteresis][determinism]") {
#if defined(_OPENMP)
  const int saved = omp_get_max_threads();
  omp_set_num_threads(1);
  sys_t a = viscous_heap(1e-3, 40 * deg, 15 * deg);
  a.run(1500);
  CHECK(a.bridges() > 100);
  CHECK(a.wall_bridges() > 10);
  omp_set_num_threads(2);
  sys_t b = viscous_heap(1e-3, 40 * deg, 15 * deg);
  b.run(1500);
  omp_set_num_threads(saved);
  CHECK(same_bits(a, b));
  // and the viscous force and hysteresis change the run (the test above is not of a no-op)
  sys_t c = viscous_heap(0, 40 * deg, 40 * deg);
  omp_set_num_threads(1);
  c.run(1500);
  omp_set_num_threads(saved);
  CHECK_FALSE(same_bits(a, c));
#else
  WARN("built without OpenMP: thread-count determinism not exercised");
#endif
}

TEST_CASE("viscous + hysteresis: a resumed run equals the uninterrupted one, bitwise",
          "[dem][viscous][hysteresis][checkpoint]") {
  sys_t a = viscous_heap(1e-3, 40 * deg, 15 * deg);
  a.run(1000);
  sys_t b = viscous_heap(1e-3, 40 * deg, 15 * deg);
  b.run(400);
  std::stringstream blob;
  b.serialize(blob);
  sys_t c;  // default parameters: the blob brings the viscosity and the angles
  c.deserialize(blob);
  CHECK(c.liquid().viscosity == 1e-3);
  CHECK(c.liquid().receding_contact_angle == 15 * deg);
  c.run(600);
  CHECK(same_bits(a, c));
}

TEST_CASE("hysteresis off: a receding angle equal to the contact angle gives the default's bits",
          "[dem][hysteresis]") {
  sys_t a = viscous_heap(0, 20 * deg, liquid_params::same_angle);
  sys_t b = viscous_heap(0, 20 * deg, 20 * deg);
  a.run(800);
  b.run(800);
  CHECK(same_bits(a, b));
}

}  // namespace viscous_hysteresis_test
