// SPDX-License-Identifier: MIT
// The conserved-liquid model (liquid_model::conserved, docs/liquid-migration.md): the rules F
// (formation draws), R (rupture returns), W (walls) and M (removal) on two- and three-particle
// cases computed by hand; total liquid conserved to round-off over a long flowing run with
// hundreds of formations and ruptures, with liquid migrating between particles; the same bits
// for 1 and 2 threads; a resumed run equals the uninterrupted one.
#include <capillary/constants.hpp>
#include <capillary/dem/bridge_list.hpp>
#include <capillary/dem/system.hpp>

#include "dem/support.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <numeric>
#include <random>
#include <sstream>
#include <vector>

#if defined(_OPENMP)
#  include <omp.h>
#endif

namespace liquid_conserved_test {  // one namespace per file: tests/CMakeLists.txt builds each target as one unit

using capillary::dem::contact_params;
using capillary::dem::liquid_model;
using capillary::dem::liquid_params;
using capillary::dem::run_params;
using capillary::dem::wall;
using sys_t = capillary::dem::system<double>;
using vec = sys_t::vec;

namespace {

constexpr double pi = capillary::constants<double>::pi;
constexpr double w = 0.01, rho_s = 2500.0, rho_w = 1000.0;

/// Eq. 6 (corrected) by hand: V = (4/3) pi r^3 (rho_s / rho_w) w.
double eq6(double r) { return 4.0 / 3.0 * pi * r * r * r * rho_s / rho_w * w; }

liquid_params conserved(double f_max = 0.25, double f_min = 0.01) {
  liquid_params l;
  l.w = w;
  l.model = liquid_model::conserved;
  l.bridge_max_fraction = f_max;
  l.bridge_min_fraction = f_min;
  return l;
}

run_params no_gravity() {
  run_params r;
  r.gz = 0;
  return r;
}

/// The bridge volumes of `s` (pairs in list order, then walls).
std::vector<double> volumes(const sys_t& s) {
  std::vector<double> v;
  for (const auto& b : capillary::dem::bridge_list(s)) v.push_back(b.volume);
  return v;
}

/// The heap of the determinism tests (400 beads in a lifted cylinder), with the conserved model.
sys_t heap(int n = 400) {
  sys_t s(contact_params{}, conserved(), run_params{});
  s.add_wall(wall<double>::floor(0.0));
  s.add_wall(wall<double>::cylinder(0.0, 0.0, 8e-3, 0.0, 0.1));
  s.walls()[1].vz = 0.02;
  demtest::lattice_in_cylinder(s, n, 1.0e-3, 1.25e-3, 8e-3, 0.05, 42, rho_s, 1.96);
  return s;
}

/// One OpenMP thread for a test's lifetime: the long runs below test the liquid, not the
/// threads (the thread test is separate), and a team of two spin-waits badly on a loaded
/// machine.
struct one_thread {
#if defined(_OPENMP)
  int saved = omp_get_max_threads();
  one_thread() { omp_set_num_threads(1); }
  ~one_thread() { omp_set_num_threads(saved); }
#else
  one_thread() noexcept {}  // user-provided: no unused-variable warning
#endif
};

bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

bool same_state(const sys_t& a, const sys_t& b) {
  for (int d = 0; d < 3; ++d)
    if (!same_bits(a.position(d), b.position(d)) || !same_bits(a.velocity(d), b.velocity(d)) ||
        !same_bits(a.force(d), b.force(d)))
      return false;
  return same_bits(a.free_liquid_volume(), b.free_liquid_volume()) && same_bits(volumes(a), volumes(b)) &&
         a.bridge_formations() == b.bridge_formations() && a.bridge_ruptures() == b.bridge_ruptures() &&
         a.steps() == b.steps();
}

}  // namespace

TEST_CASE("conserved liquid: a bridge draws by rule F and returns by rule R (two particles, by hand)",
          "[dem][liquid][conserved]") {
  const double ra = 1.0e-3, rb = 1.2e-3;
  sys_t s(contact_params{}, conserved(), no_gravity());
  // touching (overlap 0.1 um), b moving away at 0.5 m/s: the bridge forms at the set-up pass,
  // stretches and ruptures
  s.add_particle(vec(0, 0, 0), ra, rho_s);
  s.add_particle(vec(ra + rb - 1e-7, 0, 0), rb, rho_s, vec(0.5, 0, 0));
  s.prepare();
  const double va = eq6(ra), vb = eq6(rb);
  REQUIRE(s.bridges() == 1);
  CHECK(s.initial_liquid() == Approx(va + vb).epsilon(1e-14));
  // rule F: offers F_a = V_a, F_b = V_b (k = 1 each), their sum above V_max = 0.25 (V_a + V_b):
  // the bridge holds V_max, each particle gives in proportion to its offer, i.e. 0.25 of its own
  const double vmax = 0.25 * (va + vb);
  CHECK(volumes(s)[0] == Approx(vmax).epsilon(1e-14));
  CHECK(s.free_liquid_volume()[0] == Approx(0.75 * va).epsilon(1e-14));
  CHECK(s.free_liquid_volume()[1] == Approx(0.75 * vb).epsilon(1e-14));
  CHECK(s.bridge_formations() == 1);
  // rule R: at rupture a gets V r_a / (r_a + r_b), b the rest
  for (int k = 0; k < 2000 && s.bridges() == 1; ++k) s.step();
  REQUIRE(s.bridges() == 0);
  CHECK(s.bridge_ruptures() == 1);
  CHECK(s.free_liquid_volume()[0] == Approx(0.75 * va + vmax * ra / (ra + rb)).epsilon(1e-14));
  CHECK(s.free_liquid_volume()[1] == Approx(0.75 * vb + vmax * rb / (ra + rb)).epsilon(1e-14));
  CHECK(s.liquid_in_bridges() == 0);
  CHECK(std::abs(s.total_liquid() - (va + vb)) <= 1e-15 * (va + vb));
}

TEST_CASE("conserved liquid: two bridges forming at one particle in one step share its offer",
          "[dem][liquid][conserved]") {
  // a - b - c in a row, b touching both at the set-up pass: k_b = 2, offer_b = F_b / 2; no cap
  // (f_max = 1): bridge ab = F_a + F_b / 2, bridge bc = F_b / 2 + F_c, and every particle is dry
  const double r = 1.0e-3;
  sys_t s(contact_params{}, conserved(1.0, 0.0), no_gravity());
  s.add_particle(vec(-2 * r + 1e-7, 0, 0), r, rho_s);
  s.add_particle(vec(0, 0, 0), r, rho_s);
  s.add_particle(vec(2 * r - 1e-7, 0, 0), r, rho_s);
  s.prepare();
  REQUIRE(s.bridges() == 2);
  const double v = eq6(r);
  const std::vector<double> got = volumes(s);
  CHECK(got[0] == Approx(1.5 * v).epsilon(1e-14));
  CHECK(got[1] == Approx(1.5 * v).epsilon(1e-14));
  for (int i = 0; i < 3; ++i) CHECK(std::abs(s.free_liquid_volume()[std::size_t(i)]) <= 1e-15 * v);
  CHECK(s.bridge_formations() == 2);
}

TEST_CASE("conserved liquid: no bridge without liquid, none below V_min", "[dem][liquid][conserved]") {
  const double r = 1.0e-3, v = eq6(r);
  for (const double f_a : {0.0, 0.01}) {
    CAPTURE(f_a);
    // f_min = 0.01: V_min = 0.01 (V_a + V_b) = 0.02 v; a pair offering 0.01 v in all stays apart
    sys_t s(contact_params{}, conserved(0.25, 0.01), no_gravity());
    s.add_particle(vec(0, 0, 0), r, rho_s);
    s.add_particle(vec(2 * r - 1e-7, 0, 0), r, rho_s);
    s.add_particle(vec(0, 5 * r, 0), r, rho_s);  // far away, keeps the rest of the liquid
    s.prepare();
    REQUIRE(s.bridges() == 1);
    // dry a and b by hand, then separate them and let them touch again
    s.set_free_liquid(0, f_a * v);
    s.set_free_liquid(1, 0.0);
    s.set_velocity(1, vec(0.5, 0, 0));
    for (int k = 0; k < 2000 && s.bridges() == 1; ++k) s.step();
    REQUIRE(s.bridges() == 0);  // ruptured: each got half the bridge back
    s.set_free_liquid(0, f_a * v);
    s.set_free_liquid(1, 0.0);
    s.set_velocity(1, vec(-0.5, 0, 0));
    for (int k = 0; k < 2000 && s.contacts() == 0; ++k) s.step();
    REQUIRE(s.contacts() == 1);
    CHECK(s.bridges() == 0);  // V = f_a v < V_min, or 0
    CHECK(s.free_liquid_volume()[0] == f_a * v);  // nothing drawn
    CHECK(std::abs(s.total_liquid() - s.initial_liquid()) <= 1e-15 * s.initial_liquid());
  }
}

TEST_CASE("conserved liquid: a wall bridge draws from its particle only and returns all to it (rule W)",
          "[dem][liquid][conserved]") {
  const double r = 1.0e-3, v = eq6(r);
  sys_t s(contact_params{}, conserved(), no_gravity());
  s.add_wall(wall<double>::floor(0.0));
  s.add_particle(vec(0, 0, r - 1e-7), r, rho_s, vec(0, 0, 0.5));
  s.prepare();
  REQUIRE(s.wall_bridges() == 1);
  // offer F = v, V_max = 0.25 v: the bridge holds 0.25 v, all from the particle
  CHECK(volumes(s)[0] == Approx(0.25 * v).epsilon(1e-14));
  CHECK(s.free_liquid_volume()[0] == Approx(0.75 * v).epsilon(1e-14));
  for (int k = 0; k < 2000 && s.wall_bridges() == 1; ++k) s.step();
  REQUIRE(s.wall_bridges() == 0);
  CHECK(s.free_liquid_volume()[0] == Approx(v).epsilon(1e-14));
  CHECK(s.bridge_ruptures() == 1);
}

TEST_CASE("conserved liquid: removed particles take their free liquid and their share of their bridges (rule M)",
          "[dem][liquid][conserved]") {
  const double r = 1.0e-3, v = eq6(r);
  sys_t s(contact_params{}, conserved(), no_gravity());
  s.add_particle(vec(0, 0, 0), r, rho_s);
  s.add_particle(vec(2 * r - 1e-7, 0, 0), r, rho_s);
  s.prepare();
  REQUIRE(s.bridges() == 1);  // 0.25 v from each: 0.5 v in the bridge, 0.75 v free on each
  s.remove_particles({1, 0});
  // the kept particle gets half the bridge (rule R); the removed one takes 0.75 v + 0.25 v
  CHECK(s.free_liquid_volume()[0] == Approx(v).epsilon(1e-14));
  CHECK(s.liquid_removed() == Approx(v).epsilon(1e-14));
  CHECK(s.total_liquid() + s.liquid_removed() == Approx(s.initial_liquid()).epsilon(1e-15));
}

TEST_CASE("conserved liquid: the total is conserved over a long flowing run, and liquid migrates",
          "[dem][liquid][conserved]") {
  // 400 beads collapse from the lifted cylinder: hundreds of formations and ruptures. Bound:
  // each of the N formations or ruptures changes the sums by a few roundings of its volume
  // (<= 0.25 (V_i + V_j)), and the two totals are sums of ~n terms each rounded once, so
  // |total - initial| <= (4 N + 2 n) eps V_total; with N < 10^5 that is < 1e-10 V_total. We ask
  // for 1e-12, a bound the exact bookkeeping meets with room (measured: ~1e-15).
  const one_thread serial;
  sys_t s = heap();
  s.walls()[1].vz = 0.2;  // lifted fast: the column collapses within the run
  s.prepare();
  const double initial = s.initial_liquid();
  std::vector<double> eq6_start;  // each bead's Eq. 6 liquid, what it was loaded with
  for (const double r : s.radius()) eq6_start.push_back(eq6(r));
  CHECK(initial == Approx(std::accumulate(eq6_start.begin(), eq6_start.end(), 0.0)).epsilon(1e-14));
  double worst = 0;
  for (int k = 0; k < 100; ++k) {
    s.run(100);
    worst = std::max(worst, std::abs(s.total_liquid() - initial) / initial);
  }
  CAPTURE(s.bridge_formations(), s.bridge_ruptures(), worst * 1e16, s.free_liquid() / initial);
  CHECK(s.bridge_formations() > 1000);
  CHECK(s.bridge_ruptures() > 300);
  CHECK(worst <= 1e-12);
  CHECK(s.liquid_removed() == 0);
  // migration: a particle's liquid (free + half of its bridges) departs from its own Eq. 6
  // liquid; some gained, some lost more than 20 %
  std::vector<double> content = s.free_liquid_volume();
  for (const auto& b : capillary::dem::bridge_list(s)) {
    content[b.i] += b.wall ? b.volume : 0.5 * b.volume;
    if (!b.wall) content[b.j] += 0.5 * b.volume;
  }
  int gained = 0, lost = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    gained += content[i] > 1.2 * eq6_start[i];
    lost += content[i] < 0.8 * eq6_start[i];
  }
  CAPTURE(gained, lost);
  CHECK(gained > 10);
  CHECK(lost > 10);
  for (const double f : s.free_liquid_volume()) CHECK(f >= -1e-15 * initial);
}

