// Tests of the adaptive Gauss-Kronrod quadrature of include/capillary/quadrature.hpp: the
// nodes and weights through the exactness of the rules on polynomials (a wrong digit in a
// node or weight breaks it), and the adaptive loop on integrals with known closed forms.
#include <capillary/quadrature.hpp>

#include "support/approx.hpp"

#include <cmath>

namespace quadrature_test {  // one namespace per file: tests/CMakeLists.txt builds each target as one unit

namespace q = capillary::quadrature;

// The 15-point Kronrod rule integrates polynomials up to degree 3*7+1 = 22 exactly, its
// embedded 7-point Gauss rule up to degree 2*7-1 = 13 (Kronrod 1965; QUADPACK QK15), so on
// [-1, 1] K15 of x^k must be 2/(k+1) for even k <= 22 and 0 for odd k, and |K15 - G7| (the
// error estimate) must vanish for k <= 13 and not for k = 14. Tolerance: a few ulp of the
// sum of 15 products (1e-15 absolute; the exact values are at most 2).
TEST_CASE("quadrature: K15 exact to degree 22, G7 to degree 13", "[core][quadrature]") {
  for (int k = 0; k <= 22; ++k) {
    const q::panel p = q::gauss_kronrod15([k](double x) { return std::pow(x, k); }, -1.0, 1.0);
    const double exact = k % 2 == 0 ? 2.0 / (k + 1) : 0.0;
    CAPTURE(k);
    CHECK(std::abs(p.kronrod - exact) <= 1e-15);
    if (k <= 13) CHECK(p.error <= 1e-15);
  }
  const q::panel p14 = q::gauss_kronrod15([](double x) { return std::pow(x, 14); }, -1.0, 1.0);
  CHECK(p14.error > 1e-6);
  // Degree 24 is beyond K15: the rule must not be exact (else the test above proves little).
  const q::panel p24 = q::gauss_kronrod15([](double x) { return std::pow(x, 24); }, -1.0, 1.0);
  CHECK(std::abs(p24.kronrod - 2.0 / 25) > 1e-9);
}

TEST_CASE("quadrature: adaptive integration of a kink and of a square-root singularity", "[core][quadrature]") {
  // integral_0^2 |x - 1.3| dx = (1.3^2 + 0.7^2) / 2 = 1.09 (two triangles).
  const auto kink = [](double x) { return std::abs(x - 1.3); };
  const q::result a = q::integrate(kink, 0.0, 2.0, 0.0, 1e-12);
  CHECK(a.converged);
  CHECK_THAT(a.value, test::within_rel(1.09, 1e-11));
  // With the kink as a break point both panels are linear: exact at once.
  const q::result b = q::integrate(kink, 0.0, 2.0, 0.0, 1e-12, 500, {1.3, 5.0, -1.0});
  CHECK(b.converged);
  CHECK(b.intervals == 2);
  CHECK_THAT(b.value, test::within_rel(1.09, 1e-14));
  // integral_0^1 sqrt(x) dx = 2/3: unbounded derivative at 0, as a bridge force near a fold.
  const q::result c = q::integrate([](double x) { return std::sqrt(x); }, 0.0, 1.0, 0.0, 1e-11);
  CHECK(c.converged);
  CHECK_THAT(c.value, test::within_rel(2.0 / 3.0, 1e-10));
  // Reversed limits give minus the integral; equal limits give 0.
  const q::result d = q::integrate([](double x) { return std::exp(x); }, 1.0, 0.0, 0.0, 1e-12);
  CHECK_THAT(d.value, test::within_rel(-(std::exp(1.0) - 1.0), 1e-12));
  CHECK(q::integrate([](double x) { return x; }, 0.5, 0.5, 0.0, 1e-12).value == 0.0);
}

TEST_CASE("quadrature: an interval budget too small is reported, not hidden", "[core][quadrature]") {
  // 1/sqrt(x) on [1e-300, 1]: the tolerance 1e-14 needs far more than 3 intervals.
  const q::result r = q::integrate([](double x) { return 1 / std::sqrt(x); }, 1e-300, 1.0, 0.0, 1e-14, 3);
  CHECK_FALSE(r.converged);
  CHECK(r.intervals == 3);
}

}  // namespace quadrature_test
