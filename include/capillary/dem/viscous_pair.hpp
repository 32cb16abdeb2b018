// SPDX-License-Identifier: MIT
/// \file
/// \brief The viscous force of a DEM bridge (viscous.hpp's normal and tangential lubrication
///        from the pair's relative velocity at the bridge's mid-gap point) and the time-step
///        bound that the explicit integration of it needs.
///
/// Reference: viscous.hpp (Pitois et al. 2000, normal with the finite-bridge factor; Goldman,
///            Cox & Brenner 1967, tangential; both regularised below h_min = ratio R*);
///            docs/viscous-bridge.md section "In capillary::dem" (the point of application and
///            the derivation of the time-step bound).
/// Point of application: the middle of the gap on the line of centres, x_c = x_1 + a1 n with
///            a1 = r_1 + h/2 and x_c = x_2 - a2 n with a2 = r_2 + h/2 (a wall: halfway from the
///            sphere to the wall along n, a1 = r_1 + h/2), which is the contact point of rrlinear
///            when the surfaces overlap (h < 0: a = r - delta/2). The relative velocity
///            there, vc = (v_2 + w_2 x (x_c - x_2)) - (v_1 + w_1 x (x_c - x_1)), has the normal
///            part n.vc = dh/dt (the rotations add nothing along n) and the tangential part
///            vc - (n.vc) n, which is what the lubrication forces act against.
#pragma once

#include <capillary/constants.hpp>
#include <capillary/errors.hpp>
#include <capillary/fluid.hpp>
#include <capillary/geometry.hpp>
#include <capillary/units.hpp>
#include <capillary/viscous.hpp>

#include <capillary/dem/contact.hpp>
#include <capillary/dem/params.hpp>
#include <capillary/dem/vec3.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <vector>

