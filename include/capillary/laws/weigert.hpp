// SPDX-License-Identifier: MIT
/// \file
/// \brief Weigert & Ripperger (1999): toroidal bridge with the half-filling angle from their
///        volume fit, force evaluated at the contact line.
///
/// Reference: [Weigert1999] T. Weigert, S. Ripperger, "Calculation of the liquid bridge volume
///            and bulk saturation from the half-filling angle", Part. Part. Syst. Charact. 16
///            (1999) 238. Equation numbers as cited by Yade's ViscoelasticCapillarPM (the paper
///            is not stored here; see docs/laws/weigert.md). d = 2R particle diameter, a gap:
///            Eq. 15:  V = 0.12 d^3 C_a C_theta sin^4(beta)          (inverted for beta)
///            Eq. 16:  C_a = 1 + 6 a / d
///            Eq. 17:  C_theta = 1 + 1.1 sin(theta)
///            Eq. 5:   r1 = (d (1 - cos beta) + a) / (2 cos(beta + theta))   (meridian radius)
///            Eq. 6:   r2 = (d/2) sin(beta) - r1 (1 - sin(beta + theta))     (neck radius)
///            Eq. 22:  dp = gamma (1/r1 - 1/r2)   (r1 counted positive, r2 negative: suction > 0)
///            Eq. 21:  F = (pi/4) d^2 sin^2(beta) dp + pi gamma d sin(beta) sin(beta + theta)
///            (Eqs. 13, 14, 19, the same volume fit written with porosity and saturation, are
///            algebraically Eq. 15 and are not needed here.)
/// Geometry:  a is the FULL surface-to-surface gap. The paper treats equal spheres; unequal
///            spheres use the Derjaguin radius R = 2 r1 r2 / (r1 + r2), d = 2R (as Yade does for
///            pairs). Flat wall: the r2 -> inf limit R = 2 r1 (Yade uses R = r1 for walls).
///            Overlap (a < 0) is treated as contact (a = 0).
/// Validity:  pendular bridges with beta + theta < 90 deg and a positive neck radius r2; the
///            toroidal construction is used only up to the rupture distance. Beyond about
///            1.1-1.9 Lian rupture distances (V/R^3 = 1e-3 .. 0.1, theta <= 20 deg) the pressure
///            term makes F negative; `max_gap()` declares the gap up to which the published
///            formula is used (the Lian rupture distance, this law's default rupture), and the
///            conformance tests check the law on [0, max_gap]. Beyond max_gap the published
///            formula is returned unchanged (it is not clamped: the authors prescribe nothing
///            there); the rupture criterion removes the bridge first.
/// Rupture:   not part of the law (the paper gives none); laws/lian_rupture.hpp by default.
/// Sign:      returns the attractive force (>= 0 on [0, max_gap]), as if the bridge exists.
///            V = 0 (no liquid) gives 0.
#pragma once

#include <capillary/config.hpp>
#include <capillary/constants.hpp>
#include <capillary/fluid.hpp>
#include <capillary/geometry.hpp>
#include <capillary/laws/lian_rupture.hpp>
#include <capillary/math.hpp>
#include <capillary/units.hpp>

namespace capillary::laws {

/// Weigert & Ripperger 1999, Eqs. 5, 6, 15-17, 21, 22. Stateless; no parameters.
struct weigert {
  static constexpr const char* name = "weigert";
  static constexpr const char* citation_key = "Weigert1999";
  static constexpr const char* citation =
      "T. Weigert, S. Ripperger, Part. Part. Syst. Charact. 16 (1999) 238, Eqs. 5, 6, 15-17, 21, 22 "
      "(toroidal bridge, V = 0.12 d^3 C_a C_theta sin^4 beta, force at the contact line)";
  static constexpr const char* validity =
      "pendular bridges, V/R^3 <= ~0.1, 0 <= theta < 90 deg, beta + theta < 90 deg, gap <= Lian rupture";
  using default_rupture = lian_rupture;

  /// Attractive force of a bridge of volume V at the geometry's gap.
  template <class U>
  CAPILLARY_FN typename U::force force(const pair_geometry<U>& g, const fluid<U>& f,
                                       const typename U::volume& V) const noexcept {
    using E = typename U::element;
    using L = typename U::length;
    using N = typename U::number;
    using mask = typename math::math_traits<N>::mask;
    constexpr E pi = constants<E>::pi;
    // Derjaguin radius; a flat wall is r2 -> inf, R = 2 r1. d = 2R is the particle diameter.
    const L R = harmonic_mean_radius(g);
    const L d = E(2) * R;
    const L zero_l = math::broadcast<L>(E(0));
    const N zero = math::broadcast<N>(E(0));
    const N one = math::broadcast<N>(E(1));
    // Overlap is contact; work with a* = a/d and V* = V/d^3.
    const N a = N(math::max(g.separation, zero_l) / d);
    const N v = N(V / (d * d * d));
    const N theta = f.contact_angle_rad();
    // Eqs. 16, 17.
    const N c_a = one + E(6) * a;
    const N c_theta = one + E(1.1) * math::sin(theta);
    // Eq. 15 inverted: sin(beta) = (V / (0.12 d^3 C_a C_theta))^(1/4).
    const N sin_beta = math::sqrt(N(math::sqrt(N(v / (E(0.12) * c_a * c_theta)))));
    const N beta = math::asin(sin_beta);
    const N bt = beta + theta;
    // Eqs. 5, 6 in units of d.
    const N r1 = (one - math::cos(beta) + a) / (E(2) * math::cos(bt));
    const N r2 = E(0.5) * sin_beta - r1 * (one - math::sin(bt));
    // Eqs. 21, 22: F / (pi gamma d) = (1/4) sin^2(beta) (1/r1 - 1/r2) + sin(beta) sin(beta + theta).
    const N bracket = E(0.25) * sin_beta * sin_beta * (one / r1 - one / r2) + sin_beta * math::sin(bt);
    // V = 0: sin(beta) = 0 and r1 = a/(2 cos theta) may be 0 (0 * inf); there is no bridge.
    const mask wet = sin_beta > zero;
    return pi * d * f.surface_tension * math::select(wet, bracket, zero);
  }

  /// Largest gap at which the published construction is used: the Lian rupture distance
  /// (paper Eq. 7), this law's default rupture. Conformance tests check [0, max_gap].
  template <class U>
  CAPILLARY_FN typename U::length max_gap(const pair_geometry<U>& g, const fluid<U>& f,
                                          const typename U::volume& V) const noexcept {
    return lian_rupture{}.distance(g, f, V);
  }
};

}  // namespace capillary::laws
