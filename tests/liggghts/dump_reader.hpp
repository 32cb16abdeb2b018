// SPDX-License-Identifier: MIT
/// \file
/// \brief Reader for LIGGGHTS/LAMMPS `dump custom` text files (the test checker's input).
#pragma once

#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace liggghts_test {

/// One dumped step: per-atom rows keyed by atom id, each a column-name -> value map.
struct frame {
  long step = 0;
  std::map<long, std::map<std::string, double>> atoms;

  double at(long id, const std::string& column) const {
    const auto a = atoms.find(id);
    if (a == atoms.end()) throw std::runtime_error("step " + std::to_string(step) + ": no atom " + std::to_string(id));
    const auto c = a->second.find(column);
    if (c == a->second.end()) throw std::runtime_error("dump has no column " + column);
    return c->second;
  }
};

/// Every frame of a dump file, in file order.
inline std::vector<frame> read_dump(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open dump file " + path);
  std::vector<frame> frames;
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("ITEM: TIMESTEP", 0) != 0) continue;
    frame f;
    std::getline(in, line);
    f.step = std::stol(line);
    std::getline(in, line);  // ITEM: NUMBER OF ATOMS
    std::getline(in, line);
    const long n = std::stol(line);
    std::getline(in, line);  // ITEM: BOX BOUNDS
    for (int k = 0; k < 3; ++k) std::getline(in, line);
    std::getline(in, line);  // ITEM: ATOMS id ...
    std::istringstream header(line.substr(std::string("ITEM: ATOMS").size()));
    std::vector<std::string> columns;
    for (std::string c; header >> c;) columns.push_back(c);
    for (long a = 0; a < n; ++a) {
      std::getline(in, line);
      std::istringstream row(line);
      std::map<std::string, double> values;
      for (const std::string& c : columns) {
        double v = 0;
        if (!(row >> v)) throw std::runtime_error("short row in " + path + " at step " + std::to_string(f.step));
        values[c] = v;
      }
      f.atoms[long(values.at("id"))] = values;
    }
    frames.push_back(std::move(f));
  }
  if (frames.empty()) throw std::runtime_error("no frames in " + path);
  return frames;
}

}  // namespace liggghts_test
