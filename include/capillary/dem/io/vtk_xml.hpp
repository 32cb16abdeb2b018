// SPDX-License-Identifier: MIT
/// \file
/// \brief A run as a ParaView animation: VTK XML PolyData (.vtp) frames of the particles, of
///        the liquid bridges as line cells carrying their force, and of the walls (cylinder and
///        base) as surfaces, listed with their times in a ParaView data collection (.pvd).
///
/// Formats (VTK's "VTK XML formats", version 0.1, ASCII data arrays):
/// - particles: `Points` = centres, one vertex cell each (`Verts`), point data `radius` [m],
///   `tag` (int), `velocity` [m/s] (in ParaView: Glyph, Sphere, scale array radius, factor 2);
/// - bridges: `Points` = the particle centres, then one wall point per particle-wall bridge;
///   one line cell per bridge (centre to centre, or centre to the nearest wall point), cell
///   data `force_N` (attractive), `volume_m3`, `gap_m`, `wall` (0 pair, 1 particle-wall);
/// - walls: the floor as a disc of the base radius (a 64-gon) and each active cylinder as a
///   tube of 64 quads over its current z range, cell data `wall` (its index);
/// - the collection: `<Collection>` of `<DataSet timestep= part= file=/>`, part 0 particles,
///   1 bridges, 2 walls, file names relative to the .pvd; ParaView opens it as one
///   multiblock source with a time axis. (ParaView's PVD reader reads XML files only, not the
///   legacy .vtk of particles.hpp; hence this writer. VTK itself would be the usual writer,
///   but libvtk is far too heavy a dependency for a header-only library.)
/// Numbers are written with 17 significant digits (exact round trip). Standard library only.
#pragma once

#include <capillary/constants.hpp>
#include <capillary/dem/bridge_list.hpp>
#include <capillary/dem/io/particles.hpp>
#include <capillary/dem/walls.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <initializer_list>
#include <istream>
#include <ostream>
#include <regex>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace capillary::dem::io {

/// One liquid bridge as a line cell (dem::bridge_info, without the engine's types).
struct bridge_cell {
  std::uint32_t i = 0;     ///< particle (an index of the frame)
  std::uint32_t j = 0;     ///< other particle, or the wall's index when `wall`
  bool wall = false;
  double volume = 0, gap = 0, force = 0;
  double contact[3] = {0, 0, 0};  ///< wall point (wall bridges)
};

/// The bridges of a system (dem::bridge_list()) as bridge cells.
template <class System>
std::vector<bridge_cell> bridge_cells_of(const System& sys) {
  std::vector<bridge_cell> out;
  for (const auto& b : capillary::dem::bridge_list(sys)) {
    bridge_cell c;
    c.i = b.i;
    c.j = b.j;
    c.wall = b.wall;
    c.volume = b.volume;
    c.gap = b.gap;
    c.force = b.force;
    for (int d = 0; d < 3; ++d) c.contact[d] = b.contact[d];
    out.push_back(c);
  }
  return out;
}

namespace detail {

inline void vtp_header(std::ostream& os) {
  os << "<?xml version=\"1.0\"?>\n"
        "<VTKFile type=\"PolyData\" version=\"0.1\" byte_order=\"LittleEndian\">\n<PolyData>\n";
}
inline void vtp_footer(std::ostream& os) { os << "</PolyData>\n</VTKFile>\n"; }

/// <DataArray> of doubles (components per tuple) in ASCII.
inline void data_array(std::ostream& os, const char* name, int components, const std::vector<double>& v) {
  os << "<DataArray type=\"Float64\"" << (name[0] ? std::string(" Name=\"") + name + "\"" : std::string())
     << " NumberOfComponents=\"" << components << "\" format=\"ascii\">\n";
  for (std::size_t k = 0; k < v.size(); ++k) os << g17(v[k]) << ((k + 1) % std::size_t(components) ? ' ' : '\n');
  os << "</DataArray>\n";
}
template <class Int>
void int_array(std::ostream& os, const char* name, const char* type, const std::vector<Int>& v) {
  os << "<DataArray type=\"" << type << "\" Name=\"" << name << "\" format=\"ascii\">\n";
  for (std::size_t k = 0; k < v.size(); ++k) os << v[k] << ((k + 1) % 12 && k + 1 < v.size() ? ' ' : '\n');
  os << "</DataArray>\n";
}
/// A cell block (<Verts>, <Lines>, <Polys>): connectivity and offsets.
inline void cells(std::ostream& os, const char* block, const std::vector<std::int64_t>& conn,
                  const std::vector<std::int64_t>& offsets) {
  os << '<' << block << ">\n";
  int_array(os, "connectivity", "Int64", conn);
  int_array(os, "offsets", "Int64", offsets);
  os << "</" << block << ">\n";
}
inline std::string xml_escape(const std::string& s) {
  std::string o;
  for (char c : s) {
    if (c == '&') o += "&amp;";
    else if (c == '<') o += "&lt;";
    else if (c == '>') o += "&gt;";
    else if (c == '"') o += "&quot;";
    else o += c;
  }
  return o;
}

/// One PolyData file of one piece: the points, `n_cells` cells of `block` ("Verts", "Lines" or
/// "Polys") and the attributes that `data` writes inside <`data_tag` `data_attrs`>.
template <class Data>
void write_piece(std::ostream& os, const char* who, const std::vector<double>& pts, const char* block,
                 std::size_t n_cells, const std::vector<std::int64_t>& conn, const std::vector<std::int64_t>& off,
                 const char* data_tag, const char* data_attrs, Data&& data) {
  vtp_header(os);
  os << "<Piece NumberOfPoints=\"" << pts.size() / 3 << '"';
  for (const char* b : {"Verts", "Lines", "Strips", "Polys"})
    os << " NumberOf" << b << "=\"" << (std::string(b) == block ? n_cells : 0) << '"';
  os << ">\n<" << data_tag << ' ' << data_attrs << ">\n";
  data();
  os << "</" << data_tag << ">\n<Points>\n";
  data_array(os, "", 3, pts);
  os << "</Points>\n";
  cells(os, block, conn, off);
  os << "</Piece>\n";
  vtp_footer(os);
  if (!os) throw io_error(std::string(who) + ": write failed");
}

}  // namespace detail

