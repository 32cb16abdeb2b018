// SPDX-License-Identifier: MIT
/// \file
/// \brief Geometry of a liquid bridge: two spheres, or a sphere and a flat wall.
#pragma once

#include <capillary/config.hpp>
#include <capillary/units.hpp>

namespace capillary {

/// Sphere-sphere or sphere-wall geometry in policy U.
///
/// `separation` is the surface-to-surface gap h (negative = overlap). For a flat wall
/// set `wall = true`; `r2` is then ignored (use `sphere_wall()`). Named members, because
/// r1, r2 and h are all lengths and no units library can catch a swap.
template <class U>
struct pair_geometry {
  typename U::length r1;          ///< radius of sphere 1
  typename U::length r2;          ///< radius of sphere 2 (ignored for a wall)
  typename U::length separation;  ///< surface-to-surface gap h
  bool wall = false;              ///< true: sphere 1 against a flat wall

  static CAPILLARY_FN pair_geometry spheres(const typename U::length& r1, const typename U::length& r2,
                                            const typename U::length& h) noexcept {
    return {r1, r2, h, false};
  }
  static CAPILLARY_FN pair_geometry sphere_wall(const typename U::length& r1,
                                                const typename U::length& h) noexcept {
    return {r1, r1, h, true};
  }
};

/// Paper's R = 2 r_i r_j / (r_i + r_j) (harmonic mean; = r for equal spheres, Eq. 3).
template <class L>
CAPILLARY_FN L harmonic_mean_radius(const L& r1, const L& r2) noexcept {
  using E = math::element_t<L>;
  return L(E(2) * r1 * r2 / (r1 + r2));
}

/// Derjaguin effective radius R* = r_i r_j / (r_i + r_j) (half the harmonic mean).
template <class L>
CAPILLARY_FN L reduced_radius(const L& r1, const L& r2) noexcept {
  return L(r1 * r2 / (r1 + r2));
}

/// The paper's R of a pair geometry (Eq. 3): the harmonic mean 2 r1 r2 / (r1 + r2) of two
/// spheres, and its limit r2 -> inf, R = 2 r1, for a flat wall (docs/theory.md erratum E5, "harmonic" reading).
template <class U>
CAPILLARY_FN typename U::length harmonic_mean_radius(const pair_geometry<U>& g) noexcept {
  using L = typename U::length;
  using E = typename U::element;
  return g.wall ? L(E(2) * g.r1) : harmonic_mean_radius(g.r1, g.r2);
}

}  // namespace capillary
