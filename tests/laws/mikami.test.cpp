// Reference and limit tests of Mikami, Kamiya & Horio 1998 (laws/mikami.hpp, mikami_rupture.hpp).
#include <capillary/laws.hpp>
#include <capillary/laws/mikami.hpp>
#include <capillary/laws/mikami_rupture.hpp>

#include "laws/zoo_support.hpp"

#include <cmath>
#include <cstring>
#include <type_traits>

namespace mikami_test {  // one namespace per file: tests/CMakeLists.txt builds each target as one unit

using capillary::fluid;
using capillary::pair_geometry;
using capillary::raw;
using capillary::laws::mikami;
using capillary::laws::mikami_rupture;
using zoo::deg;
using zoo::pi;

// Provenance: mpmath (30 digits) evaluating the regression as printed, written fresh (script
// docs/laws/zoo_reference_values.py), natural log, R = 2 r1 r2/(r1 + r2):
//   A = -1.1 V*^-0.53, B = (-0.34 ln V* - 0.96) th^2 - 0.019 ln V* + 0.48, C = 0.0042 ln V* + 0.078,
//   F = pi R g (exp(A h/R + B) + C);  h_c = R (0.62 th + 0.99) V*^0.34.
// Tolerance 1e-13 relative (exp/pow of O(1) arguments, no cancellation).
TEST_CASE("mikami: regression reference values", "[laws][mikami][reference]") {
  const mikami law{};
  CHECK_THAT(zoo::force(law, 1e-3, 1e-3, 0.05e-3, 1e-11, 0.072, 0.0),
             test::within_rel(0.00022544283947253259, 1e-13));
  CHECK_THAT(zoo::force(law, 1e-3, 1.25e-3, 0.1e-3, 5e-11, 0.072, 20 * deg),
             test::within_rel(0.00026504436902821857, 1e-13));
  CHECK_THAT(zoo::force(law, 1e-3, 1e-3, 0.0, 1e-12, 0.05, 40 * deg),
             test::within_rel(0.00057722123334724614, 1e-13));
  CHECK_THAT(zoo::wall_force(law, 1e-3, 0.1e-3, 5e-11, 0.072, 20 * deg),
             test::within_rel(0.00041877254595177325, 1e-13));
}

// Same provenance, the regression with log10 V* in B and C (log_base::decimal, Soulie's reading).
TEST_CASE("mikami: log_base::decimal reference values", "[laws][mikami][reference]") {
  mikami law{};
  law.logarithm = capillary::laws::log_base::decimal;
  CHECK_THAT(zoo::force(law, 1e-3, 1e-3, 0.05e-3, 1e-11, 0.072, 20 * deg),
             test::within_rel(0.00021089819738911407, 1e-13));
  CHECK_THAT(zoo::force(law, 1e-3, 1e-3, 0.0, 1e-13, 0.072, 50 * deg),
             test::within_rel(0.00054870760363292552, 1e-13));
  // As printed (ln) the same contact point is 5.05 x 2 pi R gamma = 2.2847e-3 N: the documented
  // breakdown of the printed form at small V* and large theta.
  CHECK_THAT(zoo::force(mikami{}, 1e-3, 1e-3, 0.0, 1e-13, 0.072, 50 * deg),
             test::within_rel(0.0022847144731554061, 1e-13));
  zoo::check_policies(law, 2e-5);
}

TEST_CASE("mikami: rupture distance reference values", "[laws][mikami][rupture]") {
  const mikami_rupture crit{};
  const auto d = [&](double r1, double r2, double V, double th, bool wall) {
    return crit.distance(pair_geometry<raw<double>>{r1, r2, 0.0, wall}, fluid<raw<double>>{0.072, th}, V);
  };
  CHECK_THAT(d(1e-3, 1e-3, 1e-12, 0.0, false), test::within_rel(9.4544266016122159e-5, 1e-13));
  CHECK_THAT(d(1e-3, 1.25e-3, 5e-11, 20 * deg, false), test::within_rel(0.0004347438807253969, 1e-13));
  CHECK_THAT(d(1e-3, 1e-3, 5e-11, 20 * deg, true), test::within_rel(0.00042966307044861483, 1e-13));
  // Close to Lian's (1 + theta/2) V^(1/3) = 1e-4 m at V* = 1e-3, theta = 0: within 6 %.
  CHECK_THAT(d(1e-3, 1e-3, 1e-12, 0.0, false), test::within_rel(1e-4, 0.06));
  // Registered, and the law names it as its default.
  STATIC_REQUIRE(std::is_same_v<mikami::default_rupture, mikami_rupture>);
  int found = 0;
  capillary::for_each_type(capillary::all_rupture_criteria{}, [&found](auto c) {
    if (std::strcmp(decltype(c)::name, "mikami") == 0) ++found;
  });
  CHECK(found == 1);
}

TEST_CASE("mikami: structure and limits", "[laws][mikami][limits]") {
  const mikami law{};
  const double r = 1e-3, gamma = 0.072;
  SECTION("contact, theta = 0: F/(pi R gamma) = exp(B) + C close to the exact 2 for small V*") {
    // V* = 1e-4: B = 0.019*9.21034 + 0.48 = 0.654996, C = 0.078 - 0.0042*9.21034 = 0.039317,
    // exp(B) + C = 1.964452 (Python); the V* -> 0 limit of the exact bridge is 2.
    CHECK_THAT(zoo::force(law, r, r, 0.0, 1e-13, gamma, 0.0) / (pi * r * gamma), test::within_rel(1.964452, 1e-6));
  }
  SECTION("F decreases monotonically to the floor C > 0 (never 0: rupture is essential)") {
    const double V = 1e-11, v = V / (r * r * r);
    const double C = 0.0042 * std::log(v) + 0.078;
    CHECK_THAT(zoo::force(law, r, r, 10 * r, V, gamma, 0.0), test::within_rel(pi * r * gamma * C, 1e-12));
  }
  SECTION("overlap is contact") {
    CHECK(zoo::force(law, r, r, -0.05 * r, 1e-11, gamma, 0.3) == zoo::force(law, r, r, 0.0, 1e-11, gamma, 0.3));
  }
  SECTION("as printed, B grows with theta for V* < exp(-0.96/0.34) = 0.059 (documented)") {
    // F(40 deg) > F(0) at V* = 1e-3: the (-0.34 ln V* - 0.96) theta^2 term is positive there.
    CHECK(zoo::force(law, r, r, 0.0, 1e-12, gamma, 40 * deg) > zoo::force(law, r, r, 0.0, 1e-12, gamma, 0.0));
  }
  SECTION("r2 -> infinity of the pair formula equals the wall formula") {
    CHECK_THAT(zoo::force(law, r, 1e9 * r, 0.05 * r, 1e-11, gamma, 0.3),
               test::within_rel(zoo::wall_force(law, r, 0.05 * r, 1e-11, gamma, 0.3), 1e-8));
  }
}

// Tolerance for raw<float>: 2e-5 relative (log/pow/exp chain with O(1) arguments).
TEST_CASE("mikami: policies agree (float, si, batch lane by lane)", "[laws][mikami][units]") {
  zoo::check_policies(mikami{}, 2e-5);
}

}  // namespace mikami_test
