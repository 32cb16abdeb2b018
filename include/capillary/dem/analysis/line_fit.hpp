// SPDX-License-Identifier: MIT
/// \file
/// \brief Ordinary least-squares straight line y = a + b x, used by the repose-angle metrics.
///
/// Two-pass (mean-centred) sums, so heights of order 1e-2 m fitted over radii of order 1e-2 m
/// keep full precision. Standard library only.
#pragma once

#include <capillary/require_cxx17.hpp>

#include <cmath>
#include <cstddef>

namespace capillary::dem::analysis {

/// Result of a straight-line fit y = intercept + slope * x.
struct line_fit {
  double intercept = 0;   ///< a
  double slope = 0;       ///< b
  double r2 = 0;          ///< coefficient of determination (1 for collinear points)
  std::size_t points = 0; ///< number of (x, y) pairs used
  bool valid = false;     ///< false when fewer than 2 points or all x equal
};

/// Least-squares line through (x[i], y[i]), i < n. Invalid (valid = false) when n < 2 or the
/// x values have zero spread; never produces NaN for finite input.
inline line_fit fit_line(const double* x, const double* y, std::size_t n) noexcept {
  line_fit f;
  f.points = n;
  if (n < 2) return f;
  double mx = 0, my = 0;
  for (std::size_t i = 0; i < n; ++i) {
    mx += x[i];
    my += y[i];
  }
  mx /= double(n);
  my /= double(n);
  double sxx = 0, sxy = 0, syy = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double dx = x[i] - mx, dy = y[i] - my;
    sxx += dx * dx;
    sxy += dx * dy;
    syy += dy * dy;
  }
  if (!(sxx > 0)) return f;
  f.slope = sxy / sxx;
  f.intercept = my - f.slope * mx;
  f.r2 = syy > 0 ? (sxy * sxy) / (sxx * syy) : 1.0;
  f.valid = true;
  return f;
}

}  // namespace capillary::dem::analysis
