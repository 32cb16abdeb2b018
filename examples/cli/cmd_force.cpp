// SPDX-License-Identifier: MIT
/// \file
/// \brief `capillary force`: one force-law evaluation (JSON), or a CSV of them.
#include "command.hpp"
#include "csv.hpp"
#include "law_table.hpp"
#include "quantity_option.hpp"

#include <capillary/constants.hpp>
#include <capillary/errors.hpp>
#include <capillary/validate.hpp>

#include <fmt/format.h>

#include <cmath>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

namespace cli_force {  // named, not anonymous: the CLI files are compiled as one unit (CMakeLists.txt)

namespace cli = capillary_cli;
using cli::trim;
using cli::quantity_kind;

struct force_options {
  std::string law;
  double r1 = 0, r2 = 0, gap = 0, volume = 0, gamma = 0, theta = 0, lambda = 0;
  bool wall = false;
  std::string wall_reading;
  std::string rupture;
  std::string csv;
  CLI::Option *r1_opt = nullptr, *r2_opt = nullptr, *wall_opt = nullptr, *gap_opt = nullptr,
              *volume_opt = nullptr, *gamma_opt = nullptr, *theta_opt = nullptr, *lambda_opt = nullptr,
              *wall_reading_opt = nullptr, *rupture_opt = nullptr, *csv_opt = nullptr;
};

using cli::validate_force_inputs;

struct evaluation {
  double force, rupture_distance;
};

evaluation evaluate(const cli::configured_law& law, const cli::rupture_entry& rupture, const cli::geometry& g,
                    const cli::fluid& f, double V) {
  return {law.force(g, f, V), rupture.distance(g, f, V)};
}

// ---- CSV mode ----------------------------------------------------------------------------

/// Shortest text that reads back as the same double (>= 12 significant digits kept).
std::string number_text(const char* what, double v) {
  if (!std::isfinite(v))
    throw cli::internal_error(std::string("the result ") + what + " is not a finite number for these inputs; nothing printed");
  return fmt::format("{}", v);
}

int run_csv(const force_options& o, const cli::law_entry& entry, const cli::configured_law& law,
            const cli::rupture_entry& rupture) {
  const std::vector<std::string> columns{"r1", "r2", "gap", "volume", "gamma", "theta_deg"};
  std::size_t row_no = 0, outside = 0;
  std::string first_outside;
  const int rc = cli::run_csv_batch(
      o.csv, columns, {}, "force_N,rupture_distance_m,bridge,force_with_rupture_N,within_validity,law,rupture",
      [&](const cli::csv_row& c) {
        ++row_no;
        const double r1 = cli::parse_quantity(c[0], quantity_kind::length, "r1");
        const std::string r2_text = trim(c[1]);
        const bool wall = r2_text.empty() || r2_text == "inf" || r2_text == "+inf" || r2_text == "Inf";
        const double r2 = wall ? r1 : cli::parse_quantity(r2_text, quantity_kind::length, "r2");
        const double gap = cli::parse_quantity(c[2], quantity_kind::length, "gap");
        const double V = cli::parse_quantity(c[3], quantity_kind::volume, "volume");
        const double gamma = cli::parse_quantity(c[4], quantity_kind::surface_tension, "gamma");
        // theta_deg: the column name gives the unit, so a plain number is in degrees here.
        const double theta =
            cli::parse_quantity(c[5], quantity_kind::angle, "theta_deg", capillary::constants<double>::deg);
        const cli::geometry g = wall ? cli::geometry::sphere_wall(r1, gap) : cli::geometry::spheres(r1, r2, gap);
        const cli::fluid f{gamma, theta};
        validate_force_inputs(g, f, V);
        const evaluation e = evaluate(law, rupture, g, f, V);
        const bool bridge = gap <= e.rupture_distance;
        const std::string why = cli::outside_validity(entry.validity_numbers, g, f, V);
        if (!why.empty() && outside++ == 0) first_outside = "data row " + std::to_string(row_no) + ": " + why;
        return number_text("force_N", e.force) + "," + number_text("rupture_distance_m", e.rupture_distance) + "," +
               (bridge ? "true" : "false") + "," + number_text("force_with_rupture_N", bridge ? e.force : 0.0) + "," +
               (why.empty() ? "true" : "false") + "," + law.name + "," + rupture.name;
      });
  if (outside > 0)
    cli::warn(fmt::format("{} of {} rows outside the stated validity of law '{}' ({}), first {}: the force is "
                          "extrapolated there (column within_validity)",
                          outside, row_no, law.name, entry.validity, first_outside));
  return rc;
}

// ---- single evaluation -------------------------------------------------------------------

int run_single(const force_options& o, const cli::law_entry& entry, const cli::configured_law& law,
               const cli::rupture_entry& rupture) {
  const std::pair<const char*, CLI::Option*> required[] = {
      {"--r1", o.r1_opt}, {"--gap", o.gap_opt}, {"--volume", o.volume_opt}, {"--gamma", o.gamma_opt},
      {"--theta", o.theta_opt}};
  for (const auto& [flag, opt] : required)
    if (opt->count() == 0) cli::fail(std::string(flag) + " is required (or give --csv FILE)");
  const bool has_r2 = o.r2_opt->count() > 0;
  if (!has_r2 && !o.wall) cli::fail("give --r2 RADIUS (sphere-sphere) or --wall (sphere-wall)");
  const bool wall = o.wall || (has_r2 && std::isinf(o.r2) && o.r2 > 0);  // --r2 inf: a flat wall
  const cli::geometry g = wall ? cli::geometry::sphere_wall(o.r1, o.gap) : cli::geometry::spheres(o.r1, o.r2, o.gap);
  const cli::fluid f{o.gamma, o.theta};
  validate_force_inputs(g, f, o.volume);
  const evaluation e = evaluate(law, rupture, g, f, o.volume);
  const bool bridge = o.gap <= e.rupture_distance;
  const std::string why = cli::outside_validity(entry.validity_numbers, g, f, o.volume);
  if (!why.empty())
    cli::warn(fmt::format("{} is outside the stated validity of law '{}' ({}): the force is extrapolated", why,
                          law.name, entry.validity));

  cli::json inputs = {{"r1_m", o.r1},
                      {"r2_m", wall ? cli::json(nullptr) : cli::json(o.r2)},  // null for a wall: same keys
                      {"wall", wall},
                      {"gap_m", o.gap},
                      {"volume_m3", o.volume},
                      {"gamma_N_per_m", o.gamma},
                      {"theta_rad", o.theta},
                      {"theta_deg", o.theta / capillary::constants<double>::deg}};
  const cli::json j = {{"law", law.name},
                       {"force_N", e.force},
                       {"rupture_distance_m", e.rupture_distance},
                       {"bridge", bridge},
                       {"force_with_rupture_N", bridge ? e.force : 0.0},
                       {"within_validity", why.empty()},
                       {"rupture", rupture.name},
                       {"parameters", law.parameters},
                       {"inputs", inputs}};
  cli::print_json(j);
  return 0;
}

cli::run_callback setup(CLI::App& sub) {
  auto o = std::make_shared<force_options>();
  std::string law_names, rupture_names;
  for (const cli::law_entry& l : cli::law_table()) law_names += (law_names.empty() ? "" : ", ") + l.name;
  for (const cli::rupture_entry& r : cli::rupture_table())
    rupture_names += (rupture_names.empty() ? "" : ", ") + r.name;

  sub.footer(
      "force_N is the law's attractive force as if the bridge exists; bridge is true when\n"
      "gap <= rupture_distance_m, and force_with_rupture_N is then force_N, else 0.\n"
      "within_validity: the inputs are inside the law's stated validity (`capillary laws`); outside\n"
      "it a warning is given on stderr. CSV mode: header r1,r2,gap,volume,gamma,theta_deg (SI,\n"
      "theta_deg in degrees; r2 empty or inf for a wall); the same CSV is written to stdout with\n"
      "force_N,rupture_distance_m,bridge,force_with_rupture_N,within_validity,law,rupture appended.\n"
      "Example: capillary force --law toroidal --r1 1mm --r2 1mm --gap 10um --volume 5nL \\\n"
      "         --gamma 72mN/m --theta 20deg");
  sub.add_option("--law", o->law, "Force law: " + law_names + " (see `capillary laws`)")->required();
  o->r1_opt = cli::add_quantity(sub, "--r1", o->r1, quantity_kind::length, "Radius of sphere 1");
  o->r2_opt = cli::add_quantity(sub, "--r2", o->r2, quantity_kind::length, "Radius of sphere 2 (inf: a wall)");
  o->wall_opt = sub.add_flag("--wall", o->wall, "Sphere 1 against a flat wall instead of sphere 2");
  o->gap_opt = cli::add_quantity(sub, "--gap", o->gap, quantity_kind::length, "Surface-to-surface gap h >= 0");
  o->volume_opt = cli::add_quantity(sub, "--volume", o->volume, quantity_kind::volume, "Liquid-bridge volume V");
  o->gamma_opt =
      cli::add_quantity(sub, "--gamma", o->gamma, quantity_kind::surface_tension, "Surface tension (water: 72mN/m)");
  o->theta_opt = cli::add_quantity(sub, "--theta", o->theta, quantity_kind::angle, "Contact angle, [0, 90) deg");
  o->lambda_opt = cli::add_quantity(sub, "--lambda", o->lambda, quantity_kind::number,
                                    "Minimum-gap coefficient of Eq. 4 (laws with a lambda; default: the law's)");
  o->wall_reading_opt = sub.add_option("--wall-reading", o->wall_reading,
                                       "Particle-wall reading of Eq. 3 (laws with one; default: the law's)")
                            ->check(CLI::IsMember({"harmonic", "printed"}));
  o->rupture_opt = sub.add_option("--rupture", o->rupture,
                                  "Rupture criterion: " + rupture_names + " (default: the law's)");
  CLI::Option* csv = o->csv_opt = sub.add_option("--csv", o->csv, "Evaluate every row of a CSV file ('-': stdin)");
  csv->excludes(o->r1_opt)->excludes(o->r2_opt)->excludes(o->wall_opt)->excludes(o->gap_opt);
  csv->excludes(o->volume_opt)->excludes(o->gamma_opt)->excludes(o->theta_opt);
  o->wall_opt->excludes(o->r2_opt);

  return [o]() -> int {
    const cli::law_entry& entry = cli::find_law(o->law);
    cli::law_options lo;
    if (o->lambda_opt->count()) lo.lambda = o->lambda;
    if (o->wall_reading_opt->count()) lo.wall = cli::wall_reading_from(o->wall_reading);
    const cli::configured_law law = entry.configure(lo);
    const cli::rupture_entry& rupture = cli::find_rupture(o->rupture.empty() ? entry.default_rupture : o->rupture);
    return o->csv_opt->count() == 0 ? run_single(*o, entry, law, rupture) : run_csv(*o, entry, law, rupture);
  };
}

const cli::register_command reg{"force", "Capillary force of one liquid bridge (or of every row of a CSV)", setup};

}  // namespace cli_force
