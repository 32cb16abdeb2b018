// SPDX-License-Identifier: MIT
/// \file
/// \brief Angle of repose of a deposit from particle positions (docs/test-procedure.md §5, metrics A, B, C)
///        and the mean surface profile z(rho).
///
/// Pure functions over plain arrays x, y, z, r (SI metres) and the heap axis (x0, y0); standard
/// library only, no DEM engine needed. Heights are measured from the base plane z = base_z and use
/// the top of each bead, z_top = z + r.
///
/// - **A (sector fit, primary).** N_phi sectors about the axis, radial bins of width d (default:
///   the mean bead diameter). In each (sector, bin) the highest z_top. Bins whose height lies in
///   [lo, hi] * H_heap (default 15-85 %, H_heap = max z_top) are fitted by least squares
///   z = a - tan(alpha_k) rho_bin (rho_bin = bin centre). Scanning outward, the sector ends at the
///   first empty bin met after the scan has left the cap, and only bins beyond the sector's last
///   bin above the window are fitted (see below). Reported: mean and sample
///   standard deviation of alpha_k over the sectors with >= min_bins bins, and the pooled fit of
///   all kept bins.
/// - **B (side silhouette, as a camera sees it).** For P vertical planes through the axis at
///   azimuths k*180/P deg, project s = (x - x0) cos + (y - y0) sin; the silhouette at s_m = m d is
///   the highest z_top among beads with |s - s_m| < d/2. Each plane gives two flanks (s > 0 and
///   s < 0), fitted over the same window and with the same empty-bin rule. Reported: mean and
///   standard deviation over all flanks (= left and right averaged, then over planes).
/// - **C (height / base, sanity).** alpha_HD = atan(H_heap / (R_base - R_top)); R_base = radius
///   containing the fraction q (default 98 %) of the beads (nearest rank), R_top = radius where the
///   mean profile first drops below hi * H_heap (linear interpolation between bin centres).
/// - **Profile.** For every radial bin: mean, standard deviation (population), min and max over
///   sectors of the per-sector highest z_top, and the number of sectors and beads in the bin.
///
/// Clarification of "drop bins past the first empty bin" (docs/test-procedure.md §5, metric A): near the axis a
/// 30 deg sector bin is only pi d^2 / 12 in area and may hold no bead centre although the heap is
/// there. An empty bin therefore ends the scan only after an occupied bin at or below the top of the
/// window has been seen; empty bins inside the cap are skipped. Runaway beads beyond a gap are
/// excluded as intended. Likewise "the window excludes the cap" is enforced per sector: a flat
/// top whose per-sector maxima fluctuate by a bead around 0.85 H_heap would otherwise put
/// plateau bins into the fit and flatten it; only the bins outward of the last cap bin count.
///
/// Errors: empty input, non-finite coordinates, non-positive radii, a heap with no height, or a
/// heap for which metric A (the primary metric) has no valid fit throw `heap_error` naming the
/// cause; invalid options throw `capillary::invalid_argument`. When only metric B or C cannot be
/// evaluated (e.g. a small wet heap whose flanks span fewer than min_bins slabs), the result says
/// so (`silhouette_valid`, `height_valid` false, the angle 0 and the reason in `warnings`).
/// No result field is ever NaN.
#pragma once

#include <capillary/dem/analysis/line_fit.hpp>
#include <capillary/constants.hpp>
#include <capillary/errors.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace capillary::dem::analysis {

/// Raised when the particle data cannot yield an angle (empty, non-finite, degenerate heap).
class heap_error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Parameters of the measurement (SI units; defaults are those of docs/test-procedure.md §5).
struct repose_options {
  double axis_x = 0;            ///< heap axis x0 [m]
  double axis_y = 0;            ///< heap axis y0 [m]
  double base_z = 0;            ///< height of the base plane [m]
  int sectors = 12;             ///< N_phi, metric A
  double sector_offset = 0;     ///< azimuth of the first sector boundary [rad]
  double bin_width = 0;         ///< radial bin width d [m]; 0 = mean bead diameter of the input
  double window_lo = 0.15;      ///< lower edge of the fitted height window, fraction of H_heap
  double window_hi = 0.85;      ///< upper edge of the fitted height window, fraction of H_heap
  int silhouette_planes = 6;    ///< P, metric B (2P flanks)
  double base_quantile = 0.98;  ///< q, metric C: R_base contains this fraction of the beads
  std::size_t min_bins = 3;     ///< a sector/flank needs at least this many bins in the window
};

