// Reference and limit tests of the toroidal law (paper Eqs. 3-4, docs/theory.md section 1 and errata E1, E5).
#include <capillary/constants.hpp>
#include <capillary/laws/toroidal.hpp>
#include <capillary/units/boost_units.hpp>

#include "support/approx.hpp"

#include <cmath>

namespace toroidal_test {  // one namespace per file: tests/CMakeLists.txt builds each target as one unit

using capillary::fluid;
using capillary::pair_geometry;
using capillary::raw;
using capillary::laws::toroidal;
using capillary::laws::wall_reading;

namespace {
constexpr double pi = capillary::constants<double>::pi;
constexpr double deg = pi / 180;

double force(const toroidal& law, double r1, double r2, double h, double V, double gamma, double theta) {
  return law.force(pair_geometry<raw<double>>::spheres(r1, r2, h), fluid<raw<double>>{gamma, theta}, V);
}
}  // namespace

// Provenance: Python 3.11 (double) evaluating Eq. 3 in the paper's printed nested form
//   F = 2 pi R gamma cos(theta) / (1 + 1/(sqrt(1 + 2V/(pi R h^2)) - 1)),  h = max(h, 0.1 R),
// an independent evaluation of the algebraically rearranged kernel. Tolerance 1e-12
// relative: both are double evaluations of well-conditioned expressions (cancellation in
// the nested form costs a few digits at most here).
TEST_CASE("toroidal: Eq. 3 reference values (pairs)", "[laws][toroidal][reference]") {
  const toroidal law{};
  CHECK_THAT(force(law, 1e-3, 1e-3, 0.2e-3, 1e-10, 0.072, 0.0), test::within_rel(0.0001713723271266157, 1e-12));
  CHECK_THAT(force(law, 1e-3, 1.25e-3, 0.3e-3, 5e-11, 0.072, 20 * deg), test::within_rel(6.095748346632086e-05, 1e-12));
  // h = 0 < lambda R: Eq. 4 sets h = 0.1 R.
  CHECK_THAT(force(law, 1.1e-3, 1e-3, 0.0, 2e-11, 0.05, 40 * deg), test::within_rel(7.844590623135398e-05, 1e-12));
}

TEST_CASE("toroidal: particle-wall readings (theory.md E5)", "[laws][toroidal][reference][wall]") {
  const auto g = pair_geometry<raw<double>>::sphere_wall(1e-3, 0.3e-3);
  const fluid<raw<double>> f{0.072, 20 * deg};
  // Same Python evaluation as above with R = 2 r1 (harmonic) / R = r1 inside (printed).
  CHECK_THAT((toroidal{0.1, wall_reading::harmonic}.force(g, f, 5e-11)), test::within_rel(6.647805717210858e-05, 1e-12));
  CHECK_THAT((toroidal{0.1, wall_reading::printed}.force(g, f, 5e-11)), test::within_rel(0.00011946095320269971, 1e-12));
  // Both readings share the prefactor 4 pi r1 gamma cos(theta) at contact when lambda = 0.
  const auto g0 = pair_geometry<raw<double>>::sphere_wall(1e-3, 0.0);
  const double F0 = 4 * pi * 1e-3 * 0.072 * std::cos(20 * deg);
  CHECK_THAT((toroidal{0.0, wall_reading::harmonic}.force(g0, f, 5e-11)), test::within_rel(F0, 1e-15));
  CHECK_THAT((toroidal{0.0, wall_reading::printed}.force(g0, f, 5e-11)), test::within_rel(F0, 1e-15));
}

TEST_CASE("toroidal: limits", "[laws][toroidal][limits]") {
  const double r = 1e-3, gamma = 0.072, theta = 20 * deg, V = 1e-11;
  const double F0 = 2 * pi * r * gamma * std::cos(theta);  // Eq. 3 at h = 0, equal spheres
  SECTION("lambda = 0 and h -> 0 gives F0 = 2 pi R gamma cos(theta)") {
    const toroidal law{0.0};
    CHECK_THAT(force(law, r, r, 0.0, V, gamma, theta), test::within_rel(F0, 1e-15));
    // F = F0 (1 - h/sqrt(...)) ~ F0 (1 - h sqrt(pi R / 2V)) for small h: 1e-9 m gives ~5e-4.
    CHECK_THAT(force(law, r, r, 1e-12, V, gamma, theta), test::within_rel(F0, 1e-6));
  }
  SECTION("h below lambda R saturates at the Eq. 4 value, overlap included") {
    const toroidal law{};
    const double at_min = force(law, r, r, 0.1 * r, V, gamma, theta);
    CHECK(force(law, r, r, 0.0, V, gamma, theta) == at_min);
    CHECK(force(law, r, r, -0.05 * r, V, gamma, theta) == at_min);
  }
  SECTION("h -> infinity decays to 0 like F0 V / (pi R h^2)") {
    const toroidal law{};
    const double h = 1.0;  // 1000 R
    const double F = force(law, r, r, h, V, gamma, theta);
    CHECK_THAT(F, test::within_rel(F0 * V / (pi * r * h * h), 1e-6));
  }
  SECTION("V -> infinity gives F0") {
    CHECK_THAT(force(toroidal{}, r, r, 0.1 * r, 1e3, gamma, theta), test::within_rel(F0, 1e-6));
  }
  SECTION("V = 0 is no liquid: zero force at any positive gap") {
    CHECK(force(toroidal{}, r, r, 0.0, 0.0, gamma, theta) == 0.0);
  }
  SECTION("r2 -> infinity of the pair formula equals the harmonic wall formula") {
    const auto wall = pair_geometry<raw<double>>::sphere_wall(r, 0.2 * r);
    const double Fw = toroidal{}.force(wall, fluid<raw<double>>{gamma, theta}, V);
    CHECK_THAT(force(toroidal{}, r, 1e9 * r, 0.2 * r, V, gamma, theta), test::within_rel(Fw, 1e-8));
  }
}

TEST_CASE("toroidal: units policy gives the raw value", "[laws][toroidal][units]") {
  using namespace capillary::units;
  using S = capillary::si<double>;
  const auto g = pair_geometry<S>::spheres(millimeters(1.0), millimeters(1.25), millimeters(0.3));
  const fluid<S> f{0.072 * newtons / meter, degrees(20.0)};
  const S::force F = toroidal{}.force(g, f, S::volume(5e-11 * cubic_meters));
  CHECK_THAT(F.value(), test::within_rel(6.095748346632086e-05, 1e-12));
}

}  // namespace toroidal_test
