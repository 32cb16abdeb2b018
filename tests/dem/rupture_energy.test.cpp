// SPDX-License-Identifier: MIT
// The energy dissipated by bridge ruptures in capillary::dem::system (system::rupture_energy(),
// ruptures(); docs/dem-model.md, "Energy dissipated by ruptures"): a bridge formed at contact
// and stretched to rupture logs W(0) = integral_0^{L_r} F(h, V) dh at its volume at rupture,
// with the law bound to the fluid the rupture criterion reads (the receding angle with
// hysteresis), for sphere-sphere and sphere-wall bridges and both liquid models. The expected
// value is an independent composite trapezoid integration of the law's force (not
// bridge_energy.hpp, which the engine calls). Then: the same bits for 1 and 2 threads on a
// flowing wet packing, and an interrupted run resumed from serialize() continues the total
// bitwise.
#include <capillary/dem/bridge_list.hpp>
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

namespace rupture_energy_test {  // one namespace per file: tests/CMakeLists.txt builds each target as one unit

using capillary::dem::contact_params;
using capillary::dem::liquid_params;
using capillary::dem::run_params;
using capillary::dem::wall;
using sys_t = capillary::dem::system<double>;
using vec = sys_t::vec;
using G = capillary::pair_geometry<capillary::raw<double>>;

namespace {

constexpr double pi = 3.14159265358979323846;
constexpr double r = 1.0e-3, rho = 2500.0;  // the paper's beads
constexpr double deg = pi / 180;

liquid_params water(double theta_a, double theta_r = liquid_params::same_angle) {
  liquid_params l;
  l.w = 0.01;
  l.contact_angle = theta_a;
  l.receding_contact_angle = theta_r;
  return l;
}

run_params no_gravity() {
  run_params run;
  run.dt = 2e-7;  // well below the critical step of the beads (~1e-6 s)
  run.gz = 0;
  return run;
}

/// The composite trapezoid rule for the toroidal force (fluid gamma, theta) over [0, L] with
/// n intervals. Its error is -(L^3 / 12 n^2) F'' on a smooth stretch, and the force has kinks
/// only at the Eq. 4 clamp (lambda R*): n = 200000 gives a relative error far below 1e-9
/// (|F''| L^2 / F = O(10) for this law, so (1/12) 10 / 4e10 ~ 2e-11, and a kink costs
/// O(h^2 |jump of F'|) ~ 1e-11 relative).
double trapezoid(const G& g0, double gamma, double theta, double V, double L, int n = 200000) {
  const capillary::laws::toroidal law{};
  const capillary::fluid<capillary::raw<double>> f{gamma, theta};
  auto F = [&](double h) {
    G g = g0;
    g.separation = h;
    return law.force(g, f, V);
  };
  const double dh = L / n;
  double s = 0.5 * (F(0) + F(L));
  for (int k = 1; k < n; ++k) s += F(k * dh);
  return s * dh;
}

/// Steps s until its one bridge (pair or wall) ruptures; returns the bridge's volume of the
/// last step it existed (the volume at rupture: the Eq. 5 shares do not change in between,
/// each bead having this one bridge; the conserved model keeps its volume).
double run_to_rupture(sys_t& s, int max_steps = 200000) {
  s.prepare();
  double V = 0;
  for (int k = 0; k < max_steps; ++k) {
    const auto b = capillary::dem::bridge_list(s);
    if (!b.empty()) V = b.front().volume;
    if (b.empty() && s.steps() > 0 && s.ruptures() > 0) return V;
    s.step();
  }
  FAIL("no rupture within " << max_steps << " steps");
  return V;
}

/// Two beads touching (gap 0: the bridge forms at the first force pass), bead 2 moving
/// away along +x at 1 m/s: far more than the bridge's energy (~1e-7 J against 5e-6 J of
/// relative kinetic energy), so the pair separates to rupture.
sys_t pulled_pair(const liquid_params& l) {
  sys_t s(contact_params{}, l, no_gravity());
  s.add_particle(vec(0, 0, 0), r, rho);
  s.add_particle(vec(2 * r, 0, 0), r, rho, vec(1.0, 0, 0));
  return s;
}

/// The expected log of one rupture of a bridge of volume V in geometry g0 (at contact): the
/// trapezoid over [0, L_r], L_r = Lian's distance at V with the angle theta_r.
double expected(const G& g0, const liquid_params& l, double V) {
  const double theta_r = capillary::dem::receding_angle(l);
  const capillary::fluid<capillary::raw<double>> f{l.surface_tension, theta_r};
  const double L = capillary::laws::lian_rupture{}.distance(g0, f, V);
  return trapezoid(g0, l.surface_tension, theta_r, V, L);
}

void check_one_rupture(sys_t& s, const G& g0) {
  CHECK(s.rupture_energy() == 0.0);
  const double V = run_to_rupture(s);
  REQUIRE(V > 0);
  REQUIRE(s.ruptures() == 1);
  const double E = expected(g0, s.liquid(), V);
  const double rel_ppb = 1e9 * std::abs(s.rupture_energy() - E) / E;  // parts per 1e9
  CAPTURE(V, E, s.rupture_energy(), rel_ppb);
  // the trapezoid's error (above: ~2e-11; seen 3e-12 to 6e-12) and the engine's closed form
  // (round-off): 1e-9 relative
  CHECK(std::abs(s.rupture_energy() - E) <= 1e-9 * E);
  // and the bridge is gone for good: nothing more is logged while the beads fly apart
  const double logged = s.rupture_energy();
  s.run(200);
  CHECK(s.ruptures() == 1);
  CHECK(s.rupture_energy() == logged);
}

}  // namespace

TEST_CASE("a pair pulled apart once logs the bridge energy from contact to rupture", "[dem][energy][rupture]") {
  sys_t s = pulled_pair(water(20 * deg));
  check_one_rupture(s, G::spheres(r, r, 0.0));
}

TEST_CASE("with hysteresis the rupture energy uses the receding angle", "[dem][energy][rupture]") {
  // theta_a = 60 deg, theta_r = 20 deg (theta_r <= theta_a): the criterion and the stretched
  // bridge's force use theta_r. The advancing angle halves the force (cos 60 / cos 20 = 0.53)
  // and lengthens L_r = (1 + theta/2) V^(1/3) by 30 %: its energy differs by far more than the
  // tolerance (the mutation check in docs/dem-model.md)
  sys_t s = pulled_pair(water(60 * deg, 20 * deg));
  check_one_rupture(s, G::spheres(r, r, 0.0));
}

TEST_CASE("the conserved liquid model logs its ruptures alike", "[dem][energy][rupture]") {
  liquid_params l = water(20 * deg);
  l.model = capillary::dem::liquid_model::conserved;
  sys_t s = pulled_pair(l);
  check_one_rupture(s, G::spheres(r, r, 0.0));
}

TEST_CASE("a wall bridge's rupture is logged with the sphere-wall geometry", "[dem][energy][rupture]") {
  sys_t s(contact_params{}, water(20 * deg), no_gravity());
  s.add_wall(wall<double>::floor(0.0));
  s.add_particle(vec(0, 0, r), r, rho, vec(0, 0, 1.0));  // touching the floor, leaving it
  check_one_rupture(s, G::sphere_wall(r, 0.0));
}

TEST_CASE("a wall bridge dropped before its rupture distance logs the work it had left", "[dem][energy][rupture]") {
  // A bead bridged to the inside of a cylinder (radius 8 mm) at gap h0 = 20 um < L_r, at rest,
  // no gravity; the cylinder's bottom edge is then moved above it, so that the bead leaves the
  // wall's extent and the bridge is dropped at the next force pass (as under the lifted
  // cylinder's rim). Expected: the trapezoid of the force from the gap at that pass to L_r.
  const double Rc = 8e-3, h0 = 20e-6;
  sys_t s(contact_params{}, water(20 * deg), no_gravity());
  s.add_wall(wall<double>::cylinder(0.0, 0.0, Rc, 0.0, 0.1));
  s.add_particle(vec(Rc - r, 0, 0.05), r, rho);  // touching: the bridge forms
  s.prepare();
  REQUIRE(s.wall_bridges() == 1);
  s.set_position(0, vec(Rc - r - h0, 0, 0.05));
  s.step();
  REQUIRE(s.wall_bridges() == 1);  // still bridged at h0 < L_r
  const double V = capillary::dem::bridge_list(s).front().volume;
  s.walls()[0].z_bottom = 0.06;
  s.step();
  CHECK(s.wall_bridges() == 0);
  CHECK(s.drops() == 1);
  CHECK(s.ruptures() == 0);
  CHECK(s.rupture_energy() == 0.0);
  // the gap at the pass that dropped it: the bead's position after the step (velocity Verlet
  // evaluates the forces after the drift); it moved by (F/m) dt^2 ~ 1e-12 m from h0
  const double h = Rc - s.position(0)[0] - r;
  REQUIRE(std::abs(h - h0) < 1e-9);
  const G g0 = G::sphere_wall(r, 0.0);
  const capillary::fluid<capillary::raw<double>> f{0.072, 20 * deg};
  const double L = capillary::laws::lian_rupture{}.distance(g0, f, V);
  REQUIRE(h < 0.5 * L);
  const double E = trapezoid(g0, 0.072, 20 * deg, V, L) - trapezoid(g0, 0.072, 20 * deg, V, h, 20000);
  CAPTURE(V, h, L, E, s.dropped_energy());
  CHECK(std::abs(s.dropped_energy() - E) <= 1e-9 * E);
  // nothing more is logged
  s.run(100);
  CHECK(s.drops() == 1);

  // A wall switched off (the cylinder removed) drops its bridges too, at gap <= 0 the whole W(0).
  sys_t t(contact_params{}, water(20 * deg), no_gravity());
  t.add_wall(wall<double>::floor(0.0));
  t.add_particle(vec(0, 0, r), r, rho);
  t.prepare();
  REQUIRE(t.wall_bridges() == 1);
  const double V0 = capillary::dem::bridge_list(t).front().volume;
  t.walls()[0].active = false;
  t.step();
  CHECK(t.wall_bridges() == 0);
  CHECK(t.drops() == 1);
  const double E0 = expected(G::sphere_wall(r, 0.0), t.liquid(), V0);
  CHECK(std::abs(t.dropped_energy() - E0) <= 1e-9 * E0);
}

namespace {
/// A wet packing poured onto a floor inside a lifted cylinder: contacts, bridges forming and
/// rupturing from the first steps.
sys_t flowing(int n = 300) {
  liquid_params l = water(20 * deg);
  sys_t s(contact_params{}, l, run_params{});
  s.add_wall(wall<double>::floor(0.0));
  s.add_wall(wall<double>::cylinder(0.0, 0.0, 8e-3, 0.0, 0.1));
  s.walls()[1].vz = 0.02;
  demtest::lattice_in_cylinder(s, n, 1.0e-3, 1.25e-3, 8e-3, 0.2, 7, 2500.0, 1.96);
  return s;
}
bool bits_equal(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }
}  // namespace

TEST_CASE("the rupture energy is bitwise the same for 1 and 2 threads", "[dem][energy][rupture][determinism]") {
#if defined(_OPENMP)
  const int saved = omp_get_max_threads();
  omp_set_num_threads(1);
  sys_t a = flowing();
  a.run(1500);
  omp_set_num_threads(2);
  sys_t b = flowing();
  b.run(1500);
  omp_set_num_threads(saved);
  CAPTURE(a.ruptures(), a.rupture_energy(), b.rupture_energy());
  REQUIRE(a.ruptures() > 10);  // the test sees many ruptures, some in each chunk
  CHECK(a.ruptures() == b.ruptures());
  CHECK(bits_equal(a.rupture_energy(), b.rupture_energy()));
  CHECK(a.drops() == b.drops());
  CHECK(bits_equal(a.dropped_energy(), b.dropped_energy()));
#else
  SUCCEED("built without OpenMP: one thread only");
#endif
}

TEST_CASE("the rupture energy survives serialize() and deserialize() bitwise", "[dem][energy][rupture][checkpoint]") {
  sys_t a = flowing();
  a.run(1500);
  sys_t b = flowing();
  b.run(700);
  REQUIRE(b.ruptures() > 0);  // the checkpoint holds a nonzero total
  std::stringstream blob;
  b.serialize(blob);
  sys_t c;
  c.deserialize(blob);
  CHECK(c.ruptures() == b.ruptures());
  CHECK(bits_equal(c.rupture_energy(), b.rupture_energy()));
  c.run(800);
  CAPTURE(a.ruptures(), c.ruptures(), a.rupture_energy(), c.rupture_energy());
  REQUIRE(a.ruptures() > b.ruptures());  // ruptures after the resume too
  CHECK(a.ruptures() == c.ruptures());
  CHECK(bits_equal(a.rupture_energy(), c.rupture_energy()));
  CHECK(a.drops() == c.drops());
  CHECK(bits_equal(a.dropped_energy(), c.dropped_energy()));
}

}  // namespace rupture_energy_test
