// SPDX-License-Identifier: MIT
/// \file
/// \brief Reader of the LAMMPS data files (atom_style sphere, as written by write_data) that
///        `capillary bench-dem --bed` runs on: the Atoms and Velocities sections.
///
/// Atoms lines: `id type diameter density x y z [ix iy iz]`; Velocities lines:
/// `id vx vy vz wx wy wz`. Every other section (Masses, ...) and the header are skipped.
/// Standard library only (the fuzz harness tests/fuzz/lammps_data.fuzz.cpp builds on it alone).
#pragma once

#include "bad_input.hpp"

#include <cctype>
#include <cmath>
#include <cstddef>
#include <sstream>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

namespace capillary_cli {

/// One sphere of a LAMMPS data file (SI units as the file gives them).
struct lammps_bead {
  double d = 0, rho = 0, x = 0, y = 0, z = 0, v[3] = {0, 0, 0}, om[3] = {0, 0, 0};
};

/// Parses the text of a data file; `source` names it in messages. Throws bad_input for a
/// malformed Atoms or Velocities line, a diameter or density that is not positive and finite,
/// a non-finite coordinate or velocity, velocities for an unknown atom id, a repeated atom id,
/// or a file without atoms.
inline std::vector<lammps_bead> parse_lammps_data(std::string_view text, const std::string& source) {
  std::istringstream in{std::string(text)};
  std::string line;
  std::vector<lammps_bead> beads;
  std::unordered_map<long, std::size_t> by_id;
  enum { header, atoms, velocities, other } section = header;
  std::size_t line_no = 0;
  const auto bad = [&](const std::string& what) {
    fail(what + " (" + source + " line " + std::to_string(line_no) + ")");
  };
  while (std::getline(in, line)) {
    ++line_no;
    const auto first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos) continue;
    if (line.compare(first, 5, "Atoms") == 0) { section = atoms; continue; }
    if (line.compare(first, 10, "Velocities") == 0) { section = velocities; continue; }
    if (std::isalpha(static_cast<unsigned char>(line[first])) && section != header) { section = other; continue; }
    std::istringstream ls(line);
    if (section == atoms) {
      long id = 0, type = 0;
      lammps_bead b;
      if (!(ls >> id >> type >> b.d >> b.rho >> b.x >> b.y >> b.z))
        bad("bad Atoms line '" + line + "': expected id type diameter density x y z");
      if (!(std::isfinite(b.d) && b.d > 0)) bad("invalid diameter = " + std::to_string(b.d) + ": valid range (0, inf)");
      if (!(std::isfinite(b.rho) && b.rho > 0))
        bad("invalid density = " + std::to_string(b.rho) + ": valid range (0, inf)");
      if (!(std::isfinite(b.x) && std::isfinite(b.y) && std::isfinite(b.z))) bad("a non-finite position");
      if (!by_id.emplace(id, beads.size()).second) bad("atom id " + std::to_string(id) + " given twice");
      beads.push_back(b);
    } else if (section == velocities) {
      long id = 0;
      double v[6];
      if (!(ls >> id >> v[0] >> v[1] >> v[2] >> v[3] >> v[4] >> v[5]))
        bad("bad Velocities line '" + line + "': expected id vx vy vz wx wy wz");
      const auto it = by_id.find(id);
      if (it == by_id.end()) bad("Velocities for an unknown atom id " + std::to_string(id));
      for (int k = 0; k < 6; ++k)
        if (!std::isfinite(v[k])) bad("a non-finite velocity");
      for (int k = 0; k < 3; ++k) {
        beads[it->second].v[k] = v[k];
        beads[it->second].om[k] = v[3 + k];
      }
    }
  }
  if (beads.empty()) fail("no atoms in " + source);
  return beads;
}

}  // namespace capillary_cli
