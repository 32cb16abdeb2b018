// SPDX-License-Identifier: MIT
/// \file
/// \brief The viscous force of a liquid bridge: normal lubrication (Reynolds) with the
///        finite-bridge correction of Pitois et al. (2000), and the tangential lubrication
///        force of Goldman, Cox & Brenner (1967), regularised below a minimum gap.
///
/// Reference: [Pitois2000] O. Pitois, P. Moucheront, X. Chateau, "Liquid bridge between two
///            moving spheres: an experimental study of viscous effects", J. Colloid Interface
///            Sci. 231 (2000) 26: the normal viscous force of a bridge of finite volume,
///              F_n = 6 pi eta R*^2 (1/h) (dh/dt) X^2,   X = 1 - 1/sqrt(1 + 2V/(pi R h^2))
///            (R = 2 R* the harmonic-mean radius of geometry.hpp, = r for equal spheres; the
///            paper is not stored here, docs/viscous-bridge.md derives the same factor).
///            [Goldman1967] A.J. Goldman, R.G. Cox, H. Brenner, "Slow viscous motion of a sphere
///            parallel to a plane wall - I Motion through a quiescent fluid", Chem. Eng. Sci. 22
///            (1967) 637, the near-contact asymptote of the force on a sphere sliding parallel
///            to a plane: F_t = 6 pi eta R v_t ((8/15) ln(R/h) + 0.9588).
/// Geometry:  h is the full surface-to-surface gap, dh/dt its rate (> 0 separating). R* is the
///            Derjaguin reduced radius r1 r2 / (r1 + r2) (geometry.hpp reduced_radius), R* = r1
///            for a flat wall: the gap between the two surfaces near the axis is
///            h + r^2 / (2 R*) for both, which is all the lubrication integrals use.
/// Finite bridge: the liquid wets the surfaces out to the radius where the gap is
///            H = sqrt(h^2 + V/(pi R*)) (the volume between the two paraboloids, pi R* (H^2 - h^2),
///            equal to V; the same immersion as the toroidal law's Eq. 3), and the Reynolds
///            pressure vanishes there; integrating it gives X = 1 - h/H, i.e. Pitois's factor.
///            X -> 1 for a bridge much wider than the gap, X -> 0 for V -> 0.
/// Regularisation: below h_min = min_gap_ratio R* (default 1e-3 R*, 0.5 um for the paper's 1 mm
///            beads, the roughness scale of glass beads) the force is evaluated at h_min: the
///            continuum lubrication film ends where asperities touch (the rebound model of
///            Davis, Serayssol & Hinch 1986 and Barnocky & Davis 1988 stops the approach at a
///            roughness height), and the 1/h divergence would otherwise make the force unbounded
///            at contact and undefined in overlap. The coefficient 6 pi eta R*^2 X^2 / h is then at
///            most 6 pi eta R* / min_gap_ratio; an explicit integrator needs that coefficient
///            times dt below the reduced mass (docs/viscous-bridge.md).
/// Tangential: Goldman et al.'s asymptote, with the gap clamped at h_min as above and the
///            bracket held at >= 0 (it would turn negative only beyond h = 6.0 R*, far beyond any
///            rupture distance). It is the fully immersed result; no finite-bridge factor is
///            applied (none is published for it that we could cite), only V = 0 gives 0.
/// Sign:      both return the force on body 2 along the direction of the given relative velocity
///            of 2 with respect to 1: opposing it (negative for a positive velocity). eta = 0 or
///            V = 0 gives exactly 0.
#pragma once

#include <capillary/config.hpp>
#include <capillary/constants.hpp>
#include <capillary/errors.hpp>
#include <capillary/fluid.hpp>
#include <capillary/geometry.hpp>
#include <capillary/math.hpp>
#include <capillary/units.hpp>
#include <capillary/validate.hpp>

#include <cmath>

namespace capillary {

/// Normal and tangential viscous force of a liquid bridge. Stateless call; one parameter.
struct viscous_bridge {
  static constexpr const char* citation_key = "Pitois2000; Goldman1967";
  static constexpr const char* citation =
      "O. Pitois, P. Moucheront, X. Chateau, J. Colloid Interface Sci. 231 (2000) 26 (normal, finite "
      "bridge); A.J. Goldman, R.G. Cox, H. Brenner, Chem. Eng. Sci. 22 (1967) 637 (tangential)";