TEST_CASE("conserved liquid: the same bits for 1 and 2 threads", "[dem][liquid][conserved][determinism]") {
#if defined(_OPENMP)
  const int saved = omp_get_max_threads();
  omp_set_num_threads(1);
  sys_t a = heap();
  a.run(1500);
  REQUIRE(a.bridge_formations() > 100);
  omp_set_num_threads(2);
  sys_t b = heap();
  b.run(1500);
  CHECK(same_state(a, b));
  omp_set_num_threads(saved);
#else
  WARN("built without OpenMP: thread-count determinism not exercised");
#endif
}

TEST_CASE("conserved liquid: a resumed run equals the uninterrupted one, bitwise", "[dem][liquid][conserved][checkpoint]") {
  const one_thread serial;
  sys_t a = heap();
  a.run(1200);
  sys_t b = heap();
  b.run(500);
  REQUIRE(b.bridge_ruptures() > 0);
  std::stringstream blob;
  b.serialize(blob);
  sys_t c;  // Eq. 5, dry: everything comes from the blob
  c.deserialize(blob);
  CHECK(c.conserved_liquid_loaded());
  CHECK(c.initial_liquid() == b.initial_liquid());
  c.run(700);
  CHECK(same_state(a, c));
}

TEST_CASE("conserved liquid: bad parameters are refused by name", "[dem][liquid][conserved]") {
  liquid_params l = conserved();
  l.bridge_max_fraction = 0;
  CHECK_THROWS_WITH(sys_t(contact_params{}, l), Catch::Contains("bridge_max_fraction"));
  l.bridge_max_fraction = 1.5;
  CHECK_THROWS_WITH(sys_t(contact_params{}, l), Catch::Contains("bridge_max_fraction"));
  l = conserved(0.25, 0.3);
  CHECK_THROWS_WITH(sys_t(contact_params{}, l), Catch::Contains("bridge_min_fraction"));
  l = conserved();
  l.model = liquid_model(7);
  CHECK_THROWS_WITH(sys_t(contact_params{}, l), Catch::Contains("liquid model"));
  sys_t s(contact_params{}, conserved(), no_gravity());
  s.add_particle(vec(0, 0, 0), 1e-3, rho_s);
  CHECK_THROWS_WITH(s.set_free_liquid(0, 1e-9), Catch::Contains("before the conserved liquid is loaded"));
  s.prepare();
  CHECK_THROWS_WITH(s.set_free_liquid(0, -1e-9), Catch::Contains("free liquid"));
  CHECK_THROWS_WITH(s.set_free_liquid(3, 1e-9), Catch::Contains("particle index"));
}

