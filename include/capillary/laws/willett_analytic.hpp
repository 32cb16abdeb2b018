// SPDX-License-Identifier: MIT
/// \file
/// \brief Willett et al. (2000) simple closed-form bridge force (their Eq. 12).
///
/// Reference: [Willett2000] C.D. Willett, M.J. Adams, S.A. Johnson, J.P.K. Seville,
///            "Capillary bridges between two spherical bodies", Langmuir 16 (2000) 9396.
///            Eq. 12:  F* = F / (2 pi R gamma) = cos(theta) / (1 + 2.1 S+ + 10.0 S+^2),
///            S+ = (S/2) sqrt(R/V) the dimensionless HALF-separation (defined after Eq. 11).
///            Same as Herminghaus (2005) Eq. 7 written with the full gap:
///            F = 2 pi R gamma cos(theta) / (1 + 1.05 s + 2.5 s^2), s = S sqrt(R/V).
///            (Equation numbers as cited by Yade's ViscoelasticCapillarPM; see docs/laws.)
/// Geometry:  S = h is the FULL surface-to-surface gap of pair_geometry; the kernel halves it.
///            Unequal spheres: Derjaguin radius R = 2 r1 r2 / (r1 + r2) (symmetric in r1, r2).
///            Flat wall: the r2 -> inf limit, R = 2 r1.
///            Overlap (h < 0) is treated as contact (S+ = 0, F = 2 pi R gamma cos(theta)).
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

/// Willett et al. 2000, Eq. 12. Stateless; no parameters.
struct willett_analytic {
  static constexpr const char* name = "willett_analytic";
  static constexpr const char* citation_key = "Willett2000";
  static constexpr const char* citation =
      "C.D. Willett, M.J. Adams, S.A. Johnson, J.P.K. Seville, Langmuir 16 (2000) 9396, Eq. 12 "
      "(F* = cos(theta)/(1 + 2.1 S+ + 10 S+^2), S+ = (S/2) sqrt(R/V))";
  static constexpr const char* validity = "pendular bridges, V/R^3 <= 0.1, 0 <= theta <= 50 deg";
  using default_rupture = willett_rupture;

  /// Attractive force magnitude of a bridge of volume V at the geometry's gap.
  template <class U>
  CAPILLARY_FN typename U::force force(const pair_geometry<U>& g, const fluid<U>& f,
                                       const typename U::volume& V) const noexcept {
    return force_given(g, fluid_factor(f), V);
  }

  /// The fluid's factor of Eq. 12, gamma cos(theta): the same for every bridge of a run, so a
  /// DEM evaluates it once (capillary::bound_law) and calls force_given().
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
    // Derjaguin radius; a flat wall is r2 -> inf, R = 2 r1.
    const L R = harmonic_mean_radius(g);
    const L zero_l = math::broadcast<L>(E(0));
    const N zero = math::broadcast<N>(E(0));
    const N one = math::broadcast<N>(E(1));
    // S+ = (S/2) sqrt(R/V), written as S / (2 sqrt(V/R)) so that V = 0 gives S+ = inf (F = 0)
    // for S > 0; S <= 0 (contact or overlap) is S+ = 0 without evaluating 0/0.
    const L root = math::sqrt(typename U::area(V / R));
    const L h = math::max(g.separation, zero_l);
    using mask = typename math::math_traits<L>::mask;
    const mask open = h > zero_l;
    const mask wet = V > math::broadcast<typename U::volume>(E(0));
    const N s_plus = math::select(open, N(h / (E(2) * root)), zero);
    // Eq. 12: F = 2 pi R gamma cos(theta) / (1 + 2.1 S+ + 10.0 S+^2)
    const N denom = one + s_plus * (E(2.1) + E(10) * s_plus);
    const N liquid = math::select(wet, one, zero);
    return E(2) * pi * R * gamma_cos_theta * (liquid / denom);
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
    using mask = typename math::math_traits<L>::mask;
    constexpr E pi = constants<E>::pi;
    const L R = harmonic_mean_radius(g);
    const L zero_l = math::broadcast<L>(E(0));
    const N zero = math::broadcast<N>(E(0));
    const L root = math::sqrt(typename U::area(V / R));
    const mask wet = V > math::broadcast<typename U::volume>(E(0));
    const L one_l = math::broadcast<L>(E(1));
    const L root_safe = math::select(wet, root, one_l);
    const L h = math::max(s, zero_l);
    const N x = math::select(s > zero_l, N(h / (E(2) * root_safe)), zero);
    const typename U::force F0 = E(2) * pi * R * fluid_factor(f);
    // Eq. 12 in x = S+ = s / (2 sqrt(V/R)): F = F0 / (1 + 2.1 x + 10 x^2), ds = 2 sqrt(V/R) dx.
    // For a x^2 + b x + c with D = 4 a c - b^2 > 0 (here 40 - 4.41 = 35.59), the integral of
    // 1 / (a x^2 + b x + c) is (2 / sqrt(D)) atan((2 a x + b) / sqrt(D)) (any table of
    // integrals, e.g. Gradshteyn & Ryzhik 2.172), so for s >= 0
    // P(s) = F0 2 sqrt(V/R) (2 / sqrt(D)) atan((20 x + 2.1) / sqrt(D)). Overlap (s < 0) is
    // contact: the force is the constant F0 there and P continues linearly.
    const E sqrt_d = E(5.965735495309862);  // sqrt(35.59)
    const N arc = math::atan(N((E(20) * x + E(2.1)) / sqrt_d));
    const typename U::energy P_open = F0 * L(E(4) / sqrt_d * root) * arc;
    const typename U::energy P = P_open + F0 * math::min(s, zero_l);
    return math::select(wet, P, math::broadcast<typename U::energy>(E(0)));
  }
};

}  // namespace capillary::laws
