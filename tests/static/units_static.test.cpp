// Compile-time guarantees of the unit policies and of every law in capillary::all_laws, and
// the runtime check that a batch evaluation equals the scalar one lane by lane.
//
// Most checks are static_assert: this file failing to compile IS the test failure. They are
// written over capillary::all_laws / all_rupture_criteria (TEMPLATE_LIST_TEST_CASE), so a law
// added to laws.hpp is covered without editing this file.
#include <capillary/constants.hpp>
#include <capillary/capillary.hpp>
#include <capillary/simd/eigen.hpp>
#include <capillary/units/boost_units.hpp>

#include "support/approx.hpp"

#include <cmath>
#include <type_traits>
#include <utility>

namespace units_static_test {  // one namespace per file: tests/CMakeLists.txt builds each target as one unit

using capillary::fluid;
using capillary::pair_geometry;
using capillary::raw;
using capillary::si;

using batch8 = capillary::batch<8>;
using S = si<double>;
using B = raw<batch8>;

// ---- si<double> quantities are zero-overhead wrappers of double ------------------------
// Same size and alignment as double, standard layout, trivially destructible.
// NOT trivially copyable: boost::units::quantity declares its own copy constructor and copy
// assignment (boost/units/quantity.hpp, not noexcept either), so std::is_trivially_copyable_v
// (and std::is_nothrow_copy_constructible_v) is false for every
// si<double> quantity (checked with g++ 12 / Boost 1.74). That is why capillary::bridge<U>
// stores its volume as the SI scalar (see below), and why a DEM code should keep raw<double>
// in its per-pair storage and convert at the boundary.
template <class Q>
constexpr bool thin_double_v = sizeof(Q) == sizeof(double) && alignof(Q) == alignof(double) &&
                               std::is_standard_layout_v<Q> && std::is_trivially_destructible_v<Q> &&
                               std::is_copy_constructible_v<Q>;
static_assert(thin_double_v<S::length>);
static_assert(thin_double_v<S::area>);
static_assert(thin_double_v<S::volume>);
static_assert(thin_double_v<S::force>);
static_assert(thin_double_v<S::surface_tension>);
static_assert(thin_double_v<S::angle>);
static_assert(thin_double_v<S::pressure>);
static_assert(thin_double_v<S::mass_density>);
static_assert(thin_double_v<S::acceleration>);
static_assert(thin_double_v<S::mass>);
static_assert(std::is_same_v<S::number, double>);
// raw quantities are the plain floats themselves.
static_assert(std::is_same_v<raw<double>::force, double> && std::is_same_v<raw<float>::volume, float>);
static_assert(std::is_same_v<B::force, batch8> && sizeof(batch8) == 8 * sizeof(double));

// Distinct dimensions are distinct types (what the tests/fail cases rely on).
static_assert(!std::is_convertible_v<S::length, S::volume>);
static_assert(!std::is_convertible_v<S::force, S::pressure>);
static_assert(!std::is_convertible_v<S::acceleration, S::number>);

// ---- value types a DEM code stores per pair / per run --------------------------------
// bridge<U> is trivially copyable for every scalar policy, si<double> included.
template <class U>
constexpr bool bridge_storable_v = std::is_trivially_copyable_v<capillary::bridge<U>> &&
                                   std::is_trivially_destructible_v<capillary::bridge<U>> &&
                                   std::is_nothrow_default_constructible_v<capillary::bridge<U>> &&
                                   std::is_standard_layout_v<capillary::bridge<U>>;
static_assert(bridge_storable_v<raw<double>>);
static_assert(bridge_storable_v<raw<float>>);
static_assert(bridge_storable_v<S>);
static_assert(sizeof(capillary::bridge<S>) == sizeof(capillary::bridge<raw<double>>));
static_assert(sizeof(capillary::bridge<raw<double>>) == 2 * sizeof(double));
static_assert(sizeof(capillary::bridge<raw<float>>) == 2 * sizeof(float));
// The aggregates of the raw policies are trivially copyable too.
template <class U>
constexpr bool raw_records_v = std::is_trivially_copyable_v<pair_geometry<U>> &&
                               std::is_trivially_copyable_v<fluid<U>> &&
                               std::is_trivially_copyable_v<capillary::bond_inputs<U>> &&
                               std::is_trivially_copyable_v<capillary::bond_result<U>>;
static_assert(raw_records_v<raw<double>> && raw_records_v<raw<float>>);

// ---- result types of the core API for every policy ------------------------------------
template <class U>
constexpr bool core_result_types_v() {
  using L = typename U::length;
  using N = typename U::number;
  using V = typename U::volume;
  using D = typename U::mass_density;
  constexpr auto c = capillary::liquid_convention::corrected;
  static_assert(std::is_same_v<decltype(capillary::liquid_per_particle<U>(std::declval<L>(), std::declval<N>(),
                                                                          std::declval<D>(), std::declval<D>(), c,
                                                                          std::declval<N>())),
                               V>);
  static_assert(std::is_same_v<decltype(capillary::bridge_volume<U>(std::declval<V>(), std::declval<N>(),
                                                                    std::declval<V>(), std::declval<N>())),
                               V>);
  static_assert(std::is_same_v<decltype(capillary::wall_bridge_volume<U>(std::declval<V>(), std::declval<N>())), V>);
  using in_t = capillary::bond_inputs<U>;
  static_assert(std::is_same_v<decltype(capillary::bond_number<U>(std::declval<const in_t&>(),
                                                                   capillary::bond_convention::printed)),
                               capillary::bond_result<U>>);
  static_assert(std::is_same_v<decltype(capillary::repose_angle_deg<U>(std::declval<const in_t&>())), N>);
  static_assert(std::is_same_v<decltype(capillary::repose_angle_deg(std::declval<N>())), N>);
  return true;
}
static_assert(core_result_types_v<raw<double>>());
static_assert(core_result_types_v<raw<float>>());
static_assert(core_result_types_v<S>());
static_assert(core_result_types_v<B>());

// Eq. 13 accepts only dimensionless Bo: an acceleration (Eq. 14 as printed, without g) is no
// candidate, a dimensionless quantity is (tests/fail/eq14_without_g.cpp is the hard check).
template <class T, class = void>
struct eq13_accepts : std::false_type {};
template <class T>
struct eq13_accepts<T, std::void_t<decltype(capillary::repose_angle_deg(std::declval<T>()))>> : std::true_type {};
static_assert(eq13_accepts<double>::value && eq13_accepts<float>::value && eq13_accepts<batch8>::value);
static_assert(eq13_accepts<boost::units::quantity<boost::units::si::dimensionless, double>>::value);
static_assert(!eq13_accepts<S::acceleration>::value);
static_assert(!eq13_accepts<S::length>::value);

// ---- result type of every law and rupture criterion, for every policy ----------------
// The law contract (capillary/laws/law_concept.hpp) in every policy: force() returns exactly
// U::force (for the batch: the batch, not an Eigen expression) and is noexcept; the law is
// default constructible and trivially copyable; its default_rupture is a rupture criterion.
template <class Law>
constexpr bool law_result_types_v() {
  using capillary::is_capillary_law_for_v;
  static_assert(is_capillary_law_for_v<Law, raw<double>>, "raw<double>: force must be double");
  static_assert(is_capillary_law_for_v<Law, raw<float>>, "raw<float>: force must be float");
  static_assert(is_capillary_law_for_v<Law, S>, "si<double>: force must be si::force");
  static_assert(is_capillary_law_for_v<Law, B>, "raw<batch<8>>: force must be the batch, not an Eigen expression");
  return true;
}
template <class Crit>
constexpr bool rupture_result_types_v() {
  using capillary::is_rupture_criterion_for_v;
  static_assert(is_rupture_criterion_for_v<Crit, raw<double>>);
  static_assert(is_rupture_criterion_for_v<Crit, raw<float>>);
  static_assert(is_rupture_criterion_for_v<Crit, S>);
  static_assert(is_rupture_criterion_for_v<Crit, B>);
  return true;
}

// The contract rejects what it should: a type without the reference text, a force() in the
// wrong type or not noexcept, a law whose default_rupture is not a criterion.
namespace contract_probe {
struct no_text {
  template <class U>
  typename U::force force(const pair_geometry<U>&, const fluid<U>&, const typename U::volume&) const noexcept {
    return {};
  }
};
struct texts {
  static constexpr const char* name = "probe";
  static constexpr const char* citation_key = "Paper";
  static constexpr const char* citation = "none";
  static constexpr const char* validity = "none";
  using default_rupture = capillary::laws::lian_rupture;
};
struct good : texts, no_text {};
struct throwing : texts {
  template <class U>
  typename U::force force(const pair_geometry<U>&, const fluid<U>&, const typename U::volume&) const {
    return {};
  }
};
struct wrong_type : texts {
  template <class U>
  float force(const pair_geometry<U>&, const fluid<U>&, const typename U::volume&) const noexcept { return 0; }
};
struct bad_default : good {
  using default_rupture = good;  // a law, not a criterion
};
static_assert(capillary::is_capillary_law_v<good>);
static_assert(!capillary::is_capillary_law_v<no_text>);
static_assert(!capillary::is_capillary_law_v<throwing>);
static_assert(!capillary::is_capillary_law_v<wrong_type>);
static_assert(!capillary::is_capillary_law_v<bad_default>);
static_assert(!capillary::is_rupture_criterion_v<good>);
static_assert(capillary::is_rupture_criterion_v<capillary::laws::lian_rupture>);
static_assert(capillary::has_lambda_v<capillary::laws::toroidal> && !capillary::has_lambda_v<good>);
static_assert(capillary::has_wall_reading_v<capillary::laws::toroidal> && !capillary::has_wall_reading_v<good>);
static_assert(capillary::has_max_gap_v<capillary::laws::weigert> && !capillary::has_max_gap_v<good>);
}  // namespace contract_probe

// Namespace-scope check over the whole list (fires at compile time even if no test runs).
template <class... Ls>
constexpr bool all_law_types(capillary::type_list<Ls...>) { return (law_result_types_v<Ls>() && ...); }
template <class... Cs>
constexpr bool all_rupture_types(capillary::type_list<Cs...>) { return (rupture_result_types_v<Cs>() && ...); }
static_assert(all_law_types(capillary::all_laws{}));
static_assert(all_rupture_types(capillary::all_rupture_criteria{}));

TEST_CASE("static: every law in all_laws was checked at compile time", "[static]") {
  int n = 0;
  capillary::for_each_type(capillary::all_laws{}, [&n](auto law) {
    static_assert(law_result_types_v<decltype(law)>());
    ++n;
  });
  CHECK(n == int(capillary::all_laws::size));
  CHECK(n >= 1);
}

// ---- runtime: batch result == scalar result, lane by lane, for every law --------------
// 8 lanes with different radii, gaps (inside and beyond Eq. 4's lambda R, overlap, and up to
// about 1.5 Lian rupture distances), volumes, surface tensions and contact angles.
// Tolerance 1e-12 relative (+1e-300 absolute for zero forces): the batch path uses Eigen's
// vectorised cos/pow/log, which may differ from libm by a few ulps, and laws of the form
// F0 (1 - s) can amplify that by the condition number of 1 - s (< ~100 on these inputs).
namespace {
struct lanes {
  double r1[8] = {1e-3, 1e-3, 1.25e-3, 0.5e-3, 2e-3, 1e-3, 1.1e-3, 0.8e-3};
  double r2[8] = {1e-3, 1.25e-3, 1e-3, 0.9e-3, 2e-3, 3e-3, 1.1e-3, 1e-3};
  double h[8] = {0.0, 0.05e-3, 0.2e-3, -0.01e-3, 0.4e-3, 0.1e-3, 0.02e-3, 0.3e-3};
  double V[8] = {1e-11, 5e-11, 1e-12, 2e-12, 1e-10, 3e-11, 7e-12, 2e-11};
  double gamma[8] = {0.072, 0.072, 0.05, 0.02, 0.072, 0.03, 0.072, 0.06};
  double theta[8] = {0.0, 0.2, 0.5, 0.1, 0.7, 0.3, 1.2, 0.05};
};

template <class Law>
void check_batch_equals_scalar(bool wall) {
  const lanes in{};
  const Law law{};
  batch8 r1, r2, h, V, gamma, theta;
  for (int k = 0; k < 8; ++k) {
    r1[k] = in.r1[k]; r2[k] = in.r2[k]; h[k] = in.h[k]; V[k] = in.V[k]; gamma[k] = in.gamma[k];
    theta[k] = in.theta[k];
  }
  const pair_geometry<B> gb{r1, r2, h, wall};
  const batch8 Fb = law.force(gb, fluid<B>{gamma, theta}, V);
  for (int k = 0; k < 8; ++k) {
    const pair_geometry<raw<double>> gs{in.r1[k], in.r2[k], in.h[k], wall};
    const double Fs = law.force(gs, fluid<raw<double>>{in.gamma[k], in.theta[k]}, in.V[k]);
    CAPTURE(Law::name, wall, k, in.r1[k], in.r2[k], in.h[k], in.V[k], in.theta[k]);
    CHECK_THAT(Fb[k], test::within_rel(Fs, 1e-12, 1e-300));
  }
}
}  // namespace

TEMPLATE_LIST_TEST_CASE("static: batch force equals scalar force lane by lane", "[static][simd]", capillary::all_laws) {
  check_batch_equals_scalar<TestType>(false);
  check_batch_equals_scalar<TestType>(true);
}

TEMPLATE_LIST_TEST_CASE("static: batch rupture distance equals scalar lane by lane", "[static][simd]",
                        capillary::all_rupture_criteria) {
  const lanes in{};
  const TestType crit{};
  batch8 r1, r2, h, V, gamma, theta;
  for (int k = 0; k < 8; ++k) {
    r1[k] = in.r1[k]; r2[k] = in.r2[k]; h[k] = in.h[k]; V[k] = in.V[k]; gamma[k] = in.gamma[k];
    theta[k] = in.theta[k];
  }
  const batch8 Lb = crit.distance(pair_geometry<B>{r1, r2, h, false}, fluid<B>{gamma, theta}, V);
  for (int k = 0; k < 8; ++k) {
    const double Ls = crit.distance(pair_geometry<raw<double>>{in.r1[k], in.r2[k], in.h[k], false},
                                    fluid<raw<double>>{in.gamma[k], in.theta[k]}, in.V[k]);
    CAPTURE(TestType::name, k);
    CHECK_THAT(Lb[k], test::within_rel(Ls, 1e-12, 1e-300));
  }
}

TEST_CASE("static: batch Bond number and repose angle equal the scalar ones lane by lane", "[static][simd]") {
  const double w[8] = {0.0, 0.001, 0.0025, 0.005, 0.01, 0.02, 0.03, 0.05};
  const double R[8] = {1e-3, 1e-3, 1.1e-3, 1e-3, 1e-3, 1.2e-3, 1e-3, 0.5e-3};
  batch8 wb, Rb;
  for (int k = 0; k < 8; ++k) { wb[k] = w[k]; Rb[k] = R[k]; }
  const auto c8 = [](double v) { return batch8::Constant(v); };
  const capillary::bond_inputs<B> ib{c8(0.072), c8(0.3), Rb, c8(2500), c8(1000), c8(9.81), wb};
  for (auto conv : {capillary::bond_convention::printed, capillary::bond_convention::consistent}) {
    const auto rb = capillary::bond_number(ib, conv);
    const batch8 ab = capillary::repose_angle_deg(ib, conv);
    for (int k = 0; k < 8; ++k) {
      const capillary::bond_inputs<raw<double>> is{0.072, 0.3, R[k], 2500, 1000, 9.81, w[k]};
      const auto rs = capillary::bond_number(is, conv);
      CAPTURE(k, int(conv));
      CHECK_THAT(rb.bond[k], test::within_rel(rs.bond, 1e-12, 1e-300));
      CHECK_THAT(rb.f_max[k], test::within_rel(rs.f_max, 1e-12, 1e-300));
      CHECK_THAT(rb.bridge_volume[k], test::within_rel(rs.bridge_volume, 1e-12, 1e-300));
      CHECK_THAT(ab[k], test::within_rel(capillary::repose_angle_deg(is, conv), 1e-12));
    }
  }
}

// ---- every law's body instantiates and agrees across scalar policies -------------------
// The result-type checks above only look at declarations; calling each law with raw<float>
// and si<double> instantiates the bodies. si<double> must equal raw<double> to rounding
// (Boost.Units roots/pow may take another libm path: 1e-12 relative). raw<float> is a
// smoke check for gross errors: 1e-4 relative + 1e-4 F0 absolute (F0 = 2 pi R gamma cos(theta)),
// since laws of the form F0 (1 - s) lose float digits where s -> 1 (near rupture).
TEMPLATE_LIST_TEST_CASE("static: every law agrees across raw<double>, si<double>, raw<float>", "[static][units]",
                        capillary::all_laws) {
  const lanes in{};
  const TestType law{};
  for (bool wall : {false, true})
    for (int k = 0; k < 8; ++k) {
      const double Fd = law.force(pair_geometry<raw<double>>{in.r1[k], in.r2[k], in.h[k], wall},
                                  fluid<raw<double>>{in.gamma[k], in.theta[k]}, in.V[k]);
      const S::force Fs =
          law.force(pair_geometry<S>{S::length::from_value(in.r1[k]), S::length::from_value(in.r2[k]),
                                     S::length::from_value(in.h[k]), wall},
                    fluid<S>{S::surface_tension::from_value(in.gamma[k]), S::angle::from_value(in.theta[k])},
                    S::volume::from_value(in.V[k]));
      const float Ff = law.force(pair_geometry<raw<float>>{float(in.r1[k]), float(in.r2[k]), float(in.h[k]), wall},
                                 fluid<raw<float>>{float(in.gamma[k]), float(in.theta[k])}, float(in.V[k]));
      const double F0 = 2 * capillary::constants<double>::pi * in.r1[k] * in.gamma[k] * std::cos(in.theta[k]);
      CAPTURE(TestType::name, wall, k);
      CHECK_THAT(Fs.value(), test::within_rel(Fd, 1e-12, 1e-300));
      CHECK_THAT(double(Ff), test::within_rel(Fd, 1e-4, 1e-4 * F0));
    }
}

TEST_CASE("static: batch liquid bookkeeping equals the scalar one lane by lane", "[static][simd]") {
  const lanes in{};
  batch8 r, w, N;
  for (int k = 0; k < 8; ++k) { r[k] = in.r1[k]; w[k] = 0.005 * (k + 1); N[k] = 1 + k; }
  const auto c8 = [](double v) { return batch8::Constant(v); };
  for (auto conv : {capillary::liquid_convention::corrected, capillary::liquid_convention::printed}) {
    const batch8 Vi = capillary::liquid_per_particle<B>(r, w, c8(2500), c8(1000), conv, N);
    const batch8 Vb = capillary::bridge_volume<B>(Vi, N, Vi.reverse(), N.reverse());
    const batch8 Vw = capillary::wall_bridge_volume<B>(Vi, N);
    for (int k = 0; k < 8; ++k) {
      const double vi = capillary::liquid_per_particle<raw<double>>(in.r1[k], 0.005 * (k + 1), 2500, 1000, conv, 1.0 + k);
      const double vj = capillary::liquid_per_particle<raw<double>>(in.r1[7 - k], 0.005 * (8 - k), 2500, 1000, conv, 8.0 - k);
      CAPTURE(k, int(conv));
      CHECK_THAT(Vi[k], test::within_rel(vi, test::eps_tol<double>(4)));
      CHECK_THAT(Vb[k], test::within_rel(capillary::bridge_volume<raw<double>>(vi, 1.0 + k, vj, 8.0 - k), test::eps_tol<double>(4)));
      CHECK_THAT(Vw[k], test::within_rel(capillary::wall_bridge_volume<raw<double>>(vi, 1.0 + k), test::eps_tol<double>(4)));
    }
  }
}

}  // namespace units_static_test