namespace {

/// The rocking box of the migration figure (scripts/plot_liquid_migration.py): beads r in [1,
/// 1.2] mm on a lattice in a box 29 x 8 mm, the left half wet (twice its Eq. 6 liquid), the
/// right half dry; gravity tilts by 60 deg sin(2 pi t / 0.2 s) about y, so the packing flows
/// to and fro. Returns the system after set-up (liquid loaded, not stepped).
sys_t rocking_box() {
  sys_t s(contact_params{}, conserved(), run_params{});
  s.add_wall(wall<double>::floor(0.0));
  s.add_wall(wall<double>::plane(-14.5e-3, 0, 0, 1, 0, 0));
  s.add_wall(wall<double>::plane(14.5e-3, 0, 0, -1, 0, 0));
  s.add_wall(wall<double>::plane(0, -4e-3, 0, 0, 1, 0));
  s.add_wall(wall<double>::plane(0, 4e-3, 0, 0, -1, 0));
  std::mt19937_64 g(7);
  const double a = 2.5e-3;
  for (int k = 0; k < 10; ++k)
    for (int j = -1; j <= 1; ++j)
      for (int i = -5; i <= 5; ++i)
        s.add_particle(vec(i * a + demtest::uniform(g, -0.05, 0.05) * a, j * a, 1.3e-3 + k * a),
                       demtest::uniform(g, 1.0e-3, 1.2e-3), rho_s);
  s.prepare();
  for (std::size_t i = 0; i < s.size(); ++i) s.set_free_liquid(i, s.position(0)[i] < 0 ? 2 * eq6(s.radius()[i]) : 0.0);
  return s;
}

/// Sets the rocking gravity for time t.
void rock(sys_t& s, double t) {
  const double th = 60.0 * pi / 180.0 * std::sin(2 * pi * t / 0.2);
  run_params r = s.run_parameters();
  r.gx = 9.81 * std::sin(th);
  r.gz = -9.81 * std::cos(th);
  s.set_run(r);
}

/// Each bead's liquid: its free liquid, half of each of its bridges, all of its wall bridges.
std::vector<double> contents(const sys_t& s) {
  std::vector<double> c = s.free_liquid_volume();
  for (const auto& b : capillary::dem::bridge_list(s)) {
    c[b.i] += b.wall ? b.volume : 0.5 * b.volume;
    if (!b.wall) c[b.j] += 0.5 * b.volume;
  }
  return c;
}

}  // namespace

