// SPDX-License-Identifier: MIT
/// \file
/// \brief Willett et al. (2000) rupture distance (their Eq. 15).
///
/// Reference: [Willett2000] C.D. Willett, M.J. Adams, S.A. Johnson, J.P.K. Seville,
///            Langmuir 16 (2000) 9396, Eq. 15:
///            S_c* = (1 + 0.5 theta) (V*^(1/3) + 0.1 V*^(2/3)),  S_c* = S_c / R,  V* = V / R^3,
///            theta in radians.
/// Geometry:  S_c is a FULL surface-to-surface gap (compare with pair_geometry::separation
///            directly). Check: for V* -> 0 it reduces to Lian et al.'s (1 + 0.5 theta) V^(1/3),
///            which is a full gap; the 0.1 V*^(2/3) term is the finite-volume correction.
///            R = 2 r1 r2 / (r1 + r2) (Derjaguin radius, as in Yade's implementation of Eq. 15);
///            a flat wall is the r2 -> inf limit, R = 2 r1.
/// Validity:  as the force fits: V/R^3 <= 0.1, 0 <= theta <= 50 deg.
#pragma once

#include <capillary/config.hpp>
#include <capillary/fluid.hpp>
#include <capillary/geometry.hpp>
#include <capillary/math.hpp>

namespace capillary::laws {

/// Rupture criterion of Willett et al. 2000 (Eq. 15).
struct willett_rupture {
  static constexpr const char* name = "willett";
  static constexpr const char* citation_key = "Willett2000";
  static constexpr const char* citation =
      "C.D. Willett, M.J. Adams, S.A. Johnson, J.P.K. Seville, Langmuir 16 (2000) 9396, Eq. 15";

  /// Gap beyond which a bridge of volume V no longer exists.
  template <class U>
  CAPILLARY_FN typename U::length distance(const pair_geometry<U>& g, const fluid<U>& f,
                                           const typename U::volume& V) const noexcept {
    using E = typename U::element;
    using L = typename U::length;
    using N = typename U::number;
    const L R = harmonic_mean_radius(g);
    const N v_star = N(V / (R * R * R));
    const N c = math::cbrt(v_star);  // V*^(1/3)
    // Eq. 15: S_c / R = (1 + 0.5 theta) (V*^(1/3) + 0.1 V*^(2/3))
    const N s_c = (E(1) + E(0.5) * f.contact_angle_rad()) * (c + E(0.1) * c * c);
    return L(s_c * R);
  }
};

}  // namespace capillary::laws
