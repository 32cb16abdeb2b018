// SPDX-License-Identifier: MIT
/// \file
/// \brief The DEM's interaction kernels as functions over a view of the particles: one
///        particle-particle pair (rrlinear contact and liquid bridge) and one
///        particle-wall couple (the same with a plane or a cylinder), each updating its
///        pair_state record, and the per-pair contact constants.
///
/// Reference: docs/dem-model.md (contact model §1-§4, bridges §7-§8), paper Eqs. 1-7.
/// A kernel reads only the state at the start of the force evaluation and its own record,
/// so it gives the same bits wherever and by whichever thread it is evaluated.
#pragma once

#include <capillary/bound_law.hpp>
#include <capillary/bridge.hpp>
#include <capillary/fluid.hpp>
#include <capillary/geometry.hpp>
#include <capillary/units.hpp>
#include <capillary/viscous.hpp>

#include <capillary/dem/contact.hpp>
#include <capillary/dem/liquid_conserved.hpp>
#include <capillary/dem/pair_state.hpp>
#include <capillary/dem/vec3.hpp>
#include <capillary/dem/viscous_pair.hpp>
#include <capillary/dem/walls.hpp>

#include <cmath>
#include <cstdint>
#include <limits>

namespace capillary::dem {

/// What the kernels read of the particles (structure of arrays, indexed by particle).
template <class S>
struct particle_view {
  const S* x[3];     ///< positions
  const S* v[3];     ///< velocities
  const S* w[3];     ///< angular velocities
  const S* r;        ///< radii
  const S* m;        ///< masses
  const S* inv_m;    ///< 1 / mass
  const S* share;    ///< Eq. 5: V_i / N_i for this step (what each bridge of i receives);
                     ///< conserved model: the offer F_i / k_i (liquid_conserved.hpp)
  const S* eq6;      ///< Eq. 6 liquid of each particle, V_i (the conserved model's bounds)
};

/// The liquid side of an interaction: the bound force law, the rupture criterion, the
/// fluid, whether bridges are on, the liquid model (docs/liquid-migration.md), contact-angle
/// hysteresis (hysteresis.hpp) and the viscous force (viscous_pair.hpp).
template <class S, class Kernel, class Rupture>
struct bridge_model {
  const Kernel& kernel;           ///< the law bound to the fluid with the advancing angle theta_a
  const Rupture& rupture;
  /// The fluid with the receding angle theta_r (theta_a without hysteresis) and the viscosity:
  /// what the rupture criterion (a bridge ruptures while stretched) and the viscous force read.
  const fluid<raw<S>>& fl;
  bool on;
  bool conserved;      ///< liquid_model::conserved (else Eq. 5)
  double f_max, f_min;  ///< conserved: liquid_params::bridge_max_fraction, bridge_min_fraction
  const Kernel& kernel_receding;  ///< the law bound to the fluid with theta_r
  bool hysteresis;     ///< theta_r != theta_a: a bridge whose gap grows uses kernel_receding
  bool viscous;        ///< viscosity > 0: the viscous force of `visc` is added
  viscous_bridge visc; ///< its minimum gap
};

/// The fluid of liquid l in the simulation's scalar type with theta_a = contact_angle (what the
/// force law is bound to, unchanged by hysteresis and viscosity).
template <class S>
fluid<raw<S>> advancing_fluid(const liquid_params& l) noexcept {
  return fluid<raw<S>>{S(l.surface_tension), S(l.contact_angle)};
}
/// The same with the receding angle theta_r as its contact angle (hysteresis.hpp's receding()) and
/// the viscosity: bridge_model::fl. Without hysteresis its angle is theta_a.
template <class S>
fluid<raw<S>> receding_fluid(const liquid_params& l) noexcept {
  fluid<raw<S>> f{S(l.surface_tension), S(receding_angle(l))};
  f.viscosity = S(l.viscosity);
  return f;
}

/// Whether a bridge whose gap changes at gap_rate (dh/dt) has the receding angle: hysteresis.hpp's
/// moving_bridge_fluid(), theta_r while the gap grows (with hysteresis), theta_a otherwise.
template <class S, class Kernel, class Rupture>
CAPILLARY_DEM_INLINE bool receding_now(const bridge_model<S, Kernel, Rupture>& liq, S gap_rate) noexcept {
  return liq.hysteresis && gap_rate > S(0);
}
/// The law bound to that angle.
template <class S, class Kernel, class Rupture>
CAPILLARY_DEM_INLINE const Kernel& moving_kernel(const bridge_model<S, Kernel, Rupture>& liq, S gap_rate) noexcept {
  return receding_now(liq, gap_rate) ? liq.kernel_receding : liq.kernel;
}

/// The forces of an existing bridge of volume V in geometry g with normal nrm (from body 1 to
/// body 2), as the force on body 2 and the torques on 1 and 2 added to f2, t1, t2: the law's
/// capillary force (attractive; with theta_r while the gap grows if there is hysteresis) and the
/// viscous force. `motion` gives the bodies' relative motion (viscous_pair.hpp); it is called
/// only when hysteresis or viscosity needs it, so that the plain bridge costs what it did.
template <class S, class Kernel, class Rupture, class Motion>
CAPILLARY_DEM_INLINE void add_bridge_force(const bridge_model<S, Kernel, Rupture>& liq, const pair_geometry<raw<S>>& g,
                                           S volume, const v3<S>& nrm, Motion motion, v3<S>& f2, v3<S>& t1,
                                           v3<S>& t2, const S* given = nullptr) noexcept {
  if (!(liq.hysteresis || liq.viscous)) {
    // attractive: pulls 2 towards 1 (`given`: the same force, evaluated in a pack)
    f2 -= (given ? *given : liq.kernel.force(g, volume)) * nrm;
    return;
  }
  const bridge_motion<S> m = motion();
  f2 -= moving_kernel(liq, m.gap_rate).force(g, volume) * nrm;
  if (liq.viscous) {
    const viscous_result<S> v = viscous_force(liq.visc, g, liq.fl, volume, nrm, m);
    f2 += v.f2;
    t1 -= m.a1 * v.nxt;
    t2 -= m.a2 * v.nxt;
  }
}

/// Particle i's velocity and angular velocity.
template <class S, class I>
CAPILLARY_DEM_INLINE void particle_motion(const particle_view<S>& pv, I i, v3<S>& v, v3<S>& w) noexcept {
  v = v3<S>{pv.v[0][i], pv.v[1][i], pv.v[2][i]};
  w = v3<S>{pv.w[0][i], pv.w[1][i], pv.w[2][i]};
}

/// Conserved model, the bridge of a record with surface gap `gap` (liquid_conserved.hpp): a
/// candidate forms with the volume of rule F (or W: eq6_j = 0) from the offers, if it reaches
/// V_min and is > 0; an existing bridge ruptures at gap > L_r, keeping its volume for the
/// settling sweep. Returns whether the bridge exists.
template <class S, class Kernel, class Rupture>
CAPILLARY_DEM_INLINE bool conserved_bridge(const bridge_model<S, Kernel, Rupture>& liq, const pair_geometry<raw<S>>& g,
                                           pair_state<S>& h, S gap, const bridge_draw<S>& d, S eq6_sum) noexcept {
  if (h.event == liquid_event::candidate) {
    if (d.volume > S(0) && d.volume >= S(liq.f_min) * eq6_sum) {
      h.volume = d.volume;
      h.bridged = 1;
      h.event = liquid_event::formed;
    }
  } else if (h.bridged && gap > S(0) && gap > liq.rupture.template distance<raw<S>>(g, liq.fl, h.volume)) {
    h.bridged = 0;  // the volume stays in the record until conserved_settle() returns it
    h.event = liquid_event::ruptured;
  }
  return h.bridged != 0;
}

/// Centre separation x_j - x_i of a pair and its square.
template <class S>
struct separation {
  v3<S> d;
  S d2;
};

/// Result of one pair: force on j (f2), torques on i and j, bridge flag, and whether the bridge
/// ruptured in this evaluation (the rupture criterion, gap > L_r: what the rupture log records).
template <class S>
struct pair_result {
  v3<S> f2, t1, t2;
  std::uint32_t bridged;
  std::uint32_t ruptured = 0;
};

/// The body-pair contact constants of pair (i, j) (deformability kn = pi E* min(r)^2
/// / (r_i + r_j), docs/dem-model.md §2; m_c = m_i m_j / (m_i + m_j); Rbar = r_i r_j / (r_i + r_j)).
template <class S, class I>
contact_pair_base<S> pair_base(const particle_view<S>& pv, const contact_coeffs<S>& cc, I i, I j) noexcept {
  const S ri = pv.r[i], rj = pv.r[j], rsum = ri + rj;
  const S rmin = ri < rj ? ri : rj;
  const S inv_rsum = S(1) / rsum;
  const S kn = cc.emod_pi * rmin * rmin * inv_rsum;
  const S mc = S(1) / (pv.inv_m[i] + pv.inv_m[j]);  // m_i m_j / (m_i + m_j)
  const S rbar = ri * rj * inv_rsum;
  return make_pair_base(kn, mc, rbar);
}

/// The contact of a touching pair (gap < 0) with unit normal nrm from i to j, lane-wise (P: a
/// lane type, lanes.hpp): the force on j and the torques on i and j, from the bodies' radii,
/// velocities and angular velocities and the contact's history hc (updated).
template <class P>
struct pair_contact {
  v3<P> f2, t1, t2;
  lane_mask_t<P> slip, rr_slip;
};
template <class S, class P>
CAPILLARY_DEM_INLINE pair_contact<P> touching_pair(const contact_coeffs<S>& cc, const contact_pair_base<P>& pc,
                                                   const v3<P>& nrm, const P& gap, const P& ri, const P& rj,
                                                   const v3<P>& vi, const v3<P>& wi, const v3<P>& vj,
                                                   const v3<P>& wj, contact_history<P>& hc) noexcept {
  const P delta = -gap;
  const P a1 = ri - S(0.5) * delta, a2 = rj - S(0.5) * delta;
  // vc = (v_j + w_j x (x_c - x_j)) - (v_i + w_i x (x_c - x_i)), x_c - x_i = a1 n, x_c - x_j = -a2 n
  const v3<P> vc = (vj - vi) - cross(a1 * wi + a2 * wj, nrm);
  const contact_result<P> c = rrlinear(cc, expand_pair_coeffs(cc, pc), nrm, delta, vc, wj - wi, hc);
  return {c.f2, -(a1 * c.nxs) - hc.mr, hc.mr - a2 * c.nxs, c.slip, c.rr_slip};
}

/// What pair_force() computes of a pair before its liquid: the unit normal, the surface gap
/// and, where gap < 0, the contact (its new history in c). pair_batch.hpp computes it for
/// packs of pairs.
template <class S>
struct pair_geometry_contact {
  v3<S> nrm;
  S gap;
  v3<S> f2, t1, t2;
  contact_history<S> c;
  unsigned char slip;  ///< pair_state::slip of a touching pair
  bool bridge_force = false;  ///< fb is the force magnitude of the pair's Eq. 5 bridge (packed_bridge.hpp)
  S fb = S(0);
};

/// The liquid side of pair (i, j) with unit normal nrm and gap (bridge volume V_i/N_i + V_j/N_j,
/// Eq. 5, or the conserved model): updates the bridge of h, adds its forces to res and sets
/// res.bridged and res.ruptured. `given`: the Eq. 5 bridge's force magnitude, evaluated in a
/// pack (packed_bridge.hpp), or null.
template <class S, class Kernel, class Rupture, class I>
CAPILLARY_DEM_INLINE void pair_liquid(const particle_view<S>& pv, const bridge_model<S, Kernel, Rupture>& liq, I i,
                                      I j, pair_state<S>& h, const v3<S>& nrm, S gap, pair_result<S>& res,
                                      const S* given = nullptr) noexcept {
  using policy = raw<S>;
  const S ri = pv.r[i], rj = pv.r[j];
  // the relative motion at the bridge (only read with hysteresis or viscosity)
  const auto motion = [&] {
    v3<S> vi, wi, vj, wj;
    particle_motion(pv, i, vi, wi);
    particle_motion(pv, j, vj, wj);
    return pair_motion(vi, wi, ri, vj, wj, rj, nrm, gap);
  };
  if (liq.on && liq.conserved) {
    const pair_geometry<policy> g = pair_geometry<policy>::spheres(ri, rj, gap);
    const bridge_draw<S> draw =
        h.event == liquid_event::candidate
            ? pair_draw(pv.share[i], pv.share[j], bridge_volume_bound(liq.f_max, pv.eq6[i], pv.eq6[j]))
            : bridge_draw<S>{S(0), S(0), S(0)};
    const unsigned was = h.bridged;
    if (conserved_bridge(liq, g, h, gap, draw, pv.eq6[i] + pv.eq6[j])) {
      add_bridge_force(liq, g, h.volume, nrm, motion, res.f2, res.t1, res.t2);
      res.bridged = 1;
    } else {
      res.ruptured = was;  // a bridge that existed and is gone: conserved_bridge()'s rupture
    }
  } else if (liq.on) {
    const pair_geometry<policy> g = pair_geometry<policy>::spheres(ri, rj, gap);
    bridge<policy> b = h.b();
    b.set_volume(pv.share[i] + pv.share[j]);  // Eq. 5: V = V_i/N_i + V_j/N_j
    // touching (h <= 0): the bridge forms or holds whatever L_r >= 0 is, so the rupture
    // criterion (a cube root for Lian) is evaluated only for separated surfaces
    const bridge_event e =
        b.update(gap, gap > S(0) ? liq.rupture.template distance<policy>(g, liq.fl, b.volume()) : S(0));
    h.set_bridge(b);
    if (b.exists()) {
      add_bridge_force(liq, g, b.volume(), nrm, motion, res.f2, res.t1, res.t2, given);
      res.bridged = 1;
    } else {
      res.ruptured = e == bridge_event::ruptured ? 1u : 0u;
    }
  } else if (h.bridged) {
    if (liq.conserved) {  // liquid switched off: a rupture (rule R)
      h.bridged = 0;
      h.event = liquid_event::ruptured;
    } else {
      h.set_bridge(bridge<policy>{});
    }
  }
}

/// Pair (i, j) with centre separation d2 = |x_j - x_i|^2 whose normal, gap and contact are
/// given (pair_geometry_contact): the rest of pair_force(), which updates the pair's record h.
template <class S, class Kernel, class Rupture, class I>
CAPILLARY_DEM_INLINE pair_result<S> finish_pair(const particle_view<S>& pv, const bridge_model<S, Kernel, Rupture>& liq,
                                                I i, I j, pair_state<S>& h, S d2,
                                                const pair_geometry_contact<S>& gc) noexcept {
  const S rsum = pv.r[i] + pv.r[j];
  const v3<S> zero{S(0), S(0), S(0)};
  if (d2 > rsum * rsum && !h.bridged) {  // apart, no bridge: the common case
    if (h.touching) { h.c = contact_history<S>{}; h.touching = 0; h.slip = 0; }
    return {zero, zero, zero, 0, 0};
  }
  pair_result<S> res{zero, zero, zero, 0, 0};
  if (gc.gap < S(0)) {
    h.c = gc.c;
    res.f2 = gc.f2;
    res.t1 = gc.t1;
    res.t2 = gc.t2;
    h.touching = 1;
    h.slip = gc.slip;
  } else if (h.touching) {
    h.c = contact_history<S>{};
    h.touching = 0;
    h.slip = 0;
  }
  pair_liquid(pv, liq, i, j, h, gc.nrm, gc.gap, res, gc.bridge_force ? &gc.fb : nullptr);
  return res;
}

/// Pair (i, j) with centre separation d = x_j - x_i, d2 = |d|^2: contact (rrlinear) and
/// bridge (volume V_i/N_i + V_j/N_j, Eq. 5); updates the pair's record h. The scalar
/// reference of pair_batch.hpp's packed evaluation (the force pass evaluates every pair there).
template <class S, class Kernel, class Rupture, class I>
CAPILLARY_DEM_INLINE pair_result<S> pair_force(const particle_view<S>& pv, const contact_coeffs<S>& cc,
                                               const bridge_model<S, Kernel, Rupture>& liq, I i, I j,
                                               pair_state<S>& h, const contact_pair_base<S>& pc, const v3<S>& d,
                                               S d2) noexcept {
  const S ri = pv.r[i], rj = pv.r[j], rsum = ri + rj;
  const v3<S> zero{S(0), S(0), S(0)};
  if (d2 > rsum * rsum && !h.bridged) {  // apart, no bridge: the common case
    if (h.touching) { h.c = contact_history<S>{}; h.touching = 0; h.slip = 0; }
    return {zero, zero, zero, 0, 0};
  }
  pair_geometry_contact<S> gc{};
  const S dist = std::sqrt(d2);
  gc.nrm = (S(1) / dist) * d;
  gc.gap = dist - rsum;
  if (gc.gap < S(0)) {
    v3<S> vi, wi, vj, wj;
    particle_motion(pv, i, vi, wi);
    particle_motion(pv, j, vj, wj);
    gc.c = h.c;
    const pair_contact<S> c = touching_pair(cc, pc, gc.nrm, gc.gap, ri, rj, vi, wi, vj, wj, gc.c);
    gc.f2 = c.f2;
    gc.t1 = c.t1;
    gc.t2 = c.t2;
    gc.slip = (unsigned char)((c.slip ? 1 : 0) | (c.rr_slip ? 2 : 0));
  }
  return finish_pair(pv, liq, i, j, h, d2, gc);
}

/// Bit of wall_force()'s result: the bridge ruptured in this evaluation (the rupture criterion,
/// gap > L_r; not a bridge dropped because the particle left the wall's extent or the liquid
/// was switched off). Its volume at rupture stays in the record.
inline constexpr std::uint32_t wall_ruptured = 2;
/// Bit of wall_force()'s result: a bridge dropped before its rupture distance because the
/// particle left the wall's extent (a bead below the lifted cylinder's rim) or the wall was
/// switched off (the cylinder removed); its volume and gap are in wall_force()'s `drop`.
inline constexpr std::uint32_t wall_dropped = 4;

/// The bridge wall_force() dropped (wall_dropped): its volume and surface gap at that moment.
template <class S>
struct wall_drop {
  S volume = S(0);
  S gap = S(0);
};

/// Particle i against wall w: adds force and torque on i to F, T, returns 1 if bridged
/// (bridge volume V_i/N_i: the wall carries no liquid), with wall_ruptured set if the bridge
/// has just ruptured and wall_dropped (and `drop`) if it was dropped out of the wall's extent.
/// `live` is h.touching | h.bridged, kept up to date here (so that h is read only near the wall).
template <class S, class Kernel, class Rupture, class I>
CAPILLARY_DEM_INLINE std::uint32_t wall_force(const particle_view<S>& pv, const contact_coeffs<S>& cc,
                                              const bridge_model<S, Kernel, Rupture>& liq, const wall<S>& w,
                                              pair_state<S>& h, unsigned char& live, I i, v3<S>& F,
                                              v3<S>& T, wall_drop<S>& drop) noexcept {
  using policy = raw<S>;
  const S xi = pv.x[0][i], yi = pv.x[1][i], zi = pv.x[2][i], ri = pv.r[i];
  S dist;          // centre to wall surface
  S rho = S(0);    // cylinder: distance of the centre from the axis
  bool in_range = w.active;
  if (w.kind == wall_kind::plane) {
    dist = (xi - w.px) * w.nx + (yi - w.py) * w.ny + (zi - w.pz) * w.nz;
    in_range = in_range && dist > S(0);
  } else {
    const S dx = xi - w.px, dy = yi - w.py, rho2 = dx * dx + dy * dy;
    // far from the surface with nothing to clear: done without the square root.
    // rho^2 < (R - r_i)^2 (1 - 64 eps) keeps the gap above 30 eps (R - r_i), far beyond
    // the rounding of the exact test below when r_i < R/2, so both agree.
    const S lim = w.radius - ri;
    if (!live && ri < S(0.5) * w.radius && rho2 < lim * lim * (S(1) - S(64) * std::numeric_limits<S>::epsilon()))
      return 0;
    rho = std::sqrt(rho2);
    dist = w.radius - rho;
    in_range = in_range && zi >= w.z_bottom && zi <= w.z_top && dist > S(0);
  }
  const S gap = dist - ri;
  if (!in_range || (gap > S(0) && !(live && h.bridged))) {
    if (live) {
      const bool bridged = h.bridged != 0;
      const bool give_back = liq.conserved && bridged;  // conserved: a rupture (rule W)
      const S v = h.volume;
      h = pair_state<S>{};
      if (give_back) { h.volume = v; h.event = liquid_event::ruptured; }
      live = 0;
      if (bridged && liq.on) {  // (gap > 0 and in range is not a drop: the bridge was not there)
        drop = wall_drop<S>{v, gap};
        return wall_dropped;
      }
    }
    return 0;
  }
  // unit normal from the particle towards the wall (the cylinder's divisions only for
  // particles within reach)
  v3<S> nrm{-w.nx, -w.ny, -w.nz};
  if (w.kind != wall_kind::plane) {
    const S dx = xi - w.px, dy = yi - w.py;
    nrm = rho > S(0) ? v3<S>{dx / rho, dy / rho, S(0)} : v3<S>{S(1), S(0), S(0)};
  }
  if (gap < S(0)) {
    const S delta = -gap, a1 = ri - S(0.5) * delta;
    const v3<S> vi{pv.v[0][i], pv.v[1][i], pv.v[2][i]}, wi{pv.w[0][i], pv.w[1][i], pv.w[2][i]};
    const v3<S> vw{w.vx, w.vy, w.vz};
    const v3<S> vc = vw - (vi + a1 * cross(wi, nrm));
    // particle-wall: A = pi r_i^2, L = r_i -> kn = pi E* r_i; Rbar = r_i; m_c = m_i
    const S kn = cc.emod_pi * ri;
    const contact_result<S> res = rrlinear(cc, kn, pv.m[i], ri, nrm, delta, vc, -wi, h.c);
    F -= res.f2;
    T -= a1 * res.nxs + h.c.mr;
    h.touching = 1;
    h.slip = (unsigned char)((res.slip ? 1 : 0) | (res.rr_slip ? 2 : 0));
  } else if (h.touching) {
    h.c = contact_history<S>{};
    h.touching = 0;
    h.slip = 0;
  }
  if (!liq.on) {
    if (liq.conserved && h.bridged) {  // wall bridges switched off: a rupture (rule W)
      h.bridged = 0;
      h.event = liquid_event::ruptured;
    } else {
      h.set_bridge(bridge<policy>{});
    }
    live = h.touching;
    return 0;
  }
  const pair_geometry<policy> g = pair_geometry<policy>::sphere_wall(ri, gap);
  // the bridge's forces with the particle as body 1 and the wall as body 2 (add_bridge_force()):
  // the particle gets -f2 and the torque t1 (t2 would be the wall's)
  const auto add_wall_bridge_force = [&](S volume) {
    const auto motion = [&] {
      v3<S> vi, wi;
      particle_motion(pv, i, vi, wi);
      return wall_motion(vi, wi, ri, v3<S>{w.vx, w.vy, w.vz}, nrm, gap);
    };
    if (!(liq.hysteresis || liq.viscous)) {
      F += liq.kernel.force(g, volume) * nrm;  // attractive: towards the wall
      return;
    }
    v3<S> f2{S(0), S(0), S(0)}, t1 = f2, t2 = f2;
    add_bridge_force(liq, g, volume, nrm, motion, f2, t1, t2);
    F -= f2;
    T += t1;
  };
  if (liq.conserved) {
    const bridge_draw<S> draw = h.event == liquid_event::candidate
                                    ? wall_draw(pv.share[i], bridge_volume_bound(liq.f_max, pv.eq6[i], S(0)))
                                    : bridge_draw<S>{S(0), S(0), S(0)};
    const unsigned char was = h.bridged;
    const bool on = conserved_bridge(liq, g, h, gap, draw, pv.eq6[i]);
    live = (unsigned char)(h.touching | h.bridged);
    if (!on) return was ? wall_ruptured : 0;
    add_wall_bridge_force(h.volume);
    return 1;
  }
  bridge<policy> b = h.b();
  b.set_volume(pv.share[i]);
  const bridge_event e =
      b.update(gap, gap > S(0) ? liq.rupture.template distance<policy>(g, liq.fl, b.volume()) : S(0));
  h.set_bridge(b);
  live = (unsigned char)(h.touching | h.bridged);
  if (!b.exists()) return e == bridge_event::ruptured ? wall_ruptured : 0;
  add_wall_bridge_force(b.volume());
  return 1;
}

}  // namespace capillary::dem
