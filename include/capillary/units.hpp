// SPDX-License-Identifier: MIT
/// \file
/// \brief Unit policies. `raw<T>`: every quantity is a plain `T` holding its SI value.
///
/// Laws are written once against a policy `U` (`typename U::length`, `U::force`, ...).
/// `raw<double>`, `raw<float>` and `raw<batch>` (an Eigen array, see simd/eigen.hpp) are
/// the zero-dependency hot path; `si<T>` in units/boost_units.hpp makes every quantity a
/// Boost.Units quantity so that dimensional mistakes do not compile.
#pragma once

#include <capillary/config.hpp>
#include <capillary/math.hpp>

namespace capillary {

/// Raw SI policy: quantities are `T` (a float type or a batch of them), values in SI units.
template <class T>
struct raw {
  using scalar = T;                          ///< storage type of every quantity
  using element = math::element_t<T>;        ///< lane type: double for a batch of doubles
  using number = T;                          ///< a dimensionless value
  using length = T;                          ///< m
  using area = T;                            ///< m^2
  using volume = T;                          ///< m^3
  using force = T;                           ///< N
  using surface_tension = T;                 ///< N/m
  using angle = T;                           ///< rad
  using pressure = T;                        ///< Pa
  using mass_density = T;                    ///< kg/m^3
  using acceleration = T;                    ///< m/s^2
  using mass = T;                            ///< kg
  using energy = T;                          ///< J (a bridge's work integral, bridge_energy.hpp)
  using velocity = T;                        ///< m/s
  using viscosity = T;                       ///< Pa s (dynamic viscosity)

  /// Make a quantity of type Q from its SI value.
  template <class Q>
  static CAPILLARY_FN Q from_si(const T& v) noexcept { return v; }
  /// SI value of a quantity (the identity here).
  template <class Q>
  static CAPILLARY_FN T si_value(const Q& q) noexcept { return q; }
  /// An angle as a dimensionless number of radians (for linear formulas such as Eq. 7).
  static CAPILLARY_FN number radians(const angle& a) noexcept { return a; }
};

/// SI value of any quantity of policy U.
template <class U, class Q>
CAPILLARY_FN auto si_value(const Q& q) noexcept { return U::template si_value<Q>(q); }

}  // namespace capillary
