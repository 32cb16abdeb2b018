// SPDX-License-Identifier: MIT
/// \file
/// \brief The fixed force-law benchmark workload (core issue, bench/ item).
///
/// 4096 sphere-sphere pairs: r1, r2 uniform in [1.0, 1.25] mm, gap uniform in [0, 0.5] mm,
/// V uniform in [1e-12, 1e-10] m^3; gamma = 0.072 N/m, theta = 20 deg, lambda = 0.1 (the
/// laws' default). Generated once from a fixed seed with std::mt19937_64 and an explicit
/// 53-bit transform (std::uniform_real_distribution is not specified bit-exactly, so the
/// inputs would otherwise differ between standard libraries).
#pragma once

#include <capillary/constants.hpp>

#include <cstddef>
#include <cstdint>
#include <random>

namespace capillary::bench {

inline constexpr std::size_t n_pairs = 4096;
inline constexpr std::uint64_t seed = 20261213;
inline constexpr double gamma = 0.072;                                // N/m
inline constexpr double theta = 20.0 * capillary::constants<double>::pi / 180.0;  // rad
inline constexpr double lambda = 0.1;                                 // Eq. 4

/// Structure-of-arrays input, SI values. Aligned for the batch loads.
struct workload {
  alignas(64) double r1[n_pairs];
  alignas(64) double r2[n_pairs];
  alignas(64) double gap[n_pairs];
  alignas(64) double V[n_pairs];
};

/// u in [0, 1) from the top 53 bits of one draw.
inline double unit_interval(std::mt19937_64& g) { return double(g() >> 11) * 0x1.0p-53; }
inline double uniform(std::mt19937_64& g, double a, double b) { return a + (b - a) * unit_interval(g); }

/// The workload, generated on first use (draw order per pair: r1, r2, gap, V).
inline const workload& the_workload() {
  static const workload* w = [] {
    auto* p = new workload;
    std::mt19937_64 g(seed);
    for (std::size_t i = 0; i < n_pairs; ++i) {
      p->r1[i] = uniform(g, 1.0e-3, 1.25e-3);
      p->r2[i] = uniform(g, 1.0e-3, 1.25e-3);
      p->gap[i] = uniform(g, 0.0, 0.5e-3);
      p->V[i] = uniform(g, 1e-12, 1e-10);
    }
    return p;
  }();
  return *w;
}

/// The plain vectorisable C loop of laws/toroidal.hpp (defined in c_reference.cpp, a
/// separate translation unit built with -fno-math-errno -fno-trapping-math so that GCC
/// vectorises it). Same formula, same operation order as the law.
void toroidal_c_loop(std::size_t n, const double* r1, const double* r2, const double* gap,
                     const double* V, double gamma, double theta, double lambda, double* out);

}  // namespace capillary::bench
