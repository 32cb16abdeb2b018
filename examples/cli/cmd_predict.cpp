// SPDX-License-Identifier: MIT
/// \file
/// \brief `capillary predict`: Bond number (paper Eqs. 8-12) and repose angle (Eq. 13) from
///        the water content, via predict.hpp (capillary/bond.hpp and capillary/repose.hpp).
#include "command.hpp"
#include "predict.hpp"
#include "quantity_option.hpp"

#include <memory>
#include <string>

namespace cli_predict {  // named, not anonymous: the CLI files are compiled as one unit (CMakeLists.txt)

namespace cli = capillary_cli;
using cli::quantity_kind;

cli::run_callback setup(CLI::App& sub) {
  auto o = std::make_shared<cli::predict_inputs>();
  sub.footer(
      "Bo = F_max / W (Eqs. 8-12) with F_max the toroidal force (Eq. 9) of a bridge of the\n"
      "Eq. 11 volume at h = lambda R_min, W the weight of the smallest particle; alpha from Eq. 13.\n"
      "--bond-convention printed (default) is Eq. 12 as printed (an extra pi in X; the Eq. 13\n"
      "fit used it); consistent substitutes Eq. 11 into Eq. 10. Example: capillary predict --w 1%\n"
      "Deprecated spellings (still accepted, with a warning): --rmin, --convention.");
  cli::add_quantity(sub, "--w", o->w, quantity_kind::fraction, "Water content m_w/m_s, [0, 1]")->required();
  cli::add_quantity(sub, "--gamma", o->gamma, quantity_kind::surface_tension, "Surface tension", "72mN/m");
  cli::add_quantity(sub, "--theta", o->theta, quantity_kind::angle, "Contact angle, [0, 90) deg", "0deg");
  cli::add_quantity(sub, cli::with_deprecated(sub, "--r-min", "--rmin"), o->r_min, quantity_kind::length,
                    "Radius of the smallest particle R_min", "1mm");
  cli::add_quantity(sub, "--rho-s", o->rho_s, quantity_kind::mass_density, "Solid density", "2500kg/m3");
  cli::add_quantity(sub, "--rho-w", o->rho_w, quantity_kind::mass_density, "Liquid density", "1000kg/m3");
  cli::add_quantity(sub, "--g", o->g, quantity_kind::acceleration, "Gravitational acceleration", "9.81m/s2");
  cli::add_quantity(sub, "--lambda", o->lambda, quantity_kind::number, "Minimum-gap coefficient (Eq. 4, 9)", "0.1");
  cli::add_quantity(sub, "--n-avg", o->n_avg, quantity_kind::number, "Average bridges per particle N_avg (Eq. 11)",
                    "6");
  sub.add_option(cli::with_deprecated(sub, "--bond-convention", "--convention"), o->bond_convention,
                 "Eq. 12 convention of the Bond number's X")
      ->check(CLI::IsMember({"printed", "consistent"}))
      ->default_str("printed");

  return [o]() -> int {
    const cli::prediction p = cli::predict(*o);  // throws capillary::invalid_argument: exit 2
    const std::string warning = cli::range_warning(*o, p);
    if (!warning.empty()) cli::warn(warning);
    cli::print_json(cli::to_json(*o, p));
    return 0;
  };
}

const cli::register_command reg{"predict", "Bond number and repose angle from the water content (Eqs. 8-13)",
                                setup};

}  // namespace cli_predict
