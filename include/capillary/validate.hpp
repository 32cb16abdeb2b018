// SPDX-License-Identifier: MIT
/// \file
/// \brief Validation of law inputs (throws capillary::invalid_argument); scalar policies only.
#pragma once

#include <capillary/constants.hpp>
#include <capillary/errors.hpp>
#include <capillary/fluid.hpp>
#include <capillary/geometry.hpp>

#include <cmath>
#include <sstream>

namespace capillary {

/// Radii > 0 and a finite gap (negative = overlap, allowed).
template <class U>
void validate(const pair_geometry<U>& g) {
  check::positive("r1", double(si_value<U>(g.r1)), "m");
  if (!g.wall) check::positive("r2", double(si_value<U>(g.r2)), "m");
  check::finite("gap", double(si_value<U>(g.separation)), "m");
}

/// gamma >= 0, 0 <= theta < 90 deg (pi/2 rad), eta >= 0 and 0 <= theta_r <= theta.
template <class U>
void validate(const fluid<U>& f) {
  check::non_negative("gamma", double(si_value<U>(f.surface_tension)), "N/m");
  const double theta = double(si_value<U>(f.contact_angle));
  if (!(std::isfinite(theta) && theta >= 0 && theta < constants<double>::pi / 2))
    throw invalid_argument("theta", theta / constants<double>::deg, "[0, 90)", "deg");
  check::non_negative("viscosity", double(si_value<U>(f.viscosity)), "Pa s");
  // 0 <= theta_r <= theta (hysteresis.hpp); theta_r = theta without hysteresis.
  const double theta_r = double(si_value<U>(f.receding_contact_angle));
  if (!(std::isfinite(theta_r) && theta_r >= 0 && theta_r <= theta)) {
    std::ostringstream range;
    range.precision(12);
    range << "[0, " << theta / constants<double>::deg << "]";
    throw invalid_argument("receding_contact_angle", theta_r / constants<double>::deg, range.str(), "deg");
  }
}

/// Bridge volume: finite and >= 0.
template <class U>
void validate_volume(const typename U::volume& v) {
  check::non_negative("volume", double(si_value<U>(v)), "m^3");
}

/// All inputs of a force evaluation.
template <class U>
void validate(const pair_geometry<U>& g, const fluid<U>& f, const typename U::volume& v) {
  validate(g);
  validate(f);
  validate_volume<U>(v);
}

}  // namespace capillary
