// SPDX-License-Identifier: MIT
/// \file
/// \brief `capillary predict`: Bond number (paper Eqs. 8-12) and repose angle (Eq. 13) from
///        the water content, via capillary/bond.hpp and capillary/repose.hpp.
#include "command.hpp"
#include "quantity_parse.hpp"

#include <capillary/bond.hpp>
#include <capillary/constants.hpp>
#include <capillary/repose.hpp>

#include <fmt/format.h>

#include <memory>
#include <string>

namespace {

namespace cli = capillary_cli;
using cli::quantity_kind;
using policy = capillary::raw<double>;

/// Upper end of the toroidal law's validity, V/R^3 <= ~0.1 (laws/toroidal.hpp `validity`;
/// Eq. 9 is the toroidal law at R = R_min).
constexpr double toroidal_max_volume_ratio = 0.1;

// Defaults: the worked inputs of docs/theory.md (water on glass beads).
struct predict_options {
  double w = 0;
  double gamma = 0.072, theta = 0, r_min = 1e-3, rho_s = 2500, rho_w = 1000, g = 9.81, lambda = 0.1, n_avg = 6;
  std::string convention = "printed";
};

cli::run_callback setup(CLI::App& sub) {
  auto o = std::make_shared<predict_options>();
  sub.footer(
      "Bo = F_max / W (Eqs. 8-12) with F_max the toroidal force (Eq. 9) of a bridge of the\n"
      "Eq. 11 volume at h = lambda R_min, W the weight of the smallest particle; alpha from Eq. 13.\n"
      "--convention printed (default) is Eq. 12 as printed (an extra pi in X; the Eq. 13 fit\n"
      "used it); consistent substitutes Eq. 11 into Eq. 10. Example: capillary predict --w 1%");
  cli::add_quantity(sub, "--w", o->w, quantity_kind::fraction, "Water content m_w/m_s, [0, 1]")->required();
  cli::add_quantity(sub, "--gamma", o->gamma, quantity_kind::surface_tension, "Surface tension", "72mN/m");
  cli::add_quantity(sub, "--theta", o->theta, quantity_kind::angle, "Contact angle, [0, 90) deg", "0deg");
  cli::add_quantity(sub, "--rmin", o->r_min, quantity_kind::length, "Radius of the smallest particle R_min", "1mm");
  cli::add_quantity(sub, "--rho-s", o->rho_s, quantity_kind::mass_density, "Solid density", "2500kg/m3");
  cli::add_quantity(sub, "--rho-w", o->rho_w, quantity_kind::mass_density, "Liquid density", "1000kg/m3");
  cli::add_quantity(sub, "--g", o->g, quantity_kind::acceleration, "Gravitational acceleration", "9.81m/s2");
  cli::add_quantity(sub, "--lambda", o->lambda, quantity_kind::number, "Minimum-gap coefficient (Eq. 4, 9)", "0.1");
  cli::add_quantity(sub, "--n-avg", o->n_avg, quantity_kind::number, "Average bridges per particle N_avg (Eq. 11)",
                    "6");
  sub.add_option("--convention", o->convention, "Eq. 12 convention")
      ->check(CLI::IsMember({"printed", "consistent"}))
      ->default_str("printed");

  return [o]() -> int {
    capillary::bond_inputs<policy> in{o->gamma, o->theta, o->r_min, o->rho_s, o->rho_w, o->g, o->w};
    in.lambda = o->lambda;
    in.n_avg = o->n_avg;
    capillary::validate(in);  // throws capillary::invalid_argument: exit 2
    const capillary::bond_convention c =
        o->convention == "consistent" ? capillary::bond_convention::consistent : capillary::bond_convention::printed;
    const capillary::bond_result<policy> r = capillary::bond_number<policy>(in, c);
    const double alpha = capillary::repose_angle_deg(r.bond);

    // Validity: the liquid of one bridge is the Eq. 11 volume in both conventions (the
    // printed X corresponds to a volume pi times smaller, an artefact of Eq. 12's typo).
    const double v_eq11 = capillary::bond_number<policy>(in, capillary::bond_convention::consistent).bridge_volume;
    const double ratio = v_eq11 / (o->r_min * o->r_min * o->r_min);
    const bool in_range = ratio <= toroidal_max_volume_ratio;
    if (!in_range) {
      // Eq. 11: V/R^3 = 8 pi rho_s w / (3 N_avg rho_w), so the limit in w is linear.
      const double w_max = o->w * toroidal_max_volume_ratio / ratio;
      cli::warn(fmt::format("w = {} gives an Eq. 11 bridge volume V/R_min^3 = {:.4g}, above the toroidal law's "
                            "validity V/R^3 <= {} (w <= {:.4g} here): Bo and alpha are extrapolated",
                            o->w, ratio, toroidal_max_volume_ratio, w_max));
    }

    const cli::json j = {
        {"Bo", r.bond},
        {"alpha_deg", alpha},
        {"convention", o->convention},
        {"bridge_volume_m3", r.bridge_volume},
        {"f_max_N", r.f_max},
        {"weight_N", r.weight},
        {"X", r.x},
        {"eq11_volume_m3", v_eq11},
        {"volume_ratio", ratio},
        {"toroidal_range", in_range},
        {"inputs",
         {{"w", o->w},
          {"gamma_N_per_m", o->gamma},
          {"theta_rad", o->theta},
          {"theta_deg", o->theta / capillary::constants<double>::deg},
          {"r_min_m", o->r_min},
          {"rho_s_kg_per_m3", o->rho_s},
          {"rho_w_kg_per_m3", o->rho_w},
          {"g_m_per_s2", o->g},
          {"lambda", o->lambda},
          {"n_avg", o->n_avg}}}};
    cli::print_json(j);
    return 0;
  };
}

const cli::register_command reg{"predict", "Bond number and repose angle from the water content (Eqs. 8-13)",
                                setup};

}  // namespace
