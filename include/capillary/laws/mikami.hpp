// SPDX-License-Identifier: MIT
/// \file
/// \brief Mikami, Kamiya & Horio (1998) regression of the bridge force between equal spheres.
///
/// Reference: [Mikami1998] T. Mikami, H. Kamiya, M. Horio, "Numerical simulation of cohesive
///            powder behavior in a fluidized bed", Chem. Eng. Sci. 53 (1998) 1927. Regression of
///            numerical Young-Laplace solutions (the paper is not stored here; formula as quoted
///            by MUSEN's capillary-viscous liquid-bond model and an independent DEM code, see
///            docs/laws/mikami.md):
///              F* = F / (pi R gamma) = exp(A h* + B) + C,   h* = h/R,  V* = V/R^3
///              A  = -1.1 V*^(-0.53)
///              B  = (-0.34 ln V* - 0.96) theta^2 - 0.019 ln V* + 0.48
///              C  = 0.0042 ln V* + 0.078
///            theta in radians, ln the natural logarithm. The normalisation pi R gamma is the
///            one that makes F* at contact close to the exact 2 (exp(B) + C = 1.89 at V* = 1e-3,
///            theta = 0; Willett et al.'s fit of exact solutions gives 1.84 there), and the one
///            Soulie et al. and LIGGGHTS use for the same form (pi gamma sqrt(R1 R2)).
///            Log base: Soulie et al. 2006 (laws/soulie.hpp) print the same form with the three
///            ln coefficients divided by ln 10, i.e. Mikami's coefficients read with log10.
///            Evaluated with ln as printed, B grows with theta for V* < 0.059 and at V* = 1e-4,
///            theta = 50 deg the force at contact is 5.0 x 2 pi R gamma (Willett et al.'s fit of
///            exact solutions: 0.61 x); read with log10 it is 1.2 x. Both readings are offered:
///            `logarithm = log_base::natural` (default: as printed and as the implementations
///            found evaluate it) and `log_base::decimal` (Soulie's reading). docs/laws/mikami.md.
/// Geometry:  h is the FULL surface-to-surface gap. The fit is for equal spheres of radius R;
///            unequal spheres use the Derjaguin radius R = 2 r1 r2 / (r1 + r2) (= R for equal
///            spheres). Flat wall: R = 2 r1 (the Derjaguin-equivalent pair). Mikami et al. also
///            give a separate particle-wall regression; it is not implemented (only one source
///            quotes it, and it gives F/(pi r gamma) > 4 at contact, above the sphere-plate
///            limit 4 cos(theta); see the doc page). Overlap (h < 0) is treated as contact.
/// Validity:  pendular bridges between equal spheres; V* in ~[1e-4, 0.1], theta in [0, 50 deg]
///            are what the tests exercise (the fit's range is not verified here).
///            F decreases monotonically in h and stays above C > 0; it never reaches zero,
///            so a rupture criterion is essential: Mikami's own, laws/mikami_rupture.hpp.
/// Sign:      returns the attractive force magnitude (> 0), as if the bridge exists.
#pragma once

#include <capillary/config.hpp>
#include <capillary/constants.hpp>
#include <capillary/fluid.hpp>
#include <capillary/geometry.hpp>
#include <capillary/math.hpp>
#include <capillary/units.hpp>
#include <capillary/laws/mikami_rupture.hpp>

namespace capillary::laws {

/// Which logarithm the printed "ln V*" terms of Mikami's regression are evaluated with.
enum class log_base {
  natural,  ///< ln, as printed (default)
  decimal,  ///< log10: the coefficients as Soulie et al. 2006 convert them (= laws::soulie for equal spheres)
};

/// Mikami et al. 1998 particle-particle regression. Parameter: the log base of B and C.
struct mikami {
  static constexpr const char* name = "mikami";
  static constexpr const char* citation_key = "Mikami1998";
  static constexpr const char* citation =
      "T. Mikami, H. Kamiya, M. Horio, Chem. Eng. Sci. 53 (1998) 1927, particle-particle regression "
      "(F/(pi R gamma) = exp(A h/R + B) + C, A, B, C in ln(V/R^3) and theta)";
  static constexpr const char* validity =
      "pendular bridges between equal spheres, V/R^3 in ~[1e-4, 0.1], 0 <= theta <= 50 deg";
  using default_rupture = mikami_rupture;

  log_base logarithm = log_base::natural;  ///< how "ln V*" in B and C is evaluated

  /// Attractive force magnitude of a bridge of volume V at the geometry's gap.
  template <class U>
  CAPILLARY_FN typename U::force force(const pair_geometry<U>& g, const fluid<U>& f,
                                       const typename U::volume& V) const noexcept {
    using E = typename U::element;
    using L = typename U::length;
    using N = typename U::number;
    constexpr E pi = constants<E>::pi;
    // Derjaguin radius; a flat wall is the equivalent pair, R = 2 r1.
    const L R = harmonic_mean_radius(g);
    const L zero_l = math::broadcast<L>(E(0));
    const N h = N(math::max(g.separation, zero_l) / R);
    const N v = N(V / (R * R * R));
    // log_base::decimal divides by ln 10 (log10 V* = ln V* / ln 10).
    const E to_base = logarithm == log_base::decimal ? E(0.43429448190325182765) : E(1);
    const N ln_v = to_base * math::log(v);
    const N theta = f.contact_angle_rad();
    const N A = E(-1.1) * math::pow(v, E(-0.53));
    const N B = (E(-0.34) * ln_v - E(0.96)) * theta * theta - E(0.019) * ln_v + E(0.48);
    const N C = E(0.0042) * ln_v + E(0.078);
    // F* = F / (pi R gamma) = exp(A h* + B) + C
    const typename U::force F = pi * R * f.surface_tension * (math::exp(N(A * h + B)) + C);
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
    // The same R, A, B, C as force().
    const L R = harmonic_mean_radius(g);
    const L zero_l = math::broadcast<L>(E(0));
    const N h = N(math::max(s, zero_l) / R);
    const N v = N(V / (R * R * R));
    const E to_base = logarithm == log_base::decimal ? E(0.43429448190325182765) : E(1);
    const N ln_v = to_base * math::log(v);
    const N theta = f.contact_angle_rad();
    const N A = E(-1.1) * math::pow(v, E(-0.53));
    const N B = (E(-0.34) * ln_v - E(0.96)) * theta * theta - E(0.019) * ln_v + E(0.48);
    const N C = E(0.0042) * ln_v + E(0.078);
    const typename U::force scale = pi * R * f.surface_tension;
    // F = scale (exp(A h* + B) + C) in h* = s / R; ds = R dh*, so for s >= 0
    // P(s) = scale R (C h* + exp(A h* + B) / A) (A < 0 for every V > 0). Overlap (s < 0) is
    // contact: the force is the constant F(0) there and P continues linearly.
    const typename U::energy P_open = scale * R * N(C * h + math::exp(N(A * h + B)) / A);
    const typename U::force F_contact = scale * (math::exp(B) + C);
    const typename U::energy P = P_open + F_contact * math::min(s, zero_l);
    using Vol = typename U::volume;
    return math::select(V > math::broadcast<Vol>(E(0)), P, math::broadcast<typename U::energy>(E(0)));
  }
};

}  // namespace capillary::laws
