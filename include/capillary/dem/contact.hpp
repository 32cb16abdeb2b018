// SPDX-License-Identifier: MIT
/// \file
/// \brief The dry contact kernel: PFC "rolling resistance linear" (rrlinear) for one
///        touching pair (particle-particle or particle-wall).
///
/// Reference: docs/dem-model.md §1-§4 (after Itasca PFC rrlinear; same law as LIGGGHTS
///            rolling_friction epsd2); paper Eqs. 1-2 and Table 2.
/// Conventions: bodies 1 and 2, unit normal n from 1 to 2, overlap delta = -h > 0,
///            lever arms a1, a2 from the centres to the contact point (r - delta/2; a2 = 0 for
///            a wall), vc = velocity of 2 minus velocity of 1 at the contact point,
///            dw = w2 - w1. The kernel returns the force on body 2 (body 1 gets the opposite)
///            and the tangential force on 2; torques are then
///            T1 = -a1 n x St - Mr,  T2 = -a2 n x St + Mr   (docs/dem-model.md §3).
#pragma once

#include <capillary/constants.hpp>
#include <capillary/dem/lanes.hpp>
#include <capillary/dem/params.hpp>
#include <capillary/dem/vec3.hpp>

#include <cmath>

/// Forces inlining of the per-pair kernels into the force loop (GCC otherwise keeps them
/// out of line and passes the results through memory).
#if !defined(CAPILLARY_DEM_INLINE)
#  if defined(__GNUC__)
#    define CAPILLARY_DEM_INLINE inline __attribute__((always_inline))
#  else
#    define CAPILLARY_DEM_INLINE inline
#  endif
#endif

