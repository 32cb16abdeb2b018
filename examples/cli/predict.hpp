// SPDX-License-Identifier: MIT
/// \file
/// \brief The prediction of `capillary predict` (Bond number, paper Eqs. 8-12; repose angle,
///        Eq. 13) and its JSON object, shared by the CLI and the Python module.
#pragma once

#include "diagnostics.hpp"

#include <capillary/bond.hpp>
#include <capillary/constants.hpp>
#include <capillary/repose.hpp>

#include <fmt/format.h>

#include <string>

namespace capillary_cli {

/// Upper end of the toroidal law's validity, V/R^3 <= ~0.1 (laws/toroidal.hpp `validity`;
/// Eq. 9 is the toroidal law at R = R_min).
inline constexpr double toroidal_max_volume_ratio = 0.1;

/// Inputs, SI; the defaults are the paper's worked numbers (water on 1 mm glass beads).
struct predict_inputs {
  double w = 0;
  double gamma = 0.072, theta = 0, r_min = 1e-3, rho_s = 2500, rho_w = 1000, g = 9.81, lambda = 0.1, n_avg = 6;
  std::string bond_convention = "printed";  ///< Eq. 12 convention of X: "printed" or "consistent"
};

struct prediction {
  capillary::bond_result<capillary::raw<double>> bond;
  double alpha_deg = 0;
  double eq11_volume = 0;  ///< the Eq. 11 volume of one bridge [m^3] (both conventions)
  double volume_ratio = 0; ///< eq11_volume / r_min^3
  bool toroidal_range = true;
};

/// Validates (throws capillary::invalid_argument or bad_input) and predicts.
inline prediction predict(const predict_inputs& o) {
  using policy = capillary::raw<double>;
  if (o.bond_convention != "printed" && o.bond_convention != "consistent")
    fail("invalid bond-convention = '" + o.bond_convention + "': valid values are printed, consistent");
  capillary::bond_inputs<policy> in{o.gamma, o.theta, o.r_min, o.rho_s, o.rho_w, o.g, o.w};
  in.lambda = o.lambda;
  in.n_avg = o.n_avg;
  capillary::validate(in);
  const capillary::bond_convention c =
      o.bond_convention == "consistent" ? capillary::bond_convention::consistent : capillary::bond_convention::printed;
  prediction p;
  p.bond = capillary::bond_number<policy>(in, c);
  p.alpha_deg = capillary::repose_angle_deg(p.bond.bond);
  // Validity: the liquid of one bridge is the Eq. 11 volume in both conventions (the
  // printed X corresponds to a volume pi times smaller, an artefact of Eq. 12's typo).
  p.eq11_volume = capillary::bond_number<policy>(in, capillary::bond_convention::consistent).bridge_volume;
  p.volume_ratio = p.eq11_volume / (o.r_min * o.r_min * o.r_min);
  p.toroidal_range = p.volume_ratio <= toroidal_max_volume_ratio;
  return p;
}

/// The warning for a prediction outside the toroidal law's range (empty inside it).
inline std::string range_warning(const predict_inputs& o, const prediction& p) {
  if (p.toroidal_range) return {};
  // Eq. 11: V/R^3 = 8 pi rho_s w / (3 N_avg rho_w), so the limit in w is linear.
  const double w_max = o.w * toroidal_max_volume_ratio / p.volume_ratio;
  return fmt::format("w = {} gives an Eq. 11 bridge volume V/R_min^3 = {:.4g}, above the toroidal law's "
                     "validity V/R^3 <= {} (w <= {:.4g} here): Bo and alpha are extrapolated",
                     o.w, p.volume_ratio, toroidal_max_volume_ratio, w_max);
}

/// The JSON object `capillary predict` prints.
inline json to_json(const predict_inputs& o, const prediction& p) {
  return json{{"Bo", p.bond.bond},
              {"alpha_deg", p.alpha_deg},
              {"bond_convention", o.bond_convention},
              {"bridge_volume_m3", p.bond.bridge_volume},
              {"f_max_N", p.bond.f_max},
              {"weight_N", p.bond.weight},
              {"X", p.bond.x},
              {"eq11_volume_m3", p.eq11_volume},
              {"volume_ratio", p.volume_ratio},
              {"toroidal_range", p.toroidal_range},
              {"inputs",
               {{"w", o.w},
                {"gamma_N_per_m", o.gamma},
                {"theta_rad", o.theta},
                {"theta_deg", o.theta / capillary::constants<double>::deg},
                {"r_min_m", o.r_min},
                {"rho_s_kg_per_m3", o.rho_s},
                {"rho_w_kg_per_m3", o.rho_w},
                {"g_m_per_s2", o.g},
                {"lambda", o.lambda},
                {"n_avg", o.n_avg}}}};
}

}  // namespace capillary_cli