/// The particles of a frame as .vtp (see the file comment).
inline void write_particles_vtp(std::ostream& os, const particle_frame& f) {
  f.check();
  const std::size_t n = f.size();
  std::vector<double> pts(3 * n), vel(3 * n);
  std::vector<std::int64_t> conn(n), off(n);
  for (std::size_t i = 0; i < n; ++i) {
    pts[3 * i] = f.x[i], pts[3 * i + 1] = f.y[i], pts[3 * i + 2] = f.z[i];
    vel[3 * i] = f.vx[i], vel[3 * i + 1] = f.vy[i], vel[3 * i + 2] = f.vz[i];
    conn[i] = std::int64_t(i);
    off[i] = std::int64_t(i + 1);
  }
  detail::write_piece(os, "write_particles_vtp", pts, "Verts", n, conn, off, "PointData",
                      "Scalars=\"radius\" Vectors=\"velocity\"", [&] {
                        detail::data_array(os, "radius", 1, f.r);
                        detail::int_array(os, "tag", "Int32", f.tag);
                        detail::data_array(os, "velocity", 3, vel);
                      });
}

/// The bridges of a frame as line cells (see the file comment). Throws io_error for a cell
/// naming a particle outside the frame.
inline void write_bridges_vtp(std::ostream& os, const particle_frame& f, const std::vector<bridge_cell>& bridges) {
  f.check();
  const std::size_t n = f.size();
  std::vector<double> pts(3 * n);
  for (std::size_t i = 0; i < n; ++i) pts[3 * i] = f.x[i], pts[3 * i + 1] = f.y[i], pts[3 * i + 2] = f.z[i];
  std::vector<std::int64_t> conn, off;
  std::vector<double> force, volume, gap;
  std::vector<int> wall;
  for (const bridge_cell& b : bridges) {
    if (b.i >= n || (!b.wall && b.j >= n)) throw io_error("write_bridges_vtp: a bridge names a particle outside the frame");
    conn.push_back(b.i);
    if (b.wall) {
      conn.push_back(std::int64_t(pts.size() / 3));
      pts.insert(pts.end(), {b.contact[0], b.contact[1], b.contact[2]});
    } else {
      conn.push_back(b.j);
    }
    off.push_back(std::int64_t(conn.size()));
    force.push_back(b.force);
    volume.push_back(b.volume);
    gap.push_back(b.gap);
    wall.push_back(b.wall ? 1 : 0);
  }
  detail::write_piece(os, "write_bridges_vtp", pts, "Lines", bridges.size(), conn, off, "CellData",
                      "Scalars=\"force_N\"", [&] {
                        detail::data_array(os, "force_N", 1, force);
                        detail::data_array(os, "volume_m3", 1, volume);
                        detail::data_array(os, "gap_m", 1, gap);
                        detail::int_array(os, "wall", "Int32", wall);
                      });
}