namespace capillary::dem {

/// Coefficients of the contact model in the scalar type of the simulation (precomputed).
template <class S>
struct contact_coeffs {
  S emod_pi;      ///< pi E*
  S inv_kratio;   ///< 1 / kappa*
  S sqrt_inv_kratio;
  S mu, mu_r;
  S two_beta_n, two_beta_s;
  S kr_factor;
  bool no_tension;  ///< dp_mode 1 or 3
  bool slip_cut;    ///< dp_mode 2 or 3
  S dt;
};

/// The coefficients of parameters p for time step dt.
template <class S>
contact_coeffs<S> make_contact_coeffs(const contact_params& p, double dt) {
  contact_coeffs<S> c;
  c.emod_pi = constants<S>::pi * S(p.emod);
  c.inv_kratio = S(1) / S(p.kratio);
  c.sqrt_inv_kratio = std::sqrt(c.inv_kratio);
  c.mu = S(p.fric);
  c.mu_r = S(p.rr_fric);
  c.two_beta_n = S(2) * S(p.dp_nratio);
  c.two_beta_s = S(2) * S(p.dp_sratio);
  c.kr_factor = S(p.rr_kr_factor);
  const int mode = int(p.dp_mode);
  c.no_tension = (mode & 1) != 0;
  c.slip_cut = (mode & 2) != 0;
  c.dt = S(dt);
  return c;
}

/// Mechanical history of one contact (zero while the surfaces are apart).
template <class S>
struct contact_history {
  v3<S> fs{S(0), S(0), S(0)};  ///< shear spring force on body 2
  v3<S> mr{S(0), S(0), S(0)};  ///< rolling-resistance moment on body 2
};

/// Removes the n component of a stored vector and rescales it to keep its length
/// (docs/dem-model.md §3 "rotated into the current tangent plane"; §8 pitfall 3). P: a lane
/// type (lanes.hpp); a zero vector stays as it is, one along n becomes zero.
template <class P>
CAPILLARY_DEM_INLINE void rotate_into_plane(v3<P>& a, const v3<P>& n) noexcept {
  const P l0 = norm2(a);
  const v3<P> p = a - dot(a, n) * n;
  const P l1 = norm2(p);
  const v3<P> zero{P(0), P(0), P(0)};
  const v3<P> rotated = select(l1 > P(0), lane_sqrt(l0 / l1) * p, zero);
  a = select(l0 == P(0), a, rotated);
}

/// Result of one contact evaluation (per lane of lane type P).
template <class P>
struct contact_result {
  v3<P> f2;                ///< total contact force on body 2
  v3<P> nxs;               ///< n x (tangential force on 2), for the torques
  lane_mask_t<P> slip;     ///< shear spring at its Coulomb limit
  lane_mask_t<P> rr_slip;  ///< rolling moment at its limit
};

/// The constants of one contact that depend only on the two bodies, not on the overlap:
/// computed once per list pair (system::build_pair_coeffs(), after each list build) instead
/// of once per contact and step.
/// Each is the same expression, in the same evaluation order, as the per-step code had, so
/// caching them changes no bit.
template <class P>
struct contact_pair_coeffs {
  P kn;        ///< normal stiffness (deformability method, caller)
  P ks_dt;     ///< ks dt, ks = kn / kappa*
  P c_n;       ///< normal dashpot 2 beta_n sqrt(m_c kn)
  P c_s;       ///< shear dashpot 2 beta_s sqrt(m_c ks) = 2 beta_s sqrt(1/kappa*) sqrt(m_c kn)
  P kr_dt;     ///< kr dt, kr = kr_factor ks Rbar^2
  P mur_rbar;  ///< mu_r Rbar (rolling limit per unit Fn_l)
};

/// What contact_pair_coeffs is derived from, as stored per list pair (24 bytes for double
/// instead of 48: the force pass streams one per pair; expanding it costs five products).
template <class S>
struct contact_pair_base {
  S kn;    ///< normal stiffness
  S sq;    ///< sqrt(m_c kn)
  S rbar;  ///< rolling radius
};

/// The base for stiffness kn, contact mass mc and rolling radius rbar.
template <class S>
CAPILLARY_DEM_INLINE contact_pair_base<S> make_pair_base(S kn, S mc, S rbar) noexcept {
  return {kn, std::sqrt(mc * kn), rbar};
}

/// The body-pair constants from their base (per lane of lane type P).
template <class S, class P>
CAPILLARY_DEM_INLINE contact_pair_coeffs<P> expand_pair_coeffs(const contact_coeffs<S>& c, const contact_pair_base<P>& b) noexcept {
  const P ks = b.kn * c.inv_kratio;
  // dashpots by critical-damping ratio: c_n = 2 beta_n sqrt(m_c kn), c_s = 2 beta_s sqrt(m_c ks)
  // rolling resistance: kr = ks Rbar^2 (times rr_kr_factor)
  const P kr = c.kr_factor * ks * b.rbar * b.rbar;
  return {b.kn, ks * c.dt, c.two_beta_n * b.sq, c.two_beta_s * c.sqrt_inv_kratio * b.sq, kr * c.dt, c.mu_r * b.rbar};
}

/// The body-pair constants for stiffness kn, contact mass mc and rolling radius rbar.
template <class S>
CAPILLARY_DEM_INLINE contact_pair_coeffs<S> make_pair_coeffs(const contact_coeffs<S>& c, S kn, S mc, S rbar) noexcept {
  return expand_pair_coeffs(c, make_pair_base(kn, mc, rbar));
}

/// One touching contact with the precomputed body-pair constants pc. Updates h.fs and h.mr.
/// P: a lane type (lanes.hpp), a scalar or a pack of pairs evaluated lane by lane; the limits
/// are select()s, so a pack's lanes get their scalar instantiation's bits.
template <class S, class P>
CAPILLARY_DEM_INLINE contact_result<P> rrlinear(const contact_coeffs<S>& c, const contact_pair_coeffs<P>& pc, const v3<P>& n,
                                                const P& delta, const v3<P>& vc, const v3<P>& dw,
                                                contact_history<P>& h) noexcept {
  // normal: linear spring, compression only (absolute update, lin_mode 0), plus dashpot
  const P fn_l = pc.kn * delta;
  const P vn = dot(vc, n);
  P fn = fn_l - pc.c_n * vn;
  if (c.no_tension) fn = select(fn < P(0), P(0), fn);
  // shear: incremental spring with history, Coulomb limit mu Fn_l
  const v3<P> vt = vc - vn * n;
  rotate_into_plane(h.fs, n);
  v3<P> fs = h.fs - pc.ks_dt * vt;
  const P fs_max = c.mu * fn_l;
  const P fs2 = norm2(fs);
  const lane_mask_t<P> slip = fs2 > fs_max * fs_max;
  fs = select(slip, (fs_max / lane_sqrt(fs2)) * fs, fs);
  h.fs = fs;
  const P cs = c.slip_cut ? select(slip, P(0), pc.c_s) : pc.c_s;
  const v3<P> st = fs - cs * vt;
  // rolling resistance: bend part of the relative rotation only, limit mu_r Rbar Fn_l
  const v3<P> dwt = dw - dot(dw, n) * n;
  rotate_into_plane(h.mr, n);
  v3<P> mr = h.mr - pc.kr_dt * dwt;
  const P mr_max = pc.mur_rbar * fn_l;
  const P mr2 = norm2(mr);
  const lane_mask_t<P> rr_slip = mr2 > mr_max * mr_max;
  mr = select(rr_slip, (mr_max / lane_sqrt(mr2)) * mr, mr);
  h.mr = mr;
  return {fn * n + st, cross(n, st), slip, rr_slip};
}

/// One touching contact. kn from the deformability method (caller), mc the contact mass,
/// rbar the rolling radius (R1 R2/(R1+R2), wall: R1). Updates h.fs and h.mr.
template <class S>
CAPILLARY_DEM_INLINE contact_result<S> rrlinear(const contact_coeffs<S>& c, S kn, S mc, S rbar, const v3<S>& n, S delta,
                                  const v3<S>& vc, const v3<S>& dw, contact_history<S>& h) noexcept {
  return rrlinear(c, make_pair_coeffs(c, kn, mc, rbar), n, delta, vc, dw, h);
}

}  // namespace capillary::dem
