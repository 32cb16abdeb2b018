// SPDX-License-Identifier: MIT
/// \file
/// \brief The input checks of `capillary meniscus`, shared by the CLI and the Python module:
///        the exact solver's ranges as capillary::invalid_argument (parameter, value, range).
#pragma once

#include <capillary/constants.hpp>
#include <capillary/errors.hpp>
#include <capillary/meniscus/solver.hpp>

#include <cmath>

namespace capillary_cli {

/// Throws capillary::invalid_argument for an input outside the solver's range.
inline void check_meniscus_input(const capillary::meniscus::bridge_input& in) {
  const auto bad = [](const char* name, double v, const char* range, const char* unit) {
    throw capillary::invalid_argument(name, v, range, unit);
  };
  if (!(std::isfinite(in.r1) && in.r1 > 0)) bad("r1", in.r1, "(0, inf)", "m");
  if (!in.wall && !(std::isfinite(in.r2) && in.r2 > 0)) bad("r2", in.r2, "(0, inf)", "m");
  if (!(std::isfinite(in.gap) && in.gap >= 0)) bad("gap", in.gap, "[0, inf)", "m");
  if (!(std::isfinite(in.volume) && in.volume > 0)) bad("volume", in.volume, "(0, inf)", "m^3");
  if (!(std::isfinite(in.surface_tension) && in.surface_tension > 0)) bad("gamma", in.surface_tension, "(0, inf)", "N/m");
  const double deg = capillary::constants<double>::deg;
  if (!(std::isfinite(in.theta1) && in.theta1 >= 0 && in.theta1 < 90 * deg)) bad("theta", in.theta1 / deg, "[0, 90)", "deg");
  if (!(std::isfinite(in.theta2) && in.theta2 >= 0 && in.theta2 < 90 * deg)) bad("theta2", in.theta2 / deg, "[0, 90)", "deg");
}

}  // namespace capillary_cli
