// SPDX-License-Identifier: MIT
/// \file
/// \brief Liquid properties that enter a bridge force law (and the viscous force, viscous.hpp).
#pragma once

#include <capillary/config.hpp>
#include <capillary/math.hpp>
#include <capillary/units.hpp>

namespace capillary {

/// Surface tension gamma, solid-liquid contact angle theta and dynamic viscosity eta, in policy U.
///
/// `fluid<U>{gamma, theta}` leaves eta = 0: no viscous force (viscous.hpp), and every force law
/// ignores eta, so a two-member fluid behaves exactly as before eta existed.
template <class U>
struct fluid {
  typename U::surface_tension surface_tension;  ///< gamma
  typename U::angle contact_angle;              ///< theta (radians for raw policies)
  /// eta [Pa s]; 0 (default) switches the viscous force off (water at 20 C: 1.0e-3 Pa s).
  typename U::viscosity viscosity = math::broadcast<typename U::viscosity>(typename U::element(0));

  /// theta as a dimensionless number of radians.
  CAPILLARY_FN typename U::number contact_angle_rad() const noexcept { return U::radians(contact_angle); }
};

}  // namespace capillary
