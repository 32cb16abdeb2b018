// SPDX-License-Identifier: MIT
/// \file
/// \brief Adaptive Gauss-Kronrod quadrature (7-point Gauss, 15-point Kronrod) of a scalar
///        function on a finite interval, for the work integrals of bridge_energy.hpp.
///
/// Reference: R. Piessens, E. de Doncker-Kapenga, C.W. Ueberhuber, D.K. Kahaner, QUADPACK
///            (Springer 1983), routines QK15 (the rule, nodes and weights below) and QAG (the
///            globally adaptive bisection of the interval with the largest error estimate). GSL's
///            gsl_integration_qag with GSL_INTEG_GAUSS15 is the same algorithm.
/// Why not GSL: the core headers depend on the standard library only (GSL is confined to
///            capillary::meniscus), and the bridge energy is wanted in the core and in
///            capillary::dem. The rule is about forty lines; tests/core/quadrature.test.cpp checks
///            its nodes and weights (exact for polynomials up to degree 22, the 7-point Gauss
///            part up to degree 13) and the adaptive loop on integrands with a kink and with an
///            integrable square-root singularity.
/// Error estimate: |K15 - G7| per interval (QUADPACK's rescaling of that difference is left out:
///            the plain difference over-estimates the error of a converged K15 result, which is
///            what a caller asking for a tolerance wants).
#pragma once

#include <capillary/require_cxx17.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace capillary::quadrature {

/// Result of an integration.
struct result {
  double value = 0;      ///< the integral (the sum of the K15 results of the final intervals)
  double abs_error = 0;  ///< estimated absolute error (sum of |K15 - G7| over the intervals)
  int intervals = 0;     ///< intervals in the final partition
  bool converged = false;  ///< abs_error <= max(abs_tol, rel_tol |value|) was reached
};

/// K15 and G7 on one interval.
struct panel {
  double a, b;
  double kronrod, error;
};

namespace detail {
// QK15 (QUADPACK): Kronrod abscissae xk[0..7] on [-1, 1] (xk[1], xk[3], xk[5], xk[7] are the
// 7-point Gauss abscissae), Kronrod weights wk, Gauss weights wg of xk[1], xk[3], xk[5], xk[7].
inline constexpr double xk[8] = {0.991455371120812639206854697526329, 0.949107912342758524526189684047851,
                                 0.864864423359769072789712788640926, 0.741531185599394439863864773280788,
                                 0.586087235467691130294144845693013, 0.405845151377397166906606412076961,
                                 0.207784955007898467600689403773245, 0.000000000000000000000000000000000};
inline constexpr double wk[8] = {0.022935322010529224963732008058970, 0.063092092629978553290700663189204,
                                 0.104790010322250183839876322541518, 0.140653259715525918745189590510238,
                                 0.169004726639267902826583426598550, 0.190350578064785409913256402421014,
                                 0.204432940075298892414161999234649, 0.209482141084727828012999174891714};
inline constexpr double wg[4] = {0.129484966168869693270611432679082, 0.279705391489276667901467771423780,
                                 0.381830050505118944950369775488975, 0.417959183673469387755102040816327};
}  // namespace detail

/// The 15-point Kronrod and 7-point Gauss rules of f on [a, b] (one panel, no adaptation).
template <class F>
panel gauss_kronrod15(const F& f, double a, double b) {
  const double c = 0.5 * (a + b), half = 0.5 * (b - a);
  const double fc = f(c);
  double k = detail::wk[7] * fc, g = detail::wg[3] * fc;
  for (int j = 0; j < 7; ++j) {
    const double dx = half * detail::xk[j];
    const double s = f(c - dx) + f(c + dx);
    k += detail::wk[j] * s;
    if (j % 2 == 1) g += detail::wg[j / 2] * s;
  }
  return {a, b, k * half, std::abs((k - g) * half)};
}

/// Integral of f over [a, b] (a > b gives minus the integral over [b, a]) to
/// max(abs_tol, rel_tol |I|), bisecting the interval with the largest error first, with at
/// most max_intervals intervals. `breaks` (optional, any order, points outside (a, b) ignored)
/// start the partition at points where f has a kink (an Eq. 4 clamp, contact), so the
/// adaptation needs not find them. f must be finite on [a, b] (it is not evaluated at a or b).
template <class F>
result integrate(const F& f, double a, double b, double abs_tol, double rel_tol, int max_intervals = 500,
                 const std::vector<double>& breaks = {}) {
  result r;
  if (a == b) {
    r.converged = true;
    return r;
  }
  if (a > b) {
    r = integrate(f, b, a, abs_tol, rel_tol, max_intervals, breaks);
    r.value = -r.value;
    return r;
  }
  std::vector<double> points{a};
  for (double x : breaks)
    if (x > a && x < b) points.push_back(x);
  points.push_back(b);
  std::sort(points.begin(), points.end());
  std::vector<panel> parts;
  parts.reserve(std::size_t(max_intervals > 0 ? max_intervals : 1));
  for (std::size_t i = 0; i + 1 < points.size(); ++i)
    if (points[i + 1] > points[i]) parts.push_back(gauss_kronrod15(f, points[i], points[i + 1]));
  for (;;) {
    double value = 0, error = 0;
    std::size_t worst = 0;
    for (std::size_t i = 0; i < parts.size(); ++i) {
      value += parts[i].kronrod;
      error += parts[i].error;
      if (parts[i].error > parts[worst].error) worst = i;
    }
    r = {value, error, int(parts.size()), std::isfinite(value) && error <= std::max(abs_tol, rel_tol * std::abs(value))};
    if (r.converged || !std::isfinite(value) || int(parts.size()) >= max_intervals) return r;
    const panel w = parts[worst];
    const double m = 0.5 * (w.a + w.b);
    if (!(m > w.a && m < w.b)) return r;  // the interval cannot be split in double any more
    parts[worst] = gauss_kronrod15(f, w.a, m);
    parts.push_back(gauss_kronrod15(f, m, w.b));
  }
}

}  // namespace capillary::quadrature
