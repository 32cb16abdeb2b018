// SPDX-License-Identifier: MIT
/// \file
/// \brief Per-pair liquid-bridge state with formation on contact and rupture hysteresis.
///
/// Reference: the paper (docs/bibliography.md), Section 4.1 (bridge breakage and formation)
///            and Eq. 7 (Lian et al. 1993); docs/theory.md section 4.
///
/// Rule (docs/theory.md section 4): a bridge forms when the two surfaces touch (gap h <= 0) and
/// persists, also when the surfaces separate again, until h > L_r (the rupture distance,
/// e.g. laws::lian_rupture); then it is gone until the next contact. A pair that has never
/// touched, or that ruptured and approaches again without touching, has no bridge and no
/// force, even at h < L_r.
///
/// `bridge<U>` is a small trivially copyable value (a volume and a flag) that a DEM code
/// stores per pair, next to its contact history; it has no global state and no allocation.
/// Scalar policies: raw<double>, raw<float>, si<double>.
///
/// Typical use, once per pair and time step:
///
///     capillary::bridge<U>& b = history[pair];
///     const auto V_new = capillary::bridge_volume<U>(Vi, Ni, Vj, Nj);   // Eq. 5, used only on formation
///     b.update(h, capillary::laws::lian_rupture{}.distance(g, f, b.volume()), V_new);
///     const auto F = b.force(capillary::laws::toroidal{}, g, f);     // 0 without a bridge
///
/// After a `bridge_event::ruptured` event `volume()` still returns the released liquid, so the
/// caller can give it back to the particles; it is overwritten at the next formation.
#pragma once

#include <capillary/config.hpp>
#include <capillary/fluid.hpp>
#include <capillary/geometry.hpp>
#include <capillary/math.hpp>
#include <capillary/units.hpp>

namespace capillary {

/// What bridge::update() did.
enum class bridge_event : unsigned char {
  none,      ///< no bridge before, none now (not in contact)
  formed,    ///< surfaces touched (h <= 0): a bridge now exists
  held,      ///< the bridge existed and still exists (h <= L_r)
  ruptured,  ///< the bridge existed and broke (h > L_r); gone until the next contact
};

/// Liquid bridge of one pair (particle-particle or particle-wall).
///
/// The volume is stored as its SI value (`U::scalar`), not as a `U::volume`: Boost.Units
/// quantities declare their own copy constructor and are therefore not trivially copyable,
/// and a per-pair record must be (memcpy into DEM history arrays, MPI buffers, restart files).
/// `volume()` returns it as a `U::volume`.
template <class U>
class bridge {
 public:
  using length = typename U::length;
  using volume_type = typename U::volume;
  using force_type = typename U::force;
  using scalar = typename U::scalar;

  /// No bridge, zero volume.
  bridge() = default;
  /// A bridge that exists (`present = true`) or not, holding volume V.
  CAPILLARY_FN bridge(const volume_type& V, bool present) noexcept : volume_si_(U::si_value(V)), present_(present) {}

  /// Whether a bridge exists now.
  CAPILLARY_FN bool exists() const noexcept { return present_; }
  /// Liquid volume of the bridge (set on formation; after a rupture: the released volume).
  CAPILLARY_FN volume_type volume() const noexcept { return U::template from_si<volume_type>(volume_si_); }
  /// Replaces the stored volume (e.g. when the host redistributes liquid).
  CAPILLARY_FN void set_volume(const volume_type& V) noexcept { volume_si_ = U::si_value(V); }

  /// Advances the state for the current gap h. On formation the bridge keeps the volume it
  /// already holds (set_volume() first, or use the three-argument overload). h exactly at
  /// the rupture distance keeps the bridge (rupture is h > L_r).
  CAPILLARY_FN bridge_event update(const length& gap, const length& rupture_distance) noexcept {
    using E = typename U::element;
    if (!present_) {
      if (gap <= math::broadcast<length>(E(0))) {
        present_ = true;
        return bridge_event::formed;
      }
      return bridge_event::none;
    }
    if (gap > rupture_distance) {
      present_ = false;
      return bridge_event::ruptured;
    }
    return bridge_event::held;
  }

  /// As update(gap, rupture_distance), but a newly formed bridge gets `formation_volume`
  /// (e.g. Eq. 5 with the current coordination numbers). An existing bridge keeps its volume.
  CAPILLARY_FN bridge_event update(const length& gap, const length& rupture_distance,
                                   const volume_type& formation_volume) noexcept {
    const bridge_event e = update(gap, rupture_distance);
    if (e == bridge_event::formed) set_volume(formation_volume);
    return e;
  }

  /// The law's force for this bridge's volume if the bridge exists, else 0.
  template <class Law>
  CAPILLARY_FN force_type force(const Law& law, const pair_geometry<U>& g, const fluid<U>& f) const noexcept {
    using E = typename U::element;
    return present_ ? force_type(law.force(g, f, volume())) : math::broadcast<force_type>(E(0));
  }

 private:
  scalar volume_si_ = scalar(0);  // SI value of the volume [m^3]
  bool present_ = false;
};

}  // namespace capillary
