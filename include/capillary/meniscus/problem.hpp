// SPDX-License-Identifier: MIT
/// \file
/// \brief What the exact bridge solver is asked (`problem`, `options`) and what it answers
///        (`solution`, its `status`), all dimensionless.
///
/// Units: lengths / r1, pressure * r1 / gamma, force / (gamma r1), volume / r1^3 (r1 the
/// radius of sphere 1, gamma the surface tension). The SI front end is solver.hpp.
#pragma once

#include <capillary/require_cxx17.hpp>

#include <cmath>
#include <string>
#include <vector>

namespace capillary::meniscus {

/// A dimensionless problem: lengths / r1, volume / r1^3.
struct problem {
  double radius_ratio = 1;  ///< r2 / r1 (> 0); ignored for a wall
  bool wall = false;        ///< true: sphere 1 against a flat plate
  double gap = 0;           ///< surface-to-surface gap h / r1 (>= 0)
  double volume = 0;        ///< liquid volume V / r1^3 (> 0)
  double theta1 = 0;        ///< contact angle on sphere 1 [rad], [0, pi/2)
  double theta2 = 0;        ///< contact angle on sphere 2 or the plate [rad], [0, pi/2)
};

/// Tolerances and budgets. Defaults give forces to ~1e-9 relative (tests/meniscus).
struct options {
  double ode_eps_rel = 1e-11;     ///< gsl_odeiv2 control, relative
  double ode_eps_abs = 1e-12;     ///< gsl_odeiv2 control, absolute, scaled per component
  int max_integrations = 20000;   ///< profile integrations per call (a budget: no_convergence when spent)
  int profile_samples = 0;        ///< 0: the integrator's nodes; n > 1: n points uniform in s
  bool cross_check = false;       ///< also compute the volume by gsl_integration quadrature
  bool keep_profile = true;       ///< store the meridian profile in the result
};

/// Outcome of a solver call (Eigen ComputationInfo style).
enum class status {
  success,         ///< converged within the stated tolerances
  no_solution,     ///< no (stable) bridge exists: gap beyond rupture, or volume too large
  no_convergence,  ///< an iteration budget was exhausted or the integrator failed
  invalid_input,   ///< an input is outside its valid range (message says which)
};

/// Human-readable status name (`"success"`, `"no_solution"`, ...), as used in the CLI JSON.
inline const char* to_string(status s) noexcept {
  switch (s) {
    case status::success: return "success";
    case status::no_solution: return "no_solution";
    case status::no_convergence: return "no_convergence";
    case status::invalid_input: return "invalid_input";
  }
  return "unknown";
}

/// A point of the meridian: arc length s, radius r, height z, tangent angle alpha.
struct profile_point {
  double s, r, z, alpha;
};

/// Dimensionless solution. Fields are NaN unless `state == status::success`.
struct solution {
  status state = status::invalid_input;
  std::string message;
  double gap = NAN;                 ///< h / r1 solved (the request; h_r if that is within 1e-8 of h_r)
  double pressure = NAN;            ///< H = dp r1 / gamma (negative: suction)
  double psi1 = NAN, psi2 = NAN;    ///< half-filling angles [rad] (psi2 = 0 on a plate)
  double contact_radius1 = NAN;     ///< radius of the contact line on sphere 1 (= sin psi1)
  double contact_radius2 = NAN;     ///< radius of the contact line on the second solid
  double neck_radius = NAN;         ///< radius where dr/ds = 0 (neck; a bulge if H > 0), else min radius
  bool has_neck = false;            ///< whether the profile has a stationary radius
  double force = NAN;               ///< F / (gamma r1) evaluated at the neck (or mid-arc section)
  double force_contact_line = NAN;  ///< F / (gamma r1) evaluated at the contact line on sphere 1
  double force_contact_line2 = NAN; ///< F / (gamma r1) at the contact line on the second solid
  double volume = NAN;              ///< V / r1^3 integrated along the profile
  double volume_quadrature = NAN;   ///< V / r1^3 by gsl_integration (options.cross_check)
  double arc_length = NAN;          ///< length of the meridian
  int integrations = 0;             ///< number of profile integrations spent
  std::vector<profile_point> profile;
};

}  // namespace capillary::meniscus
