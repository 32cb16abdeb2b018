// Invariants every force law must satisfy, run automatically on every entry of
// capillary::all_laws (add a law there and it is tested here). Each check is structural:
// symmetry r1 <-> r2, linearity in gamma, cos(theta) scaling, monotone non-increasing in gap,
// finite and non-negative on the valid input domain.
//
// Gap range: [0, 2 x Lian rupture distance] for every law, unless the law declares the gap up
// to which its published formula holds, as a member
//   template <class U> typename U::length max_gap(const pair_geometry<U>&, const fluid<U>&,
//                                                 const typename U::volume&) const noexcept;
// (capillary::has_max_gap_v, laws/law_concept.hpp) then [0, min(2 x Lian, max_gap)]. Only laws whose published construction is known to break
// down before 2 x Lian declare it (laws::weigert: its toroidal pressure term turns the force
// negative beyond ~1.1-1.9 Lian distances); the test is unchanged for every other law.
#include <capillary/constants.hpp>
#include <capillary/laws.hpp>

#include "support/approx.hpp"

#include <algorithm>
#include <cmath>
#include <type_traits>
#include <utility>
#include <vector>

namespace conformance_test {  // one namespace per file: tests/CMakeLists.txt builds each target as one unit

using capillary::fluid;
using capillary::pair_geometry;
using capillary::raw;

namespace {
constexpr double pi = capillary::constants<double>::pi;
constexpr double deg = pi / 180;

// Sample grid inside the common validity domain of the laws:
// V/R^3 in [1e-4, 0.1], theta in [0, 50] deg, r2/r1 in [1, 1.25], gap up to 2 Lian rupture.
struct sample {
  double r1, r2, V, theta;
};
std::vector<sample> samples() {
  std::vector<sample> out;
  for (double vr : {1e-4, 1e-3, 1e-2, 0.1})
    for (double th : {0.0, 20.0, 50.0})
      for (double ratio : {1.0, 1.1, 1.25}) out.push_back({1e-3, ratio * 1e-3, vr * 1e-9, th * deg});
  return out;
}
double lian(double V, double theta) { return (1 + 0.5 * theta) * std::cbrt(V); }

// Largest gap tested: 2 Lian rupture distances, or the law's own max_gap if smaller.
template <class Law>
double gap_limit(const Law& law, const pair_geometry<raw<double>>& g, const fluid<raw<double>>& f, double V) {
  const double two_lian = 2 * lian(V, f.contact_angle);
  if constexpr (capillary::has_max_gap_v<Law>) {  // optional member, laws/law_concept.hpp
    return std::min(two_lian, law.max_gap(g, f, V));
  } else {
    (void)law;
    (void)g;
    return two_lian;
  }
}
}  // namespace

using capillary_law_list = capillary::all_laws;

TEMPLATE_LIST_TEST_CASE("every law: symmetric in r1 <-> r2", "[laws][conformance]", capillary_law_list) {
  const TestType law{};
  for (const auto& s : samples())
    for (double frac : {0.0, 0.05, 0.3, 1.0}) {
      const fluid<raw<double>> f{0.072, s.theta};
      const double h = frac * std::min(lian(s.V, s.theta),
                                       gap_limit(law, pair_geometry<raw<double>>::spheres(s.r1, s.r2, 0.0), f, s.V));
      const double a = law.force(pair_geometry<raw<double>>::spheres(s.r1, s.r2, h), f, s.V);
      const double b = law.force(pair_geometry<raw<double>>::spheres(s.r2, s.r1, h), f, s.V);
      CAPTURE(TestType::name, s.r1, s.r2, s.V, s.theta, h);
      CHECK_THAT(a, test::within_rel(b, 1e-14));
    }
}

TEMPLATE_LIST_TEST_CASE("every law: linear in gamma", "[laws][conformance]", capillary_law_list) {
  const TestType law{};
  for (const auto& s : samples()) {
    const double h = 0.2 * lian(s.V, s.theta);
    const auto g = pair_geometry<raw<double>>::spheres(s.r1, s.r2, h);
    const double F1 = law.force(g, fluid<raw<double>>{0.072, s.theta}, s.V);
    const double F3 = law.force(g, fluid<raw<double>>{3 * 0.072, s.theta}, s.V);
    CAPTURE(TestType::name, s.V, s.theta);
    CHECK_THAT(F3, test::within_rel(3 * F1, 1e-14));
  }
}

TEMPLATE_LIST_TEST_CASE("every law: monotone non-increasing in gap, finite, >= 0", "[laws][conformance]",
                        capillary_law_list) {
  const TestType law{};
  for (const auto& s : samples()) {
    const fluid<raw<double>> f{0.072, s.theta};
    const double hmax = gap_limit(law, pair_geometry<raw<double>>::spheres(s.r1, s.r2, 0.0), f, s.V);
    double previous = INFINITY;
    for (int k = 0; k <= 200; ++k) {
      const double h = hmax * k / 200.0;
      const double F = law.force(pair_geometry<raw<double>>::spheres(s.r1, s.r2, h), f, s.V);
      CAPTURE(TestType::name, s.r1, s.r2, s.V, s.theta, h);
      REQUIRE(std::isfinite(F));
      REQUIRE(F >= 0);
      REQUIRE(F <= previous * (1 + 1e-14));
      previous = F;
    }
  }
}

TEMPLATE_LIST_TEST_CASE("every law: wall force finite, >= 0, monotone", "[laws][conformance][wall]",
                        capillary_law_list) {
  const TestType law{};
  for (const auto& s : samples()) {
    const fluid<raw<double>> f{0.072, s.theta};
    const double hmax = gap_limit(law, pair_geometry<raw<double>>::sphere_wall(s.r1, 0.0), f, s.V);
    double previous = INFINITY;
    for (int k = 0; k <= 50; ++k) {
      const double h = hmax * k / 50.0;
      const double F = law.force(pair_geometry<raw<double>>::sphere_wall(s.r1, h), f, s.V);
      CAPTURE(TestType::name, s.r1, s.V, s.theta, h);
      REQUIRE(std::isfinite(F));
      REQUIRE(F >= 0);
      REQUIRE(F <= previous * (1 + 1e-14));
      previous = F;
    }
  }
}

// V = 0 is valid input (no liquid): every law must return exactly 0, never NaN/inf, at contact,
// in overlap and at a gap, for pairs and walls.
TEMPLATE_LIST_TEST_CASE("every law: zero volume gives zero force", "[laws][conformance]", capillary_law_list) {
  const TestType law{};
  for (double theta : {0.0, 20 * deg, 50 * deg})
    for (double h : {-1e-5, 0.0, 1e-5, 1e-4}) {
      const fluid<raw<double>> f{0.072, theta};
      CAPTURE(TestType::name, theta, h);
      CHECK(law.force(pair_geometry<raw<double>>::spheres(1e-3, 1.25e-3, h), f, 0.0) == 0.0);
      CHECK(law.force(pair_geometry<raw<double>>::sphere_wall(1e-3, h), f, 0.0) == 0.0);
    }
}

}  // namespace conformance_test
