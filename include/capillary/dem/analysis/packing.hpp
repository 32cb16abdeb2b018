// SPDX-License-Identifier: MIT
/// \file
/// \brief Packing density of a fill of spheres in a cylindrical bore: solid fraction of the
///        core, bulk porosity, fill height and the porosity profiles against height and radius.
///
/// Method: the solid volume is counted on a cubic lattice of sample points (pitch h, default
/// a tenth of the mean diameter) covering the bore: a point is solid when it lies inside at
/// least one sphere, so overlaps are not counted twice. The solid fraction of a region is its
/// solid points over its points. For a sphere of radius 5 h the count of one sphere is off by
/// a few per cent at most, with a random sign from sphere to sphere, so over the thousands of
/// spheres of a core the relative error is well below 1e-3 (tested against the closed-form cap
/// volumes of spheres cut by slabs, and against a face-centred cubic packing).
///
/// Regions (all about the bore axis, heights above the base plane):
///  - fill height H: the mean over the lattice columns with rho < R - margin of the height of
///    the highest solid point (the mean free surface of a settled fill);
///  - core: rho < R - margin, base + margin <= z <= H - margin, i.e. away from the wall, the
///    base and the free surface by `margin` (default two mean diameters), where the wall's
///    ordering of the first layers has faded;
///  - bulk porosity: 1 - (solid volume of all spheres) / (pi R^2 H), the figure a mass and a
///    fill height give in the laboratory (paper Table 2: 0.40).
/// Standard library only.
#pragma once

#include <capillary/constants.hpp>
#include <capillary/errors.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace capillary::dem::analysis {

/// Where the bore is and how finely to sample it.
struct packing_options {
  double axis_x = 0, axis_y = 0;  ///< bore axis [m]
  double base_z = 0;              ///< base plane [m]
  double bore_radius = 0;         ///< R, inner radius of the bore [m]; required
  double margin = 0;              ///< distance of the core from wall, base and surface [m]; 0 = 2 mean diameters
  double spacing = 0;             ///< lattice pitch h [m]; 0 = mean diameter / 10
  double bin = 0;                 ///< profile bin width [m]; 0 = mean diameter (radial: half of it)
};

/// Solid fraction (1 - porosity) against height or radius.
struct packing_profile {
  std::vector<double> at;        ///< bin centre: height above the base or distance from the axis [m]
  std::vector<double> fraction;  ///< solid fraction of the bin
};

struct packing_result {
  double solid_fraction_core = 0;  ///< solid fraction of the core
  double porosity_core = 0;        ///< 1 - solid_fraction_core
  double porosity_bulk = 0;        ///< 1 - V_solid / (pi R^2 H)
  double fill_height = 0;          ///< H, mean free-surface height above the base [m]
  double fill_top = 0;             ///< highest sphere top above the base [m]
  double core_radius = 0, core_z_lo = 0, core_z_hi = 0;  ///< the core region [m]
  double spacing = 0, margin = 0;  ///< the lattice pitch and margin used [m]
  std::size_t core_samples = 0;    ///< lattice points in the core
  packing_profile by_height;       ///< slabs over rho < R - margin
  packing_profile by_radius;       ///< shells over the core's height range
};

