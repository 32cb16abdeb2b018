// SPDX-License-Identifier: MIT
/// \file
/// \brief `capillary meniscus`: the exact Young-Laplace pendular bridge (capillary::meniscus,
///        GSL) for one geometry (JSON), or for every row of a CSV.
#include "command.hpp"
#include "csv.hpp"
#include "meniscus_input.hpp"
#include "quantity_option.hpp"

#include <capillary/constants.hpp>
#include <capillary/errors.hpp>
#include <capillary/meniscus/solver.hpp>

#include <fmt/format.h>

#include <cmath>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

namespace cli_meniscus {  // named, not anonymous: the CLI files are compiled as one unit (CMakeLists.txt)

namespace cli = capillary_cli;
using cli::trim;
namespace m = capillary::meniscus;
using cli::quantity_kind;

struct meniscus_options {
  double r1 = 0, r2 = 0, gap = 0, volume = 0, gamma = 0, theta = 0, theta2 = 0;
  bool wall = false, no_rupture = false;
  std::string profile, csv;
  CLI::Option *r1_opt = nullptr, *r2_opt = nullptr, *wall_opt = nullptr, *gap_opt = nullptr, *volume_opt = nullptr,
              *gamma_opt = nullptr, *theta_opt = nullptr, *theta2_opt = nullptr, *csv_opt = nullptr;
};

/// The library's input checks, as the CLI's one-line bad-input error (exit 2).
void check_input(const m::bridge_input& in) { cli::check_meniscus_input(in); }

struct outcome {
  m::bridge b;
  double rupture = NAN;
  m::status rupture_state = m::status::success;
};

outcome evaluate(m::young_laplace_solver& solver, const m::bridge_input& in, bool rupture) {
  outcome o;
  o.b = m::solve(solver, in);
  if (rupture) o.rupture = m::rupture_distance(solver, in, &o.rupture_state);
  return o;
}

cli::json number_or_null(double v) { return std::isfinite(v) ? cli::json(v) : cli::json(nullptr); }

std::string cell(double v) { return std::isfinite(v) ? fmt::format("{}", v) : std::string(); }

/// Free text as one CSV cell of the unquoted format: commas become semicolons.
std::string csv_text(std::string s) {
  for (char& c : s)
    if (c == ',' || c == '\n' || c == '\r') c = ';';
  return s;
}

std::string rupture_status(const meniscus_options& o, const outcome& e) {
  return o.no_rupture ? "not computed" : m::to_string(e.rupture_state);
}

void write_profile(const std::string& file, const m::bridge& b) {
  std::ofstream os(file);
  if (!os) cli::fail("invalid profile = '" + file + "': cannot open the file for writing");
  os << "s_m,r_m,z_m,alpha_rad\n";
  for (const m::profile_point& q : b.profile)
    os << fmt::format("{},{},{},{}\n", q.s, q.r, q.z, q.alpha);
}

/// Solver options of both modes: the volume also by quadrature (volume_quadrature_m3).
m::options cross_checked() {
  m::options opt;
  opt.cross_check = true;
  return opt;
}

int run_csv(const meniscus_options& o) {
  const std::vector<std::string> columns{"r1", "r2", "gap", "volume", "gamma", "theta_deg"};
  m::young_laplace_solver solver(cross_checked());  // as single mode: volume_quadrature_m3 too
  const double deg = capillary::constants<double>::deg;
  return cli::run_csv_batch(
      o.csv, columns, {"theta2_deg"},
      "force_N,force_contact_line_N,pressure_Pa,rupture_distance_m,half_filling_angle_1_rad,neck_radius_m,"
      "volume_m3,status,rupture_status,half_filling_angle_2_rad,contact_radius_1_m,contact_radius_2_m,"
      "volume_quadrature_m3,profile_integrations,message",
      [&](const cli::csv_row& c) {
        m::bridge_input b;
        b.r1 = cli::parse_quantity(c[0], quantity_kind::length, "r1");
        const std::string r2_text = trim(c[1]);
        b.wall = r2_text.empty() || r2_text == "inf" || r2_text == "+inf" || r2_text == "Inf";
        b.r2 = b.wall ? b.r1 : cli::parse_quantity(r2_text, quantity_kind::length, "r2");
        b.gap = cli::parse_quantity(c[2], quantity_kind::length, "gap");
        b.volume = cli::parse_quantity(c[3], quantity_kind::volume, "volume");
        b.surface_tension = cli::parse_quantity(c[4], quantity_kind::surface_tension, "gamma");
        b.theta1 = cli::parse_quantity(c[5], quantity_kind::angle, "theta_deg", deg);
        b.theta2 = trim(c[6]).empty() ? b.theta1 : cli::parse_quantity(c[6], quantity_kind::angle, "theta2_deg", deg);
        check_input(b);
        const outcome e = evaluate(solver, b, !o.no_rupture);
        return cell(e.b.force) + "," + cell(e.b.force_contact_line) + "," + cell(e.b.pressure) + "," +
               cell(e.rupture) + "," + cell(e.b.half_filling_angle1) + "," + cell(e.b.neck_radius) + "," +
               cell(e.b.volume) + "," + m::to_string(e.b.state) + "," + rupture_status(o, e) + "," +
               cell(e.b.half_filling_angle2) + "," + cell(e.b.contact_radius1) + "," + cell(e.b.contact_radius2) +
               "," + cell(e.b.volume_quadrature) + "," + std::to_string(e.b.integrations) + "," +
               csv_text(e.b.message);
      });
}

int run_single(const meniscus_options& o) {
  const std::pair<const char*, CLI::Option*> required[] = {{"--r1", o.r1_opt},       {"--gap", o.gap_opt},
                                                            {"--volume", o.volume_opt}, {"--gamma", o.gamma_opt},
                                                            {"--theta", o.theta_opt}};
  for (const auto& [flag, opt] : required)
    if (opt->count() == 0) cli::fail(std::string(flag) + " is required (or give --csv FILE)");
  const bool has_r2 = o.r2_opt->count() > 0;
  if (!has_r2 && !o.wall) cli::fail("give --r2 RADIUS (sphere-sphere) or --wall (sphere-plate)");
  m::bridge_input in;
  in.r1 = o.r1;
  in.wall = o.wall || (has_r2 && std::isinf(o.r2) && o.r2 > 0);
  in.r2 = in.wall ? o.r1 : o.r2;
  in.gap = o.gap;
  in.volume = o.volume;
  in.surface_tension = o.gamma;
  in.theta1 = o.theta;
  in.theta2 = o.theta2_opt->count() ? o.theta2 : o.theta;
  check_input(in);
  m::young_laplace_solver solver(cross_checked());
  const outcome e = evaluate(solver, in, !o.no_rupture);
  if (!o.profile.empty() && e.b.state == m::status::success) write_profile(o.profile, e.b);
  const double deg = capillary::constants<double>::deg;
  const cli::json inputs = {{"r1_m", in.r1},
                            {"r2_m", in.wall ? cli::json(nullptr) : cli::json(in.r2)},  // null for a plate: same keys
                            {"wall", in.wall},
                            {"gap_m", in.gap},
                            {"volume_m3", in.volume},
                            {"gamma_N_per_m", in.surface_tension},
                            {"theta_rad", in.theta1},
                            {"theta_deg", in.theta1 / deg},
                            {"theta2_rad", in.theta2},
                            {"theta2_deg", in.theta2 / deg}};
  cli::json j = {{"status", m::to_string(e.b.state)},
                 {"message", e.b.message.empty() ? cli::json(nullptr) : cli::json(e.b.message)}};
  j.update(cli::json{{"force_N", number_or_null(e.b.force)},
                     {"force_contact_line_N", number_or_null(e.b.force_contact_line)},
                     {"pressure_Pa", number_or_null(e.b.pressure)},
                     {"rupture_distance_m", number_or_null(e.rupture)},
                     {"rupture_status", rupture_status(o, e)},
                     {"half_filling_angle_1_rad", number_or_null(e.b.half_filling_angle1)},
                     {"half_filling_angle_2_rad", number_or_null(e.b.half_filling_angle2)},
                     {"neck_radius_m", number_or_null(e.b.neck_radius)},
                     {"contact_radius_1_m", number_or_null(e.b.contact_radius1)},
                     {"contact_radius_2_m", number_or_null(e.b.contact_radius2)},
                     {"volume_m3", number_or_null(e.b.volume)},
                     {"volume_quadrature_m3", number_or_null(e.b.volume_quadrature)},
                     {"profile_integrations", e.b.integrations},
                     {"inputs", inputs}});
  // null without --profile, or when there is no profile to write (no success)
  j["profile_csv"] = !o.profile.empty() && e.b.state == m::status::success ? cli::json(o.profile) : cli::json(nullptr);
  cli::print_json(j);
  return 0;
}

cli::run_callback setup(CLI::App& sub) {
  auto o = std::make_shared<meniscus_options>();
  sub.footer(
      "Exact axisymmetric Young-Laplace bridge (gravity neglected) on the stable branch; see\n"
      "docs/meniscus.md. status: success, no_solution (gap beyond rupture, or volume too large\n"
      "for a pendular bridge), no_convergence, invalid_input; numbers are null unless success.\n"
      "force_N is evaluated at the neck, force_contact_line_N at the contact line on sphere 1.\n"
      "CSV mode: header r1,r2,gap,volume,gamma,theta_deg[,theta2_deg] (SI, angles in degrees; r2\n"
      "empty or inf for a plate); the CSV is echoed with the JSON's result fields appended:\n"
      "force_N,force_contact_line_N,pressure_Pa,rupture_distance_m,half_filling_angle_1_rad,\n"
      "neck_radius_m,volume_m3,status,rupture_status,half_filling_angle_2_rad,contact_radius_1_m,\n"
      "contact_radius_2_m,volume_quadrature_m3,profile_integrations,message (empty cell: null).\n"
      "Example: capillary meniscus --r1 1mm --r2 1mm --gap 10um --volume 5nL --theta 20deg --gamma 72mN/m");
  o->r1_opt = cli::add_quantity(sub, "--r1", o->r1, quantity_kind::length, "Radius of sphere 1");
  o->r2_opt = cli::add_quantity(sub, "--r2", o->r2, quantity_kind::length, "Radius of sphere 2 (inf: a plate)");
  o->wall_opt = sub.add_flag("--wall", o->wall, "Sphere 1 against a flat plate instead of sphere 2");
  o->gap_opt = cli::add_quantity(sub, "--gap", o->gap, quantity_kind::length, "Surface-to-surface gap h >= 0");
  o->volume_opt = cli::add_quantity(sub, "--volume", o->volume, quantity_kind::volume, "Liquid volume V > 0");
  o->gamma_opt = cli::add_quantity(sub, "--gamma", o->gamma, quantity_kind::surface_tension, "Surface tension");
  o->theta_opt = cli::add_quantity(sub, "--theta", o->theta, quantity_kind::angle, "Contact angle on sphere 1");
  o->theta2_opt = cli::add_quantity(sub, "--theta2", o->theta2, quantity_kind::angle,
                                    "Contact angle on sphere 2 / the plate (default: --theta)");
  sub.add_option("--profile", o->profile, "Write the meridian profile (s,r,z,alpha; SI) to this CSV file");
  sub.add_flag("--no-rupture", o->no_rupture, "Skip the rupture distance (it costs many solves)");
  CLI::Option* csv = o->csv_opt = sub.add_option("--csv", o->csv, "Solve every row of a CSV file ('-': stdin)");
  csv->excludes(o->r1_opt)->excludes(o->r2_opt)->excludes(o->wall_opt)->excludes(o->gap_opt);
  csv->excludes(o->volume_opt)->excludes(o->gamma_opt)->excludes(o->theta_opt)->excludes(o->theta2_opt);
  o->wall_opt->excludes(o->r2_opt);
  return [o]() -> int { return o->csv_opt->count() == 0 ? run_single(*o) : run_csv(*o); };
}

const cli::register_command reg{"meniscus", "Exact Young-Laplace liquid bridge (GSL): force, pressure, rupture",
                                setup};

}  // namespace cli_meniscus