/// Metric A fit of one sector.
struct sector_fit {
  int index = 0;
  double phi_lo = 0, phi_hi = 0;  ///< azimuth range [rad]
  line_fit fit;                   ///< z [m above base] = intercept + slope * rho [m]
  double alpha_deg = 0;           ///< atan(-slope), valid sectors only (0 otherwise)
  double rho_min = 0, rho_max = 0;///< bin centres fitted [m]
  bool valid = false;             ///< fit.points >= min_bins
};

/// Metric B fit of one flank of one silhouette.
struct flank_fit {
  double plane_deg = 0;  ///< azimuth of the projection direction [deg]
  int side = +1;         ///< +1: s > 0, -1: s < 0
  line_fit fit;          ///< z = intercept + slope * |s|
  double alpha_deg = 0;
  double s_min = 0, s_max = 0;  ///< |s| of the slab centres fitted [m]
  bool valid = false;
};

/// One radial bin of the mean profile z(rho) (heights above the base).
struct profile_bin {
  double rho_lo = 0, rho_hi = 0, rho_mid = 0;  ///< [m]
  double z_mean = 0, z_std = 0, z_min = 0, z_max = 0;  ///< over sectors holding beads [m]
  int sectors = 0;           ///< sectors with at least one bead centre in this bin
  std::size_t beads = 0;     ///< bead centres in this bin (all sectors)
};

/// The fitted window, stated with every result.
struct fit_window {
  double H_heap = 0;                 ///< max z_top above the base [m]
  double lo_fraction = 0, hi_fraction = 0;
  double z_lo = 0, z_hi = 0;         ///< absolute window [m above base]
  double rho_min = 0, rho_max = 0;   ///< range of bin centres fitted in metric A [m]
  double bin_width = 0;              ///< d [m]
};

/// Everything the three metrics and the profile produce.
struct repose_result {
  std::size_t particles = 0;
  // metric A
  double alpha_deg = 0;          ///< mean over valid sectors
  double alpha_std_deg = 0;      ///< sample standard deviation over valid sectors (0 if one)
  double alpha_pooled_deg = 0;   ///< one fit through all kept bins of all valid sectors
  line_fit pooled;
  int sectors_used = 0;
  std::vector<sector_fit> sectors;
  // metric B
  double alpha_silhouette_deg = 0;   ///< 0 unless silhouette_valid
  double alpha_silhouette_std_deg = 0;
  bool silhouette_valid = false;
  int flanks_used = 0;
  std::vector<flank_fit> flanks;
  // metric C
  double alpha_height_deg = 0;   ///< 0 unless height_valid
  bool height_valid = false;
  double R_base = 0, R_top = 0;  ///< [m]
  std::vector<std::string> warnings;  ///< why metric B or C is not valid
  // window and profile
  fit_window window;
  std::vector<profile_bin> profile;
};