  double min_gap_ratio = 1e-3;  ///< h_min / R*: the gap below which the force is that at h_min

  /// Derjaguin reduced radius R* = r1 r2 / (r1 + r2); a flat wall: R* = r1.
  template <class U>
  static CAPILLARY_FN typename U::length reduced_radius_of(const pair_geometry<U>& g) noexcept {
    return g.wall ? typename U::length(g.r1) : reduced_radius(g.r1, g.r2);
  }

  /// The gap the force is evaluated at: max(h, h_min), h_min = min_gap_ratio R*.
  template <class U>
  CAPILLARY_FN typename U::length effective_gap(const pair_geometry<U>& g) const noexcept {
    using E = typename U::element;
    return math::max(g.separation, typename U::length(E(min_gap_ratio) * reduced_radius_of(g)));
  }

  /// Pitois et al.'s finite-bridge factor X = 1 - h / sqrt(h^2 + V/(pi R*)) at the effective gap.
  template <class U>
  CAPILLARY_FN typename U::number finite_bridge_factor(const pair_geometry<U>& g,
                                                       const typename U::volume& V) const noexcept {
    using E = typename U::element;
    using L = typename U::length;
    constexpr E pi = constants<E>::pi;
    const L h = effective_gap(g);
    const L R = reduced_radius_of(g);
    // H = sqrt(h^2 + V/(pi R*)): the gap at the edge of the wetted area (see \file).
    const L H = math::sqrt(typename U::area(h * h + V / (pi * R)));
    return typename U::number(E(1) - h / H);
  }

  /// Normal viscous force on body 2 along n (from 1 to 2), for the gap rate dh/dt (> 0 separating):
  /// F_n = -6 pi eta R*^2 X^2 (dh/dt) / h_eff (Reynolds with Pitois's factor; repulsive on approach).
  template <class U>
  CAPILLARY_FN typename U::force normal_force(const pair_geometry<U>& g, const fluid<U>& f,
                                              const typename U::volume& V,
                                              const typename U::velocity& gap_rate) const noexcept {
    using E = typename U::element;
    constexpr E pi = constants<E>::pi;
    const typename U::length R = reduced_radius_of(g);
    const typename U::number X = finite_bridge_factor(g, V);
    // Reynolds (sphere-sphere in the Derjaguin approximation): 6 pi eta R*^2 v / h; Pitois: X^2.
    return typename U::force(E(-6) * pi * f.viscosity * R * R * X * X * gap_rate / effective_gap(g));
  }

  /// Tangential viscous force on body 2 along the tangential relative velocity v_t of 2 w.r.t. 1:
  /// F_t = -6 pi eta R* v_t ((8/15) ln(R*/h_eff) + 0.9588) (Goldman et al. 1967), 0 for V = 0.
  template <class U>
  CAPILLARY_FN typename U::force tangential_force(const pair_geometry<U>& g, const fluid<U>& f,
                                                  const typename U::volume& V,
                                                  const typename U::velocity& tangential_velocity) const noexcept {
    using E = typename U::element;
    using N = typename U::number;
    constexpr E pi = constants<E>::pi;
    const typename U::length R = reduced_radius_of(g);
    // Goldman, Cox & Brenner 1967: (8/15) ln(R/h) + 0.9588, held at >= 0.
    const N bracket = math::max(N(E(8) / E(15) * math::log(N(R / effective_gap(g))) + E(0.9588)),
                                math::broadcast<N>(E(0)));
    const N liquid = math::select(V > math::broadcast<typename U::volume>(E(0)), math::broadcast<N>(E(1)),
                                  math::broadcast<N>(E(0)));
    return typename U::force(E(-6) * pi * f.viscosity * R * tangential_velocity * bracket * liquid);
  }
};

/// Checks a viscous model's parameter and the fluid (validate.hpp: gamma, theta, eta >= 0 and
/// finite): min_gap_ratio in (0, 1). Throws capillary::invalid_argument naming the parameter.
template <class U>
void validate(const viscous_bridge& v, const fluid<U>& f) {
  if (!(std::isfinite(v.min_gap_ratio) && v.min_gap_ratio > 0 && v.min_gap_ratio < 1))
    throw invalid_argument("min_gap_ratio", v.min_gap_ratio, "(0, 1)");
  validate(f);
}

}  // namespace capillary
