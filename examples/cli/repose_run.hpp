// SPDX-License-Identifier: MIT
/// \file
/// \brief The hollow-cylinder test with its law chosen by name at run time, compiled once.
///
/// `capillary repose` (the CLI) and `capillary.repose` (the Python module) both run
/// `scenario::hollow_cylinder<L, C>` for whichever law the user names. Instantiating the scenario
/// and the DEM for every law of `all_laws` is the most expensive code we compile, so it is done
/// once, in the static library `capillary_repose_run` (repose_run_part*.cpp), behind this
/// interface; the front ends are plain code that both compile quickly.
///
/// `repose_run` forwards to the scenario: the same calls, the same bits.
/// `run_directory` writes the run directory's files (frames, packing profiles, profile, fits,
/// result, checkpoint), the part of a run that both front ends share.
#pragma once

#include "law_table.hpp"

#include <capillary/dem/analysis/packing.hpp>
#include <capillary/dem/io/particles.hpp>
#include <capillary/dem/io/vtk_xml.hpp>
#include <capillary/dem/scenario/hollow_cylinder.hpp>

#include "diagnostics.hpp"

#include <cstdint>
#include <functional>
#include <iosfwd>
#include <memory>
#include <string>
#include <vector>

namespace capillary_cli {

namespace scenario = capillary::dem::scenario;

/// One hollow-cylinder run of some law (see the file comment).
class repose_run {
 public:
  virtual ~repose_run() = default;

  virtual const scenario::cylinder_test& card() const = 0;
  virtual const scenario::cylinder_state& state() const = 0;
  virtual scenario::phase current_phase() const = 0;
  virtual bool done() const = 0;
  virtual std::uint64_t steps() const = 0;
  virtual std::uint64_t list_builds() const = 0;  ///< neighbour-list builds so far
  virtual double time() const = 0;
  virtual std::size_t particles() const = 0;
  /// The law's name, e.g. "toroidal", and its JSON object (name, parameters, rupture).
  virtual const char* law_name() const = 0;
  virtual json law_json() const = 0;

  /// Wall-clock seconds of the earlier invocations of this run (kept in the checkpoint).
  virtual double wall_seconds() const = 0;
  virtual void set_wall_seconds(double s) = 0;

  virtual void generate() = 0;
  virtual void start_from_packing(std::istream& is, const scenario::cylinder_test& card) = 0;
  virtual void set_phase_callback(std::function<void(scenario::phase)> f) = 0;
  virtual void set_settled_callback(std::function<void()> f) = 0;
  virtual bool run(const std::function<bool()>& stop,
                   const std::function<void(const scenario::progress_info&)>& on_check) = 0;

  virtual capillary::dem::io::particle_frame frame() const = 0;
  /// The liquid bridges now, with their force (dem::bridge_list(); indices of frame()).
  virtual std::vector<capillary::dem::io::bridge_cell> bridges() const = 0;
  /// The walls now (the base, and the cylinder where it is).
  virtual std::vector<capillary::dem::wall<double>> walls() const = 0;
  /// Porosity and solid-fraction profiles of the beads as they are now (analysis/packing.hpp).
  virtual capillary::dem::analysis::packing_result measure_packing(
      const capillary::dem::analysis::packing_options& o) const = 0;
  virtual scenario::cylinder_result result() const = 0;
  virtual void save(std::ostream& os) const = 0;
};

/// A new run of the law called `law` (its default rupture criterion) with `options` applied.
/// Throws capillary_cli::bad_input for an unknown law, naming the valid ones.
std::unique_ptr<repose_run> make_repose_run(const std::string& law, const law_options& options,
                                            const scenario::cylinder_test& card);

/// The run saved in `checkpoint` (a whole checkpoint.bin or packing file). Throws
/// scenario::checkpoint_error for a file that cannot be read (corrupt, truncated, unknown law).
std::unique_ptr<repose_run> load_repose_run(std::istream& checkpoint);

/// The files of a run directory (`--out DIR` / `out=`), written atomically.
class run_directory {
 public:
  /// Creates `dir` (an empty path: no directory, every call does nothing); `option` names it
  /// in the error message ("--out", "out").
  run_directory(std::string dir, const std::string& option);
  bool enabled() const noexcept { return !dir_.empty(); }
  const std::string& path() const noexcept { return dir_; }
  std::string file(const std::string& name) const;

  /// particles_<name>.csv and .vtk, and the frame of the ParaView collection run.pvd:
  /// particles_<name>.vtp, bridges_<name>.vtp, walls_<name>.vtp (io/vtk_xml.hpp).
  void write_frame(const repose_run& r, const std::string& name) const;
  /// packing.csv: the settled fill's solid fraction against height and radius.
  void write_packing_profiles(const repose_run& r) const;
  /// checkpoint.bin (temporary file + rename).
  void write_checkpoint(const repose_run& r) const;
  /// The finished run: the final frame, profile.csv, fits.csv, result.json, checkpoint.bin.
  void write_results(const repose_run& r, const scenario::cylinder_result& res, const json& j) const;

 private:
  std::string dir_;
};

}  // namespace capillary_cli
