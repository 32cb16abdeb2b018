// Reference, limit and policy tests of the Willett et al. (2000) full fit (Eq. 11 + Appendix).
#include <capillary/constants.hpp>
#include <capillary/laws/willett_numeric.hpp>
#include <capillary/simd/eigen.hpp>
#include <capillary/units/boost_units.hpp>

#include "support/approx.hpp"

#include <cmath>

namespace willett_numeric_test {  // one namespace per file: tests/CMakeLists.txt builds each target as one unit

using capillary::fluid;
using capillary::pair_geometry;
using capillary::raw;
using capillary::laws::willett_numeric;

namespace {
constexpr double pi = capillary::constants<double>::pi;
constexpr double deg = pi / 180;

double force(const willett_numeric& law, double r1, double r2, double h, double V, double gamma, double theta) {
  return law.force(pair_geometry<raw<double>>::spheres(r1, r2, h), fluid<raw<double>>{gamma, theta}, V);
}
// Appendix f1 (for the contact limit F = 2 pi R gamma exp(f1)), written out for the test.
double f1(double vstar, double t) {
  const double l = std::log(vstar);
  return (-0.44507 + 0.050832 * t - 1.1466 * t * t) + (-0.1119 - 0.000411 * t - 0.1490 * t * t) * l +
         (-0.012101 - 0.0036456 * t - 0.01255 * t * t) * l * l +
         (-0.0005 - 0.0003505 * t - 0.00029076 * t * t) * l * l * l;
}

// Provenance of every expected value below: /usr/bin/python3 + mpmath 1.2.1 at 40 digits,
// written from the paper's equations (not from this kernel), script kept in docs/laws/willett_numeric.md:
//   R = 2 r1 r2/(r1+r2) (wall: 2 r1), V* = V/R^3, S+ = (h/2) sqrt(R/V),
//   f_i = sum_{j,k} C_i[j][k] theta^k (ln V*)^j  (Appendix table),
//   F = 2 pi R gamma exp(f1 - f2 exp(f3 ln S+ + f4 ln^2 S+)),  h = 0: F = 2 pi R gamma exp(f1).
// Tolerance 1e-13 relative for double: the reference is exact to ~1e-17; the kernel's double
// evaluation of cubic polynomials in ln V* (|ln V*| <= 10) and two nested exponentials loses
// a few ulps here (measured <= 3.4e-16 on these cases).
struct ref_case {
  double r1, r2, h, V, gamma, theta, F;
};
const ref_case pair_refs[] = {
    {1e-3, 1e-3, 1e-5, 1e-11, 0.072, 0.0, 0.00036519641706467106},
    {1e-3, 1.25e-3, 3e-5, 5e-11, 0.072, 20 * deg, 0.00034326646549749764},
    {1.1e-3, 1e-3, 1e-5, 2e-12, 0.05, 40 * deg, 0.0001752288721004739},
    {1e-3, 1.25e-3, 0.0, 5e-11, 0.072, 20 * deg, 0.00038164843393576291},  // contact: exp(f1)
};
}  // namespace

TEST_CASE("willett_numeric: reference values (pairs)", "[laws][willett_numeric][reference]") {
  const willett_numeric law{};
  for (const auto& c : pair_refs) {
    CAPTURE(c.r1, c.r2, c.h, c.V, c.theta);
    CHECK_THAT(force(law, c.r1, c.r2, c.h, c.V, c.gamma, c.theta), test::within_rel(c.F, 1e-13));
  }
}

TEST_CASE("willett_numeric: sphere-wall is the r2 -> inf limit (R = 2 r1)", "[laws][willett_numeric][wall]") {
  const willett_numeric law{};
  const fluid<raw<double>> f{0.072, 20 * deg};
  const double Fw = law.force(pair_geometry<raw<double>>::sphere_wall(1e-3, 2e-5), f, 5e-11);
  // Same Python evaluation with R = 2 r1.
  CHECK_THAT(Fw, test::within_rel(0.00066821576341446028, 1e-13));
  // The pair formula with r2 = 1e9 r1: R = 2 r1 (1 - 1e-9), so agreement to ~1e-8.
  CHECK_THAT(force(law, 1e-3, 1e6, 2e-5, 5e-11, 0.072, 20 * deg), test::within_rel(Fw, 1e-8));
}

TEST_CASE("willett_numeric: limits", "[laws][willett_numeric][limits]") {
  const willett_numeric law{};
  const double r = 1e-3, V = 1e-11, gamma = 0.072, theta = 20 * deg;
  const double F_contact = 2 * pi * r * gamma * std::exp(f1(V / (r * r * r), theta));
  SECTION("h = 0 gives the S -> 0 limit 2 pi R gamma exp(f1); overlap is contact") {
    CHECK_THAT(force(law, r, r, 0.0, V, gamma, theta), test::within_rel(F_contact, 1e-14));
    CHECK(force(law, r, r, -1e-5, V, gamma, theta) == force(law, r, r, 0.0, V, gamma, theta));
  }
  SECTION("continuous at h -> 0+ (f4 < 0: exp(f3 x + f4 x^2) -> 0 as x = ln S+ -> -inf)") {
    CHECK_THAT(force(law, r, r, 1e-12, V, gamma, theta), test::within_rel(F_contact, 1e-9));
  }
  SECTION("V = 0 is no liquid: zero force at contact and at a gap") {
    CHECK(force(law, r, r, 0.0, 0.0, gamma, theta) == 0.0);
    CHECK(force(law, r, r, 1e-5, 0.0, gamma, theta) == 0.0);
  }
  SECTION("exactly symmetric in r1 <-> r2 (Derjaguin radius)") {
    CHECK(force(law, 1e-3, 1.7e-3, 2e-5, V, gamma, theta) == force(law, 1.7e-3, 1e-3, 2e-5, V, gamma, theta));
  }
  SECTION("gamma = 0 gives 0") { CHECK(force(law, r, r, 1e-5, V, 0.0, theta) == 0.0); }
}

// Beyond its minimum in S+ the bare fit rises again (f4 < 0): at V* = 1e-4, theta = 50 deg the
// minimum is at S+ = 6.5520046465298316 (Python: exp(-f3/(2 f4))), beyond the Eq. 15 rupture
// gap (S+ = 3.35) but inside the conformance test's 2x Lian range (S+ = 6.67).
TEST_CASE("willett_numeric: tail beyond the fit's minimum", "[laws][willett_numeric][tail]") {
  const double r = 1e-3, V = 1e-13, gamma = 0.072, theta = 50 * deg;
  const double h_min = 2 * 6.5520046465298316 * std::sqrt(V / r);  // S+ = (h/2) sqrt(R/V)
  const willett_numeric held{};
  const willett_numeric bare{false};
  // Python at h = 2e-4 (S+ = 10): hold -> 4.8956730499828437e-6, bare -> 5.5063159010725839e-6.
  CHECK_THAT(force(held, r, r, 2e-4, V, gamma, theta), test::within_rel(4.8956730499828437e-6, 1e-12));
  CHECK_THAT(force(bare, r, r, 2e-4, V, gamma, theta), test::within_rel(5.5063159010725839e-6, 1e-12));
  // Below the minimum the two agree exactly; the bare fit increases past it, the held one is flat.
  CHECK(force(held, r, r, 0.5 * h_min, V, gamma, theta) == force(bare, r, r, 0.5 * h_min, V, gamma, theta));
  CHECK(force(bare, r, r, 1.5 * h_min, V, gamma, theta) > force(bare, r, r, h_min, V, gamma, theta));
  CHECK_THAT(force(held, r, r, 1.5 * h_min, V, gamma, theta),
             test::within_rel(force(held, r, r, h_min, V, gamma, theta), 1e-12));
}

// raw<float>: the same formula in single precision. Tolerance 2e-5 relative: ln V* and ln S+
// carry ~1e-7 absolute error, amplified by the cubic polynomials in ln V* and by f2 exp(g) in
// the outer exponential. Measured: <= 1.7e-7 on these cases, worst 4.2e-6 over 1e5 samples of
// the fit range (V* 1e-4..0.1, theta 0..50 deg, gap 0..Eq. 15 rupture), input rounding included.
TEST_CASE("willett_numeric: raw<float> matches the double reference", "[laws][willett_numeric][float]") {
  const willett_numeric law{};
  for (const auto& c : pair_refs) {
    const auto g = pair_geometry<raw<float>>::spheres(float(c.r1), float(c.r2), float(c.h));
    const float F = law.force(g, fluid<raw<float>>{float(c.gamma), float(c.theta)}, float(c.V));
    CAPTURE(c.r1, c.r2, c.h, c.V, c.theta);
    CHECK_THAT(double(F), test::within_rel(c.F, 2e-5));
  }
}

TEST_CASE("willett_numeric: si<double> gives the raw value", "[laws][willett_numeric][units]") {
  using namespace capillary::units;
  using S = capillary::si<double>;
  const willett_numeric law{};
  for (const auto& c : pair_refs) {
    const auto g = pair_geometry<S>::spheres(c.r1 * meters, c.r2 * meters, c.h * meters);
    const fluid<S> f{c.gamma * newtons / meter, c.theta * radians};
    const S::force F = law.force(g, f, S::volume(c.V * cubic_meters));
    CHECK_THAT(F.value(), test::within_rel(force(law, c.r1, c.r2, c.h, c.V, c.gamma, c.theta), 4e-16));
  }
}

// raw<batch<8>>: Eigen's vectorised log/exp differ from libm by ~1 ulp; the nested exponentials
// amplify that (relative error of F = absolute error of ln F*). Measured worst 60 ulps over 16000
// random lanes of the fit range (gap up to 4e-4 m); tolerance 256 eps.
TEST_CASE("willett_numeric: raw<batch<8>> equals the scalar law lane by lane", "[laws][willett_numeric][simd]") {
  using B = capillary::batch<8>;
  using U = raw<B>;
  const double r1[8] = {1e-3, 1e-3, 1.1e-3, 2e-3, 1e-3, 1.25e-3, 0.5e-3, 1e-3};
  const double r2[8] = {1e-3, 1.25e-3, 1e-3, 1e-3, 3e-3, 1e-3, 0.5e-3, 1e-3};
  const double h[8] = {1e-5, 3e-5, 1e-5, 0.0, -1e-6, 5e-5, 2e-6, 2e-4};
  const double V[8] = {1e-11, 5e-11, 2e-12, 1e-10, 3e-11, 0.0, 1e-13, 1e-13};
  const double th[8] = {0.0, 20 * deg, 40 * deg, 10 * deg, 30 * deg, 5 * deg, 50 * deg, 50 * deg};
  const B br1 = Eigen::Map<const B>(r1), br2 = Eigen::Map<const B>(r2), bh = Eigen::Map<const B>(h);
  const B bV = Eigen::Map<const B>(V), bth = Eigen::Map<const B>(th);
  const B bgamma = B::Constant(0.072);
  for (const bool wall : {false, true}) {
    const pair_geometry<U> g{br1, br2, bh, wall};
    const B F = willett_numeric{}.force(g, fluid<U>{bgamma, bth}, bV);
    for (int i = 0; i < 8; ++i) {
      const pair_geometry<raw<double>> gs{r1[i], r2[i], h[i], wall};
      const double Fs = willett_numeric{}.force(gs, fluid<raw<double>>{0.072, th[i]}, V[i]);
      CAPTURE(i, wall);
      CHECK_THAT(F[i], test::within_rel(Fs, test::eps_tol<double>(256)));
    }
  }
}

}  // namespace willett_numeric_test