TEST_CASE("conserved liquid: liquid migrates from the wet to the dry half of a rocking box",
          "[dem][liquid][conserved][migration]") {
  // CAPILLARY_LIQUID_MIGRATION_CSV=FILE: also writes every bead's liquid (over its Eq. 6
  // liquid) every 10 ms, for the figure; CAPILLARY_LIQUID_MIGRATION_SECONDS: the simulated time
  // (default 0.2 s: the test's own run, one period of the rocking).
  const char* csv = std::getenv("CAPILLARY_LIQUID_MIGRATION_CSV");
  const char* secs = std::getenv("CAPILLARY_LIQUID_MIGRATION_SECONDS");
  const double t_end = secs ? std::atof(secs) : 0.2;
  const one_thread serial;
  sys_t s = rocking_box();
  const double initial = s.initial_liquid();
  std::vector<char> dry(s.size());
  for (std::size_t i = 0; i < s.size(); ++i) dry[i] = s.free_liquid_volume()[i] == 0;
  std::ofstream out;
  if (csv) {
    out.open(csv);
    out << "t_s,bead,x_m,z_m,initially_dry,liquid_over_eq6\n";
    out.precision(9);
  }
  const std::uint64_t every = 200, frame = 1000;  // gravity every 2 ms, a frame every 10 ms
  const std::uint64_t steps = std::uint64_t(std::llround(t_end / s.run_parameters().dt));
  double worst = 0;
  for (std::uint64_t k = 0; k <= steps; ++k) {
    if (k % every == 0) rock(s, s.time());
    if (k % frame == 0) {
      worst = std::max(worst, std::abs(s.total_liquid() - initial) / initial);
      if (csv) {
        const std::vector<double> c = contents(s);
        for (std::size_t i = 0; i < s.size(); ++i)
          out << s.time() << ',' << i << ',' << s.position(0)[i] << ',' << s.position(2)[i] << ',' << int(dry[i])
              << ',' << c[i] / eq6(s.radius()[i]) << '\n';
      }
    }
    if (k < steps) s.step();
  }
  // the beads that started dry held 0.5 % of the liquid (bridges of the set-up pass at touching
  // lattice neighbours); after 0.2 s they hold liquid drawn from the wet ones, more than 4 %
  // (measured: 5.1 %; 13.5 % after 1 s, docs/liquid-migration.md), and the total is unchanged
  const std::vector<double> c = contents(s);
  double on_dry = 0;
  for (std::size_t i = 0; i < s.size(); ++i)
    if (dry[i]) on_dry += c[i];
  CAPTURE(on_dry / initial, s.bridge_formations(), s.bridge_ruptures(), worst * 1e16);
  CHECK(on_dry > 0.04 * initial);
  CHECK(worst <= 1e-12);
}

}  // namespace liquid_conserved_test
