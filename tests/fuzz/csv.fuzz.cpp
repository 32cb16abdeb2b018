// SPDX-License-Identifier: MIT
// libFuzzer harness: the two CSV readers of user files on arbitrary text, every input fed to
// both.
// - The CLI's batch reader (examples/cli/csv.hpp, `force --csv` / `meniscus --csv`), with the
//   columns of `force --csv` and a row function that parses and validates them as that
//   command does (quantity_parse.hpp, capillary::validate). It must return the output or
//   throw bad_input (the CLI's exit code 2), never crash or throw anything else; an accepted
//   input gives one output line per non-blank input line.
// - The particle-frame reader (capillary/dem/io/particles.hpp, read_particles_csv). It must
//   return a frame whose arrays have one length, or throw io_error.
#include "csv.hpp"

#include <capillary/constants.hpp>
#include <capillary/dem/io/particles.hpp>
#include <capillary/errors.hpp>
#include <capillary/units.hpp>
#include <capillary/validate.hpp>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <sstream>
#include <string>

namespace cli = capillary_cli;
using cli::quantity_kind;
using policy = capillary::raw<double>;

namespace {

std::size_t non_blank_lines(const std::string& text) {
  std::istringstream is(text);
  std::size_t n = 0;
  for (std::string line; std::getline(is, line);) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (!cli::trim(line).empty()) ++n;
  }
  return n;
}

void batch(const std::string& text) {
  const std::vector<std::string> columns{"r1", "r2", "gap", "volume", "gamma"};
  std::istringstream in(text);
  std::string out;
  try {
    out = cli::read_csv_batch(in, "input", columns, {"theta_deg"}, "sum", [](const cli::csv_row& c) {
      const double r1 = cli::parse_quantity(c[0], quantity_kind::length, "r1");
      const double r2 = cli::parse_quantity(c[1], quantity_kind::length, "r2");
      const double gap = cli::parse_quantity(c[2], quantity_kind::length, "gap");
      const double V = cli::parse_quantity(c[3], quantity_kind::volume, "volume");
      const double gamma = cli::parse_quantity(c[4], quantity_kind::surface_tension, "gamma");
      const double theta = c[5].empty() ? 0.0
                                        : cli::parse_quantity(c[5], quantity_kind::angle, "theta_deg",
                                                              capillary::constants<double>::deg);
      const auto g = capillary::pair_geometry<policy>::spheres(r1, r2, gap);
      capillary::validate(g, capillary::fluid<policy>{gamma, theta}, V);
      return cli::exact_text(r1 + r2 + gap + V + gamma + theta);
    });
  } catch (const cli::bad_input&) {
    return;
  }
  if (std::size_t(std::count(out.begin(), out.end(), '\n')) != non_blank_lines(text)) std::abort();
}

void particles(const std::string& text) {
  std::istringstream in(text);
  capillary::dem::io::particle_frame f;
  try {
    f = capillary::dem::io::read_particles_csv(in);
  } catch (const capillary::dem::io::io_error&) {
    return;
  }
  const std::size_t n = f.size();
  for (const auto* v : {&f.y, &f.z, &f.r, &f.vx, &f.vy, &f.vz})
    if (v->size() != n) std::abort();
  if (f.tag.size() != n) std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  batch(text);
  particles(text);
  return 0;
}
