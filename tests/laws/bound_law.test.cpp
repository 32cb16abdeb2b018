// capillary::bound_law (include/capillary/bound_law.hpp): a law bound to a fluid gives the
// law's own force for every entry of capillary::all_laws, in raw<double>, raw<float>,
// si<double> and raw<batch<8>>. Reference: law.force(g, f, V) itself (the bound form only
// moves the fluid's part, gamma cos(theta) for toroidal, to the binding).
// Tolerance: exact for laws without a fluid factor (the same call); for toroidal the product
// 2 pi R gamma cos(theta) is associated differently, a few ulps (test::eps_tol), and exact at
// theta = 0 (cos = 1), which keeps the DEM's dry-contact-angle runs bitwise unchanged.
#include <capillary/bound_law.hpp>
#include <capillary/laws.hpp>

#include "laws/zoo_support.hpp"
#include "support/approx.hpp"

namespace bound_law_test {  // one namespace per file: tests/CMakeLists.txt builds each target as one unit

using capillary::bind;
using capillary::fluid;
using capillary::pair_geometry;
using capillary::raw;

TEST_CASE("bound_law: toroidal and willett_analytic declare a fluid factor, a law without one is called as is",
          "[laws][bound]") {
  STATIC_REQUIRE(capillary::has_fluid_factor_v<capillary::laws::toroidal, raw<double>>);
  STATIC_REQUIRE(capillary::has_fluid_factor_v<capillary::laws::toroidal, capillary::si<double>>);
  STATIC_REQUIRE(capillary::has_fluid_factor_v<capillary::laws::toroidal, raw<capillary::batch<8>>>);
  STATIC_REQUIRE(capillary::has_fluid_factor_v<capillary::laws::lambert, raw<double>>);  // toroidal with lambda = 0
  STATIC_REQUIRE(capillary::has_fluid_factor_v<capillary::laws::willett_analytic, raw<double>>);  // Eq. 12's gamma cos(theta)
  STATIC_REQUIRE_FALSE(capillary::has_fluid_factor_v<capillary::laws::willett_numeric, raw<double>>);
  STATIC_REQUIRE(std::is_trivially_copyable_v<capillary::bound_law<capillary::laws::toroidal, raw<double>>>);
  const capillary::laws::toroidal law{};
  const fluid<raw<double>> f{0.072, 0.3};
  CHECK(law.fluid_factor(f) == 0.072 * std::cos(0.3));
  CHECK(capillary::laws::willett_analytic{}.fluid_factor(f) == 0.072 * std::cos(0.3));
}

TEMPLATE_LIST_TEST_CASE("bound_law: equals law.force in every policy", "[laws][bound]", capillary::all_laws) {
  const TestType law{};
  constexpr bool factored = capillary::has_fluid_factor_v<TestType, raw<double>>;
  using S = capillary::si<double>;
  using B = zoo::batch_points::B;
  const zoo::batch_points in;
  for (bool wall : {false, true}) {
    const pair_geometry<B> gb{in.r1, in.r2, in.h, wall};
    const fluid<B> fb{in.gamma, in.theta};
    const B::force Fb = law.force(gb, fb, in.V);
    const B::force Fb_bound = bind(law, fb).force(gb, in.V);
    for (int k = 0; k < 8; ++k) {
      const zoo::point& p = zoo::points[k];
      CAPTURE(TestType::name, k, wall, p.theta);
      const pair_geometry<raw<double>> g{p.r1, p.r2, p.h, wall};
      const fluid<raw<double>> f{p.gamma, p.theta};
      const double F = law.force(g, f, p.V);
      const double Fbound = bind(law, f).force(g, p.V);
      const pair_geometry<raw<float>> gf{float(p.r1), float(p.r2), float(p.h), wall};
      const fluid<raw<float>> ff{float(p.gamma), float(p.theta)};
      const float Ff = law.force(gf, ff, float(p.V));
      const float Ff_bound = bind(law, ff).force(gf, float(p.V));
      const pair_geometry<S> gs{S::length::from_value(p.r1), S::length::from_value(p.r2), S::length::from_value(p.h),
                                wall};
      const fluid<S> fs{S::surface_tension::from_value(p.gamma), S::angle::from_value(p.theta)};
      const S::force Fs = law.force(gs, fs, S::volume::from_value(p.V));
      const S::force Fs_bound = bind(law, fs).force(gs, S::volume::from_value(p.V));
      if (!factored || p.theta == 0.0) {
        CHECK(Fbound == F);
        CHECK(Ff_bound == Ff);
        CHECK(Fs_bound.value() == Fs.value());
        CHECK(Fb_bound[k] == Fb[k]);
      } else {
        CHECK_THAT(Fbound, test::within_rel(F, test::eps_tol<double>()));
        CHECK_THAT(double(Ff_bound), test::within_rel(double(Ff), test::eps_tol<float>()));
        CHECK_THAT(Fs_bound.value(), test::within_rel(Fs.value(), test::eps_tol<double>()));
        CHECK_THAT(Fb_bound[k], test::within_rel(Fb[k], test::eps_tol<double>()));
      }
    }
  }
}

}  // namespace bound_law_test
