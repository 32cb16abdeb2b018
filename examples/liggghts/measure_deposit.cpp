// SPDX-License-Identifier: MIT
/// \file
/// \brief capillary-measure-deposit: the repose-angle measurement of `capillary repose`
///        (capillary::dem::analysis::measure_repose_angle, the options the hollow-cylinder
///        scenario uses: heap axis x = y = 0, base plane z = 0, all other options at their
///        defaults) applied to a deposit that another engine produced.
///
///     capillary-measure-deposit DIR
///
/// reads DIR/particles_final.csv (the particle CSV of capillary::dem::io: beads of tag 0 are the
/// deposit, others, e.g. beads stuck to the lifted wall, are left out as `capillary repose`
/// leaves them out), writes DIR/fits.csv and DIR/profile.csv in the format `capillary repose`
/// writes (so scripts/render_deposit.py draws either), and prints one JSON object with the
/// angles of metrics A, B and C and the fit window on stdout. Used by scripts/liggghts_repose.py
/// for the LIGGGHTS deposits (docs/coupling.md); on a `capillary repose` output directory it
/// reproduces that run's result.json angles exactly.
#include <capillary/dem/analysis/repose_angle.hpp>
#include <capillary/dem/io/particles.hpp>
#include <capillary/dem/io/repose.hpp>

#include <cstdio>
#include <exception>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

namespace {

namespace an = capillary::dem::analysis;
namespace dio = capillary::dem::io;

std::string num(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

int run(const std::string& dir) {
  std::ifstream in(dir + "/particles_final.csv");
  if (!in) {
    std::cerr << "capillary-measure-deposit: cannot open " << dir << "/particles_final.csv\n";
    return 2;
  }
  const dio::particle_frame f = dio::read_particles_csv(in);
  std::vector<double> x, y, z, r;
  std::size_t other = 0;
  for (std::size_t i = 0; i < f.size(); ++i) {
    if (f.tag[i] != 0) {
      ++other;
      continue;
    }
    x.push_back(f.x[i]);
    y.push_back(f.y[i]);
    z.push_back(f.z[i]);
    r.push_back(f.r[i]);
  }
  an::repose_options o;  // the scenario's: axis (0, 0), base z = 0, defaults otherwise
  o.axis_x = 0;
  o.axis_y = 0;
  o.base_z = 0;
  const an::repose_result a = an::measure_repose_angle(x, y, z, r, o);
  dio::write_file_atomically(dir + "/profile.csv", [&](std::ostream& os) { dio::write_profile_csv(os, a, o); });
  dio::write_file_atomically(dir + "/fits.csv", [&](std::ostream& os) { dio::write_fits_csv(os, a, o); });
  std::cout << "{\"deposit\": " << x.size() << ", \"other_tags\": " << other << ", \"alpha_deg\": " << num(a.alpha_deg)
            << ", \"alpha_std_deg\": " << num(a.alpha_std_deg) << ", \"alpha_pooled_deg\": " << num(a.alpha_pooled_deg)
            << ", \"sectors_used\": " << a.sectors_used << ", \"alpha_silhouette_deg\": " << num(a.alpha_silhouette_deg)
            << ", \"alpha_silhouette_std_deg\": " << num(a.alpha_silhouette_std_deg)
            << ", \"alpha_height_deg\": " << num(a.alpha_height_deg) << ", \"H_heap_m\": " << num(a.window.H_heap)
            << ", \"R_base_m\": " << num(a.R_base) << ", \"warnings\": " << a.warnings.size() << "}\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2 || std::string(argv[1]) == "--help" || std::string(argv[1]) == "-h") {
    std::cerr << "usage: capillary-measure-deposit DIR   (reads DIR/particles_final.csv; writes DIR/fits.csv, "
                 "DIR/profile.csv; prints the angles as JSON)\n";
    return argc == 2 ? 0 : 2;
  }
  try {
    return run(argv[1]);
  } catch (const std::exception& e) {
    std::cerr << "capillary-measure-deposit: " << e.what() << '\n';
    return 1;
  }
}
