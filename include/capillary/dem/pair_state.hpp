// SPDX-License-Identifier: MIT
/// \file
/// \brief The record a DEM keeps for one pair of the neighbour list or one particle-wall
///        couple from step to step: contact history, contact and slip flags, liquid bridge
///        (and the conserved liquid's event of the step).
#pragma once

#include <capillary/bridge.hpp>
#include <capillary/units.hpp>

#include <capillary/dem/contact.hpp>

namespace capillary::dem {

/// State of one pair (or one particle-wall couple): contact history and liquid bridge.
/// The bridge (a capillary::bridge: volume and presence) is stored unpacked so that the
/// record is 64 bytes for double, aligned to a cache line (the force loop streams one per
/// list pair; the prefilter's read of the flags then brings in the history as well).
template <class S>
struct alignas(8 * sizeof(S)) pair_state {
  contact_history<S> c;          ///< shear spring and rolling moment (zero when apart)
  S volume = S(0);               ///< liquid bridge volume [m^3] (kept after a rupture, as bridge<>)
  unsigned char bridged = 0;     ///< a liquid bridge exists
  unsigned char touching = 0;    ///< surfaces overlap at the last force evaluation
  unsigned char slip = 0;        ///< bit 0: shear slip, bit 1: rolling slip
  /// The conserved-liquid model's event of this step (liquid_conserved.hpp, liquid_event);
  /// always 0 under Eq. 5 and between steps.
  unsigned char event = 0;

  /// The liquid bridge as a capillary::bridge.
  bridge<raw<S>> b() const noexcept { return bridge<raw<S>>(volume, bridged != 0); }
  void set_bridge(const bridge<raw<S>>& x) noexcept { volume = x.volume(); bridged = x.exists() ? 1 : 0; }
};
static_assert(sizeof(pair_state<double>) == 64 && sizeof(pair_state<float>) == 32,
              "pair_state is one aligned record (the state blob writes it verbatim)");

}  // namespace capillary::dem