namespace capillary::dem {

/// The relative motion of the two bodies of a bridge at its mid-gap point.
template <class S>
struct bridge_motion {
  v3<S> vt;   ///< tangential relative velocity of body 2 w.r.t. body 1 [m/s]
  S gap_rate; ///< dh/dt = n . vc [m/s], > 0 while the bridge is stretched
  S a1, a2;   ///< lever arms from the centres to the mid-gap point (a wall: a2 unused)
};

/// Pair (1, 2) with unit normal n from 1 to 2 and surface gap h (any sign).
template <class S>
CAPILLARY_DEM_INLINE bridge_motion<S> pair_motion(const v3<S>& v1, const v3<S>& w1, S r1, const v3<S>& v2,
                                                  const v3<S>& w2, S r2, const v3<S>& n, S gap) noexcept {
  const S a1 = r1 + S(0.5) * gap, a2 = r2 + S(0.5) * gap;
  // vc = (v2 - v1) - (a1 w1 + a2 w2) x n  (x_c - x_1 = a1 n, x_c - x_2 = -a2 n)
  const v3<S> vc = (v2 - v1) - cross(a1 * w1 + a2 * w2, n);
  const S vn = dot(vc, n);
  return {vc - vn * n, vn, a1, a2};
}

/// Particle 1 against a wall (body 2) moving at vw, n from the particle towards the wall.
template <class S>
CAPILLARY_DEM_INLINE bridge_motion<S> wall_motion(const v3<S>& v1, const v3<S>& w1, S r1, const v3<S>& vw,
                                                  const v3<S>& n, S gap) noexcept {
  const S a1 = r1 + S(0.5) * gap;
  const v3<S> vc = vw - (v1 + a1 * cross(w1, n));
  const S vn = dot(vc, n);
  return {vc - vn * n, vn, a1, S(0)};
}

/// The viscous force on body 2 and n x (its tangential part), for the torques
/// T1 = -a1 n x Ft, T2 = -a2 n x Ft (as rrlinear's, contact.hpp).
template <class S>
struct viscous_result {
  v3<S> f2;
  v3<S> nxt;
};

/// viscous.hpp's forces for a bridge of volume V in geometry g: normal F_n(dh/dt) along n and
/// the tangential one against vt. F_t is linear in v_t (viscous.hpp), so its value for
/// v_t = 1 m/s is the coefficient that multiplies the vector vt.
template <class S>
CAPILLARY_DEM_INLINE viscous_result<S> viscous_force(const viscous_bridge& model, const pair_geometry<raw<S>>& g,
                                                     const fluid<raw<S>>& f, S volume, const v3<S>& n,
                                                     const bridge_motion<S>& m) noexcept {
  const S fn = model.normal_force(g, f, volume, m.gap_rate);
  const S ct = model.tangential_force(g, f, volume, S(1));
  const v3<S> ft = ct * m.vt;
  return {fn * n + ft, cross(n, ft)};
}

// ---- the time-step bound -------------------------------------------------------------------

/// Largest accepted dt c_max / m* of the viscous term (docs/viscous-bridge.md, "The time-step
/// bound": with up to 2 / 0.1 = 20 bridges on one particle the explicit damping stays stable
/// and, for one bridge, the velocity's decay per step is 1 - 0.1 against exp(-0.1) exactly).
inline constexpr double viscous_dt_max_fraction = 0.1;

/// The largest damping rate c / m* any bridge of the packing can have [1/s]: c_max = 6 pi eta
/// R* max(1 / ratio, (7/2) ((8/15) ln(1 / ratio) + 0.9588)) at h = h_min with X = 1 (the normal
/// coefficient 6 pi eta R*^2 X^2 / h and the tangential one of Goldman et al., the latter over
/// the sliding mass 2/7 m* of two solid spheres or a sphere and a wall), divided by m*, with
/// m* / R* >= min_i m_i / r_i for every pair and wall (docs/viscous-bridge.md).
inline double viscous_rate_bound(double viscosity, double min_gap_ratio, double min_mass_per_radius) noexcept {
  const double normal = 1.0 / min_gap_ratio;
  const double tangential = 3.5 * std::max(8.0 / 15.0 * std::log(1.0 / min_gap_ratio) + 0.9588, 0.0);
  return 6.0 * constants<double>::pi * viscosity * std::max(normal, tangential) / min_mass_per_radius;
}

/// min_i m_i / r_i of the particles (inf without any).
template <class S>
double min_mass_per_radius(const std::vector<S>& mass, const std::vector<S>& radius) noexcept {
  double q = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < mass.size(); ++i) q = std::min(q, double(mass[i]) / double(radius[i]));
  return q;
}

/// Checks dt against the viscous bound: dt <= viscous_dt_max_fraction / viscous_rate_bound().
/// Throws capillary::invalid_argument naming dt and the viscosity. Nothing to check for
/// viscosity 0 (no viscous force) or no particles.
inline void validate_viscous_dt(double dt, const liquid_params& l, double min_mass_per_radius) {
  if (!(l.viscosity > 0) || !std::isfinite(min_mass_per_radius)) return;
  const double rate = viscous_rate_bound(l.viscosity, l.viscous_min_gap_ratio, min_mass_per_radius);
  const double hi = viscous_dt_max_fraction / rate;
  if (!(dt <= hi)) {
    // "invalid dt (for the viscous bridge force: ...) = 1e-05 s: valid range is (0, 5.6e-07] s"
    std::ostringstream p, r;
    p.precision(6);
    r.precision(6);
    p << "dt (for the viscous bridge force with viscosity = " << l.viscosity
      << " Pa s and viscous_min_gap_ratio = " << l.viscous_min_gap_ratio << ": dt x the largest damping rate "
      << rate << " 1/s must be <= " << viscous_dt_max_fraction << "; lower dt or the viscosity, or raise the gap)";
    r << "(0, " << hi << "]";
    throw invalid_argument(p.str(), dt, r.str(), "s");
  }
}

}  // namespace capillary::dem
