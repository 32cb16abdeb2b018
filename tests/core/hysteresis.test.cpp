// Contact-angle hysteresis (hysteresis.hpp): the single-angle fluid is unchanged bit for bit
// through every function and every law and criterion; with hysteresis the stretched bridge
// and its rupture see the receding angle, the approaching one the advancing angle.
#include <capillary/bridge.hpp>
#include <capillary/constants.hpp>
#include <capillary/hysteresis.hpp>
#include <capillary/laws.hpp>
#include <capillary/validate.hpp>

#include "support/approx.hpp"

#include <cmath>

namespace hysteresis_test {  // one namespace per file: tests/CMakeLists.txt builds each target as one unit

using capillary::fluid;
using capillary::pair_geometry;
using capillary::raw;

namespace {
constexpr double pi = capillary::constants<double>::pi;
constexpr double deg = pi / 180;
using G = pair_geometry<raw<double>>;
using Fl = fluid<raw<double>>;
}  // namespace

TEST_CASE("hysteresis: a fluid without it has the receding angle equal to its angle", "[core][hysteresis]") {
  const Fl f{0.072, 20 * deg};
  CHECK(f.receding_contact_angle == f.contact_angle);
  Fl g{0.05, 33 * deg};
  g.viscosity = 1e-3;
  CHECK(g.receding_contact_angle == g.contact_angle);
}

using capillary_law_list = capillary::all_laws;

// Without hysteresis the force of every law, stretching or approaching, is bitwise that of the
// fluid itself (==, not a tolerance), and so is every criterion's rupture distance.
TEMPLATE_LIST_TEST_CASE("hysteresis: the single-angle fluid is unchanged bit for bit", "[core][hysteresis]",
                        capillary_law_list) {
  const TestType law{};
  for (double theta : {0.0, 20 * deg, 45 * deg})
    for (double h : {-1e-6, 0.0, 3e-5, 1.5e-4}) {
      const Fl f{0.072, theta};
      const G g = G::spheres(1e-3, 1.1e-3, h);
      const double V = 1e-11;
      CAPTURE(TestType::name, theta, h);
      CHECK(law.force(g, capillary::moving_bridge_fluid(f, 0.1), V) == law.force(g, f, V));
      CHECK(law.force(g, capillary::moving_bridge_fluid(f, -0.1), V) == law.force(g, f, V));
      CHECK(law.force(g, capillary::receding(f), V) == law.force(g, f, V));
      const typename TestType::default_rupture crit{};
      CHECK(capillary::receding_rupture_distance(crit, g, f, V) == crit.distance(g, f, V));
    }
}

TEST_CASE("hysteresis: stretching uses the receding angle, approaching the advancing one", "[core][hysteresis]") {
  Fl f{0.072, 40 * deg};
  f.receding_contact_angle = 15 * deg;
  const capillary::laws::toroidal law{};
  const G g = G::spheres(1e-3, 1e-3, 5e-5);
  const double V = 1e-11;
  // The toroidal force is proportional to cos(theta) (paper Eq. 3): the stretched bridge pulls
  // cos(15)/cos(40) = 1.2610 times harder than the approaching one.
  const double F_stretch = law.force(g, capillary::moving_bridge_fluid(f, 0.01), V);
  const double F_approach = law.force(g, capillary::moving_bridge_fluid(f, -0.01), V);
  CHECK_THAT(F_stretch / F_approach, test::within_rel(std::cos(15 * deg) / std::cos(40 * deg), 1e-14));
  CHECK(law.force(g, capillary::moving_bridge_fluid(f, 0.0), V) == F_approach);  // at rest: advancing
  // Lian's rupture distance (paper Eq. 7) with the receding angle: (1 + 0.5 theta_r) V^(1/3).
  const double L_r = capillary::receding_rupture_distance(capillary::laws::lian_rupture{}, g, f, V);
  CHECK_THAT(L_r, test::within_rel((1 + 0.5 * 15 * deg) * std::cbrt(V), 1e-15));
  CHECK(L_r < capillary::laws::lian_rupture{}.distance(g, f, V));
}

TEST_CASE("hysteresis: a bridge formed on contact ruptures at the receding distance", "[core][hysteresis]") {
  // A pair touches (the bridge forms), then separates step by step; with capillary::bridge
  // fed the receding rupture distance it breaks at the first gap beyond (1 + 0.5 theta_r) V^(1/3),
  // before the advancing angle's distance.
  Fl f{0.072, 40 * deg};
  f.receding_contact_angle = 10 * deg;
  const double V = 1e-11;
  const capillary::laws::lian_rupture crit{};
  capillary::bridge<raw<double>> b;
  REQUIRE(b.update(0.0, 1.0, V) == capillary::bridge_event::formed);
  const double L_rec = (1 + 0.5 * 10 * deg) * std::cbrt(V), L_adv = (1 + 0.5 * 40 * deg) * std::cbrt(V);
  double broke_at = -1;
  for (int k = 1; k <= 4000; ++k) {
    const double h = k * 1e-7;
    const G g = G::spheres(1e-3, 1e-3, h);
    if (b.update(h, capillary::receding_rupture_distance(crit, g, f, V)) == capillary::bridge_event::ruptured) {
      broke_at = h;
      break;
    }
  }
  CHECK(broke_at > L_rec);
  CHECK(broke_at <= L_rec + 1e-7);
  CHECK(broke_at < L_adv);
}

TEST_CASE("hysteresis: a receding angle above the advancing one is refused", "[core][hysteresis]") {
  Fl f{0.072, 20 * deg};
  f.receding_contact_angle = 30 * deg;
  CHECK_THROWS_WITH(capillary::validate(f), Catch::Contains("invalid receding_contact_angle = 30 deg"));
  f.receding_contact_angle = -1 * deg;
  CHECK_THROWS_WITH(capillary::validate(f), Catch::Contains("invalid receding_contact_angle"));
  f.receding_contact_angle = 5 * deg;
  CHECK_NOTHROW(capillary::validate(f));
}

}  // namespace hysteresis_test
