// SPDX-License-Identifier: MIT
/// \file
/// \brief When the force pass evaluates its bridge forces in packs: the law's force magnitude
///        (Eq. 3 for laws::toroidal) of every evaluated pair's Eq. 5 bridge, volume
///        V_i/N_i + V_j/N_j at the pair's surface gap, in the packs of pair_batch.hpp (four AVX
///        lanes, else two SSE2), into the scratch's field fb; finish_pair() takes it where the
///        bridge exists.
///
/// Only for a law that declares `lane_exact` (its force_given() uses only correctly rounded
/// lane operations, so each lane is the scalar call's bits) and for Eq. 5 bridges without
/// hysteresis or viscosity, whose force depends on nothing but the radii, the gap and the two
/// shares. Every lane is evaluated, also for a pair that turns out to have no bridge (its value
/// is not read), so a pack needs no branch; the radii and the gap are the contact's, already in
/// registers. tests/dem/pair_batch.test.cpp compares the results with pair_force()'s, bit for
/// bit. Opt-in (packed_bridges_enabled()), as measured.
#pragma once

#include <capillary/bound_law.hpp>
#include <capillary/dem/interactions.hpp>
#include <capillary/dem/pair_batch.hpp>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <type_traits>

namespace capillary::dem {

/// Whether Law declares `static constexpr bool lane_exact = true`.
template <class Law, class = void>
struct law_lane_exact : std::false_type {};
template <class Law>
struct law_lane_exact<Law, std::void_t<decltype(Law::lane_exact)>> : std::bool_constant<Law::lane_exact> {};

/// Whether the force pass can evaluate the bridges of kernel K (a bound law) in packs.
template <class K>
struct packable_kernel : std::false_type {};
template <class Law, class S>
struct packable_kernel<bound_law<Law, raw<S>>>
    : std::bool_constant<law_lane_exact<Law>::value && has_fluid_factor_v<Law, raw<S>>> {};

/// Whether the bridge forces of this bridge model can be evaluated in packs: a packable law,
/// liquid on, Eq. 5 volumes, no hysteresis, no viscous force.
template <class S, class Kernel, class Rupture>
bool bridges_packable(const bridge_model<S, Kernel, Rupture>& liq) noexcept {
  if constexpr (packable_kernel<Kernel>::value) {
    return liq.on && !liq.conserved && !liq.hysteresis && !liq.viscous;
  } else {
    return false;
  }
}

/// Whether the force pass packs the bridge forces where they are packable: only with the
/// environment variable CAPILLARY_DEM_PACKED_BRIDGES=1 (read once per process). Off by default:
/// measured no faster than the scalar law in finish_pair() (docs/performance.md, "The bridge
/// law in packs"); the results are the same bits either way.
inline bool packed_bridges_enabled() noexcept {
  static const bool yes = [] {
    const char* e = std::getenv("CAPILLARY_DEM_PACKED_BRIDGES");
    return e != nullptr && e[0] == '1' && e[1] == '\0';
  }();
  return yes;
}

/// Whether a force pass with this bridge model evaluates its bridge forces in packs.
template <class S, class Kernel, class Rupture>
bool packs_bridges(const bridge_model<S, Kernel, Rupture>& liq) noexcept {
  return packed_bridges_enabled() && bridges_packable(liq);
}

/// packed_contacts() of the n pairs ev[0..n-1], with their bridge forces in field fb where
/// `bridges` (packs_bridges(liq), taken once per pass), without them otherwise.
template <class S, class Kernel, class Rupture>
void packed_pairs(const particle_view<S>& pv, const contact_coeffs<S>& cc, const bridge_model<S, Kernel, Rupture>& liq,
                  bool bridges, const pair_state<S>* hs, const contact_pair_base<S>* pcs, const std::uint32_t* partner,
                  const pair_candidates<S>& c, const std::uint32_t* ev, std::size_t n,
                  pair_batch_scratch<S>& out) noexcept {
  if constexpr (packable_kernel<Kernel>::value) {
    if (bridges) {
      using law_type = std::decay_t<decltype(liq.kernel.law())>;
      const packed_bridge_law<law_type, S> b{liq.kernel.law(), liq.kernel.fluid_factor()};
      packed_contacts(pv, cc, hs, pcs, partner, c, ev, n, out, b);
      return;
    }
  }
  packed_contacts(pv, cc, hs, pcs, partner, c, ev, n, out);
}

}  // namespace capillary::dem
