// SPDX-License-Identifier: MIT
/// \file
/// \brief Mikami, Kamiya & Horio (1998) rupture distance of a bridge between equal spheres.
///
/// Reference: [Mikami1998] T. Mikami, H. Kamiya, M. Horio, Chem. Eng. Sci. 53 (1998) 1927:
///              h_c* = h_c / R = (0.62 theta + 0.99) V*^0.34,   V* = V/R^3, theta in radians
///            (as quoted by an independent DEM code; see docs/laws/mikami.md). It is close to
///            Lian's (1 + 0.5 theta) V^(1/3): at V* = 1e-3, theta = 0 it is 0.0946 R vs 0.1 R.
/// Geometry:  h_c is a FULL surface-to-surface gap. Unequal spheres: R = 2 r1 r2 / (r1 + r2);
///            flat wall: R = 2 r1, as in laws/mikami.hpp (Mikami's separate particle-wall
///            regression is not implemented, see the doc page).
#pragma once

#include <capillary/config.hpp>
#include <capillary/fluid.hpp>
#include <capillary/geometry.hpp>
#include <capillary/math.hpp>

namespace capillary::laws {

/// Rupture criterion of Mikami et al. 1998 (particle-particle).
struct mikami_rupture {
  static constexpr const char* name = "mikami";
  static constexpr const char* citation_key = "Mikami1998";
  static constexpr const char* citation =
      "T. Mikami, H. Kamiya, M. Horio, Chem. Eng. Sci. 53 (1998) 1927: h_c/R = (0.62 theta + 0.99) (V/R^3)^0.34";

  /// Gap beyond which a bridge of volume V no longer exists.
  template <class U>
  CAPILLARY_FN typename U::length distance(const pair_geometry<U>& g, const fluid<U>& f,
                                           const typename U::volume& V) const noexcept {
    using E = typename U::element;
    using L = typename U::length;
    using N = typename U::number;
    const L R = harmonic_mean_radius(g);
    const N v = N(V / (R * R * R));
    // h_c* = (0.62 theta + 0.99) V*^0.34
    const N hc = (E(0.62) * f.contact_angle_rad() + E(0.99)) * math::pow(v, E(0.34));
    return L(hc * R);
  }
};

}  // namespace capillary::laws
