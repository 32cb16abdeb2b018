// Reference and limit tests of Rabinovich et al. 2005 (laws/rabinovich.hpp, Eqs. 19, 20, A3).
#include <capillary/laws/lambert.hpp>
#include <capillary/laws/rabinovich.hpp>

#include "laws/zoo_support.hpp"

#include <cmath>

namespace rabinovich_test {  // one namespace per file: tests/CMakeLists.txt builds each target as one unit

using capillary::laws::lambert;
using capillary::laws::rabinovich;
using zoo::deg;
using zoo::pi;

// Provenance: mpmath (30 digits) evaluating the PRINTED forms, written fresh from the paper's
// equations (docs/laws/zoo_reference_values.py):
//   d = H/2 (-1 + sqrt(1 + 2V/(pi R H^2)))              (Eq. 20)
//   alpha = sqrt(H/R (-1 + sqrt(1 + 2V/(pi R H^2))))     (Eq. A3)
//   F = 2 pi R g cos(th)/(1 + H/(2d)) + 2 pi R g sin(alpha) sin(th + alpha)   (Eq. 19)
// with R = 2 r1 r2/(r1 + r2). Tolerance 1e-13 relative: the kernel uses the rearranged,
// cancellation-free d = (sqrt(H^2 + 2V/(pi R)) - H)/2; both are well conditioned here.
TEST_CASE("rabinovich: Eq. 19 reference values", "[laws][rabinovich][reference]") {
  const rabinovich law{};
  CHECK_THAT(zoo::force(law, 1e-3, 1e-3, 0.2e-3, 1e-10, 0.072, 0.0),
             test::within_rel(0.00022434132258835184, 1e-13));
  CHECK_THAT(zoo::force(law, 1e-3, 1.25e-3, 0.3e-3, 5e-11, 0.072, 20 * deg),
             test::within_rel(0.00011308118684300407, 1e-13));
  CHECK_THAT(zoo::force(law, 1.1e-3, 1e-3, 0.01e-3, 2e-11, 0.05, 40 * deg),
             test::within_rel(0.00031427649845633988, 1e-13));
  // Wall: the same expression with R = 2 r1 (r2 -> inf).
  CHECK_THAT(zoo::wall_force(law, 1e-3, 0.1e-3, 5e-11, 0.072, 20 * deg),
             test::within_rel(0.00040068069748361544, 1e-13));
}

TEST_CASE("rabinovich: limits", "[laws][rabinovich][limits]") {
  const rabinovich law{};
  const double r = 1e-3, gamma = 0.072;
  SECTION("H = 0, V -> 0: F -> 2 pi R gamma cos(theta)") {
    // At H = 0, d = sqrt(V/(2 pi R)) and alpha = sqrt(2d/R) -> 0 as V^(1/4): with V = 1e-21 m^3
    // (V/R^3 = 1e-12) alpha = 8.9e-4, so F/F0 - 1 ~ alpha tan(theta) <= 3.3e-4 at 20 deg and
    // alpha^2 = 8e-7 at theta = 0.
    for (double th : {0.0, 20 * deg}) {
      const double F0 = 2 * pi * r * gamma * std::cos(th);
      CHECK_THAT(zoo::force(law, r, r, 0.0, 1e-21, gamma, th), test::within_rel(F0, 4e-4));
    }
    CHECK_THAT(zoo::force(law, r, r, 0.0, 1e-21, gamma, 0.0), test::within_rel(2 * pi * r * gamma, 1e-6));
  }
  SECTION("H = 0 exactly: closed form with d = sqrt(V/(2 pi R)), alpha = sqrt(2 d/R)") {
    // Yade evaluates alpha = 0 at H = 0 (its H == 0 branch); the formula's limit is not 0.
    const double V = 1e-11, th = 30 * deg;
    const double d = std::sqrt(V / (2 * pi * r));
    const double a = std::sqrt(2 * d / r);
    const double F = 2 * pi * r * gamma * (std::cos(th) + std::sin(a) * std::sin(th + a));
    CHECK_THAT(zoo::force(law, r, r, 0.0, V, gamma, th), test::within_rel(F, 1e-14));
    // continuity at H -> 0+
    CHECK_THAT(zoo::force(law, r, r, 1e-15, V, gamma, th), test::within_rel(F, 1e-9));
  }
  SECTION("overlap is contact") {
    CHECK(zoo::force(law, r, r, -0.1 * r, 1e-11, gamma, 0.3) == zoo::force(law, r, r, 0.0, 1e-11, gamma, 0.3));
  }
  SECTION("the pressure term alone is lambert (= toroidal with lambda = 0)") {
    // F_rab - F_lambert = 2 pi R gamma sin(alpha) sin(theta + alpha), alpha from Eq. A3.
    const double r2 = 1.25e-3, R = 2 * r * r2 / (r + r2), h = 0.1e-3, V = 3e-11, th = 25 * deg;
    const double d = 0.5 * (std::sqrt(h * h + 2 * V / (pi * R)) - h);
    const double a = std::sqrt(2 * d / R);
    const double extra = 2 * pi * R * gamma * std::sin(a) * std::sin(th + a);
    CHECK_THAT(zoo::force(law, r, r2, h, V, gamma, th) - zoo::force(lambert{}, r, r2, h, V, gamma, th),
               test::within_rel(extra, 1e-12));
  }
  SECTION("r2 -> infinity of the pair formula equals the wall formula") {
    CHECK_THAT(zoo::force(law, r, 1e9 * r, 0.2 * r, 1e-11, gamma, 0.3),
               test::within_rel(zoo::wall_force(law, r, 0.2 * r, 1e-11, gamma, 0.3), 1e-8));
  }
  SECTION("wall pressure term is the Derjaguin sphere-plate result") {
    // 4 pi r gamma cos(th) / (1 + H/d_sp), d_sp = -H + sqrt(H^2 + V/(pi r)); the kernel adds
    // 2 pi (2r) gamma sin(alpha) sin(th + alpha) with alpha^2 = 2 d/(2r), d = d_sp/2.
    const double h = 0.05e-3, V = 2e-11, th = 15 * deg;
    const double dsp = -h + std::sqrt(h * h + V / (pi * r));
    const double a = std::sqrt(dsp / (2 * r));
    const double F = 4 * pi * r * gamma * std::cos(th) / (1 + h / dsp) +
                     4 * pi * r * gamma * std::sin(a) * std::sin(th + a);
    CHECK_THAT(zoo::wall_force(law, r, h, V, gamma, th), test::within_rel(F, 1e-13));
  }
  SECTION("V = 0 at a positive gap: no force") {
    CHECK(zoo::force(law, r, r, 0.1 * r, 0.0, gamma, 0.3) == 0.0);
  }
}

// Tolerance for raw<float>: 1e-5 relative (~80 float epsilons: sqrt/sin chain, no cancellation).
TEST_CASE("rabinovich: policies agree (float, si, batch lane by lane)", "[laws][rabinovich][units]") {
  zoo::check_policies(rabinovich{}, 1e-5);
}

}  // namespace rabinovich_test