namespace detail {

inline constexpr double pi = constants<double>::pi;
inline double deg(double rad) noexcept { return rad * 180.0 / pi; }

/// Scan bins outward (index 0 = axis) up to the first empty bin met after leaving the cap, and
/// collect (x, zmax) of the bins inside [zlo, zhi] that lie beyond the last bin above zhi (the
/// flank proper: bins of a flat or rounded cap that dip into the window are not fitted).
/// `zmax[j]` is only read where `count[j] > 0`.
inline void select_bins(const double* zmax, const std::size_t* count, std::size_t nb, double width,
                        double zlo, double zhi, std::vector<double>& xs, std::vector<double>& ys) {
  xs.clear();
  ys.clear();
  bool left_cap = false;
  for (std::size_t j = 0; j < nb; ++j) {
    if (count[j] == 0) {
      if (left_cap) break;
      continue;
    }
    if (zmax[j] > zhi) {  // still (or again) in the cap: restart the flank
      xs.clear();
      ys.clear();
      continue;
    }
    left_cap = true;
    if (zmax[j] >= zlo) {
      xs.push_back((double(j) + 0.5) * width);
      ys.push_back(zmax[j]);
    }
  }
}

inline void mean_std(const std::vector<double>& v, double& mean, double& sd) {
  mean = 0;
  sd = 0;
  if (v.empty()) return;
  for (double a : v) mean += a;
  mean /= double(v.size());
  if (v.size() < 2) return;
  double s = 0;
  for (double a : v) s += (a - mean) * (a - mean);
  sd = std::sqrt(s / double(v.size() - 1));
}

inline void validate(const repose_options& o) {
  check::finite("axis_x", o.axis_x, "m");
  check::finite("axis_y", o.axis_y, "m");
  check::finite("base_z", o.base_z, "m");
  check::finite("sector_offset", o.sector_offset, "rad");
  check::in_range("sectors", o.sectors, 1, 3600, true);
  check::in_range("silhouette_planes", o.silhouette_planes, 1, 3600, true);
  check::non_negative("bin_width", o.bin_width, "m");
  check::in_range("window_lo", o.window_lo, 0, 1, false);
  check::in_range("window_hi", o.window_hi, o.window_lo, 1, true);
  if (!(o.window_hi > o.window_lo)) throw invalid_argument("window_hi", o.window_hi, "(window_lo, 1]");
  check::in_range("base_quantile", o.base_quantile, 0, 1, true);
  if (!(o.base_quantile > 0)) throw invalid_argument("base_quantile", o.base_quantile, "(0, 1]");
  if (o.min_bins < 2) throw invalid_argument("min_bins", double(o.min_bins), "[2, inf)");
}

}  // namespace detail

