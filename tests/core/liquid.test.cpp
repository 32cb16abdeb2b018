// Liquid per particle (paper Eq. 6, corrected and as printed) and its partition into bridges
// (Eq. 5, particle-particle and particle-wall), docs/theory.md section 1 and erratum E2.
#include <capillary/constants.hpp>
#include <capillary/bond.hpp>
#include <capillary/liquid.hpp>
#include <capillary/units/boost_units.hpp>

#include "support/approx.hpp"

#include <cmath>
#include <limits>
#include <utility>
#include <vector>

namespace liquid_test {  // one namespace per file: tests/CMakeLists.txt builds each target as one unit

using capillary::liquid_convention;
using capillary::raw;

namespace {
constexpr double pi = capillary::constants<double>::pi;
using R = raw<double>;
double Vi(double r, double w, double rho_s = 2500, double rho_w = 1000,
          liquid_convention c = liquid_convention::corrected, double N = 1) {
  return capillary::liquid_per_particle<R>(r, w, rho_s, rho_w, c, N);
}
}  // namespace

// Provenance: Python 3.11, (4/3)*pi*r**3*rho_s/rho_w*w in double:
//   r = 1 mm, w = 1 %, 2500/1000       -> 1.0471975511965976e-10 m^3
//   r = 1.25 mm, w = 2 %, 2650/998     -> 4.344741844111636e-10 m^3
// Tolerance 4 eps: a product of six doubles, evaluated in another order.
TEST_CASE("liquid: Eq. 6 (corrected) reference values", "[core][liquid][reference]") {
  CHECK_THAT(Vi(1e-3, 0.01), test::within_rel(1.0471975511965976e-10, test::eps_tol<double>(4)));
  CHECK_THAT(Vi(1.25e-3, 0.02, 2650, 998), test::within_rel(4.344741844111636e-10, test::eps_tol<double>(4)));
  // Limits and scalings: dry particle carries nothing; linear in w; cubic in r.
  CHECK(Vi(1e-3, 0.0) == 0.0);
  CHECK_THAT(Vi(1e-3, 0.03), test::within_rel(3 * Vi(1e-3, 0.01), test::eps_tol<double>(4)));
  CHECK_THAT(Vi(2e-3, 0.01), test::within_rel(8 * Vi(1e-3, 0.01), test::eps_tol<double>(4)));
}

TEST_CASE("liquid: Eq. 6 as printed differs from the corrected form by exactly N_i", "[core][liquid][errata]") {
  for (double N : {1.0, 2.0, 3.0, 6.0, 11.0}) {
    const double corrected = Vi(1e-3, 0.01, 2500, 1000, liquid_convention::corrected, N);
    const double printed = Vi(1e-3, 0.01, 2500, 1000, liquid_convention::printed, N);
    CAPTURE(N);
    CHECK(corrected == Vi(1e-3, 0.01));  // N_i does not enter the corrected form
    CHECK_THAT(printed * N, test::within_rel(corrected, test::eps_tol<double>(2)));
  }
  // Printed Eq. 6 then Eq. 5: a particle's share is V_i / N_i^2 (the double division).
  const double N = 4;
  const double printed = Vi(1e-3, 0.01, 2500, 1000, liquid_convention::printed, N);
  const double share = capillary::wall_bridge_volume<R>(printed, N);
  CHECK_THAT(share * N * N, test::within_rel(Vi(1e-3, 0.01), test::eps_tol<double>(4)));
}

TEST_CASE("liquid: Eq. 5 partition, particle-particle and particle-wall", "[core][liquid]") {
  const double a = Vi(1e-3, 0.01), b = Vi(1.2e-3, 0.01);
  // Eq. 5 directly: V = V_i/N_i + V_j/N_j.
  CHECK_THAT(capillary::bridge_volume<R>(a, 3, b, 5), test::within_rel(a / 3 + b / 5, test::eps_tol<double>(1)));
  // Symmetric under i <-> j.
  CHECK(capillary::bridge_volume<R>(a, 3, b, 5) == capillary::bridge_volume<R>(b, 5, a, 3));
  // The wall carries no liquid: same as a partner with V_j = 0.
  CHECK(capillary::wall_bridge_volume<R>(a, 3) == capillary::bridge_volume<R>(a, 3, 0.0, 1));
  CHECK_THAT(capillary::wall_bridge_volume<R>(a, 4), test::within_rel(a / 4, test::eps_tol<double>(1)));
}

// Conservation: in any contact graph where N_i is the number of bridges particle i has
// (walls included), the bridges together hold exactly the liquid of the wet particles, and
// the shares particle i puts into its bridges sum to V_i.
TEST_CASE("liquid: partition conserves liquid (sum over bridges of a particle's share = V_i)",
          "[core][liquid][conservation]") {
  const std::vector<double> radii = {1e-3, 1.1e-3, 1.25e-3, 0.9e-3, 1e-3, 1.2e-3};
  const std::vector<std::pair<int, int>> bonds = {{0, 1}, {0, 2}, {1, 2}, {2, 3}, {3, 4}, {4, 5}, {0, 5}, {1, 4}};
  const std::vector<int> wall_bonds = {3, 5, 5};  // particle 5 touches two walls
  std::vector<double> N(radii.size(), 0.0), V(radii.size()), share_sum(radii.size(), 0.0);
  for (const auto& [i, j] : bonds) { N[i] += 1; N[j] += 1; }
  for (int i : wall_bonds) N[i] += 1;
  double liquid_total = 0;
  for (std::size_t i = 0; i < radii.size(); ++i) {
    REQUIRE(N[i] >= 1);
    V[i] = Vi(radii[i], 0.02);
    liquid_total += V[i];
  }
  double bridges_total = 0;
  for (const auto& [i, j] : bonds) {
    bridges_total += capillary::bridge_volume<R>(V[i], N[i], V[j], N[j]);
    share_sum[i] += V[i] / N[i];
    share_sum[j] += V[j] / N[j];
  }
  for (int i : wall_bonds) {
    bridges_total += capillary::wall_bridge_volume<R>(V[i], N[i]);
    share_sum[i] += V[i] / N[i];
  }
  // Sums of <= 11 positive terms: rounding <= 11 eps relative; allow 32 eps.
  for (std::size_t i = 0; i < radii.size(); ++i) {
    CAPTURE(i, N[i]);
    CHECK_THAT(share_sum[i], test::within_rel(V[i], test::eps_tol<double>(32)));
  }
  CHECK_THAT(bridges_total, test::within_rel(liquid_total, test::eps_tol<double>(32)));

  // With Eq. 6 as printed the same graph holds only sum V_i / N_i: liquid is lost.
  double printed_total = 0, expected_printed = 0;
  for (const auto& [i, j] : bonds)
    printed_total += capillary::bridge_volume<R>(Vi(radii[i], 0.02, 2500, 1000, liquid_convention::printed, N[i]), N[i],
                                                 Vi(radii[j], 0.02, 2500, 1000, liquid_convention::printed, N[j]), N[j]);
  for (int i : wall_bonds)
    printed_total += capillary::wall_bridge_volume<R>(Vi(radii[i], 0.02, 2500, 1000, liquid_convention::printed, N[i]), N[i]);
  for (std::size_t i = 0; i < radii.size(); ++i) expected_printed += V[i] / N[i];
  CHECK_THAT(printed_total, test::within_rel(expected_printed, test::eps_tol<double>(32)));
  CHECK(printed_total < 0.5 * liquid_total);
}

// Eq. 11 is Eq. 5 with the corrected Eq. 6 for two equal particles of radius R_min and
// N_i = N_j = N_avg: V = 2 (4/3) pi R^3 (rho_s/rho_w) w / N_avg = 8 pi R^3 rho_s w / (3 N_avg rho_w).
TEST_CASE("liquid: Eq. 11 volume equals Eq. 5 + corrected Eq. 6 with equal radii R_min", "[core][liquid][bond]") {
  for (double w : {0.001, 0.01, 0.05}) {
    const double Rmin = 1e-3, Navg = 6;
    const double v6 = Vi(Rmin, w);
    const double eq5 = capillary::bridge_volume<R>(v6, Navg, v6, Navg);
    const double eq11 = 8 * pi * Rmin * Rmin * Rmin * 2500 * w / (3 * Navg * 1000);
    CAPTURE(w);
    CHECK_THAT(eq5, test::within_rel(eq11, test::eps_tol<double>(8)));
    const capillary::bond_inputs<R> in{0.072, 0.0, Rmin, 2500, 1000, 9.81, w};
    CHECK_THAT(capillary::bond_number(in, capillary::bond_convention::consistent).bridge_volume,
               test::within_rel(eq11, test::eps_tol<double>(8)));
    // The printed convention's X implies a volume pi times smaller (bond.hpp).
    CHECK_THAT(capillary::bond_number(in, capillary::bond_convention::printed).bridge_volume * pi,
               test::within_rel(eq11, test::eps_tol<double>(8)));
  }
}

TEST_CASE("liquid: policies agree (si<double> exact, raw<float> to float precision)", "[core][liquid][units]") {
  using S = capillary::si<double>;
  using namespace capillary::units;
  const S::length r = millimeters(1.0);
  const S::mass_density rs = 2500.0 * kilogram_per_cubic_meter, rw = 1000.0 * kilogram_per_cubic_meter;
  const S::volume v = capillary::liquid_per_particle<S>(r, 0.01, rs, rw);
  CHECK_THAT(v.value(), test::within_rel(Vi(1e-3, 0.01), test::eps_tol<double>(2)));
  const S::volume b = capillary::bridge_volume<S>(v, 3.0, v, 6.0);
  CHECK_THAT(b.value(), test::within_rel(Vi(1e-3, 0.01) * (1.0 / 3 + 1.0 / 6), test::eps_tol<double>(4)));
  const S::volume wv = capillary::wall_bridge_volume<S>(v, 2.0);
  CHECK_THAT(wv.value(), test::within_rel(Vi(1e-3, 0.01) / 2, test::eps_tol<double>(4)));
  const float vf = capillary::liquid_per_particle<raw<float>>(1e-3f, 0.01f, 2500.0f, 1000.0f);
  CHECK_THAT(double(vf), test::within_rel(1.0471975511965976e-10, test::eps_tol<float>(8)));
}

TEST_CASE("liquid: toroidal water-content range (paper: 0-5 %)", "[core][liquid]") {
  CHECK(capillary::toroidal_water_content_max == 0.05);
  CHECK_FALSE(capillary::exceeds_toroidal_range(0.0));
  CHECK_FALSE(capillary::exceeds_toroidal_range(0.05));
  CHECK(capillary::exceeds_toroidal_range(0.0501));
  CHECK(capillary::exceeds_toroidal_range(0.2));
  static_assert(!capillary::exceeds_toroidal_range(0.01), "constexpr");
}

TEST_CASE("liquid: validation names parameter, value and range", "[core][liquid][errors]") {
  using Catch::Matchers::Contains;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  CHECK_NOTHROW(capillary::validate_liquid<R>(1e-3, 0.01, 2500, 1000, 4));
  CHECK_NOTHROW(capillary::validate_liquid<R>(1e-3, 0.0, 2500, 1000));
  CHECK_NOTHROW(capillary::validate_liquid<R>(1e-3, 1.0, 2500, 1000));
  CHECK_THROWS_WITH(capillary::validate_liquid<R>(0.0, 0.01, 2500, 1000), Contains("radius = 0 m") && Contains("(0, inf)"));
  CHECK_THROWS_WITH(capillary::validate_liquid<R>(-1e-3, 0.01, 2500, 1000), Contains("radius = -0.001 m"));
  CHECK_THROWS_WITH(capillary::validate_liquid<R>(1e-3, -0.01, 2500, 1000),
                    Contains("water content w = -0.01") && Contains("[0, 1]"));
  CHECK_THROWS_WITH(capillary::validate_liquid<R>(1e-3, 1.5, 2500, 1000), Contains("water content w = 1.5"));
  CHECK_THROWS_WITH(capillary::validate_liquid<R>(1e-3, nan, 2500, 1000), Contains("water content w = nan"));
  CHECK_THROWS_WITH(capillary::validate_liquid<R>(1e-3, 0.01, 0.0, 1000), Contains("rho_s = 0 kg/m^3") && Contains("(0, inf)"));
  CHECK_THROWS_WITH(capillary::validate_liquid<R>(1e-3, 0.01, 2500, -1000), Contains("rho_w = -1000 kg/m^3"));
  CHECK_THROWS_WITH(capillary::validate_liquid<R>(1e-3, 0.01, 2500, 1000, 0.5),
                    Contains("N_i") && Contains("= 0.5") && Contains("[1, inf)"));
  CHECK_THROWS_AS(capillary::validate_liquid<R>(0.0, 0.01, 2500, 1000), capillary::invalid_argument);
  // Other scalar policies.
  CHECK_NOTHROW(capillary::validate_liquid<raw<float>>(1e-3f, 0.01f, 2500.0f, 1000.0f, 2.0f));
  CHECK_THROWS_WITH(capillary::validate_liquid<raw<float>>(1e-3f, 2.0f, 2500.0f, 1000.0f), Contains("water content w = 2"));
  {
    using S = capillary::si<double>;
    using namespace capillary::units;
    CHECK_THROWS_WITH(capillary::validate_liquid<S>(millimeters(-1.0), 0.01, 2500.0 * kilogram_per_cubic_meter,
                                                    1000.0 * kilogram_per_cubic_meter),
                      Contains("radius = -0.001 m"));
    CHECK_THROWS_WITH(capillary::validate_partition<S>(-1e-9 * cubic_meters, 2.0), Contains("V_i"));
  }

  CHECK_NOTHROW(capillary::validate_partition<R>(1e-10, 3, 0.0, 1));
  CHECK_THROWS_WITH(capillary::validate_partition<R>(-1e-9, 3), Contains("V_i") && Contains("= -1e-09 m^3") && Contains("[0, inf)"));
  CHECK_THROWS_WITH(capillary::validate_partition<R>(nan, 3), Contains("V_i") && Contains("nan"));
  CHECK_THROWS_WITH(capillary::validate_partition<R>(1e-10, 0), Contains("N_i") && Contains("= 0"));
  CHECK_THROWS_WITH(capillary::validate_partition<R>(1e-10, 2, -1e-10, 2), Contains("V_j"));
  CHECK_THROWS_WITH(capillary::validate_partition<R>(1e-10, 2, 1e-10, 0.0), Contains("N_j"));
  // The general volume check of validate.hpp (used for bridge volumes) has the same shape.
  try {
    capillary::validate_partition<R>(-2e-9, 1);
    FAIL("no throw");
  } catch (const capillary::invalid_argument& e) {
    CHECK(e.value() == -2e-9);
    CHECK(e.valid_range() == "[0, inf)");
    CHECK_THAT(e.parameter(), Contains("V_i"));
  }
}

}  // namespace liquid_test
