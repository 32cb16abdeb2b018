// Bond number (paper Eqs. 8-12) and empirical repose angle (Eqs. 13-14), docs/theory.md sections 1-3.
#include <capillary/constants.hpp>
#include <capillary/bond.hpp>
#include <capillary/laws/toroidal.hpp>
#include <capillary/liquid.hpp>
#include <capillary/repose.hpp>
#include <capillary/simd/eigen.hpp>
#include <capillary/units/boost_units.hpp>

#include "support/approx.hpp"

#include <cmath>
#include <limits>

namespace bond_test {  // one namespace per file: tests/CMakeLists.txt builds each target as one unit

using capillary::bond_convention;
using capillary::bond_inputs;
using capillary::raw;

namespace {
constexpr double pi = capillary::constants<double>::pi;

// The worked example of docs/theory.md: water on 1 mm glass beads.
bond_inputs<raw<double>> spec_example(double w) {
  return bond_inputs<raw<double>>{0.072, 0.0, 1.0e-3, 2500.0, 1000.0, 9.81, w};
}
}  // namespace

// Provenance: the worked numbers of docs/theory.md section 3, computed by hand from the
// formulas independently of this code, printed to 5 significant digits (4.4037, 1.0335, 1.9504) and
// angles to 0.01 deg. A value rounded to 5 significant digits is within half a unit of the
// last digit, so the relative tolerance is 0.5e-4 / 1.0 = 5e-5 for Bo ~ 1-4.4 (Bo = 1.0335
// is the tightest: 0.00005 / 1.0335 = 4.8e-5, use 5e-5 relative with that in mind) and
// 0.005 deg absolute for the angles.
TEST_CASE("bond: the worked numbers of docs/theory.md", "[core][bond][reference]") {
  const auto in = spec_example(0.01);
  // prefactor 3 gamma cos(theta) / (2 R^2 rho_s g) = 4.4037: Bo as X -> infinity (w -> inf).
  const double prefactor = 3 * in.gamma * std::cos(in.theta) / (2 * in.r_min * in.r_min * in.rho_s * in.g);
  CHECK(std::abs(prefactor - 4.4037) <= 0.00005);
  const auto p = capillary::bond_number(in, bond_convention::printed);
  const auto c = capillary::bond_number(in, bond_convention::consistent);
  CHECK(std::abs(p.bond - 1.0335) <= 0.00005);
  CHECK(std::abs(c.bond - 1.9504) <= 0.00005);
  CHECK(std::abs(capillary::repose_angle_deg(in, bond_convention::printed) - 28.25) <= 0.005);
  CHECK(std::abs(capillary::repose_angle_deg(in, bond_convention::consistent) - 31.58) <= 0.005);
  CHECK(std::abs(capillary::repose_angle_deg(in) - 28.25) <= 0.005);  // default: printed
}

// Provenance: Python 3.11 (double), Eq. 12 in the paper's nested form, independent of the
// kernel's X/(s(s+1)) rearrangement:
//   pre = 3*0.072/(2*1e-3**2*2500*9.81)
//   X   = 16*2500*w/(3*[pi*]0.1**2*1000*6)
//   Bo  = pre/(1+1/(sqrt(1+X)-1));  alpha = 13.5+14.6*Bo**0.32
// Tolerance 1e-12 relative: the nested form loses up to ~log10(1/X) digits to cancellation
// in sqrt(1+X)-1 (X >= 0.07 here: < 2 digits), both are double evaluations.
TEST_CASE("bond: Eq. 12 and Eq. 13 reference table, both conventions", "[core][bond][reference]") {
  struct row {
    double w, bo_printed, alpha_printed, bo_consistent, alpha_consistent;
  };
  const row rows[] = {
      {0.001, 0.14794398216814592, 21.421072588363387, 0.42040058539468206, 24.564329879723541},
      {0.005, 0.61874619078836635, 26.020938085975946, 1.3728563598751466, 29.658196592473747},
      {0.01, 1.0334921413424356, 28.254726136439995, 1.9504469084866536, 31.579889773813349},
      {0.02, 1.5697849060034281, 30.366373112751774, 2.5163826998689376, 33.115590966655134},
      {0.05, 2.3361910129093375, 32.654707628605848, 3.1382845406252673, 34.552050220430893},
  };
  for (const row& r : rows) {
    const auto in = spec_example(r.w);
    CAPTURE(r.w);
    CHECK_THAT(capillary::bond_number(in, bond_convention::printed).bond, test::within_rel(r.bo_printed, 1e-12));
    CHECK_THAT(capillary::bond_number(in, bond_convention::consistent).bond, test::within_rel(r.bo_consistent, 1e-12));
    CHECK_THAT(capillary::repose_angle_deg(in, bond_convention::printed), test::within_rel(r.alpha_printed, 1e-12));
    CHECK_THAT(capillary::repose_angle_deg(in, bond_convention::consistent), test::within_rel(r.alpha_consistent, 1e-12));
  }
}

// Algebra: X is linear in w, so X_printed(w) = X_consistent(w) / pi exactly, and the printed
// Bo at w is the consistent Bo at w / pi. The two conventions differ by nothing else.
TEST_CASE("bond: the conventions differ by exactly the pi inside X", "[core][bond][errata]") {
  for (double w : {0.0005, 0.001, 0.005, 0.01, 0.03, 0.05, 0.2}) {
    const auto in = spec_example(w);
    auto in_over_pi = in;
    in_over_pi.w = w / pi;
    const auto p = capillary::bond_number(in, bond_convention::printed);
    const auto c = capillary::bond_number(in, bond_convention::consistent);
    const auto c_pi = capillary::bond_number(in_over_pi, bond_convention::consistent);
    CAPTURE(w);
    CHECK_THAT(p.x * pi, test::within_rel(c.x, test::eps_tol<double>(4)));
    CHECK_THAT(p.bridge_volume * pi, test::within_rel(c.bridge_volume, test::eps_tol<double>(4)));
    CHECK_THAT(p.bond, test::within_rel(c_pi.bond, test::eps_tol<double>(16)));
    CHECK_THAT(p.f_max, test::within_rel(c_pi.f_max, test::eps_tol<double>(16)));
    CHECK(p.weight == c.weight);  // W does not depend on the convention
    // X of Eq. 12 in closed form (consistent): 16 rho_s w / (3 lambda^2 rho_w N_avg).
    CHECK_THAT(c.x, test::within_rel(16 * 2500 * w / (3 * 0.01 * 1000 * 6), test::eps_tol<double>(8)));
    // The printed Bo is always the smaller one (X smaller, Bo increasing in X).
    CHECK(p.bond < c.bond);
  }
}

// Eq. 9 is Eq. 3 with R = R_min (equal spheres of radius R_min: harmonic mean = R_min) at the
// Eq. 4 minimum gap h = lambda R_min, with the bridge volume the convention implies.
TEST_CASE("bond: F_max (Eq. 9) equals the toroidal law at h = lambda R_min", "[core][bond]") {
  for (double w : {0.001, 0.01, 0.05})
    for (double theta : {0.0, 0.4})
      for (auto conv : {bond_convention::printed, bond_convention::consistent}) {
        auto in = spec_example(w);
        in.theta = theta;
        const auto b = capillary::bond_number(in, conv);
        const capillary::fluid<raw<double>> f{in.gamma, in.theta};
        const capillary::laws::toroidal law{in.lambda};
        const double at_min_gap = law.force(
            capillary::pair_geometry<raw<double>>::spheres(in.r_min, in.r_min, in.lambda * in.r_min), f, b.bridge_volume);
        // Contact (h = 0) gives the same through Eq. 4's h_eff = max(h, lambda R).
        const double at_contact =
            law.force(capillary::pair_geometry<raw<double>>::spheres(in.r_min, in.r_min, 0.0), f, b.bridge_volume);
        CAPTURE(w, theta, int(conv));
        CHECK_THAT(b.f_max, test::within_rel(at_min_gap, 1e-13));
        CHECK_THAT(b.f_max, test::within_rel(at_contact, 1e-13));
        // Eq. 8: Bo = F_max / W, W = (4/3) pi R^3 rho_s g.
        CHECK_THAT(b.weight, test::within_rel(4.0 / 3 * pi * 1e-9 * 2500 * 9.81, test::eps_tol<double>(8)));
        CHECK_THAT(b.bond, test::within_rel(b.f_max / b.weight, test::eps_tol<double>(16)));
      }
}

TEST_CASE("bond: limits and scalings", "[core][bond][limits]") {
  const double prefactor = 3 * 0.072 / (2 * 1e-6 * 2500 * 9.81);
  for (auto conv : {bond_convention::printed, bond_convention::consistent}) {
    CAPTURE(int(conv));
    // Dry: no bridge, Bo = 0 (no 0/0 from 1/(sqrt(1+X)-1)), alpha = 13.5 deg (Eq. 13 at Bo = 0).
    const auto dry = capillary::bond_number(spec_example(0.0), conv);
    CHECK(dry.bond == 0.0);
    CHECK(dry.f_max == 0.0);
    CHECK(capillary::repose_angle_deg(spec_example(0.0), conv) == 13.5);
    // Saturation: X -> infinity gives the prefactor 3 gamma cos(theta) / (2 R^2 rho_s g).
    // Bo = pre X/(s(s+1)) = pre (1 - 1/s): at w = 1, X ~ 222 (consistent), 1/s ~ 0.067.
    const auto wet = capillary::bond_number(spec_example(1.0), conv);
    CHECK(wet.bond < prefactor);
    CHECK(wet.bond > 0.8 * prefactor);
    // Monotone increasing in w.
    double previous = -1;
    for (int k = 0; k <= 100; ++k) {
      const double bo = capillary::bond_number(spec_example(0.001 * k), conv).bond;
      CHECK(bo > previous);
      previous = bo;
    }
    // Bo proportional to gamma cos(theta) and to 1/g.
    auto in = spec_example(0.01);
    const double base = capillary::bond_number(in, conv).bond;
    in.theta = 1.0;
    CHECK_THAT(capillary::bond_number(in, conv).bond, test::within_rel(base * std::cos(1.0), test::eps_tol<double>(8)));
    in = spec_example(0.01);
    in.g = 2 * 9.81;
    CHECK_THAT(capillary::bond_number(in, conv).bond, test::within_rel(base / 2, test::eps_tol<double>(8)));
    in = spec_example(0.01);
    in.gamma = 3 * 0.072;
    CHECK_THAT(capillary::bond_number(in, conv).bond, test::within_rel(3 * base, test::eps_tol<double>(8)));
  }
  // Small w: factor X/(s(s+1)) = X/2 (1 - 3X/4 + O(X^2)) (Taylor, s = sqrt(1+X)); with X = 2.2e-7
  // the O(X^2) remainder is ~1e-13 relative. The nested printed form would lose ~7 digits here.
  const double w = 1e-9;
  const double X = 16 * 2500 * w / (3 * 0.01 * 1000 * 6);
  CHECK_THAT(capillary::bond_number(spec_example(w), bond_convention::consistent).bond,
             test::within_rel(prefactor * X / 2 * (1 - 0.75 * X), 1e-12));
}

TEST_CASE("repose: Eq. 13 for a given Bo", "[core][repose]") {
  // alpha = 13.5 + 14.6 Bo^0.32 at exact points: Bo = 0 and Bo = 1.
  CHECK(capillary::repose_angle_deg(0.0) == 13.5);
  CHECK_THAT(capillary::repose_angle_deg(1.0), test::within_rel(28.1, test::eps_tol<double>(2)));
  // Bo = 2^(1/0.32) = 2^3.125 gives 13.5 + 29.2 = 42.7.
  CHECK_THAT(capillary::repose_angle_deg(std::pow(2.0, 3.125)), test::within_rel(42.7, test::eps_tol<double>(8)));
  CHECK_THAT(double(capillary::repose_angle_deg(1.0f)), test::within_rel(28.1, test::eps_tol<float>(4)));
  // Eq. 14 is Eq. 13 of bond_number().bond.
  const auto in = spec_example(0.02);
  CHECK(capillary::repose_angle_deg(in, bond_convention::consistent) ==
        capillary::repose_angle_deg(capillary::bond_number(in, bond_convention::consistent).bond));
  // A dimensionless Boost.Units quantity is accepted too (e.g. F / W computed by the user).
  const auto F = 2.0 * capillary::units::newtons, W = 1.0 * capillary::units::newtons;
  CHECK_THAT(double(capillary::repose_angle_deg(F / W)), test::within_rel(13.5 + 14.6 * std::pow(2.0, 0.32), 1e-15));
}

TEST_CASE("bond: policies agree (si<double>, raw<float>, raw<batch<8>>)", "[core][bond][units]") {
  using S = capillary::si<double>;
  using namespace capillary::units;
  const bond_inputs<S> in{newtons_per_meter(0.072), degrees(0.0), millimeters(1.0), 2500.0 * kilogram_per_cubic_meter,
                          1000.0 * kilogram_per_cubic_meter, 9.81 * meters_per_second_squared, 0.01};
  for (auto conv : {bond_convention::printed, bond_convention::consistent}) {
    const auto s = capillary::bond_number(in, conv);
    const auto r = capillary::bond_number(spec_example(0.01), conv);
    CHECK_THAT(s.bond, test::within_rel(r.bond, test::eps_tol<double>(4)));
    CHECK_THAT(s.f_max.value(), test::within_rel(r.f_max, test::eps_tol<double>(4)));
    CHECK_THAT(s.weight.value(), test::within_rel(r.weight, test::eps_tol<double>(4)));
    CHECK_THAT(s.bridge_volume.value(), test::within_rel(r.bridge_volume, test::eps_tol<double>(4)));
    CHECK_THAT(capillary::repose_angle_deg(in, conv), test::within_rel(capillary::repose_angle_deg(spec_example(0.01), conv), test::eps_tol<double>(4)));
    const bond_inputs<raw<float>> inf{0.072f, 0.0f, 1e-3f, 2500.0f, 1000.0f, 9.81f, 0.01f};
    // float: a dozen operations, each <= 0.5 ulp; 64 float eps (7.6e-6) covers it.
    CHECK_THAT(double(capillary::bond_number(inf, conv).bond), test::within_rel(r.bond, test::eps_tol<float>(64)));
  }
}

TEST_CASE("bond: validation names parameter, value and range", "[core][bond][errors]") {
  using Catch::Matchers::Contains;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const auto ok = spec_example(0.01);
  CHECK_NOTHROW(capillary::validate(ok));
  const auto bad = [&](auto mutate) {
    auto in = ok;
    mutate(in);
    return in;
  };
  using In = bond_inputs<raw<double>>;
  CHECK_THROWS_WITH(capillary::validate(bad([](In& i) { i.gamma = -0.01; })), Contains("gamma = -0.01 N/m") && Contains("[0, inf)"));
  CHECK_THROWS_WITH(capillary::validate(bad([](In& i) { i.theta = pi / 2; })), Contains("theta = 90 deg") && Contains("[0, 90)"));
  CHECK_THROWS_WITH(capillary::validate(bad([](In& i) { i.theta = -0.1; })), Contains("theta = -5.7295"));
  CHECK_THROWS_WITH(capillary::validate(bad([&](In& i) { i.theta = nan; })), Contains("theta = nan"));
  CHECK_THROWS_WITH(capillary::validate(bad([](In& i) { i.r_min = 0; })), Contains("r_min = 0 m") && Contains("(0, inf)"));
  CHECK_THROWS_WITH(capillary::validate(bad([](In& i) { i.r_min = -1e-3; })), Contains("r_min = -0.001 m"));
  CHECK_THROWS_WITH(capillary::validate(bad([](In& i) { i.rho_s = 0; })), Contains("rho_s = 0 kg/m^3"));
  CHECK_THROWS_WITH(capillary::validate(bad([](In& i) { i.rho_w = -1; })), Contains("rho_w = -1 kg/m^3"));
  CHECK_THROWS_WITH(capillary::validate(bad([](In& i) { i.g = 0; })), Contains("g = 0 m/s^2") && Contains("(0, inf)"));
  CHECK_THROWS_WITH(capillary::validate(bad([](In& i) { i.w = -0.001; })), Contains("water content w = -0.001") && Contains("[0, 1]"));
  CHECK_THROWS_WITH(capillary::validate(bad([](In& i) { i.w = 1.01; })), Contains("water content w = 1.01"));
  CHECK_THROWS_WITH(capillary::validate(bad([&](In& i) { i.w = nan; })), Contains("water content w = nan"));
  CHECK_THROWS_WITH(capillary::validate(bad([](In& i) { i.lambda = 0; })), Contains("lambda = 0") && Contains("(0, inf)"));
  CHECK_THROWS_WITH(capillary::validate(bad([](In& i) { i.n_avg = 0.5; })), Contains("N_avg = 0.5") && Contains("[1, inf)"));
  CHECK_THROWS_AS(capillary::validate(bad([](In& i) { i.g = -9.81; })), capillary::invalid_argument);
  // si<double> inputs validate the same way.
  using S = capillary::si<double>;
  using namespace capillary::units;
  const bond_inputs<S> s{newtons_per_meter(0.072), degrees(95.0), millimeters(1.0), 2500.0 * kilogram_per_cubic_meter,
                         1000.0 * kilogram_per_cubic_meter, 9.81 * meters_per_second_squared, 0.01};
  CHECK_THROWS_WITH(capillary::validate(s), Contains("theta = 95 deg"));
}

}  // namespace bond_test
