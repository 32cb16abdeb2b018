// SPDX-License-Identifier: MIT
// Writers of the hollow-cylinder run directory: particle CSV (exact round trip), legacy VTK
// (header, point count, point data), profile/fits CSV, atomic writes, and the PNG renderer
// (scripts/render_deposit.py) when Debian's python3 with matplotlib is present.
#include <capillary/dem/analysis/repose_angle.hpp>
#include <capillary/dem/io/particles.hpp>
#include <capillary/dem/io/repose.hpp>

#include "synthetic_heaps.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace io_test {  // one namespace per file: tests/CMakeLists.txt builds each target as one unit

namespace io = capillary::dem::io;
namespace an = capillary::dem::analysis;
namespace fs = std::filesystem;

namespace {

io::particle_frame sample_frame() {
  io::particle_frame f;
  f.step = 123456;
  f.time = 1.2345678901234567;
  const std::size_t n = 57;
  f.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    // values that need all 17 digits (thirds, pi multiples, tiny and negative numbers)
    f.x[i] = (double(i) / 3.0 - 7.0) * 1e-3;
    f.y[i] = std::sin(double(i)) * 3.14159e-2;
    f.z[i] = 1e-3 + double(i) * 2.2e-3 / 7.0;
    f.r[i] = 1e-3 + 0.25e-3 * double(i % 11) / 11.0;
    f.vx[i] = -1e-17 * double(i);
    f.vy[i] = 0.1 / (1.0 + double(i));
    f.vz[i] = double(i % 2) ? 0.0 : -9.81e-5;
    f.tag[i] = int(i % 5 == 0);
  }
  return f;
}

fs::path fresh_dir(const std::string& name) {
  const fs::path p = fs::temp_directory_path() / ("capillary_dem_analysis_" + name);
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

std::vector<std::string> lines_of(const std::string& s) {
  std::vector<std::string> v;
  std::istringstream is(s);
  std::string l;
  while (std::getline(is, l)) v.push_back(l);
  return v;
}

}  // namespace

TEST_CASE("particle CSV round-trips every double exactly", "[dem][io]") {
  const io::particle_frame f = sample_frame();
  std::stringstream ss;
  io::write_particles_csv(ss, f);
  const io::particle_frame g = io::read_particles_csv(ss);
  REQUIRE(g.size() == f.size());
  CHECK(g.step == f.step);
  CHECK(g.time == f.time);
  for (std::size_t i = 0; i < f.size(); ++i) {
    CHECK(g.x[i] == f.x[i]);
    CHECK(g.y[i] == f.y[i]);
    CHECK(g.z[i] == f.z[i]);
    CHECK(g.r[i] == f.r[i]);
    CHECK(g.vx[i] == f.vx[i]);
    CHECK(g.vy[i] == f.vy[i]);
    CHECK(g.vz[i] == f.vz[i]);
    CHECK(g.tag[i] == f.tag[i]);
  }
}

TEST_CASE("particle CSV reader rejects malformed input", "[dem][io]") {
  std::stringstream no_header("1,2,3\n");
  CHECK_THROWS_AS(io::read_particles_csv(no_header), io::io_error);
  std::stringstream short_row(std::string(io::particles_csv_header) + "\n0,1,2,3\n");
  CHECK_THROWS_AS(io::read_particles_csv(short_row), io::io_error);
  std::stringstream bad_num(std::string(io::particles_csv_header) + "\n0,x,2,3,4,5,6,7,0\n");
  CHECK_THROWS_AS(io::read_particles_csv(bad_num), io::io_error);
  io::particle_frame bad = sample_frame();
  bad.r.pop_back();
  std::stringstream out;
  CHECK_THROWS_AS(io::write_particles_csv(out, bad), io::io_error);
}

TEST_CASE("legacy VTK: header, point count, vertices and point data", "[dem][io]") {
  const io::particle_frame f = sample_frame();
  const std::size_t n = f.size();
  std::stringstream ss;
  io::write_particles_vtk(ss, f, "test frame");
  const std::vector<std::string> L = lines_of(ss.str());
  // Legacy VTK format (VTK User's Guide, "Simple Legacy Formats"): version line, title (< 256
  // chars), ASCII|BINARY, DATASET type; POINTS n type followed by n xyz triples.
  REQUIRE(L.size() > 5);
  CHECK(L[0] == "# vtk DataFile Version 3.0");
  CHECK(L[1].rfind("test frame, step 123456", 0) == 0);
  CHECK(L[1].size() < 256);
  CHECK(L[2] == "ASCII");
  CHECK(L[3] == "DATASET POLYDATA");
  CHECK(L[4] == "POINTS " + std::to_string(n) + " double");
  // n coordinate lines, then VERTICES n 2n with n cells "1 i"
  std::size_t k = 5;
  for (std::size_t i = 0; i < n; ++i, ++k) {
    std::istringstream ls(L[k]);
    double a, b, c;
    REQUIRE(bool(ls >> a >> b >> c));
    CHECK(a == f.x[i]);
    CHECK(b == f.y[i]);
    CHECK(c == f.z[i]);
  }
  CHECK(L[k++] == "VERTICES " + std::to_string(n) + " " + std::to_string(2 * n));
  for (std::size_t i = 0; i < n; ++i, ++k) CHECK(L[k] == "1 " + std::to_string(i));
  CHECK(L[k++] == "POINT_DATA " + std::to_string(n));
  CHECK(L[k++] == "SCALARS radius double 1");
  CHECK(L[k++] == "LOOKUP_TABLE default");
  for (std::size_t i = 0; i < n; ++i, ++k) CHECK(std::strtod(L[k].c_str(), nullptr) == f.r[i]);
  CHECK(L[k++] == "SCALARS tag int 1");
  CHECK(L[k++] == "LOOKUP_TABLE default");
  k += n;
  CHECK(L[k++] == "VECTORS velocity double");
  CHECK(L.size() == k + n);
}

