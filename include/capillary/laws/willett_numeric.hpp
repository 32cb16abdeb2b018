// SPDX-License-Identifier: MIT
/// \file
/// \brief Willett et al. (2000) full fitted bridge force (Eq. 11 with the Appendix coefficients).
///
/// Reference: [Willett2000] C.D. Willett, M.J. Adams, S.A. Johnson, J.P.K. Seville,
///            "Capillary bridges between two spherical bodies", Langmuir 16 (2000) 9396.
///            ln F* = f1 - f2 exp(f3 ln S+ + f4 (ln S+)^2),   F* = F / (2 pi R gamma),
///            S+ = (S/2) sqrt(R/V) the dimensionless HALF-separation, V* = V/R^3, and
///            f1..f4 polynomials in theta (radians, quadratic) and ln V* (cubic for f1, f3;
///            quadratic for f2, f4), Appendix (Eqs. A1-A4). The coefficients below are the
///            paper's; they are quoted identically by Yade (ViscoelasticCapillarPM), MercuryDPM
///            (LiquidBridgeClassicalWillet, "Appendix Eq. A1") and PDPS (pair_lbw).
/// Geometry:  S = h is the FULL surface-to-surface gap of pair_geometry; the kernel halves it.
///            The fit is the equal-sphere fit; unequal spheres use the Derjaguin radius
///            R = 2 r1 r2 / (r1 + r2) for R (so the law is exactly symmetric in r1, r2),
///            as Yade, MercuryDPM and PDPS do. A flat wall is the r2 -> inf limit, R = 2 r1.
///            Contact and overlap (h <= 0) give the S -> 0 limit F* = exp(f1).
/// Tail:      f4 < 0 on the whole fit range, so the fitted ln F* has a minimum at
///            ln S+ = -f3 / (2 f4) and rises again beyond it. That minimum lies beyond the
///            Eq. 15 rupture distance (about 2x at V* = 1e-4, theta = 50 deg, further out
///            elsewhere), i.e. outside the fit's range; `hold_minimum` (default) keeps F at its
///            minimum there so the law is non-increasing in the gap everywhere. Set it false
///            for the bare fitted expression.
/// Validity:  pendular bridges, V/R^3 <= 0.1, 0 <= theta <= 50 deg (the fit's range).
/// Rupture:   not part of the law; Willett's Eq. 15 (laws/willett_rupture.hpp) by default.
/// Sign:      returns the attractive force magnitude (>= 0), as if the bridge exists.
///            V = 0 (no liquid) gives 0 at every gap.
#pragma once

#include <capillary/config.hpp>
#include <capillary/constants.hpp>
#include <capillary/fluid.hpp>
#include <capillary/geometry.hpp>
#include <capillary/math.hpp>
#include <capillary/units.hpp>
#include <capillary/laws/willett_rupture.hpp>

namespace capillary::laws {

/// Willett et al. 2000 full fit (Eq. 11 + Appendix). Parameters by value; stateless call.
struct willett_numeric {
  static constexpr const char* name = "willett_numeric";
  static constexpr const char* citation_key = "Willett2000";
  static constexpr const char* citation =
      "C.D. Willett, M.J. Adams, S.A. Johnson, J.P.K. Seville, Langmuir 16 (2000) 9396, Eq. 11 "
      "with the Appendix coefficients (ln F* = f1 - f2 exp(f3 ln S+ + f4 ln^2 S+))";
  static constexpr const char* validity = "pendular bridges, V/R^3 <= 0.1, 0 <= theta <= 50 deg";
  using default_rupture = willett_rupture;

  bool hold_minimum = true;  ///< beyond the fit's minimum in S+, hold F there (see \file)

  /// Attractive force magnitude of a bridge of volume V at the geometry's gap.
  template <class U>
  CAPILLARY_FN typename U::force force(const pair_geometry<U>& g, const fluid<U>& f,
                                       const typename U::volume& V) const noexcept {
    using E = typename U::element;
    using L = typename U::length;
    using N = typename U::number;
    using mask = typename math::math_traits<L>::mask;
    constexpr E pi = constants<E>::pi;
    // Derjaguin radius; a flat wall is r2 -> inf, R = 2 r1.
    const L R = harmonic_mean_radius(g);
    const L zero_l = math::broadcast<L>(E(0));
    const N zero = math::broadcast<N>(E(0));
    const N tiny = math::broadcast<N>(E(1e-30));
    const mask open = g.separation > zero_l;
    const mask wet = V > math::broadcast<typename U::volume>(E(0));

    // Appendix: f1..f4 in t = theta [rad] and l = ln V*, V* = V/R^3 (floored so that the
    // V = 0 lanes stay finite; they are zeroed below).
    const N t = f.contact_angle_rad();
    const N t2 = t * t;
    const N v_star = N(V / (R * R * R));
    const N l = math::log(math::max(v_star, tiny));
    const N l2 = l * l;
    const N l3 = l2 * l;
    const N f1 = (E(-0.44507) + E(0.050832) * t - E(1.1466) * t2) +
                 (E(-0.1119) - E(0.000411) * t - E(0.1490) * t2) * l +
                 (E(-0.012101) - E(0.0036456) * t - E(0.01255) * t2) * l2 +
                 (E(-0.0005) - E(0.0003505) * t - E(0.00029076) * t2) * l3;
    const N f2 = (E(1.9222) - E(0.57473) * t - E(1.2918) * t2) +
                 (E(-0.0668) - E(0.1201) * t - E(0.22574) * t2) * l +
                 (E(-0.0013375) - E(0.0068988) * t - E(0.01137) * t2) * l2;
    const N f3 = (E(1.268) - E(0.01396) * t - E(0.23566) * t2) +
                 (E(0.198) + E(0.092) * t - E(0.06418) * t2) * l +
                 (E(0.02232) + E(0.02238) * t - E(0.009853) * t2) * l2 +
                 (E(0.0008585) + E(0.001318) * t - E(0.00053) * t2) * l3;
    const N f4 = (E(-0.010703) + E(0.073776) * t - E(0.34742) * t2) +
                 (E(0.03345) + E(0.04543) * t - E(0.09056) * t2) * l +
                 (E(0.0018574) + E(0.004456) * t - E(0.006257) * t2) * l2;

    // S+ = (S/2) sqrt(R/V) = S / (2 sqrt(V/R)); ln S+ only for S > 0 (floored elsewhere).
    const L root = math::sqrt(typename U::area(V / R));
    const N s_plus = math::select(open, N(g.separation / (E(2) * root)), tiny);
    const N ls_raw = math::log(math::max(s_plus, tiny));
    // Minimum of f3 x + f4 x^2 ... of ln F*: at x = -f3/(2 f4) when f4 < 0 (Tail, above).
    const mask concave = f4 < zero;
    const N x_min = math::select(concave, N(-f3 / (E(2) * f4)), math::broadcast<N>(E(1e30)));
    const N ls = hold_minimum ? math::min(ls_raw, x_min) : ls_raw;
    // Eq. 11: ln F* = f1 - f2 exp(f3 ln S+ + f4 ln^2 S+); S -> 0 gives ln F* = f1.
    const N ln_f_open = f1 - f2 * math::exp(N(f3 * ls + f4 * ls * ls));
    const N ln_f = math::select(open, ln_f_open, f1);
    const N f_star = math::select(wet, N(math::exp(ln_f)), zero);
    return E(2) * pi * R * f.surface_tension * f_star;
  }
};

}  // namespace capillary::laws
