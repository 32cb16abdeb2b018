// SPDX-License-Identifier: MIT
/// \file
/// \brief Contact-angle hysteresis of a liquid bridge: the advancing angle where the liquid
///        spreads (formation, approach, compression), the receding angle where it retreats
///        (a bridge being stretched, and so its rupture distance).
///
/// Model: a fluid carries two angles, `contact_angle` (theta_a, advancing; the single angle of
/// a fluid without hysteresis) and `receding_contact_angle` (theta_r, 0 <= theta_r <= theta_a;
/// equal to contact_angle unless set, fluid.hpp). A bridge whose gap grows (dh/dt > 0) has
/// its contact lines receding over the solids and is evaluated with theta_r; at rest or
/// approaching, with theta_a (a bridge forms on contact, i.e. by spreading: theta_a). The
/// rupture distance is that of a stretched bridge, so criteria see theta_r. This is the
/// two-state reading DEM studies of hysteresis use (the contact line is either advancing or
/// receding; the pinned range in between, where the angle moves from one to the other with
/// the contact line fixed, is not modelled: the switch is instantaneous at dh/dt = 0).
/// Without hysteresis (theta_r == theta_a, the default) every function here returns the
/// fluid's own angle, so results are identical bit for bit to the single-angle fluid.
#pragma once

#include <capillary/config.hpp>
#include <capillary/fluid.hpp>
#include <capillary/geometry.hpp>
#include <capillary/math.hpp>
#include <capillary/units.hpp>

namespace capillary {

/// The fluid with the receding angle as its contact angle (for a stretched bridge).
template <class U>
CAPILLARY_FN fluid<U> receding(const fluid<U>& f) noexcept {
  fluid<U> out = f;
  out.contact_angle = f.receding_contact_angle;
  return out;
}

/// The fluid a bridge with gap rate dh/dt is evaluated with: receding angle while the gap grows
/// (dh/dt > 0), the advancing angle (contact_angle) otherwise. Lane-wise for batches.
template <class U>
CAPILLARY_FN fluid<U> moving_bridge_fluid(const fluid<U>& f, const typename U::velocity& gap_rate) noexcept {
  using E = typename U::element;
  fluid<U> out = f;
  out.contact_angle = math::select(gap_rate > math::broadcast<typename U::velocity>(E(0)),
                                   f.receding_contact_angle, f.contact_angle);
  return out;
}

/// A criterion's rupture distance with the receding angle (a bridge ruptures while stretched).
template <class Crit, class U>
CAPILLARY_FN typename U::length receding_rupture_distance(const Crit& criterion, const pair_geometry<U>& g,
                                                          const fluid<U>& f, const typename U::volume& V) noexcept {
  return criterion.distance(g, receding(f), V);
}

}  // namespace capillary
