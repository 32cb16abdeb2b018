// Reference, limit and policy tests of the Willett et al. (2000) simple closed form (Eq. 12).
#include <capillary/constants.hpp>
#include <capillary/laws/willett_analytic.hpp>
#include <capillary/simd/eigen.hpp>
#include <capillary/units/boost_units.hpp>

#include "support/approx.hpp"

#include <cmath>

namespace willett_analytic_test {  // one namespace per file: tests/CMakeLists.txt builds each target as one unit

using capillary::fluid;
using capillary::pair_geometry;
using capillary::raw;
using capillary::laws::willett_analytic;

namespace {
constexpr double pi = capillary::constants<double>::pi;
constexpr double deg = pi / 180;

double force(double r1, double r2, double h, double V, double gamma, double theta) {
  return willett_analytic{}.force(pair_geometry<raw<double>>::spheres(r1, r2, h), fluid<raw<double>>{gamma, theta}, V);
}

// Provenance: /usr/bin/python3 + mpmath 1.2.1 at 40 digits from the paper's Eq. 12 (script in
// docs/laws/willett_numeric.md): R = 2 r1 r2/(r1+r2), S+ = (h/2) sqrt(R/V),
// F = 2 pi R gamma cos(theta) / (1 + 2.1 S+ + 10 S+^2). Tolerance 1e-14 relative: a rational
// function of one square root, evaluated in double (measured <= 1.1e-16 on these cases).
struct ref_case {
  double r1, r2, h, V, gamma, theta, F;
};
const ref_case pair_refs[] = {
    {1e-3, 1e-3, 1e-5, 1e-11, 0.072, 0.0, 0.00040034455054595595},
    {1e-3, 1.25e-3, 3e-5, 5e-11, 0.072, 20 * deg, 0.00039411265351109754},
    {1.1e-3, 1e-3, 1e-5, 2e-12, 0.05, 40 * deg, 0.00018385944131797046},
};
}  // namespace

TEST_CASE("willett_analytic: Eq. 12 reference values (pairs)", "[laws][willett_analytic][reference]") {
  for (const auto& c : pair_refs) {
    CAPTURE(c.r1, c.r2, c.h, c.V, c.theta);
    CHECK_THAT(force(c.r1, c.r2, c.h, c.V, c.gamma, c.theta), test::within_rel(c.F, 1e-14));
  }
}

TEST_CASE("willett_analytic: equals Herminghaus' full-gap form", "[laws][willett_analytic][reference]") {
  // 1 + 2.1 S+ + 10 S+^2 with S+ = s/2 is 1 + 1.05 s + 2.5 s^2, s = h sqrt(R/V) (Herminghaus
  // 2005, Eq. 7; MercuryDPM's LiquidMigrationWillet). Evaluated here in double; 1e-14.
  for (const auto& c : pair_refs) {
    const double R = 2 * c.r1 * c.r2 / (c.r1 + c.r2);
    const double s = c.h * std::sqrt(R / c.V);
    const double F = 2 * pi * R * c.gamma * std::cos(c.theta) / (1 + 1.05 * s + 2.5 * s * s);
    CHECK_THAT(force(c.r1, c.r2, c.h, c.V, c.gamma, c.theta), test::within_rel(F, 1e-14));
  }
}

TEST_CASE("willett_analytic: cos(theta) scaling", "[laws][willett_analytic][theta]") {
  // Eq. 12 depends on theta only through the cos(theta) prefactor.
  for (double th : {10.0, 30.0, 50.0, 70.0}) {
    const double F0 = force(1e-3, 1.25e-3, 2e-5, 3e-11, 0.072, 0.0);
    CHECK_THAT(force(1e-3, 1.25e-3, 2e-5, 3e-11, 0.072, th * deg), test::within_rel(F0 * std::cos(th * deg), 4e-16));
  }
}

TEST_CASE("willett_analytic: sphere-wall and limits", "[laws][willett_analytic][limits]") {
  const double r = 1e-3, V = 1e-11, gamma = 0.072, theta = 20 * deg;
  const double F0 = 2 * pi * r * gamma * std::cos(theta);
  SECTION("wall: R = 2 r1 (Python value as above), and the r2 -> inf limit of the pair form") {
    const fluid<raw<double>> f{0.072, 20 * deg};
    const double Fw = willett_analytic{}.force(pair_geometry<raw<double>>::sphere_wall(1e-3, 2e-5), f, 5e-11);
    CHECK_THAT(Fw, test::within_rel(0.00072493391823138613, 1e-14));
    CHECK_THAT(force(1e-3, 1e6, 2e-5, 5e-11, 0.072, 20 * deg), test::within_rel(Fw, 1e-8));
  }
  SECTION("h <= 0: 2 pi R gamma cos(theta)") {
    CHECK_THAT(force(r, r, 0.0, V, gamma, theta), test::within_rel(F0, 1e-15));
    CHECK(force(r, r, -1e-5, V, gamma, theta) == force(r, r, 0.0, V, gamma, theta));
  }
  SECTION("large gap: F -> F0 / (10 S+^2) = 0.4 F0 V / (R h^2)") {
    const double h = 1.0;
    CHECK_THAT(force(r, r, h, V, gamma, theta), test::within_rel(0.4 * F0 * V / (r * h * h), 1e-3));
  }
  SECTION("V = 0 is no liquid: zero force") {
    CHECK(force(r, r, 0.0, 0.0, gamma, theta) == 0.0);
    CHECK(force(r, r, 1e-5, 0.0, gamma, theta) == 0.0);
  }
  SECTION("exactly symmetric in r1 <-> r2") {
    CHECK(force(1e-3, 1.7e-3, 2e-5, V, gamma, theta) == force(1.7e-3, 1e-3, 2e-5, V, gamma, theta));
  }
}

// raw<float>: tolerance 2e-6 relative (one sqrt, one division, cos and a few products; measured
// worst 4.6e-7 over 1e5 samples of the fit range, input rounding to float included).
TEST_CASE("willett_analytic: raw<float> matches the double reference", "[laws][willett_analytic][float]") {
  for (const auto& c : pair_refs) {
    const auto g = pair_geometry<raw<float>>::spheres(float(c.r1), float(c.r2), float(c.h));
    const float F = willett_analytic{}.force(g, fluid<raw<float>>{float(c.gamma), float(c.theta)}, float(c.V));
    CHECK_THAT(double(F), test::within_rel(c.F, 2e-6));
  }
}

TEST_CASE("willett_analytic: si<double> gives the raw value", "[laws][willett_analytic][units]") {
  using namespace capillary::units;
  using S = capillary::si<double>;
  const auto g = pair_geometry<S>::spheres(millimeters(1.0), millimeters(1.25), micrometers(30.0));
  const fluid<S> f{0.072 * newtons / meter, degrees(20.0)};
  const S::force F = willett_analytic{}.force(g, f, S::volume(5e-11 * cubic_meters));
  CHECK_THAT(F.value(), test::within_rel(0.00039411265351109754, 1e-14));
}

TEST_CASE("willett_analytic: raw<batch<8>> equals the scalar law lane by lane", "[laws][willett_analytic][simd]") {
  using B = capillary::batch<8>;
  using U = raw<B>;
  const double r1[8] = {1e-3, 1e-3, 1.1e-3, 2e-3, 1e-3, 1.25e-3, 0.5e-3, 1e-3};
  const double r2[8] = {1e-3, 1.25e-3, 1e-3, 1e-3, 3e-3, 1e-3, 0.5e-3, 1e-3};
  const double h[8] = {1e-5, 3e-5, 1e-5, 0.0, -1e-6, 5e-5, 2e-6, 2e-4};
  const double V[8] = {1e-11, 5e-11, 2e-12, 1e-10, 3e-11, 0.0, 1e-13, 1e-13};
  const double th[8] = {0.0, 20 * deg, 40 * deg, 10 * deg, 30 * deg, 5 * deg, 50 * deg, 50 * deg};
  const B br1 = Eigen::Map<const B>(r1), br2 = Eigen::Map<const B>(r2), bh = Eigen::Map<const B>(h);
  const B bV = Eigen::Map<const B>(V), bth = Eigen::Map<const B>(th);
  for (const bool wall : {false, true}) {
    const pair_geometry<U> g{br1, br2, bh, wall};
    const B F = willett_analytic{}.force(g, fluid<U>{B::Constant(0.072), bth}, bV);
    for (int i = 0; i < 8; ++i) {
      const pair_geometry<raw<double>> gs{r1[i], r2[i], h[i], wall};
      const double Fs = willett_analytic{}.force(gs, fluid<raw<double>>{0.072, th[i]}, V[i]);
      CAPTURE(i, wall);
      // Eigen's vectorised cos differs from libm by ~1 ulp (measured worst 4.6 ulps): 16 eps.
      CHECK_THAT(F[i], test::within_rel(Fs, test::eps_tol<double>(16)));
    }
  }
}

}  // namespace willett_analytic_test
