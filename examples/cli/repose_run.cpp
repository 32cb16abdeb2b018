// SPDX-License-Identifier: MIT
/// \file
/// \brief make_repose_run / load_repose_run (the dispatch over the parts) and run_directory.
#include "repose_run.hpp"

#include "repose_run_parts.hpp"

#include <capillary/dem/io/particles.hpp>
#include <capillary/dem/io/repose.hpp>
#include <capillary/errors.hpp>
#include <capillary/laws.hpp>

#include <algorithm>
#include <filesystem>
#include <ostream>
#include <system_error>
#include <utility>

namespace capillary_cli {

namespace {

namespace dio = capillary::dem::io;
namespace an = capillary::dem::analysis;
namespace fs = std::filesystem;

template <std::size_t... K>
std::unique_ptr<repose_run> make_in_some_part(std::index_sequence<K...>, const std::string& law,
                                              const law_options& options, const scenario::cylinder_test& card) {
  std::unique_ptr<repose_run> r;
  ((r = r ? std::move(r) : make_repose_run_in_part<K>(law, options, card)), ...);
  return r;
}

template <std::size_t... K>
std::unique_ptr<repose_run> load_in_some_part(std::index_sequence<K...>, const std::string& law, std::istream& is) {
  std::unique_ptr<repose_run> r;
  ((r = r ? std::move(r) : load_repose_run_in_part<K>(law, is)), ...);
  return r;
}

/// The laws this build's repose runs, comma-separated.
std::string valid_law_names() {
  std::string valid;
  capillary::for_each_type(capillary::all_laws{}, [&](auto law) {
    if (repose_law_compiled(decltype(law)::name)) valid += (valid.empty() ? "" : ", ") + std::string(decltype(law)::name);
  });
  return valid;
}

/// Whether `law` names a law of the library (compiled into this build's repose or not).
bool is_a_law(const std::string& law) {
  bool found = false;
  capillary::for_each_type(capillary::all_laws{}, [&](auto l) { found = found || law == decltype(l)::name; });
  return found;
}

/// How many laws of all_laws repose_law_compiled() accepts; with a list, it must be one per
/// listed name (a name that is no law, or one listed twice, breaks the count).
constexpr std::size_t compiled_law_count() {
  std::size_t n = 0;
  capillary::for_each_type(capillary::all_laws{}, [&](auto l) { n += repose_law_compiled(decltype(l)::name) ? 1 : 0; });
  return n;
}
constexpr std::size_t listed_law_count() {
  std::size_t commas = 0;
  for (char c : repose_laws) commas += c == ',' ? 1 : 0;
  return repose_laws.empty() ? 0 : commas + 1;
}
static_assert(repose_laws.empty() || compiled_law_count() == listed_law_count(),
              "CAPILLARY_REPOSE_LAWS names a law that is not in all_laws, or one twice");

/// The refusal of a law that is not in this build's repose.
[[noreturn]] void refuse_law(const std::string& law) {
  if (is_a_law(law))
    fail("invalid law = '" + law + "': not compiled into this build's repose (configured with CAPILLARY_REPOSE_LAWS=" +
         std::string(repose_laws) + "); valid values are " + valid_law_names());
  fail("invalid law = '" + law + "': valid values are " + valid_law_names());
}

}  // namespace

std::unique_ptr<repose_run> make_repose_run(const std::string& law, const law_options& options,
                                            const scenario::cylinder_test& card) {
  auto r = make_in_some_part(std::make_index_sequence<repose_run_parts>{}, law, options, card);
  if (!r) refuse_law(law);
  return r;
}

std::unique_ptr<repose_run> load_repose_run(std::istream& checkpoint) {
  const scenario::checkpoint_header hdr = scenario::read_checkpoint_header(checkpoint);
  auto r = load_in_some_part(std::make_index_sequence<repose_run_parts>{}, hdr.law, checkpoint);
  if (!r)
    throw scenario::checkpoint_error("checkpoint: written for law '" + hdr.law + "', which this build does not have ("
                                     "valid: " + valid_law_names() + ")");
  return r;
}

run_directory::run_directory(std::string dir, const std::string& option) : dir_(std::move(dir)) {
  if (dir_.empty()) return;
  std::error_code ec;
  fs::create_directories(dir_, ec);
  if (ec) fail("cannot create " + option + " directory '" + dir_ + "': " + ec.message());
}

std::string run_directory::file(const std::string& name) const { return (fs::path(dir_) / name).string(); }

void run_directory::write_frame(const repose_run& r, const std::string& name) const {
  if (!enabled()) return;
  const dio::particle_frame f = r.frame();
  dio::write_file_atomically(file("particles_" + name + ".csv"), [&](std::ostream& os) { dio::write_particles_csv(os, f); });
  dio::write_file_atomically(file("particles_" + name + ".vtk"),
                             [&](std::ostream& os) { dio::write_particles_vtk(os, f, "capillary repose " + name); });
  // the ParaView collection: three .vtp per frame, listed with the frame's time in run.pvd
  const std::string particles = "particles_" + name + ".vtp", bridges = "bridges_" + name + ".vtp",
                    walls = "walls_" + name + ".vtp";
  dio::write_file_atomically(file(particles), [&](std::ostream& os) { dio::write_particles_vtp(os, f); });
  dio::write_file_atomically(file(bridges), [&](std::ostream& os) { dio::write_bridges_vtp(os, f, r.bridges()); });
  dio::write_file_atomically(file(walls),
                             [&](std::ostream& os) {
                               // the base drawn as a disc of radius D (where a deposit lies), at most base_radius
                               dio::write_walls_vtp(os, r.walls(), std::min(r.card().diameter, r.card().base_radius));
                             });
  const std::vector<dio::pvd_entry> entries = dio::add_frame(dio::read_pvd(file("run.pvd")), f.time, particles, bridges, walls);
  dio::write_file_atomically(file("run.pvd"), [&](std::ostream& os) { dio::write_pvd(os, entries); });
}

void run_directory::write_packing_profiles(const repose_run& r) const {
  if (!enabled()) return;
  an::packing_options po;
  po.bore_radius = 0.5 * r.card().diameter;
  an::packing_result pk;
  try {
    pk = r.measure_packing(po);
  } catch (const capillary::invalid_argument& ex) {
    warn(std::string("no packing.csv: ") + ex.what());
    return;
  }
  dio::write_file_atomically(file("packing.csv"), [&](std::ostream& os) {
    os << "# core: rho < " << pk.core_radius << " m, " << pk.core_z_lo << " <= z <= " << pk.core_z_hi
       << " m; porosity_core " << pk.porosity_core << ", porosity_bulk " << pk.porosity_bulk << ", fill_height "
       << pk.fill_height << " m; lattice pitch " << pk.spacing << " m\n";
    os << "profile,at_m,solid_fraction,porosity\n";
    os.precision(10);
    for (std::size_t k = 0; k < pk.by_height.at.size(); ++k)
      os << "height," << pk.by_height.at[k] << ',' << pk.by_height.fraction[k] << ',' << 1 - pk.by_height.fraction[k]
         << '\n';
    for (std::size_t k = 0; k < pk.by_radius.at.size(); ++k)
      os << "radius," << pk.by_radius.at[k] << ',' << pk.by_radius.fraction[k] << ',' << 1 - pk.by_radius.fraction[k]
         << '\n';
  });
}

void run_directory::write_checkpoint(const repose_run& r) const {
  if (!enabled()) return;
  dio::write_file_atomically(file("checkpoint.bin"), [&](std::ostream& os) { r.save(os); }, true);
}

void run_directory::write_results(const repose_run& r, const scenario::cylinder_result& res, const json& j) const {
  if (!enabled()) return;
  write_frame(r, "final");
  dio::write_file_atomically(file("profile.csv"),
                             [&](std::ostream& os) { dio::write_profile_csv(os, res.angle, res.angle_options); });
  dio::write_file_atomically(file("fits.csv"),
                             [&](std::ostream& os) { dio::write_fits_csv(os, res.angle, res.angle_options); });
  dio::write_file_atomically(file("result.json"), [&](std::ostream& os) { os << with_version(j).dump(2) << '\n'; });
  write_checkpoint(r);  // the finished state (resuming it only re-prints the result)
}

}  // namespace capillary_cli