/// Measures the packing of spheres (centres x, y, z, radii r, n of them) in a bore.
/// Throws capillary::invalid_argument for no spheres, a non-finite or non-positive radius,
/// a bore radius <= 0 or a fill too shallow to leave a core.
inline packing_result measure_packing(const double* x, const double* y, const double* z, const double* r,
                                      std::size_t n, const packing_options& o) {
  if (n == 0) throw invalid_argument("spheres", 0.0, "at least one sphere");
  check::positive("bore_radius", o.bore_radius, "m");
  double rsum = 0, vsolid = 0, top = o.base_z;
  const double pi = constants<double>::pi;
  for (std::size_t i = 0; i < n; ++i) {
    if (!(std::isfinite(r[i]) && r[i] > 0)) throw invalid_argument("r", r[i], "(0, inf) and finite", "m");
    if (!(std::isfinite(x[i]) && std::isfinite(y[i]) && std::isfinite(z[i])))
      throw invalid_argument("position", x[i] + y[i] + z[i], "finite", "m");
    rsum += r[i];
    vsolid += 4.0 / 3.0 * pi * r[i] * r[i] * r[i];
    top = std::max(top, z[i] + r[i]);
  }
  const double d_mean = 2 * rsum / double(n);
  const double h = o.spacing > 0 ? o.spacing : 0.1 * d_mean;
  const double margin = o.margin > 0 ? o.margin : 2 * d_mean;
  const double bin_z = o.bin > 0 ? o.bin : d_mean, bin_r = 0.5 * bin_z;
  const double R = o.bore_radius, Rc = R - margin;
  if (!(Rc > 0)) throw invalid_argument("margin", margin, "(0, bore_radius)", "m");

  // Lattice: points (x0 + (i + 1/2) h, ...) over the bore's square and the fill's height.
  const double x0 = o.axis_x - R, y0 = o.axis_y - R, z0 = o.base_z;
  const long nx = long(std::ceil(2 * R / h)), nz = long(std::ceil((top - z0) / h)) + 1;
  const long ny = nx;
  std::vector<std::uint8_t> solid(std::size_t(nx * ny * nz), 0);
  const auto idx = [&](long ix, long iy, long iz) { return std::size_t((iz * ny + iy) * nx + ix); };
  for (std::size_t s = 0; s < n; ++s) {
    const double rr = r[s] * r[s];
    const long ix0 = std::max(0L, long(std::floor((x[s] - r[s] - x0) / h))),
               ix1 = std::min(nx - 1, long(std::floor((x[s] + r[s] - x0) / h)));
    const long iy0 = std::max(0L, long(std::floor((y[s] - r[s] - y0) / h))),
               iy1 = std::min(ny - 1, long(std::floor((y[s] + r[s] - y0) / h)));
    const long iz0 = std::max(0L, long(std::floor((z[s] - r[s] - z0) / h))),
               iz1 = std::min(nz - 1, long(std::floor((z[s] + r[s] - z0) / h)));
    for (long iz = iz0; iz <= iz1; ++iz) {
      const double dz = z0 + (double(iz) + 0.5) * h - z[s];
      for (long iy = iy0; iy <= iy1; ++iy) {
        const double dy = y0 + (double(iy) + 0.5) * h - y[s];
        const double dyz = dy * dy + dz * dz;
        if (dyz > rr) continue;
        for (long ix = ix0; ix <= ix1; ++ix) {
          const double dx = x0 + (double(ix) + 0.5) * h - x[s];
          if (dx * dx + dyz <= rr) solid[idx(ix, iy, iz)] = 1;
        }
      }
    }
  }
  const auto rho_of = [&](long ix, long iy) {
    const double px = x0 + (double(ix) + 0.5) * h - o.axis_x, py = y0 + (double(iy) + 0.5) * h - o.axis_y;
    return std::sqrt(px * px + py * py);
  };

  packing_result res;
  res.spacing = h;
  res.margin = margin;
  res.fill_top = top - o.base_z;
  // Fill height: mean over the inner columns of the highest solid point.
  double hsum = 0;
  std::size_t cols = 0;
  for (long iy = 0; iy < ny; ++iy)
    for (long ix = 0; ix < nx; ++ix) {
      if (rho_of(ix, iy) >= Rc) continue;
      long iz = nz - 1;
      while (iz >= 0 && !solid[idx(ix, iy, iz)]) --iz;
      hsum += iz >= 0 ? (double(iz) + 1) * h : 0.0;
      ++cols;
    }
  res.fill_height = cols ? hsum / double(cols) : 0.0;
  res.core_radius = Rc;
  res.core_z_lo = margin;
  res.core_z_hi = res.fill_height - margin;
  if (!(res.core_z_hi > res.core_z_lo))
    throw invalid_argument("fill_height", res.fill_height, "above 2 x margin (a core must remain)", "m");
  res.porosity_bulk = 1 - vsolid / (pi * R * R * res.fill_height);

  // Core fraction and the two profiles in one pass over the lattice.
  const std::size_t nbz = std::size_t(std::ceil(res.fill_height / bin_z)), nbr = std::size_t(std::ceil(R / bin_r));
  std::vector<std::size_t> zs(nbz, 0), zt(nbz, 0), rs(nbr, 0), rt(nbr, 0);
  std::size_t core_solid = 0, core_total = 0;
  for (long iz = 0; iz < nz; ++iz) {
    const double pz = (double(iz) + 0.5) * h;  // above the base
    const bool in_core_z = pz >= res.core_z_lo && pz <= res.core_z_hi;
    const std::size_t bz = std::size_t(pz / bin_z);
    for (long iy = 0; iy < ny; ++iy)
      for (long ix = 0; ix < nx; ++ix) {
        const double rho = rho_of(ix, iy);
        if (rho >= R) continue;
        const std::uint8_t s = solid[idx(ix, iy, iz)];
        if (rho < Rc && bz < nbz) {
          zs[bz] += s;
          ++zt[bz];
        }
        if (in_core_z) {
          const std::size_t br = std::min(nbr - 1, std::size_t(rho / bin_r));
          rs[br] += s;
          ++rt[br];
          if (rho < Rc) {
            core_solid += s;
            ++core_total;
          }
        }
      }
  }
  res.core_samples = core_total;
  res.solid_fraction_core = double(core_solid) / double(core_total);
  res.porosity_core = 1 - res.solid_fraction_core;
  for (std::size_t b = 0; b < nbz; ++b)
    if (zt[b]) {
      res.by_height.at.push_back((double(b) + 0.5) * bin_z);
      res.by_height.fraction.push_back(double(zs[b]) / double(zt[b]));
    }
  for (std::size_t b = 0; b < nbr; ++b)
    if (rt[b]) {
      res.by_radius.at.push_back((double(b) + 0.5) * bin_r);
      res.by_radius.fraction.push_back(double(rs[b]) / double(rt[b]));
    }
  return res;
}

/// The same for arrays (std::vector or anything with data() and size()).
template <class A>
packing_result measure_packing(const A& x, const A& y, const A& z, const A& r, const packing_options& o) {
  if (y.size() != x.size() || z.size() != x.size() || r.size() != x.size())
    throw invalid_argument("array sizes", double(y.size()), "equal to x's size", "");
  return measure_packing(x.data(), y.data(), z.data(), r.data(), x.size(), o);
}

}  // namespace capillary::dem::analysis