/// The walls as surfaces (see the file comment): a plane as a disc of radius `base_radius`
/// around its point, an active cylinder as a tube over [z_bottom, z_top]; inactive walls are
/// left out. `segments` sets the polygon's resolution.
template <class S>
void write_walls_vtp(std::ostream& os, const std::vector<wall<S>>& walls, double base_radius, int segments = 64) {
  const double pi = constants<double>::pi;
  std::vector<double> pts;
  std::vector<std::int64_t> conn, off;
  std::vector<int> index;
  for (std::size_t k = 0; k < walls.size(); ++k) {
    const wall<S>& w = walls[k];
    if (!w.active) continue;
    const std::int64_t first = std::int64_t(pts.size() / 3);
    if (w.kind == wall_kind::plane) {
      // two unit vectors u, v in the plane of normal n: u = a x n / |a x n| with a = x or z, v = n x u
      const double nx = double(w.nx), ny = double(w.ny), nz = double(w.nz);
      const bool flat = std::abs(nz) >= 0.9;
      const double ax = flat ? 1.0 : 0.0, az = flat ? 0.0 : 1.0;
      double ux = -az * ny, uy = az * nx - ax * nz, uz = ax * ny;
      const double lu = std::sqrt(ux * ux + uy * uy + uz * uz);
      ux /= lu, uy /= lu, uz /= lu;
      const double vx = ny * uz - nz * uy, vy = nz * ux - nx * uz, vz = nx * uy - ny * ux;
      for (int s = 0; s < segments; ++s) {
        const double a = 2 * pi * s / segments, c = base_radius * std::cos(a), d = base_radius * std::sin(a);
        pts.insert(pts.end(), {double(w.px) + c * ux + d * vx, double(w.py) + c * uy + d * vy, double(w.pz) + c * uz + d * vz});
        conn.push_back(first + s);
      }
      off.push_back(std::int64_t(conn.size()));
      index.push_back(int(k));
    } else {
      for (int s = 0; s < segments; ++s) {
        const double a = 2 * pi * s / segments;
        const double x = double(w.px) + double(w.radius) * std::cos(a), y = double(w.py) + double(w.radius) * std::sin(a);
        pts.insert(pts.end(), {x, y, double(w.z_bottom), x, y, double(w.z_top)});
      }
      for (int s = 0; s < segments; ++s) {
        const std::int64_t a = first + 2 * s, b = first + 2 * ((s + 1) % segments);
        conn.insert(conn.end(), {a, b, b + 1, a + 1});
        off.push_back(std::int64_t(conn.size()));
        index.push_back(int(k));
      }
    }
  }
  detail::write_piece(os, "write_walls_vtp", pts, "Polys", off.size(), conn, off, "CellData", "Scalars=\"wall\"",
                      [&] { detail::int_array(os, "wall", "Int32", index); });
}

/// One data set of a .pvd collection.
struct pvd_entry {
  double time = 0;   ///< simulated time [s]
  int part = 0;      ///< 0 particles, 1 bridges, 2 walls
  std::string file;  ///< relative to the .pvd
};

/// The collection file (entries sorted by time, then part).
inline void write_pvd(std::ostream& os, std::vector<pvd_entry> entries) {
  std::stable_sort(entries.begin(), entries.end(), [](const pvd_entry& a, const pvd_entry& b) {
    return a.time < b.time || (a.time == b.time && a.part < b.part);
  });
  os << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
        "<Collection>\n";
  for (const pvd_entry& e : entries)
    os << "<DataSet timestep=\"" << detail::g17(e.time) << "\" group=\"\" part=\"" << e.part << "\" file=\""
       << detail::xml_escape(e.file) << "\"/>\n";
  os << "</Collection>\n</VTKFile>\n";
  if (!os) throw io_error("write_pvd: write failed");
}

/// The entries of a .pvd written by write_pvd() (an empty list for a missing file), so that a
/// resumed run continues its collection.
inline std::vector<pvd_entry> read_pvd(const std::string& path) {
  std::vector<pvd_entry> out;
  std::ifstream is(path);
  if (!is) return out;
  const std::regex line(R"re(<DataSet timestep="([^"]*)" group="[^"]*" part="([0-9]+)" file="([^"]*)"/>)re");
  std::string s;
  while (std::getline(is, s)) {
    std::smatch m;
    if (!std::regex_search(s, m, line)) continue;
    pvd_entry e;
    e.time = std::strtod(m[1].str().c_str(), nullptr);
    e.part = std::atoi(m[2].str().c_str());
    std::string f = m[3];
    for (const auto& [esc, c] : {std::pair<std::string, std::string>{"&lt;", "<"}, {"&gt;", ">"}, {"&quot;", "\""},
                                 {"&amp;", "&"}})
      for (std::size_t p = f.find(esc); p != std::string::npos; p = f.find(esc, p + c.size())) f.replace(p, esc.size(), c);
    e.file = f;
    out.push_back(e);
  }
  return out;
}

/// `entries` with the data sets of one frame (time, particles/bridges/walls files) added,
/// replacing any entry of the same file or of the same part at the same time.
inline std::vector<pvd_entry> add_frame(std::vector<pvd_entry> entries, double time, const std::string& particles,
                                        const std::string& bridges, const std::string& walls) {
  const pvd_entry added[] = {{time, 0, particles}, {time, 1, bridges}, {time, 2, walls}};
  for (const pvd_entry& a : added)
    entries.erase(std::remove_if(entries.begin(), entries.end(),
                                 [&](const pvd_entry& e) { return e.file == a.file || (e.time == a.time && e.part == a.part); }),
                  entries.end());
  entries.insert(entries.end(), std::begin(added), std::end(added));
  return entries;
}

}  // namespace capillary::dem::io
