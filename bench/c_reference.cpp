// SPDX-License-Identifier: MIT
// The anchor for the batch policy: laws/toroidal.hpp (paper Eqs. 3-4) written as a plain
// C-style loop over structure-of-arrays inputs, the way one writes a loop for GCC's
// auto-vectoriser: restrict pointers, no calls in the loop, the loop-invariant factor
// 2 pi gamma cos(theta) hoisted, branches as conditional expressions on values computed
// unconditionally. This file is built with -O3 -fno-math-errno -fno-trapping-math (see
// bench/CMakeLists.txt): without them GCC 12 keeps sqrt's errno branch and refuses to
// if-convert the comparisons, and the loop stays scalar. `-fopt-info-vec` confirms
// "loop vectorized" for the loop below (docs/performance.md).
#include <capillary/constants.hpp>
#include "workload.hpp"

#include <cmath>

namespace capillary::bench {

void toroidal_c_loop(std::size_t n, const double* __restrict r1, const double* __restrict r2,
                     const double* __restrict gap, const double* __restrict V, double gamma,
                     double theta, double lambda, double* __restrict out) {
  const double pi = capillary::constants<double>::pi;
  const double F0_per_R = 2 * pi * gamma * std::cos(theta);
  for (std::size_t i = 0; i < n; ++i) {
    const double R = 2 * r1[i] * r2[i] / (r1[i] + r2[i]);      // Eq. 3 harmonic mean
    const double lR = lambda * R;                               // Eq. 4 minimum gap
    const double h = gap[i] < lR ? lR : gap[i];
    const double root = std::sqrt(h * h + 2 * V[i] / (pi * R));
    const double q = h / root;
    const double s = h > 0 ? q : 0.0;
    const double F = F0_per_R * R * (1 - s);                    // Eq. 3
    out[i] = V[i] > 0 ? F : 0.0;                                // no liquid, no bridge
  }
}

}  // namespace capillary::bench
