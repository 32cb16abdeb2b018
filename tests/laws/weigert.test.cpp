// Reference and limit tests of Weigert & Ripperger 1999 (laws/weigert.hpp).
#include <capillary/laws/lian_rupture.hpp>
#include <capillary/laws/weigert.hpp>

#include "laws/zoo_support.hpp"

#include <cmath>

namespace weigert_test {  // one namespace per file: tests/CMakeLists.txt builds each target as one unit

using capillary::laws::weigert;
using zoo::deg;
using zoo::pi;

// Provenance: mpmath (30 digits) evaluating the printed equations, written fresh (script
// docs/laws/zoo_reference_values.py), d = 2R, R = 2 r1 r2/(r1 + r2), a the gap:
//   C_a = 1 + 6a/d (16), C_th = 1 + 1.1 sin th (17), beta = asin((V/(0.12 C_a C_th d^3))^(1/4)) (15),
//   r1 = (d(1 - cos b) + a)/(2 cos(b + th)) (5), r2 = (d/2) sin b - r1 (1 - sin(b + th)) (6),
//   dp = g (1/r1 - 1/r2) (22), F = pi/4 d^2 sin^2 b dp + pi g d sin b sin(b + th) (21).
// Tolerance 1e-12 relative: the kernel works in units of d and the two curvature terms of
// Eq. 22 partly cancel (condition number < ~100 at these points).
TEST_CASE("weigert: Eq. 21 reference values", "[laws][weigert][reference]") {
  const weigert law{};
  CHECK_THAT(zoo::force(law, 1e-3, 1e-3, 0.05e-3, 1e-11, 0.072, 0.0),
             test::within_rel(0.00023615439194231498, 1e-12));
  CHECK_THAT(zoo::force(law, 1e-3, 1.25e-3, 0.1e-3, 5e-11, 0.072, 20 * deg),
             test::within_rel(0.00024274294991520017, 1e-12));
  CHECK_THAT(zoo::force(law, 1e-3, 1e-3, 0.0, 1e-12, 0.05, 40 * deg),
             test::within_rel(0.00021650017738379894, 1e-12));
  CHECK_THAT(zoo::wall_force(law, 1e-3, 0.1e-3, 5e-11, 0.072, 20 * deg),
             test::within_rel(0.00041455758788587436, 1e-12));
}

TEST_CASE("weigert: limits and domain", "[laws][weigert][limits]") {
  const weigert law{};
  const double r = 1e-3, gamma = 0.072;
  SECTION("a = 0, V -> 0, theta = 0: F -> 2 pi R gamma") {
    // beta ~ (V/0.12 d^3)^(1/4) -> 0: at V/R^3 = 1e-12, beta = 1.9e-3; the toroidal contact-line
    // force is 2 pi R gamma (1 - O(beta)): 1e-2 relative covers it.
    CHECK_THAT(zoo::force(law, r, r, 0.0, 1e-21, gamma, 0.0), test::within_rel(2 * pi * r * gamma, 1e-2));
    // and it approaches from below, monotonically in V
    CHECK(zoo::force(law, r, r, 0.0, 1e-21, gamma, 0.0) > zoo::force(law, r, r, 0.0, 1e-15, gamma, 0.0));
  }
  SECTION("overlap is contact; V = 0 gives 0") {
    CHECK(zoo::force(law, r, r, -0.1 * r, 1e-11, gamma, 0.3) == zoo::force(law, r, r, 0.0, 1e-11, gamma, 0.3));
    CHECK(zoo::force(law, r, r, 0.0, 0.0, gamma, 0.3) == 0.0);
    CHECK(zoo::force(law, r, r, 0.1 * r, 0.0, gamma, 0.3) == 0.0);
  }
  SECTION("max_gap is the Lian rupture distance") {
    const auto g = capillary::pair_geometry<capillary::raw<double>>::spheres(r, 1.2 * r, 0.0);
    const capillary::fluid<capillary::raw<double>> f{gamma, 0.4};
    // Same expression evaluated in two inlining contexts: equal up to rounding (FMA contraction
    // or reassociation may differ between builds), hence a few-ulp tolerance, not ==.
    CHECK_THAT(law.max_gap(g, f, 3e-11),
               test::within_rel(capillary::laws::lian_rupture{}.distance(g, f, 3e-11), 1e-15));
  }
  SECTION("the published formula is not clamped beyond max_gap (documented breakdown)") {
    // V/R^3 = 0.1, theta = 0: mpmath scan of the printed formula gives F < 0 from about
    // 1.12 Lian distances on (docs/laws/weigert.md). At 1.5 L_r the formula is negative.
    const double V = 1e-10, Lr = std::cbrt(V);
    CHECK(zoo::force(law, r, r, 0.9 * Lr, V, gamma, 0.0) > 0.0);
    CHECK(zoo::force(law, r, r, 1.5 * Lr, V, gamma, 0.0) < 0.0);
  }
  SECTION("r2 -> infinity of the pair formula equals the wall formula") {
    CHECK_THAT(zoo::force(law, r, 1e9 * r, 0.05 * r, 1e-11, gamma, 0.3),
               test::within_rel(zoo::wall_force(law, r, 0.05 * r, 1e-11, gamma, 0.3), 1e-8));
  }
}

// Tolerance for raw<float>: 2e-4 relative. Eq. 22 subtracts two curvatures (1/r1 - 1/r2) that
// nearly cancel near the rupture end, so float loses up to ~3 of its 7 digits on these points.
TEST_CASE("weigert: policies agree (float, si, batch lane by lane)", "[laws][weigert][units]") {
  zoo::check_policies(weigert{}, 2e-4);
}

}  // namespace weigert_test