/// Measures metrics A, B, C and the mean profile of the deposit formed by beads
/// (x[i], y[i], z[i], r[i]), i < n. Beads stuck to a wall must be excluded by the caller.
template <class T>
repose_result measure_repose_angle(const T* x, const T* y, const T* z, const T* r, std::size_t n,
                                   const repose_options& opt = {}) {
  detail::validate(opt);
  if (n == 0) throw heap_error("repose angle: no particles in the deposit (empty input)");
  repose_result res;
  res.particles = n;

  // Per-bead cylindrical coordinates.
  std::vector<double> rho(n), phi(n), ztop(n);
  double rsum = 0, H = -std::numeric_limits<double>::infinity(), rho_max = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double xi = double(x[i]), yi = double(y[i]), zi = double(z[i]), ri = double(r[i]);
    if (!(std::isfinite(xi) && std::isfinite(yi) && std::isfinite(zi) && std::isfinite(ri))) {
      std::ostringstream os;
      os << "repose angle: particle " << i << " has a non-finite coordinate or radius";
      throw heap_error(os.str());
    }
    if (!(ri > 0)) {
      std::ostringstream os;
      os << "repose angle: particle " << i << " has radius " << ri << " (must be > 0)";
      throw heap_error(os.str());
    }
    const double dx = xi - opt.axis_x, dy = yi - opt.axis_y;
    rho[i] = std::hypot(dx, dy);
    phi[i] = std::atan2(dy, dx);
    ztop[i] = zi + ri - opt.base_z;
    rsum += ri;
    H = std::max(H, ztop[i]);
    rho_max = std::max(rho_max, rho[i]);
  }
  if (!(H > 0))
    throw heap_error("repose angle: the deposit has no height above the base plane (max z_top <= base_z)");
  const double d = opt.bin_width > 0 ? opt.bin_width : 2.0 * rsum / double(n);
  const double zlo = opt.window_lo * H, zhi = opt.window_hi * H;
  res.window.H_heap = H;
  res.window.lo_fraction = opt.window_lo;
  res.window.hi_fraction = opt.window_hi;
  res.window.z_lo = zlo;
  res.window.z_hi = zhi;
  res.window.bin_width = d;

  // ---- metric A: (sector, radial bin) maxima -------------------------------------------------
  const std::size_t ns = std::size_t(opt.sectors);
  // A bead far out (beyond any heap: a made-up checkpoint) would ask for more bins than there
  // is memory, and rho_max / d beyond size_t's range is undefined behaviour as a size_t.
  if (!(rho_max / d <= 1e6))
    throw heap_error("repose angle: a bead at " + std::to_string(rho_max) + " m from the axis, more than 10^6 radial "
                     "bins of width " + std::to_string(d) + " m: not a heap");
  const std::size_t nb = std::size_t(std::floor(rho_max / d)) + 1;
  std::vector<double> zmax(ns * nb, 0.0);
  std::vector<std::size_t> cnt(ns * nb, 0);
  const double two_pi = 2 * detail::pi;
  for (std::size_t i = 0; i < n; ++i) {
    double a = std::fmod(phi[i] - opt.sector_offset, two_pi);
    if (a < 0) a += two_pi;
    std::size_t k = std::size_t(std::floor(a / two_pi * double(ns)));
    if (k >= ns) k = ns - 1;
    std::size_t j = std::size_t(std::floor(rho[i] / d));
    if (j >= nb) j = nb - 1;
    const std::size_t c = k * nb + j;
    zmax[c] = cnt[c] ? std::max(zmax[c], ztop[i]) : ztop[i];
    ++cnt[c];
  }
  std::vector<double> xs, ys, pooled_x, pooled_y, alphas;
  double fit_rho_min = std::numeric_limits<double>::infinity(), fit_rho_max = 0;
  res.sectors.resize(ns);
  for (std::size_t k = 0; k < ns; ++k) {
    sector_fit& s = res.sectors[k];
    s.index = int(k);
    s.phi_lo = opt.sector_offset + two_pi * double(k) / double(ns);
    s.phi_hi = opt.sector_offset + two_pi * double(k + 1) / double(ns);
    detail::select_bins(&zmax[k * nb], &cnt[k * nb], nb, d, zlo, zhi, xs, ys);
    s.fit = fit_line(xs.data(), ys.data(), xs.size());
    s.valid = s.fit.valid && xs.size() >= opt.min_bins;
    if (!s.valid) continue;
    s.alpha_deg = detail::deg(std::atan(-s.fit.slope));
    s.rho_min = xs.front();
    s.rho_max = xs.back();
    fit_rho_min = std::min(fit_rho_min, s.rho_min);
    fit_rho_max = std::max(fit_rho_max, s.rho_max);
    alphas.push_back(s.alpha_deg);
    pooled_x.insert(pooled_x.end(), xs.begin(), xs.end());
    pooled_y.insert(pooled_y.end(), ys.begin(), ys.end());
  }
  if (alphas.empty()) {
    std::ostringstream os;
    os << "repose angle (metric A): no sector has " << opt.min_bins << " radial bins of width " << d
       << " m with heights in the window [" << zlo << ", " << zhi << "] m (H_heap = " << H
       << " m); the deposit is too flat or too small to fit";
    throw heap_error(os.str());
  }
  res.sectors_used = int(alphas.size());
  detail::mean_std(alphas, res.alpha_deg, res.alpha_std_deg);
  res.pooled = fit_line(pooled_x.data(), pooled_y.data(), pooled_x.size());
  res.alpha_pooled_deg = res.pooled.valid ? detail::deg(std::atan(-res.pooled.slope)) : res.alpha_deg;
  res.window.rho_min = fit_rho_min;
  res.window.rho_max = fit_rho_max;

  // ---- profile --------------------------------------------------------------------------------
  res.profile.resize(nb);
  for (std::size_t j = 0; j < nb; ++j) {
    profile_bin& b = res.profile[j];
    b.rho_lo = double(j) * d;
    b.rho_hi = double(j + 1) * d;
    b.rho_mid = (double(j) + 0.5) * d;
    std::vector<double> v;
    for (std::size_t k = 0; k < ns; ++k) {
      const std::size_t c = k * nb + j;
      b.beads += cnt[c];
      if (cnt[c]) v.push_back(zmax[c]);
    }
    b.sectors = int(v.size());
    if (v.empty()) continue;
    double m = 0;
    for (double a : v) m += a;
    m /= double(v.size());
    double s2 = 0;
    for (double a : v) s2 += (a - m) * (a - m);
    b.z_mean = m;
    b.z_std = std::sqrt(s2 / double(v.size()));
    b.z_min = *std::min_element(v.begin(), v.end());
    b.z_max = *std::max_element(v.begin(), v.end());
  }

  // ---- metric B: silhouettes ------------------------------------------------------------------
  const std::size_t np = std::size_t(opt.silhouette_planes);
  const std::size_t nm = std::size_t(std::ceil(rho_max / d)) + 2;
  std::vector<double> sil(2 * nm);
  std::vector<std::size_t> scnt(2 * nm);
  std::vector<double> flank_alphas;
  for (std::size_t p = 0; p < np; ++p) {
    const double th = detail::pi * double(p) / double(np);
    const double c = std::cos(th), sn = std::sin(th);
    std::fill(sil.begin(), sil.end(), 0.0);
    std::fill(scnt.begin(), scnt.end(), std::size_t(0));
    for (std::size_t i = 0; i < n; ++i) {
      const double s = (double(x[i]) - opt.axis_x) * c + (double(y[i]) - opt.axis_y) * sn;
      const double m = std::round(s / d);
      std::size_t am = std::size_t(std::fabs(m));
      if (am >= nm) am = nm - 1;
      // m = 0 belongs to both flanks.
      for (int side = 0; side < 2; ++side) {
        if ((side == 0 && m < 0) || (side == 1 && m > 0)) continue;
        const std::size_t idx = std::size_t(side) * nm + am;
        sil[idx] = scnt[idx] ? std::max(sil[idx], ztop[i]) : ztop[i];
        ++scnt[idx];
      }
    }
    for (int side = 0; side < 2; ++side) {
      flank_fit f;
      f.plane_deg = detail::deg(th);
      f.side = side == 0 ? +1 : -1;
      // Bin m has centre |s| = m d; select_bins places bin j at (j + 0.5) d, so shift by d/2.
      detail::select_bins(&sil[std::size_t(side) * nm], &scnt[std::size_t(side) * nm], nm, d, zlo, zhi, xs, ys);
      for (double& a : xs) a -= 0.5 * d;
      f.fit = fit_line(xs.data(), ys.data(), xs.size());
      f.valid = f.fit.valid && xs.size() >= opt.min_bins;
      if (f.valid) {
        f.alpha_deg = detail::deg(std::atan(-f.fit.slope));
        f.s_min = xs.front();
        f.s_max = xs.back();
        flank_alphas.push_back(f.alpha_deg);
      }
      res.flanks.push_back(f);
    }
  }
  if (flank_alphas.empty()) {
    std::ostringstream os;
    os << "metric B: no silhouette flank has " << opt.min_bins << " bins with heights in the window [" << zlo
       << ", " << zhi << "] m";
    res.warnings.push_back(os.str());
  } else {
    res.silhouette_valid = true;
    res.flanks_used = int(flank_alphas.size());
    detail::mean_std(flank_alphas, res.alpha_silhouette_deg, res.alpha_silhouette_std_deg);
  }

  // ---- metric C: height / base ----------------------------------------------------------------
  std::vector<double> sorted_rho = rho;
  std::sort(sorted_rho.begin(), sorted_rho.end());
  std::size_t rank = std::size_t(std::ceil(opt.base_quantile * double(n)));
  if (rank < 1) rank = 1;
  if (rank > n) rank = n;
  res.R_base = sorted_rho[rank - 1];
  bool have_prev = false, found = false;
  double prev_rho = 0, prev_z = 0;
  for (const profile_bin& b : res.profile) {
    if (b.sectors == 0) continue;
    if (b.z_mean < zhi) {
      if (have_prev && prev_z > b.z_mean)
        res.R_top = prev_rho + (prev_z - zhi) / (prev_z - b.z_mean) * (b.rho_mid - prev_rho);
      else
        res.R_top = have_prev ? prev_rho : 0.0;
      found = true;
      break;
    }
    have_prev = true;
    prev_rho = b.rho_mid;
    prev_z = b.z_mean;
  }
  if (!found || !(res.R_base > res.R_top)) {
    std::ostringstream os;
    os << "metric C: base radius R_base = " << res.R_base << " m is not larger than the top radius R_top = "
       << res.R_top << " m";
    res.warnings.push_back(os.str());
  } else {
    res.height_valid = true;
    res.alpha_height_deg = detail::deg(std::atan(H / (res.R_base - res.R_top)));
  }
  return res;
}

/// Convenience overload for std::vector storage.
template <class T>
repose_result measure_repose_angle(const std::vector<T>& x, const std::vector<T>& y, const std::vector<T>& z,
                                   const std::vector<T>& r, const repose_options& opt = {}) {
  const std::size_t n = x.size();
  if (y.size() != n || z.size() != n || r.size() != n)
    throw heap_error("repose angle: x, y, z, r must have the same length");
  return measure_repose_angle(x.data(), y.data(), z.data(), r.data(), n, opt);
}

}  // namespace capillary::dem::analysis
