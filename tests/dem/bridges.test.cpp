// SPDX-License-Identifier: MIT
// Capillary-bridge tests of capillary::dem::system: formation on contact, force up to the
// rupture distance, rupture, hysteresis, liquid partition by N_i, wall bridges.
#include <capillary/constants.hpp>
#include <capillary/dem/system.hpp>
#include <capillary/laws/willett_analytic.hpp>
#include <capillary/laws/willett_rupture.hpp>

#include "dem/support.hpp"
#include "support/approx.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

namespace bridges_test {  // one namespace per file: tests/CMakeLists.txt builds each target as one unit

using capillary::dem::contact_params;
using capillary::dem::liquid_params;
using capillary::dem::run_params;
using capillary::dem::wall;
using sys_d = capillary::dem::system<double>;
using vec = sys_d::vec;

namespace {
constexpr double pi = capillary::constants<double>::pi;
constexpr double R = 1.0e-3;
// Very dense spheres (1e9 kg/m^3): the bridge force (1e-4 N) does not move them visibly,
// so the gap is set by the prescribed velocity. dt stays far below the critical step.
constexpr double heavy = 1.0e9;
constexpr double gamma_w = 0.072, w = 0.01, rho_s_ref = 2500.0;

/// Liquid per particle: (4/3) pi r^3 (rho_s/rho_w) w (Eq. 6 corrected, docs/theory.md E2); rho_s is set
/// explicitly (liquid_params::rho_s) because the test particles are artificially heavy.
double Vi(double r) { return 4.0 / 3.0 * pi * r * r * r * rho_s_ref / 1000.0 * w; }

/// Toroidal law (Eqs. 3-4, docs/theory.md section 1), written out independently of laws::toroidal:
/// F = 2 pi Rh gamma (1 - h_e / sqrt(h_e^2 + 2V/(pi Rh))), h_e = max(h, 0.1 Rh).
double toroidal_F(double Rh, double h, double V) {
  const double he = std::max(h, 0.1 * Rh);
  return 2 * pi * Rh * gamma_w * (1 - he / std::sqrt(he * he + 2 * V / (pi * Rh)));
}

liquid_params wet() {
  liquid_params l;
  l.w = w;
  l.surface_tension = gamma_w;
  l.rho_s = rho_s_ref;
  return l;
}
run_params no_gravity() {
  run_params r;
  r.dt = 1e-5;
  r.gz = 0;
  return r;
}
}  // namespace

TEST_CASE("a bridge forms at contact, holds to the rupture distance, then is gone", "[dem][bridge]") {
  sys_d s(contact_params{}, wet(), no_gravity());
  // particle 0 fixed-ish, particle 1 pulled away at 1 mm/s after touching
  const double v = 1e-3;
  s.add_particle(vec(0, 0, 0), R, heavy);
  s.add_particle(vec(2 * R - 1e-7, 0, 0), R, heavy, vec(v, 0, 0));
  // both carry V_i; one bridge each, N = 1: V = 2 V_i (Eq. 5)
  const double V = 2 * Vi(R);
  const double Lr = std::cbrt(V);  // Eq. 7 with theta = 0
  s.step();
  REQUIRE(s.bridges() == 1);
  CHECK_THAT(s.liquid_in_bridges(), test::within_rel(V, 1e-12));
  // step through the stretch; compare the force on particle 0 (+x: pulled towards 1)
  int compared = 0;
  bool ruptured = false;
  for (int k = 0; k < 100000 && !ruptured; ++k) {
    s.step();
    const double h = s.position_of(1)[0] - s.position_of(0)[0] - 2 * R;
    if (h > 0 && h <= Lr * (1 - 1e-6)) {
      REQUIRE(s.bridges() == 1);
      // R = 2 r r/(r + r) = r for equal spheres
      CHECK_THAT(s.force(0)[0], test::within_rel(toroidal_F(R, h, V), 1e-9));
      ++compared;
    }
    if (h > Lr * (1 + 1e-6)) {
      ruptured = true;
      CHECK(s.bridges() == 0);
      CHECK(s.force(0)[0] == 0.0);
      CHECK(s.liquid_in_bridges() == 0.0);
    }
  }
  CHECK(ruptured);
  CHECK(compared > 100);
  // Hysteresis: coming back to h = Lr / 2 without touching gives no bridge
  s.set_velocity(1, vec(-v, 0, 0));
  for (int k = 0; k < 100000; ++k) {
    s.step();
    const double h = s.position_of(1)[0] - s.position_of(0)[0] - 2 * R;
    if (h < 0.5 * Lr) break;
  }
  CHECK(s.bridges() == 0);
  CHECK(s.force(0)[0] == 0.0);
}

// The wet list (system::build_list): the cell search reaches the largest rupture distance, but
// only the pairs within r_i + r_j + skin and the bridged ones are kept. A bridge stretched
// beyond the skin survives a rebuild and keeps its force; a pair that never touched, with a gap
// between the skin and the rupture distance, is not in the list (it could not touch before the
// next rebuild, and a bridge forms only at contact).
TEST_CASE("a wet list keeps the pairs within the skin and every bridged pair", "[dem][bridge][list]") {
  run_params rp = no_gravity();
  rp.skin = 0.3e-3;  // below L_r = 0.59 mm, so that a rebuild happens with the bridge beyond it
  sys_d s(contact_params{}, wet(), rp);
  const double v = 1e-3;
  s.add_particle(vec(0, 0, 0), R, heavy);
  s.add_particle(vec(2 * R - 1e-7, 0, 0), R, heavy, vec(v, 0, 0));
  // a pair far away, at rest, gap 0.4 mm: inside skin + L_r, outside the skin, never touched
  s.add_particle(vec(0.1, 0, 0), R, heavy);
  s.add_particle(vec(0.1 + 2 * R + 0.4e-3, 0, 0), R, heavy);
  const double V = 2 * Vi(R), Lr = std::cbrt(V);
  REQUIRE(Lr > rp.skin);
  s.prepare();
  CHECK(s.pairs() == 1);  // the touching pair only
  s.step();
  REQUIRE(s.bridges() == 1);
  bool checked = false;
  for (int k = 0; k < 100000 && !checked; ++k) {
    const std::uint64_t before = s.rebuilds();
    s.step();
    const double h = s.position_of(1)[0] - s.position_of(0)[0] - 2 * R;
    if (s.rebuilds() > before && h > rp.skin) {
      REQUIRE(h < Lr);
      CHECK(s.pairs() == 1);  // the stretched bridge, not the far pair
      CHECK(s.bridges() == 1);
      CHECK_THAT(s.force(0)[0], test::within_rel(toroidal_F(R, h, V), 1e-9));
      checked = true;
    }
  }
  CHECK(checked);
}

TEST_CASE("bridge volume is partitioned by the previous step's bridge counts", "[dem][bridge][liquid]") {
  // Chain A - B - C touching: N_A = N_C = 1, N_B = 2 once the bridges exist. No dashpots,
  // so that the dry twin below has the same contact forces to ~1e-8 (relative).
  contact_params c;
  c.dp_nratio = 0;
  c.dp_sratio = 0;
  sys_d s(c, wet(), no_gravity());
  s.add_particle(vec(-2 * R + 1e-7, 0, 0), R, heavy);
  s.add_particle(vec(0, 0, 0), R, heavy);
  s.add_particle(vec(2 * R - 1e-7, 0, 0), R, heavy);
  const double v = Vi(R);
  // First evaluation (setup force in prepare()): no bridge existed, N = max(0, 1) = 1:
  // each bridge V_i/1 + V_j/1 = 2 v.
  s.prepare();
  REQUIRE(s.bridges() == 2);
  CHECK_THAT(s.liquid_in_bridges(), test::within_rel(4 * v, 1e-12));
  CHECK(s.bridge_counts()[1] == 2);
  // Next step uses N_B = 2: V_AB = v/1 + v/2 = 1.5 v, total 3 v (Eq. 5; more than the 3 v
  // carried? No: exactly the liquid of A, B, C here; in general not conserved).
  s.step();
  CHECK_THAT(s.liquid_in_bridges(), test::within_rel(3 * v, 1e-12));
  CHECK_THAT(s.total_liquid(), test::within_rel(3 * v, 1e-12));
  // the force on A uses V = 1.5 v (h < 0: plateau at h_e = 0.1 R)
  const double h = s.position_of(1)[0] - s.position_of(0)[0] - 2 * R;
  REQUIRE(h < 0);
  // contact (repulsive, along -x on A) + capillary (+x on A): isolate the capillary part by
  // comparing with the same configuration dry.
  sys_d d(c, liquid_params{}, no_gravity());
  d.add_particle(vec(-2 * R + 1e-7, 0, 0), R, heavy);
  d.add_particle(vec(0, 0, 0), R, heavy);
  d.add_particle(vec(2 * R - 1e-7, 0, 0), R, heavy);
  d.prepare();
  d.step();
  // 1e-6: the capillary pull moves the (heavy) spheres by ~1e-14 m in one step, which changes
  // the contact force by kn * 1e-14 ~ 1e-11 N against a capillary force of 4e-4 N.
  CHECK_THAT(s.force(0)[0] - d.force(0)[0], test::within_rel(toroidal_F(R, h, 1.5 * v), 1e-6));
}

TEST_CASE("particle-wall bridges: the wall carries no liquid", "[dem][bridge][wall]") {
  // A sphere touching the floor and one sphere above it: N = 2 for the lower one.
  sys_d s(contact_params{}, wet(), no_gravity());
  s.add_wall(wall<double>::floor(0.0));
  const double vup = 1e-3;
  s.add_particle(vec(0, 0, R - 1e-7), R, heavy, vec(0, 0, vup));
  s.prepare();
  REQUIRE(s.wall_bridges() == 1);
  CHECK(s.wall_bridge(0, 0));
  const double v = Vi(R);
  CHECK_THAT(s.liquid_in_bridges(), test::within_rel(v, 1e-12));  // V = V_i / N_i, N_i = 1
  // lift it off: the force follows the wall form of the law ("harmonic" reading: R = 2 r)
  const double Lr = std::cbrt(v);
  bool ruptured = false;
  int compared = 0;
  for (int k = 0; k < 100000 && !ruptured; ++k) {
    s.step();
    const double h = s.position_of(0)[2] - R;
    if (h > 0 && h < Lr * (1 - 1e-6)) {
      REQUIRE(s.wall_bridges() == 1);
      CHECK_THAT(-s.force(2)[0], test::within_rel(toroidal_F(2 * R, h, v), 1e-9));
      ++compared;
    }
    if (h > Lr * (1 + 1e-6)) {
      ruptured = true;
      CHECK(s.wall_bridges() == 0);
      CHECK(s.force(2)[0] == 0.0);
    }
  }
  CHECK(ruptured);
  CHECK(compared > 100);

  // With a second sphere bridged on top, N = 2 and the wall bridge holds V_i / 2
  sys_d t(contact_params{}, wet(), no_gravity());
  t.add_wall(wall<double>::floor(0.0));
  t.add_particle(vec(0, 0, R - 1e-7), R, heavy);
  t.add_particle(vec(0, 0, 3 * R - 3e-7), R, heavy);
  t.prepare();
  t.step();
  // bridges: wall-0 V_0/2, 0-1 V_0/2 + V_1/1
  REQUIRE(t.wall_bridges() == 1);
  REQUIRE(t.bridges() == 1);
  CHECK_THAT(t.liquid_in_bridges(), test::within_rel(0.5 * v + 1.5 * v, 1e-12));
}

TEST_CASE("a dry run has no bridges; switching the liquid on forms them at contacts", "[dem][bridge]") {
  sys_d s(contact_params{}, liquid_params{}, run_params{});
  s.add_wall(wall<double>::floor(0.0));
  demtest::lattice_in_cylinder(s, 60, 1.0e-3, 1.25e-3, 5e-3, 0.0, 3);
  s.run(5000);
  CHECK(s.bridges() == 0);
  CHECK(s.contacts() > 30);
  const std::size_t contacts = s.contacts();
  s.set_liquid(wet());
  s.step();
  // every touching pair got a bridge (near-contacts did not: "form on contact")
  CHECK(s.bridges() >= contacts - 2);
  CHECK(s.bridges() <= s.pairs());
  CHECK(s.wall_bridges() > 0);
  CHECK(s.liquid_in_bridges() > 0);
}

// The neighbour list keeps every pair within the largest rupture distance of max_rupture_distance().
// Willett's criterion (Eq. 15, S_c = (1 + theta/2)(V^(1/3) + 0.1 V^(2/3) / R)) falls with the
// pair radius, so in a polydisperse packing the small pairs reach furthest; the bound is checked
// here against the criterion evaluated independently for every pair of radii with the most
// liquid (twice the largest particle's Eq. 6 share, N = 1 on both sides).
TEST_CASE("max_rupture_distance bounds every pair's rupture distance, for a criterion that falls with R",
          "[dem][bridge][list]") {
  using capillary::laws::willett_analytic;
  using capillary::laws::willett_rupture;
  liquid_params l;
  l.w = 0.01;
  l.contact_angle = 0.3;
  capillary::dem::system<double, willett_analytic, willett_rupture> s(contact_params{}, l, run_params{});
  const double radii[] = {0.5e-3, 1.0e-3, 2.0e-3};
  for (int k = 0; k < 3; ++k) s.add_particle(vec(0.01 * k, 0.0, 0.0), radii[k], 2500.0);
  using raw = capillary::raw<double>;
  const double v_max = 2.0 * capillary::liquid_per_particle<raw>(2.0e-3, 0.01, 2500.0, 1000.0);
  const capillary::fluid<raw> f{l.surface_tension, l.contact_angle};
  double worst = 0;
  for (double a : radii)
    for (double b : radii)
      worst = std::max(worst, willett_rupture{}.distance<raw>(capillary::pair_geometry<raw>::spheres(a, b, 0.0), f, v_max));
  // the smallest pair reaches furthest: a bound taken at the largest radius would miss it
  CHECK(worst > willett_rupture{}.distance<raw>(capillary::pair_geometry<raw>::spheres(2.0e-3, 2.0e-3, 0.0), f, v_max));
  CHECK(s.max_rupture_distance() >= worst);
  CHECK(s.max_rupture_distance() <= worst * (1 + 1e-15));
}

}  // namespace bridges_test
