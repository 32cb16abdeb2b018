// SPDX-License-Identifier: MIT
/// \file
/// \brief Toroidal-approximation bridge force with a minimum gap (paper Eqs. 3-4).
///
/// Reference: the paper (docs/bibliography.md) ("Effect of the capillary force on the repose angle
///            of granular materials"), Eq. 3 after Tsunazawa et al. and Rabinovich et al.
///            (2005); Eq. 4 minimum gap. docs/theory.md (section 1, errata E1 and E5) gives the readings used here.
/// Geometry:  h is the full surface-to-surface gap; R = 2 r1 r2 / (r1 + r2).
/// Validity:  pendular bridges, V/R^3 up to about 0.1, theta < 90 deg.
/// Rupture:   not part of the law; pick a criterion (laws/lian_rupture.hpp by default).
/// Sign:      returns the attractive force magnitude (>= 0), as if the bridge exists.
#pragma once

#include <capillary/config.hpp>
#include <capillary/constants.hpp>
#include <capillary/fluid.hpp>
#include <capillary/geometry.hpp>
#include <capillary/math.hpp>
#include <capillary/units.hpp>
#include <capillary/laws/lian_rupture.hpp>
#include <capillary/laws/wall_reading.hpp>

namespace capillary::laws {

/// Toroidal law of the paper. Parameters by value; the call is stateless and noexcept.
struct toroidal {
  static constexpr const char* name = "toroidal";
  static constexpr const char* citation_key = "Paper Eq. 3-4; Rabinovich2005";
  static constexpr const char* citation =
      "Eq. 3-4 of 'Effect of the capillary force on the repose angle of granular materials' "
      "(toroidal approximation after Tsunazawa et al. 2016 and Rabinovich et al. 2005, "
      "Langmuir 21, 10992)";
  static constexpr const char* validity = "pendular bridges, V/R^3 <= ~0.1, 0 <= theta < 90 deg";
  using default_rupture = lian_rupture;
  /// force_given() uses only + - * /, sqrt and selects, each correctly rounded: evaluated on
  /// packs of lanes (the DEM's dem/packed_bridge.hpp) it gives, lane by lane, the scalar bits.
  static constexpr bool lane_exact = true;

  double lambda = 0.1;                         ///< Eq. 4 minimum-gap coefficient (0 disables it)
  wall_reading wall = wall_reading::harmonic;  ///< particle-wall reading of Eq. 3

  /// Attractive force magnitude of a bridge of volume V at the geometry's gap.
  template <class U>
  CAPILLARY_FN typename U::force force(const pair_geometry<U>& g, const fluid<U>& f,
                                       const typename U::volume& V) const noexcept {
    return force_given(g, fluid_factor(f), V);
  }

  /// The fluid's factor of Eq. 3, gamma cos(theta). It is the same for every bridge of a run,
  /// so a DEM evaluates it once (capillary::bound_law) and calls force_given().
  template <class U>
  CAPILLARY_FN typename U::surface_tension fluid_factor(const fluid<U>& f) const noexcept {
    return f.surface_tension * math::cos(f.contact_angle);
  }

  /// force() with the fluid factor gamma cos(theta) given (fluid_factor()).
  template <class U>
  CAPILLARY_FN typename U::force force_given(const pair_geometry<U>& g,
                                             const typename U::surface_tension& gamma_cos_theta,
                                             const typename U::volume& V) const noexcept {
    using E = typename U::element;
    using L = typename U::length;
    using N = typename U::number;
    constexpr E pi = constants<E>::pi;
    // Eq. 3: R = 2 r_i r_j / (r_i + r_j); a flat wall is r_j -> inf, R = 2 r_i.
    const L R = harmonic_mean_radius(g);
    // docs/theory.md E5, "printed" wall reading: R = r_i inside the root (and in Eq. 4).
    const L R_in = (g.wall && wall == wall_reading::printed) ? L(g.r1) : R;
    // Eq. 4: h_eff = max(h, lambda R); also covers overlap (h < 0).
    const L h = math::max(g.separation, L(E(lambda) * R_in));
    // Eq. 3 in the form F = F0 (1 - h / sqrt(h^2 + 2V/(pi R))), no 0/0 at h = 0.
    const typename U::area root_arg = h * h + E(2) * V / (pi * R_in);
    const L root = math::sqrt(root_arg);
    // h <= 0 only when lambda = 0: the limit h -> 0 is s = 0 for every V (F = F0).
    const N s = math::select(h > math::broadcast<L>(E(0)), N(h / root), math::broadcast<N>(E(0)));
    // Eq. 3: F0 = 2 pi R gamma cos(theta)
    const typename U::force F = E(2) * pi * R * gamma_cos_theta * (E(1) - s);
    // No liquid, no bridge: V = 0 gives 0 also at h = 0 with lambda = 0.
    return math::select(V > math::broadcast<typename U::volume>(E(0)), F, math::broadcast<typename U::force>(E(0)));
  }

  /// Work of force() over the gap, from g.separation to h_end (bridge_energy.hpp), closed form.
  template <class U>
  CAPILLARY_FN typename U::energy work(const pair_geometry<U>& g, const fluid<U>& f, const typename U::volume& V,
                                       const typename U::length& h_end) const noexcept {
    const typename U::surface_tension gc = fluid_factor(f);
    return antiderivative(g, gc, V, h_end) - antiderivative(g, gc, V, g.separation);
  }

 private:
  /// An antiderivative P(s) of force_given() in the gap s (P' = F, P(s) -> 0 for s -> inf).
  template <class U>
  CAPILLARY_FN typename U::energy antiderivative(const pair_geometry<U>& g,
                                                 const typename U::surface_tension& gamma_cos_theta,
                                                 const typename U::volume& V, const typename U::length& s) const noexcept {
    using E = typename U::element;
    using L = typename U::length;
    constexpr E pi = constants<E>::pi;
    const L R = harmonic_mean_radius(g);
    const L R_in = (g.wall && wall == wall_reading::printed) ? L(g.r1) : R;
    // Eq. 4: below h_c = lambda R the force is the constant F(h_c); P continues linearly there.
    const L h_c = L(E(lambda) * R_in);
    const L s_eff = math::max(s, h_c);
    // Eq. 3, F = F0 (1 - s / sqrt(s^2 + c)) with c = 2V/(pi R), F0 = 2 pi R gamma cos(theta):
    // d/ds sqrt(s^2 + c) = s / sqrt(s^2 + c), so P(s) = F0 (s - sqrt(s^2 + c)), written as
    // -F0 c / (s + sqrt(s^2 + c)) (no cancellation for s >> sqrt(c)).
    const typename U::area c = E(2) * V / (pi * R_in);
    const L root = math::sqrt(typename U::area(s_eff * s_eff + c));
    const typename U::force F0 = E(2) * pi * R * gamma_cos_theta;
    const typename U::volume zero_v = math::broadcast<typename U::volume>(E(0));
    const auto wet = V > zero_v;
    const L denom = math::select(wet, L(s_eff + root), math::broadcast<L>(E(1)));
    const typename U::energy above = -F0 * L(c / denom);
    pair_geometry<U> at_clamp = g;
    at_clamp.separation = h_c;
    const typename U::force F_c = force_given(at_clamp, gamma_cos_theta, V);
    const typename U::energy P = above + F_c * math::min(L(s - h_c), math::broadcast<L>(E(0)));
    // No liquid, no force: P = 0.
    return math::select(wet, P, math::broadcast<typename U::energy>(E(0)));
  }
};

}  // namespace capillary::laws