TEST_CASE("profile and fits CSV list the profile bins and every fitted line", "[dem][io]") {
  const double t = std::tan(33 * synth::pi / 180), a = 30e-3 * t;
  const synth::surface cone = [=](double rho, double) { return a - t * rho; };
  const synth::beads b = synth::shell(cone, 30e-3, 0.4e-3, 1.1e-3);
  const an::repose_result r = an::measure_repose_angle(b.x, b.y, b.z, b.r);
  std::stringstream ps, fsx;
  io::write_profile_csv(ps, r);
  io::write_fits_csv(fsx, r);
  const auto P = lines_of(ps.str()), F = lines_of(fsx.str());
  std::size_t nonempty = 0;
  for (const auto& pb : r.profile) nonempty += pb.sectors > 0;
  REQUIRE(P.size() == 2 + nonempty);  // window comment, header, rows
  CHECK(P[0].find("H_heap_m=") != std::string::npos);
  CHECK(P[1] == "rho_lo_m,rho_hi_m,rho_mid_m,z_mean_m,z_std_m,z_min_m,z_max_m,sectors,beads");
  REQUIRE(F.size() == 2 + r.sectors.size() + 1 + r.flanks.size());
  CHECK(F[2].rfind("A,0,", 0) == 0);
  CHECK(F[2 + r.sectors.size()].rfind("A_pooled,", 0) == 0);
  CHECK(F.back().rfind("B,", 0) == 0);
}

TEST_CASE("atomic write leaves either the old or the new file, never a temporary", "[dem][io]") {
  const fs::path d = fresh_dir("atomic");
  const std::string p = (d / "state.bin").string();
  io::write_file_atomically(p, [](std::ostream& os) { os << "first"; }, true);
  io::write_file_atomically(p, [](std::ostream& os) { os << "second"; }, true);
  std::ifstream is(p);
  std::string s;
  is >> s;
  CHECK(s == "second");
  CHECK_FALSE(fs::exists(p + ".tmp"));
  // A writer that throws leaves the previous content in place.
  CHECK_THROWS(io::write_file_atomically(p, [](std::ostream&) { throw std::runtime_error("boom"); }, true));
  std::ifstream is2(p);
  is2 >> s;
  CHECK(s == "second");
  CHECK_THROWS_AS(io::write_file_atomically((d / "no" / "such" / "dir").string(), [](std::ostream&) {}),
                  io::io_error);
  fs::remove_all(d);
}

#if defined(CAPILLARY_SOURCE_DIR)
TEST_CASE("render_deposit.py draws a PNG of a cone and of an inverted bowl", "[dem][io][render]") {
  if (std::system("/usr/bin/python3 -c 'import matplotlib, numpy' >/dev/null 2>&1") != 0) {
    WARN("Debian /usr/bin/python3 with matplotlib not found: renderer not tested");
    return;
  }
  const double R = 30e-3;
  const double t = std::tan(25 * synth::pi / 180);
  const synth::surface cone = [=](double rho, double) { return R * t - t * rho; };
  const synth::surface bowl = [=](double rho, double) { return 18e-3 * (1 - std::pow(rho / R, 4)); };
  int k = 0;
  for (const synth::surface& s : {cone, bowl}) {
    synth::beads b = synth::shell(s, R, 2.0e-3, 1.1e-3);
    b.append(synth::fill(s, R, 1.1e-3));
    const an::repose_result r = an::measure_repose_angle(b.x, b.y, b.z, b.r);
    const fs::path d = fresh_dir(k ? "render_bowl" : "render_cone");
    io::particle_frame f;
    f.resize(b.size());
    f.x = b.x;
    f.y = b.y;
    f.z = b.z;
    f.r = b.r;
    io::write_file_atomically((d / "particles_final.csv").string(), [&](std::ostream& os) { io::write_particles_csv(os, f); });
    io::write_file_atomically((d / "profile.csv").string(), [&](std::ostream& os) { io::write_profile_csv(os, r); });
    io::write_file_atomically((d / "fits.csv").string(), [&](std::ostream& os) { io::write_fits_csv(os, r); });
    const std::string cmd = std::string("/usr/bin/python3 ") + CAPILLARY_SOURCE_DIR + "/scripts/render_deposit.py " +
                            d.string() + " --title synthetic >/dev/null";
    REQUIRE(std::system(cmd.c_str()) == 0);
    std::ifstream png(d / "deposit.png", std::ios::binary);
    char sig[8] = {};
    png.read(sig, 8);
    // PNG signature (RFC 2083, section 3.1): 137 80 78 71 13 10 26 10.
    CHECK(std::string(sig, 8) == std::string("\x89PNG\r\n\x1a\n", 8));
    ++k;
  }
}
#endif

}  // namespace io_test
