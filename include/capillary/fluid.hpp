// SPDX-License-Identifier: MIT
/// \file
/// \brief Liquid properties that enter a bridge force law (and the viscous force, viscous.hpp).
#pragma once

#include <capillary/config.hpp>
#include <capillary/math.hpp>
#include <capillary/units.hpp>

namespace capillary {

/// Surface tension gamma, solid-liquid contact angle theta, dynamic viscosity eta and receding
/// contact angle theta_r, in policy U.
///
/// `fluid<U>{gamma, theta}` leaves eta = 0 (no viscous force, viscous.hpp) and theta_r = theta
/// (no contact-angle hysteresis, hysteresis.hpp); the force laws read gamma and theta only, so
/// a two-member fluid behaves exactly as before eta and theta_r existed.
template <class U>
struct fluid {
  typename U::surface_tension surface_tension;  ///< gamma
  typename U::angle contact_angle;              ///< theta (radians for raw policies)
  /// eta [Pa s]; 0 (default) switches the viscous force off (water at 20 C: 1.0e-3 Pa s).
  typename U::viscosity viscosity = math::broadcast<typename U::viscosity>(typename U::element(0));
  /// Receding contact angle theta_r <= theta (hysteresis.hpp): the angle of a bridge being
  /// stretched and of its rupture; theta itself is then the advancing angle (formation,
  /// approach). Unless set it is theta: no hysteresis, the single-angle fluid.
  typename U::angle receding_contact_angle = contact_angle;

  /// theta as a dimensionless number of radians.
  CAPILLARY_FN typename U::number contact_angle_rad() const noexcept { return U::radians(contact_angle); }
};

}  // namespace capillary
