// SPDX-License-Identifier: MIT
/// \file
/// \brief Particle frames on disk: CSV (exact round trip) and legacy VTK POLYDATA (ParaView).
///
/// A frame is a plain copy of the particle arrays (SI units), independent of the DEM engine:
/// positions, radii, velocities and an integer tag per particle (the hollow-cylinder scenario
/// uses 0 = deposit, 1 = stuck to the cylinder wall). Standard library only.
///
/// CSV: one header line
///     `id,x_m,y_m,z_m,r_m,vx_m_per_s,vy_m_per_s,vz_m_per_s,tag`
/// then one row per particle, numbers printed with 17 significant digits so that reading the
/// file back gives the same doubles. Lines starting with `#` are comments (the writer puts the
/// step and time there).
///
/// VTK: legacy format version 3.0, ASCII, `DATASET POLYDATA` with `POINTS n double`, one vertex
/// cell per point (so ParaView draws them without a filter), and point data `radius` (scalar),
/// `tag` (int scalar) and `velocity` (vector). In ParaView: Glyph filter, glyph type Sphere,
/// scale array `radius`, scale factor 2 (the glyph's default diameter is 1).
#pragma once

#include <capillary/require_cxx17.hpp>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <istream>
#include <ostream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace capillary::dem::io {

/// Thrown for unreadable or malformed files.
class io_error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// One frame of particles (SI units).
struct particle_frame {
  std::uint64_t step = 0;
  double time = 0;  ///< simulated time [s]
  std::vector<double> x, y, z, r, vx, vy, vz;
  std::vector<int> tag;

  std::size_t size() const noexcept { return x.size(); }
  void resize(std::size_t n) {
    for (auto* v : {&x, &y, &z, &r, &vx, &vy, &vz}) v->assign(n, 0.0);
    tag.assign(n, 0);
  }
  /// Throws io_error unless every array has size().
  void check() const {
    const std::size_t n = x.size();
    for (const auto* v : {&y, &z, &r, &vx, &vy, &vz})
      if (v->size() != n) throw io_error("particle_frame: arrays of different lengths");
    if (tag.size() != n) throw io_error("particle_frame: tag array has a different length");
  }
};

namespace detail {
inline std::string g17(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}
}  // namespace detail

inline constexpr const char* particles_csv_header = "id,x_m,y_m,z_m,r_m,vx_m_per_s,vy_m_per_s,vz_m_per_s,tag";

/// Writes the frame as CSV (see the file comment).
inline void write_particles_csv(std::ostream& os, const particle_frame& f) {
  f.check();
  os << "# capillary particles, step " << f.step << ", time " << detail::g17(f.time) << " s\n";
  os << particles_csv_header << '\n';
  for (std::size_t i = 0; i < f.size(); ++i) {
    os << i << ',' << detail::g17(f.x[i]) << ',' << detail::g17(f.y[i]) << ',' << detail::g17(f.z[i]) << ','
       << detail::g17(f.r[i]) << ',' << detail::g17(f.vx[i]) << ',' << detail::g17(f.vy[i]) << ','
       << detail::g17(f.vz[i]) << ',' << f.tag[i] << '\n';
  }
  if (!os) throw io_error("write_particles_csv: write failed");
}

/// Reads a CSV written by write_particles_csv (step/time from the comment line when present).
inline particle_frame read_particles_csv(std::istream& is) {
  particle_frame f;
  std::string line;
  bool header = false;
  std::size_t lineno = 0;
  while (std::getline(is, line)) {
    ++lineno;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    if (line[0] == '#') {
      unsigned long long st = 0;
      double t = 0;
      if (std::sscanf(line.c_str(), "# capillary particles, step %llu, time %lf", &st, &t) == 2) {
        f.step = st;
        f.time = t;
      }
      continue;
    }
    if (!header) {
      if (line != particles_csv_header)
        throw io_error("read_particles_csv: line " + std::to_string(lineno) + ": expected the header '" +
                       particles_csv_header + "'");
      header = true;
      continue;
    }
    std::istringstream ls(line);
    std::string cell;
    double v[8];
    int tag = 0;
    for (int k = 0; k < 9; ++k) {
      if (!std::getline(ls, cell, ','))
        throw io_error("read_particles_csv: line " + std::to_string(lineno) + ": expected 9 columns");
      char* end = nullptr;
      if (k < 8) {
        v[k] = std::strtod(cell.c_str(), &end);
      } else {
        tag = int(std::strtol(cell.c_str(), &end, 10));
      }
      if (end == cell.c_str())
        throw io_error("read_particles_csv: line " + std::to_string(lineno) + ": bad number '" + cell + "'");
    }
    f.x.push_back(v[1]);
    f.y.push_back(v[2]);
    f.z.push_back(v[3]);
    f.r.push_back(v[4]);
    f.vx.push_back(v[5]);
    f.vy.push_back(v[6]);
    f.vz.push_back(v[7]);
    f.tag.push_back(tag);
  }
  if (!header) throw io_error("read_particles_csv: no header line");
  return f;
}

/// Writes the frame as legacy VTK POLYDATA (see the file comment).
inline void write_particles_vtk(std::ostream& os, const particle_frame& f, const std::string& title = "capillary particles") {
  f.check();
  const std::size_t n = f.size();
  std::string t = title + ", step " + std::to_string(f.step) + ", time " + detail::g17(f.time) + " s";
  for (char& c : t)
    if (c == '\n' || c == '\r') c = ' ';
  if (t.size() > 255) t.resize(255);  // the legacy format limits the title line to 256 chars
  os << "# vtk DataFile Version 3.0\n" << t << "\nASCII\nDATASET POLYDATA\n";
  os << "POINTS " << n << " double\n";
  for (std::size_t i = 0; i < n; ++i)
    os << detail::g17(f.x[i]) << ' ' << detail::g17(f.y[i]) << ' ' << detail::g17(f.z[i]) << '\n';
  os << "VERTICES " << n << ' ' << 2 * n << '\n';
  for (std::size_t i = 0; i < n; ++i) os << "1 " << i << '\n';
  os << "POINT_DATA " << n << '\n';
  os << "SCALARS radius double 1\nLOOKUP_TABLE default\n";
  for (std::size_t i = 0; i < n; ++i) os << detail::g17(f.r[i]) << '\n';
  os << "SCALARS tag int 1\nLOOKUP_TABLE default\n";
  for (std::size_t i = 0; i < n; ++i) os << f.tag[i] << '\n';
  os << "VECTORS velocity double\n";
  for (std::size_t i = 0; i < n; ++i)
    os << detail::g17(f.vx[i]) << ' ' << detail::g17(f.vy[i]) << ' ' << detail::g17(f.vz[i]) << '\n';
  if (!os) throw io_error("write_particles_vtk: write failed");
}

/// Writes `content(stream)` to `path` atomically: into `path + ".tmp"`, then rename. A reader
/// never sees a half-written file; a crash leaves the previous file intact.
template <class Writer>
void write_file_atomically(const std::string& path, Writer&& content, bool binary = false) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream os(tmp, binary ? std::ios::binary | std::ios::trunc : std::ios::trunc);
    if (!os) throw io_error("cannot open '" + tmp + "' for writing");
    content(os);
    os.flush();
    if (!os) throw io_error("write to '" + tmp + "' failed");
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    std::remove(tmp.c_str());
    throw io_error("cannot rename '" + tmp + "' to '" + path + "'");
  }
}

}  // namespace capillary::dem::io
