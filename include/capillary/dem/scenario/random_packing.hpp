// SPDX-License-Identifier: MIT
/// \file
/// \brief The hollow-cylinder test's initial beads: radii drawn up to the target mass, placed
///        by random sequential addition without overlap in a column of the cylinder.
///
/// Radii are number-uniform in [r_min, r_max] until the next bead would exceed the card's
/// target mass. The beads are then placed at random, one after the other, in a column of the
/// cylinder at solid fraction `generate_fraction` above the base plane z = 0; a draw that
/// overlaps an earlier bead is drawn again (the column grows by one bead diameter after every
/// 2,000 failed draws of one bead). Overlap tests use a cell grid of its own (cell = one
/// largest bead diameter), independent of the engine's neighbour list. A lattice start is not
/// used: its settled packing is ordered enough to stand as a free column when the cylinder is
/// lifted (docs/test-procedure.md section 2).
///
/// One std::mt19937_64 seeded with the card's seed draws everything, through detail::unit(), so that
/// the packing is the same bits with any standard library.
#pragma once

#include <capillary/require_cxx17.hpp>

#include <capillary/constants.hpp>
#include <capillary/dem/scenario/cylinder_test.hpp>
#include <capillary/errors.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <random>
#include <vector>

namespace capillary::dem::scenario {

namespace detail {
/// u in [0, 1) from the top 53 bits of one draw (bit-exact across standard libraries).
inline double unit(std::mt19937_64& g) { return double(g() >> 11) * 0x1.0p-53; }
}  // namespace detail

/// The initial beads, ordered bottom to top (memory order follows height).
struct random_column {
  std::vector<double> x, y, z, r;  ///< centres and radii [m]
  double mass = 0;                 ///< total mass [kg]
};

/// Draws the radii and places the beads of `card` (see the file comment). Throws
/// capillary::invalid_argument when the target mass is below one bead's.
inline random_column random_packing(const cylinder_test& card) {
  std::mt19937_64 g(card.seed);
  const double Rc = 0.5 * card.diameter, r1 = card.r_max;
  const double target = card.mass_target();
  const double pi = constants<double>::pi;
  // Radii first: number-uniform in [r_min, r_max] until the next bead would exceed the mass.
  std::vector<double> radii;
  double mass = 0, vol = 0;
  for (;;) {
    const double r = card.r_min + (card.r_max - card.r_min) * detail::unit(g);
    const double v = 4.0 / 3.0 * pi * r * r * r;
    if (mass + v * card.rho_s > target) break;
    radii.push_back(r);
    mass += v * card.rho_s;
    vol += v;
  }
  if (radii.empty()) throw invalid_argument("target_mass", target, "at least one bead's mass", "kg");
  // The column: its height holds the beads at solid fraction generate_fraction.
  const double R_in = Rc - 1.01 * r1;
  double Z = vol / (card.generate_fraction * pi * R_in * R_in) + 2 * r1;
  const double cell = 2 * r1;
  const int nc_xy = int(std::ceil(2 * Rc / cell)) + 1;
  std::vector<std::vector<std::size_t>> grid;
  std::vector<double> px, py, pz;
  int nc_z = 0;
  const auto key = [&](double x, double y, double z, int& cx, int& cy, int& cz) {
    cx = std::clamp(int((x + Rc) / cell), 0, nc_xy - 1);
    cy = std::clamp(int((y + Rc) / cell), 0, nc_xy - 1);
    cz = std::max(int(z / cell), 0);
  };
  const auto ensure = [&](int cz) {
    if (cz >= nc_z) {
      nc_z = cz + 1;
      grid.resize(std::size_t(nc_xy) * nc_xy * std::size_t(nc_z));
    }
  };
  const auto overlaps = [&](double x, double y, double z, double r, int cx, int cy, int cz) {
    for (int dz = -1; dz <= 1; ++dz)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const int qx = cx + dx, qy = cy + dy, qz = cz + dz;
          if (qx < 0 || qy < 0 || qz < 0 || qx >= nc_xy || qy >= nc_xy || qz >= nc_z) continue;
          for (const std::size_t j : grid[(std::size_t(qz) * nc_xy + qy) * nc_xy + qx]) {
            const double ex = px[j] - x, ey = py[j] - y, ez = pz[j] - z, rr = radii[j] + r;
            if (ex * ex + ey * ey + ez * ez < rr * rr * 1.0001) return true;
          }
        }
    return false;
  };
  ensure(int(Z / cell) + 1);
  for (std::size_t k = 0; k < radii.size(); ++k) {
    const double r = radii[k];
    for (int attempt = 0;; ++attempt) {
      if (attempt > 0 && attempt % 2000 == 0) Z += 2 * r1;  // crowded: make the column taller
      const double x = (2 * detail::unit(g) - 1) * R_in;
      const double y = (2 * detail::unit(g) - 1) * R_in;
      const double z = 1.01 * r1 + (Z - 2.02 * r1) * detail::unit(g);
      if (x * x + y * y > (Rc - 1.01 * r) * (Rc - 1.01 * r)) continue;
      int cx, cy, cz;
      key(x, y, z, cx, cy, cz);
      ensure(cz + 1);
      if (overlaps(x, y, z, r, cx, cy, cz)) continue;
      px.push_back(x);
      py.push_back(y);
      pz.push_back(z);
      grid[(std::size_t(cz) * nc_xy + cy) * nc_xy + cx].push_back(k);
      break;
    }
  }
  // Bottom to top (stable: beads at the same height keep their draw order).
  std::vector<std::size_t> order(radii.size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t i, std::size_t j) { return pz[i] < pz[j]; });
  random_column c;
  c.mass = mass;
  for (const std::size_t k : order) {
    c.x.push_back(px[k]);
    c.y.push_back(py[k]);
    c.z.push_back(pz[k]);
    c.r.push_back(radii[k]);
  }
  return c;
}

}  // namespace capillary::dem::scenario
