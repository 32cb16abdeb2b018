// Rupture criteria: Lian et al. 1993 (paper Eq. 7) and Willett et al. 2000 (Eq. 15), each a
// separate selectable piece listed in capillary::all_rupture_criteria.
#include <capillary/constants.hpp>
#include <capillary/laws.hpp>
#include <capillary/simd/eigen.hpp>
#include <capillary/units/boost_units.hpp>

#include "support/approx.hpp"

#include <cmath>
#include <cstring>
#include <set>
#include <string>

namespace rupture_test {  // one namespace per file: tests/CMakeLists.txt builds each target as one unit

using capillary::fluid;
using capillary::pair_geometry;
using capillary::raw;
using capillary::laws::lian_rupture;
using capillary::laws::willett_rupture;

namespace {
constexpr double pi = capillary::constants<double>::pi;
constexpr double deg = pi / 180;

template <class C>
double dist(double r1, double r2, double V, double theta, bool wall = false) {
  const pair_geometry<raw<double>> g{r1, r2, 0.0, wall};
  return C{}.distance(g, fluid<raw<double>>{0.072, theta}, V);
}
}  // namespace

// Provenance: /usr/bin/python3 + mpmath at 40 digits (script in docs/laws/willett_numeric.md):
//   Lian (Eq. 7):     L = (1 + theta/2) V^(1/3)
//   Willett (Eq. 15): S_c = R (1 + theta/2) (V*^(1/3) + 0.1 V*^(2/3)), V* = V/R^3,
//                     R = 2 r1 r2/(r1+r2), wall R = 2 r1.
// Tolerance 1e-14 relative: cbrt and a few products in double (measured <= 2.2e-16 here).
TEST_CASE("rupture: Lian Eq. 7 reference values", "[laws][rupture][lian]") {
  CHECK_THAT(dist<lian_rupture>(1e-3, 1e-3, 1e-11, 0.0), test::within_rel(0.00021544346900318837, 1e-14));
  CHECK_THAT(dist<lian_rupture>(1e-3, 1.25e-3, 5e-11, 20 * deg), test::within_rel(0.00043270162926249441, 1e-14));
  // Independent of the radii and of the wall flag.
  CHECK(dist<lian_rupture>(1e-3, 1.25e-3, 5e-11, 20 * deg) == dist<lian_rupture>(3e-3, 1e-4, 5e-11, 20 * deg));
  CHECK(dist<lian_rupture>(1e-3, 1e-3, 5e-11, 20 * deg, true) == dist<lian_rupture>(1e-3, 1e-3, 5e-11, 20 * deg));
}

TEST_CASE("rupture: Willett Eq. 15 reference values", "[laws][rupture][willett]") {
  CHECK_THAT(dist<willett_rupture>(1e-3, 1e-3, 1e-11, 0.0), test::within_rel(0.00022008505783680115, 1e-14));
  CHECK_THAT(dist<willett_rupture>(1e-3, 1.25e-3, 5e-11, 20 * deg), test::within_rel(0.00044704840714793881, 1e-14));
  CHECK_THAT(dist<willett_rupture>(1e-3, 1e-3, 5e-11, 20 * deg, true), test::within_rel(0.00044067206142107463, 1e-14));
  // Wall is the r2 -> inf limit of the pair formula.
  CHECK_THAT(dist<willett_rupture>(1e-3, 1e6, 5e-11, 20 * deg), test::within_rel(dist<willett_rupture>(1e-3, 1e-3, 5e-11, 20 * deg, true), 1e-8));
  CHECK(dist<willett_rupture>(1e-3, 1.7e-3, 5e-11, 20 * deg) == dist<willett_rupture>(1.7e-3, 1e-3, 5e-11, 20 * deg));
}

TEST_CASE("rupture: Willett Eq. 15 is Lian's full gap plus a finite-volume term", "[laws][rupture][limits]") {
  // S_c / L_Lian = 1 + 0.1 V*^(1/3) exactly (same (1 + theta/2) factor): both are full gaps.
  const double r = 1e-3;
  for (double vstar : {1e-6, 1e-4, 1e-2, 0.1})
    for (double th : {0.0, 25 * deg, 50 * deg}) {
      const double V = vstar * r * r * r;
      const double ratio = dist<willett_rupture>(r, r, V, th) / dist<lian_rupture>(r, r, V, th);
      CAPTURE(vstar, th);
      CHECK_THAT(ratio, test::within_rel(1 + 0.1 * std::cbrt(vstar), 1e-14));
    }
}

TEST_CASE("rupture: every criterion is finite, > 0, increasing in V and theta", "[laws][rupture][conformance]") {
  std::set<std::string> names;
  capillary::for_each_type(capillary::all_rupture_criteria{}, [&](auto c) {
    using C = decltype(c);
    names.insert(C::name);
    CHECK(std::strlen(C::citation_key) > 0);
    for (double ratio : {1.0, 1.25, 3.0})
      for (double th : {0.0, 20 * deg, 50 * deg}) {
        double previous = 0;
        for (double vstar : {1e-5, 1e-4, 1e-3, 1e-2, 0.1}) {
          const double V = vstar * 1e-9;
          const double d = dist<C>(1e-3, ratio * 1e-3, V, th);
          CAPTURE(C::name, ratio, th, vstar);
          REQUIRE(std::isfinite(d));
          REQUIRE(d > previous);
          REQUIRE(dist<C>(1e-3, ratio * 1e-3, V, th + 5 * deg) > d);
          previous = d;
        }
      }
  });
  CHECK(names.size() == capillary::all_rupture_criteria::size);  // names are unique
  // Every law's default_rupture is a listed criterion (also a static_assert in laws.hpp).
  capillary::for_each_type(capillary::all_laws{}, [&](auto law) {
    using C = typename decltype(law)::default_rupture;
    CAPTURE(decltype(law)::name);
    STATIC_REQUIRE(capillary::is_rupture_criterion_v<C>);
    CHECK(names.count(C::name) == 1);
  });
}

TEST_CASE("rupture: policies (float, si<double>, batch<8>)", "[laws][rupture][policies]") {
  // float: cbrt and products, 1e-6 relative (measured worst 2.7e-7 over 1e5 samples, Eq. 15).
  const pair_geometry<raw<float>> gf{1e-3f, 1.25e-3f, 0.0f, false};
  const fluid<raw<float>> ff{0.072f, float(20 * deg)};
  CHECK_THAT(double(willett_rupture{}.distance(gf, ff, 5e-11f)), test::within_rel(0.00044704840714793881, 1e-6));
  CHECK_THAT(double(lian_rupture{}.distance(gf, ff, 5e-11f)), test::within_rel(0.00043270162926249441, 1e-6));
  // si<double>: the raw value.
  using namespace capillary::units;
  using S = capillary::si<double>;
  const auto gs = pair_geometry<S>::spheres(millimeters(1.0), millimeters(1.25), millimeters(0.0));
  const fluid<S> fs{0.072 * newtons / meter, degrees(20.0)};
  CHECK_THAT(willett_rupture{}.distance(gs, fs, S::volume(5e-11 * cubic_meters)).value(),
             test::within_rel(0.00044704840714793881, 1e-14));
  CHECK_THAT(lian_rupture{}.distance(gs, fs, S::volume(5e-11 * cubic_meters)).value(),
             test::within_rel(0.00043270162926249441, 1e-14));
  // batch<8>: lane by lane equal to the scalar criterion (cbrt is applied per lane with std::cbrt).
  using B = capillary::batch<8>;
  B r1, r2, V, th;
  for (int i = 0; i < 8; ++i) {
    r1[i] = 1e-3 * (1 + 0.1 * i);
    r2[i] = 1e-3 * (2 - 0.2 * i);
    V[i] = 1e-12 * (1 + 7 * i);
    th[i] = 7 * i * deg;
  }
  const pair_geometry<raw<B>> gb{r1, r2, B::Zero(), false};
  const fluid<raw<B>> fb{B::Constant(0.072), th};
  const B dw = willett_rupture{}.distance(gb, fb, V);
  const B dl = lian_rupture{}.distance(gb, fb, V);
  for (int i = 0; i < 8; ++i) {
    CHECK_THAT(dw[i], test::within_rel(dist<willett_rupture>(r1[i], r2[i], V[i], th[i]), test::eps_tol<double>(4)));
    CHECK_THAT(dl[i], test::within_rel(dist<lian_rupture>(r1[i], r2[i], V[i], th[i]), test::eps_tol<double>(4)));
  }
}

}  // namespace rupture_test
