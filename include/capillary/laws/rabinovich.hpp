// SPDX-License-Identifier: MIT
/// \file
/// \brief Rabinovich et al. (2005) sphere-sphere bridge force with the contact-line term.
///
/// Reference: [Rabinovich2005] Y.I. Rabinovich, M.S. Esayanur, B.M. Moudgil, "Capillary forces
///            between two spheres with a fixed volume liquid bridge: theory and experiment",
///            Langmuir 21 (2005) 10992-10997 (the page "5532" sometimes given is not this
///            article's; see docs/bibliography.md). Equation numbers as cited
///            by Yade's ViscoelasticCapillarPM (the paper itself is not stored here; see
///            docs/laws/rabinovich.md):
///            Eq. 19:  F = 2 pi R gamma cos(theta) / (1 + H/(2d)) + 2 pi R gamma sin(alpha) sin(theta + alpha)
///            Eq. 20:  d = (H/2) (-1 + sqrt(1 + 2V/(pi R H^2)))    (immersion height per sphere)
///            Eq. A3:  alpha = sqrt((H/R) (-1 + sqrt(1 + 2V/(pi R H^2)))) = sqrt(2 d / R)
///                     (the small-angle half-filling angle, from d = R (1 - cos alpha))
///            The first term alone is the paper's Eq. 3 / laws::toroidal with lambda = 0
///            (H/(2d) = 1/(sqrt(1 + 2V/(pi R H^2)) - 1)) and laws::lambert.
///            Evaluated here as d = (sqrt(H^2 + 2V/(pi R)) - H)/2, which has no 0/0 at H = 0.
/// Geometry:  H is the FULL surface-to-surface gap. Unequal spheres: R = 2 r1 r2 / (r1 + r2)
///            (the paper's Derjaguin radius). Flat wall: the r2 -> inf limit, R = 2 r1; the
///            pressure term is then exactly the Derjaguin sphere-plate result
///            4 pi r1 gamma cos(theta) / (1 + H/d_sp), d_sp = -H + sqrt(H^2 + V/(pi r1)).
///            Overlap (H < 0) is treated as contact (H = 0).
/// Validity:  pendular bridges, small filling angles (alpha from the small-angle relation),
///            theta + 2 alpha < pi (force monotone in H); V/R^3 <= ~0.1, theta < 90 deg.
/// Rupture:   not part of the law; laws/lian_rupture.hpp by default.
/// Sign:      returns the attractive force magnitude (>= 0), as if the bridge exists.
#pragma once

#include <capillary/config.hpp>
#include <capillary/constants.hpp>
#include <capillary/fluid.hpp>
#include <capillary/geometry.hpp>
#include <capillary/math.hpp>
#include <capillary/units.hpp>
#include <capillary/laws/lian_rupture.hpp>

namespace capillary::laws {

/// Rabinovich et al. 2005, Eqs. 19, 20, A3. Stateless; no parameters.
struct rabinovich {
  static constexpr const char* name = "rabinovich";
  static constexpr const char* citation_key = "Rabinovich2005";
  static constexpr const char* citation =
      "Y.I. Rabinovich, M.S. Esayanur, B.M. Moudgil, Langmuir 21 (2005) 10992, Eqs. 19, 20, A3 "
      "(F = 2 pi R gamma [cos(theta)/(1 + H/(2d)) + sin(alpha) sin(theta + alpha)])";
  static constexpr const char* validity =
      "pendular bridges, V/R^3 <= ~0.1, 0 <= theta < 90 deg, small half-filling angle alpha";
  using default_rupture = lian_rupture;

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
    const N one = math::broadcast<N>(E(1));
    // Overlap is contact.
    const L H = math::max(g.separation, zero_l);
    // Eq. 20, d = (H/2)(-1 + sqrt(1 + 2V/(pi R H^2))) = (sqrt(H^2 + 2V/(pi R)) - H)/2.
    const typename U::area root_arg = H * H + E(2) * V / (pi * R);
    const L d = E(0.5) * (L(math::sqrt(root_arg)) - H);
    // 1/(1 + H/(2d)) = 2d/(2d + H); H = 0 (contact) is 1 for every V, also V = 0 (no 0/0).
    const mask open = H > zero_l;
    const N pressure = math::select(open, N(E(2) * d / (E(2) * d + H)), one);
    // Eq. A3: alpha = sqrt(2 d / R).
    const N alpha = math::sqrt(N(E(2) * d / R));
    const N theta = f.contact_angle_rad();
    // Eq. 19.
    const N bracket = math::cos(theta) * pressure + math::sin(alpha) * math::sin(N(theta + alpha));
    const typename U::force F = E(2) * pi * R * f.surface_tension * bracket;
    // No liquid, no bridge: V = 0 gives 0 (the contact limit above would give F0).
    return math::select(V > math::broadcast<typename U::volume>(E(0)), F, math::broadcast<typename U::force>(E(0)));
  }
};

}  // namespace capillary::laws
