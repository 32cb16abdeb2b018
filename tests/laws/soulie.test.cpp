// Reference and limit tests of Soulie et al. 2006 (laws/soulie.hpp, Eqs. 13-14).
#include <capillary/laws/mikami.hpp>
#include <capillary/laws/soulie.hpp>

#include "laws/zoo_support.hpp"

#include <cmath>

namespace soulie_test {  // one namespace per file: tests/CMakeLists.txt builds each target as one unit

using capillary::laws::mikami;
using capillary::laws::soulie;
using zoo::deg;
using zoo::pi;

// Provenance: mpmath (30 digits) evaluating Eqs. 13-14 as printed, written fresh (script
// docs/laws/zoo_reference_values.py), natural log, R2 = larger radius:
//   a = -1.1 (V/R2^3)^-0.53, b = (-0.148 ln v - 0.96) th^2 - 0.0082 ln v + 0.48,
//   c = 0.0018 ln v + 0.078,  F = pi g sqrt(R1 R2) (c + exp(a D/R2 + b)).
// Tolerance 1e-13 relative (exp of an O(1) argument, no cancellation).
TEST_CASE("soulie: Eq. 13 reference values", "[laws][soulie][reference]") {
  const soulie law{};
  CHECK_THAT(zoo::force(law, 1e-3, 1e-3, 0.05e-3, 1e-11, 0.072, 0.0),
             test::within_rel(0.0002176482776824635, 1e-13));
  CHECK_THAT(zoo::force(law, 1e-3, 2e-3, 0.1e-3, 5e-11, 0.072, 20 * deg),
             test::within_rel(0.0002557249415238279, 1e-13));
  CHECK_THAT(zoo::force(law, 0.5e-3, 2e-3, 0.0, 1e-12, 0.05, 40 * deg),
             test::within_rel(0.00033699656861708714, 1e-13));
  // Wall: the Derjaguin-equivalent equal pair R1 = R2 = 2 r1.
  CHECK_THAT(zoo::wall_force(law, 1e-3, 0.1e-3, 5e-11, 0.072, 20 * deg),
             test::within_rel(0.00036164968054006407, 1e-13));
}

TEST_CASE("soulie: structure and limits", "[laws][soulie][limits]") {
  const soulie law{};
  const double r = 1e-3, gamma = 0.072;
  SECTION("R2 is the larger radius: the formula is symmetric in r1 <-> r2") {
    CHECK(zoo::force(law, r, 2 * r, 0.1 * r, 3e-11, gamma, 0.3) == zoo::force(law, 2 * r, r, 0.1 * r, 3e-11, gamma, 0.3));
  }
  SECTION("contact, theta = 0: F / (pi gamma R) = c + exp(b) with b, c from Eq. 14") {
    // V/R^3 = 1e-3: ln v = -6.907755; b = 0.0082*6.907755 + 0.48 = 0.536644,
    // c = 0.078 - 0.0018*6.907755 = 0.065566; c + exp(b) = 1.775823 (Python evaluation, 1e-6).
    CHECK_THAT(zoo::force(law, r, r, 0.0, 1e-12, gamma, 0.0) / (pi * gamma * r), test::within_rel(1.775823, 1e-6));
  }
  SECTION("overlap is contact") {
    CHECK(zoo::force(law, r, 1.5 * r, -0.05 * r, 1e-11, gamma, 0.3) == zoo::force(law, r, 1.5 * r, 0.0, 1e-11, gamma, 0.3));
  }
  SECTION("the log-base relation to Mikami: Soulie(ln) ~ Mikami(log10) for equal spheres") {
    // Soulie's ln coefficients are Mikami's / ln 10 rounded to 2-3 digits (0.34/2.302585 =
    // 0.14766 -> 0.148, 0.019/2.302585 = 0.00825 -> 0.0082, 0.0042/2.302585 = 0.00182 -> 0.0018).
    // Mikami with log10, written here: F = pi R g (exp(A h/R + B10) + C10).
    const double V = 1e-11, h = 0.05e-3, th = 20 * deg;
    const double v = V / (r * r * r), l10 = std::log10(v);
    const double A = -1.1 * std::pow(v, -0.53);
    const double B10 = (-0.34 * l10 - 0.96) * th * th - 0.019 * l10 + 0.48;
    const double C10 = 0.0042 * l10 + 0.078;
    const double F10 = pi * r * gamma * (std::exp(A * h / r + B10) + C10);
    // agree to the coefficients' rounding (< 1 %), but not with Mikami as printed (ln):
    CHECK_THAT(zoo::force(law, r, r, h, V, gamma, th), test::within_rel(F10, 1e-2));
    const double Fm = zoo::force(mikami{}, r, r, h, V, gamma, th);
    CHECK(std::abs(Fm / zoo::force(law, r, r, h, V, gamma, th) - 1) > 0.05);
  }
}

// Tolerance for raw<float>: 2e-5 relative (log/pow/exp chain; float pow/exp are ~1 ulp, and the
// exponent a D/R2 + b is O(1), so errors grow at most ~100x epsilon).
TEST_CASE("soulie: policies agree (float, si, batch lane by lane)", "[laws][soulie][units]") {
  zoo::check_policies(soulie{}, 2e-5);
}

}  // namespace soulie_test
