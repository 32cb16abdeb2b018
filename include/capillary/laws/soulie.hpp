// SPDX-License-Identifier: MIT
/// \file
/// \brief Soulie et al. (2006) fitted bridge force for unequal spheres.
///
/// Reference: [Soulie2006] F. Soulie, F. Cherblanc, M.S. El Youssoufi, C. Saix, "Influence of
///            liquid bridges on the mechanical behaviour of polydisperse granular materials",
///            Int. J. Numer. Anal. Meth. Geomech. 30 (2006) 213. Eqs. 13, 14 (numbers as cited
///            by a LIGGGHTS capillary model; the paper is not stored here, docs/laws/soulie.md):
///            Eq. 13:  F = pi gamma sqrt(R1 R2) [c + exp(a D/R2 + b)]
///            Eq. 14:  a = -1.1 (V/R2^3)^(-0.53)
///                     b = (-0.148 ln(V/R2^3) - 0.96) theta^2 - 0.0082 ln(V/R2^3) + 0.48
///                     c = 0.0018 ln(V/R2^3) + 0.078
///            with R2 the LARGER radius, theta in radians, ln the natural logarithm (as every
///            implementation found writes it: Yade, LIGGGHTS-PFM, two more DEM codes).
///            Log base: the three ln coefficients are Mikami et al.'s (-0.34, -0.019, 0.0042,
///            laws/mikami.hpp) divided by ln 10 = 2.3026 (ratios 0.435, 0.432, 0.429), the other
///            four coefficients are identical; so Soulie's ln form equals Mikami's form read
///            with log10. The two published fits therefore disagree by that factor in their
///            logarithmic terms; this kernel implements Soulie as published. See the doc page.
/// Geometry:  D is the FULL surface-to-surface gap; R1 <= R2 (symmetric in r1, r2). Flat wall:
///            Eq. 13 has no r2 -> inf limit (V/R2^3 -> 0 makes ln diverge); the wall is mapped to
///            the Derjaguin-equivalent pair of equal spheres R1 = R2 = 2 r1 (the same R = 2 r1 as
///            the other laws' wall limit). Overlap (D < 0) is treated as contact (D = 0).
/// Validity:  pendular bridges; Soulie et al. fitted Young-Laplace solutions for R2/R1 up to
///            about 4 (range not verified against the paper text here); V/R2^3 in ~[1e-4, 0.1],
///            theta in [0, 50 deg] are what the tests exercise.
/// Rupture:   not part of the law; laws/lian_rupture.hpp (Soulie et al. are quoted as using
///            Lian's (1 + theta/2) V^(1/3); not verified against the paper text here).
/// Sign:      returns the attractive force magnitude (> 0), as if the bridge exists.
#pragma once

#include <capillary/config.hpp>
#include <capillary/constants.hpp>
#include <capillary/fluid.hpp>
#include <capillary/geometry.hpp>
#include <capillary/math.hpp>
#include <capillary/units.hpp>
#include <capillary/laws/lian_rupture.hpp>

namespace capillary::laws {

/// Soulie et al. 2006, Eqs. 13-14. Stateless; no parameters.
struct soulie {
  static constexpr const char* name = "soulie";
  static constexpr const char* citation_key = "Soulie2006";
  static constexpr const char* citation =
      "F. Soulie, F. Cherblanc, M.S. El Youssoufi, C. Saix, Int. J. Numer. Anal. Meth. Geomech. 30 "
      "(2006) 213, Eqs. 13-14 (F = pi gamma sqrt(R1 R2) [c + exp(a D/R2 + b)], ln(V/R2^3))";
  static constexpr const char* validity =
      "pendular bridges, V/R2^3 in ~[1e-4, 0.1], 0 <= theta <= 50 deg, R2/R1 <= ~4";
  using default_rupture = lian_rupture;

  /// Attractive force magnitude of a bridge of volume V at the geometry's gap.
  template <class U>
  CAPILLARY_FN typename U::force force(const pair_geometry<U>& g, const fluid<U>& f,
                                       const typename U::volume& V) const noexcept {
    using E = typename U::element;
    using L = typename U::length;
    using N = typename U::number;
    constexpr E pi = constants<E>::pi;
    // R2 = larger radius; a wall is the Derjaguin-equivalent equal pair R1 = R2 = 2 r1.
    const L r_small = g.wall ? L(E(2) * g.r1) : math::min(g.r1, g.r2);
    const L r_large = g.wall ? L(E(2) * g.r1) : math::max(g.r1, g.r2);
    const L zero_l = math::broadcast<L>(E(0));
    const N D = N(math::max(g.separation, zero_l) / r_large);
    const N v = N(V / (r_large * r_large * r_large));
    const N ln_v = math::log(v);
    const N theta = f.contact_angle_rad();
    // Eq. 14.
    const N a = E(-1.1) * math::pow(v, E(-0.53));
    const N b = (E(-0.148) * ln_v - E(0.96)) * theta * theta - E(0.0082) * ln_v + E(0.48);
    const N c = E(0.0018) * ln_v + E(0.078);
    // Eq. 13.
    const L r_geo = math::sqrt(typename U::area(r_small * r_large));
    const typename U::force F = pi * f.surface_tension * r_geo * (c + math::exp(N(a * D + b)));
    // No liquid, no bridge: V = 0 gives 0 (ln V* would make the fit -inf or NaN).
    using Vol = typename U::volume;
    return math::select(V > math::broadcast<Vol>(E(0)), F, math::broadcast<typename U::force>(E(0)));
  }

  /// Work of force() over the gap, from g.separation to h_end (bridge_energy.hpp), closed form.
  template <class U>
  CAPILLARY_FN typename U::energy work(const pair_geometry<U>& g, const fluid<U>& f, const typename U::volume& V,
                                       const typename U::length& h_end) const noexcept {
    return antiderivative(g, f, V, h_end) - antiderivative(g, f, V, g.separation);
  }

 private:
  /// An antiderivative P(s) of force() in the gap s (P' = F).
  template <class U>
  CAPILLARY_FN typename U::energy antiderivative(const pair_geometry<U>& g, const fluid<U>& f,
                                                 const typename U::volume& V, const typename U::length& s) const noexcept {
    using E = typename U::element;
    using L = typename U::length;
    using N = typename U::number;
    constexpr E pi = constants<E>::pi;
    // The same R1, R2, a, b, c as force().
    const L r_small = g.wall ? L(E(2) * g.r1) : math::min(g.r1, g.r2);
    const L r_large = g.wall ? L(E(2) * g.r1) : math::max(g.r1, g.r2);
    const L zero_l = math::broadcast<L>(E(0));
    const N D = N(math::max(s, zero_l) / r_large);
    const N v = N(V / (r_large * r_large * r_large));
    const N ln_v = math::log(v);
    const N theta = f.contact_angle_rad();
    const N a = E(-1.1) * math::pow(v, E(-0.53));
    const N b = (E(-0.148) * ln_v - E(0.96)) * theta * theta - E(0.0082) * ln_v + E(0.48);
    const N c = E(0.0018) * ln_v + E(0.078);
    const L r_geo = math::sqrt(typename U::area(r_small * r_large));
    const typename U::force scale = pi * f.surface_tension * r_geo;
    // Eq. 13 in D = s / R2: F = scale (c + exp(a D + b)); ds = R2 dD, so for s >= 0
    // P(s) = scale R2 (c D + exp(a D + b) / a) (a < 0 for every V > 0). Overlap (s < 0) is
    // contact: the force is the constant F(0) there and P continues linearly.
    const typename U::energy P_open = scale * r_large * N(c * D + math::exp(N(a * D + b)) / a);
    const typename U::force F_contact = scale * (c + math::exp(b));
    const typename U::energy P = P_open + F_contact * math::min(s, zero_l);
    using Vol = typename U::volume;
    return math::select(V > math::broadcast<Vol>(E(0)), P, math::broadcast<typename U::energy>(E(0)));
  }
};

}  // namespace capillary::laws
