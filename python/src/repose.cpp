// SPDX-License-Identifier: MIT
/// \file
/// \brief capillary.repose(): the hollow-cylinder repose-angle test
///        (capillary/dem/scenario/hollow_cylinder.hpp) with the card options and the result
///        fields of `capillary repose`, both from examples/cli/repose_card.hpp (shared with
///        cmd_repose.cpp): a keyword argument per card flag of the CLI (`--fill-height` is
///        `fill_height=`), the same JSON object as a dict.
///
/// Ctrl-C: PyErr_CheckSignals() at every check point of the scenario; on a signal the
/// checkpoint is written (out= given) and KeyboardInterrupt is raised.
#include "arguments.hpp"

#if defined(CAPILLARY_PY_DEM)

#include "law_table.hpp"
#include "repose_card.hpp"
#include "repose_run.hpp"

#include <capillary/dem/io/particles.hpp>
#include <capillary/dem/scenario/hollow_cylinder.hpp>
#include <capillary/errors.hpp>

#include <fmt/format.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#if defined(_OPENMP)
#  include <omp.h>
#endif

namespace capillary_py {

namespace {

namespace cli = capillary_cli;
namespace sc = capillary::dem::scenario;
namespace dio = capillary::dem::io;
namespace fs = std::filesystem;
using T = sc::cylinder_test;

/// The keyword of a card option: the CLI flag with '_' for '-'.
std::string python_name(const cli::repose_card_option& c) {
  std::string n = c.flag;
  for (char& ch : n)
    if (ch == '-') ch = '_';
  return n;
}

/// The card option called `name` (the CLI's flag with '_' for '-'), or bad input listing them.
const cli::repose_card_option& card_option(const std::string& name) {
  std::string valid;
  for (const cli::repose_card_option& c : cli::repose_card_options()) {
    if (python_name(c) == name) return c;
    valid += (valid.empty() ? "" : ", ") + python_name(c);
  }
  cli::fail("invalid card option '" + name + "': valid options are " + valid);
}

struct run_options {
  std::string preset, out, resume, save_packing;
  bool from_packing = false;
  py::object progress;  ///< None: a line on stderr; False: silent; a callable: called with a dict
  double progress_every = 10, checkpoint_every = 300;
};

py::dict progress_dict(const sc::progress_info& p, double wall_s) {
  py::dict d;
  d["phase"] = sc::to_string(p.ph);
  d["steps"] = p.steps;
  d["time_s"] = p.time;
  d["particles"] = p.particles;
  d["contacts"] = p.contacts;
  d["bridges"] = p.bridges;
  d["kinetic_energy_J"] = p.kinetic_energy;
  d["max_speed_m_per_s"] = p.max_speed;
  d["cylinder_bottom_m"] = p.cylinder_bottom;
  d["list_builds"] = p.rebuilds;  // neighbour-list builds since step 0 (kept in checkpoints)
  d["wall_s"] = wall_s;
  return d;
}

py::object run_test(const run_options& o, cli::repose_run& h, bool resumed) {
  using clock = std::chrono::steady_clock;
  const auto t0 = clock::now();
  const double wall_before = h.wall_seconds();
  const auto elapsed = [&] { return std::chrono::duration<double>(clock::now() - t0).count(); };
  const cli::run_directory d(o.out.empty() ? o.resume : o.out, "out");
  const bool have_dir = d.enabled();
  const cli::json card = cli::repose_card_json(h.card(), o.preset, h.law_json());
  const double packing_wall_s = o.from_packing ? wall_before : 0.0;
  const auto save_checkpoint = [&] {
    h.set_wall_seconds(wall_before + elapsed());
    d.write_checkpoint(h);
  };
  sc::phase last = h.current_phase();
  h.set_phase_callback([&](sc::phase p) {
    if (last == sc::phase::settle && p != sc::phase::settle) d.write_frame(h, "packed");
    if (p == sc::phase::rest) d.write_frame(h, "removed");
    last = p;
  });
  if (!o.save_packing.empty())  // the settled fill, which from_packing= continues with another card
    h.set_settled_callback([&] {
      h.set_wall_seconds(wall_before + elapsed());  // the packing's own cost, for wall_s_packing
      dio::write_file_atomically(o.save_packing, [&](std::ostream& os) { h.save(os); }, true);
    });
  if (o.from_packing) d.write_frame(h, "packed");
  const bool line = o.progress.is_none();
  const bool callback = !line && PyCallable_Check(o.progress.ptr());
  if (!line && !callback && !(py::isinstance<py::bool_>(o.progress) && !o.progress.cast<bool>()))
    throw py::type_error("progress must be None (a line on stderr), False (silent) or a callable");
  const auto print = [](const std::string& s) { py::module_::import("sys").attr("stderr").attr("write")(s); };

  bool stop = false;  // a signal or an exception in the callback
  std::optional<py::error_already_set> pending;
  double last_progress = -1e300, last_ckpt = 0;
  {
    py::gil_scoped_release unlocked;
    if (!resumed && !o.from_packing) h.generate();
    h.run([&stop] { return stop; },
          [&](const sc::progress_info& p) {
            const double now = elapsed();
            py::gil_scoped_acquire locked;
            try {
              if (PyErr_CheckSignals() != 0) throw py::error_already_set();
              if (now - last_progress >= o.progress_every) {
                last_progress = now;
                if (callback) o.progress(progress_dict(p, wall_before + now));
                else if (line)
                  print(fmt::format("capillary.repose: {} t = {:.3f} s, step {}, {} beads, {} contacts, {} bridges, "
                                    "KE = {:.3g} J, max|v| = {:.3g} m/s; {:.0f} s wall\n",
                                    sc::to_string(p.ph), p.time, p.steps, p.particles, p.contacts, p.bridges,
                                    p.kinetic_energy, p.max_speed, wall_before + now));
              }
            } catch (py::error_already_set& e) {
              pending.emplace(std::move(e));
              stop = true;
            }
            if (have_dir && o.checkpoint_every > 0 && now - last_ckpt >= o.checkpoint_every) {
              save_checkpoint();
              last_ckpt = now;
            }
          });
  }
  h.set_phase_callback({});
  h.set_settled_callback({});
  if (!h.done()) {  // interrupted (Ctrl-C, or the progress callback raised)
    if (have_dir) {
      save_checkpoint();
      if (line) print("capillary.repose: interrupted; checkpoint written to " + d.file("checkpoint.bin") + "\n");
    } else {
      warn("interrupted without out=: no checkpoint written");
    }
    if (!pending) throw std::runtime_error("capillary.repose: the run stopped without a reason");
    py::error_already_set e = std::move(*pending);
    pending.reset();
    throw e;
  }
  const sc::cylinder_result r = h.result();
  const double wall_s = wall_before + elapsed();
  cli::json j = cli::repose_result_json(
      r, {wall_s, packing_wall_s, h.card().seed, capillary::dem::max_threads(), build_commit()}, card);
  for (const auto& m : j["warnings"]) warn(m.get<std::string>());
  if (resumed) j["resumed"] = true;
  if (have_dir) {
    j["out"] = d.path();
    h.set_wall_seconds(wall_s);
    d.write_results(h, r, j);
  }
  return to_python(j);
}

/// OpenMP thread count for the call, restored afterwards.
struct thread_scope {
#if defined(_OPENMP)
  int previous = omp_get_max_threads();
  explicit thread_scope(int n) {
    if (n > 0) omp_set_num_threads(n);
  }
  ~thread_scope() { omp_set_num_threads(previous); }
#else
  explicit thread_scope(int) {}
#endif
};

py::object repose(double w, const std::string& preset, std::uint64_t seed, int threads, const py::object& out,
                  const py::object& resume, const std::string& law, const py::object& lambda,
                  const py::object& wall_reading, std::string liquid_convention, const std::string& liquid,
                  bool wall_bridges,
                  bool lift_to_fill_top, const py::object& progress, double progress_every, double checkpoint_every,
                  const py::object& save_packing, const py::object& from_packing, const py::kwargs& card_options) {
  if (threads < 0) throw capillary::invalid_argument("threads", threads, "[0, inf)");
  const auto path = [](const py::object& p) { return p.is_none() ? std::string() : py::str(p).cast<std::string>(); };
  run_options o;
  o.out = path(out);
  o.resume = path(resume);
  o.save_packing = path(save_packing);
  const std::string packing_file = path(from_packing);
  o.from_packing = !packing_file.empty();
  o.progress = progress;
  o.progress_every = progress_every;
  o.checkpoint_every = checkpoint_every;
  const thread_scope ts(threads);
  if (!o.resume.empty()) {
    if (card_options.size() > 0) warn("card options ignored with resume= (the checkpoint holds the card)");
    const fs::path p = fs::path(o.resume) / "checkpoint.bin";
    std::ifstream is(p, std::ios::binary);
    if (!is) cli::fail("cannot open " + p.string() + " (resume=DIR needs DIR/checkpoint.bin)");
    std::stringstream blob;
    blob << is.rdbuf();
    std::unique_ptr<cli::repose_run> h;
    try {
      h = cli::load_repose_run(blob);
    } catch (const sc::checkpoint_error& e) {
      cli::fail(p.string() + ": " + e.what());
    }
    o.preset = "resumed";
    return run_test(o, *h, true);
  }
  if (preset != "small" && preset != "paper") cli::fail("invalid preset = '" + preset + "': valid values are small, paper");
  o.preset = preset;
  T card = preset == "paper" ? T::paper() : T::small();
  for (const auto& [key, value] : card_options) {
    if (py::str(key).cast<std::string>() == "convention") {  // the old name of liquid_convention
      warn_deprecated("repose(convention=...) is deprecated; use liquid_convention=...");
      liquid_convention = py::cast<std::string>(value);
      continue;
    }
    card_option(py::str(key)).apply(card, py::cast<double>(value));
  }
  const std::string w_warning =
      cli::finish_repose_card(card, seed, w, liquid_convention, wall_bridges, lift_to_fill_top, liquid);
  if (!w_warning.empty()) warn(w_warning);
  cli::law_options lo;
  const cli::law_entry& entry = cli::find_law(law);
  if (!lambda.is_none()) {
    if (entry.default_parameters.contains("lambda")) lo.lambda = py::cast<double>(lambda);
    else warn("law '" + entry.name + "' has no parameter lambda; lambda_ ignored");
  }
  if (!wall_reading.is_none()) {
    const auto reading = cli::wall_reading_from(py::cast<std::string>(wall_reading));
    if (entry.default_parameters.contains("wall")) lo.wall = reading;
    else warn("law '" + entry.name + "' has no wall reading; wall_reading ignored");
  }
  const std::unique_ptr<cli::repose_run> h = cli::make_repose_run(law, lo, card);
  if (o.from_packing) {
    std::ifstream is(packing_file, std::ios::binary);
    if (!is) cli::fail("cannot open from_packing " + packing_file);
    std::stringstream blob;
    blob << is.rdbuf();
    try {
      h->start_from_packing(blob, card);
    } catch (const sc::checkpoint_error& e) {
      cli::fail(packing_file + ": " + e.what());
    }
  }
  return run_test(o, *h, false);
}

}  // namespace

void bind_repose(py::module_& m) {
  using namespace pybind11::literals;
  std::string doc =
      "repose(w, *, preset='small', seed=1, threads=0, out=None, resume=None, law='toroidal', lambda_=None,\n"
      "       wall_reading=None, liquid_convention='corrected', liquid='eq5', wall_bridges=True,\n"
      "       lift_to_fill_top=False,\n"
      "       progress=None, progress_every=10.0, checkpoint_every=300.0, save_packing=None,\n"
      "       from_packing=None, **card) -> dict\n\n"
      "The hollow-cylinder repose-angle test with the DEM, as `capillary repose`: beads (radii\n"
      "uniform in [r_min, r_max]) up to the target mass are packed in the cylinder and settled,\n"
      "wetted (w > 0: bridges at every contact), the cylinder is lifted and removed once clear;\n"
      "the deposit runs to rest and its angle is measured (alpha_deg: sector fit, metric A).\n"
      "Returns the fields of `capillary repose`'s JSON (alpha_deg [deg], particles, deposit,\n"
      "phases, liquid, window, card, ...).\n\n"
      "w                 water content m_w/m_s, [0, 1]\n"
      "preset            'small' (D = 30 mm, ~3,200 beads, minutes) or 'paper' (D = 62 mm, 400 g, hours)\n"
      "seed              seed of the packing\n"
      "threads           OpenMP threads (0: OMP_NUM_THREADS or all cores)\n"
      "out               run directory: frames, profile.csv, fits.csv, result.json, checkpoint.bin\n"
      "resume            continue the run in this directory from its checkpoint.bin\n"
      "law               bridge force law (laws()), with its default rupture criterion\n"
      "lambda_           law parameter lambda (Eq. 4); wall_reading: 'harmonic' or 'printed'\n"
      "liquid_convention Eq. 6 liquid convention, 'corrected' or 'printed' (`convention=`: its\n"
      "                  deprecated old name, DeprecationWarning)\n"
      "liquid            liquid model, 'eq5' (Eq. 5) or 'conserved' (free liquid per bead, drawn by\n"
      "                  forming and returned by rupturing bridges; docs/liquid-migration.md)\n"
      "wall_bridges      particle-wall bridges\n"
      "lift_to_fill_top  remove the cylinder only once its bottom is clear of the settled fill's top\n"
      "progress          None: a progress line on stderr every progress_every wall seconds; False:\n"
      "                  silent; a callable: called with a dict (phase, steps, time_s, particles,\n"
      "                  contacts, bridges, kinetic_energy_J, max_speed_m_per_s, cylinder_bottom_m,\n"
      "                  list_builds (neighbour-list builds since step 0), wall_s)\n"
      "checkpoint_every  write out/checkpoint.bin every this many wall seconds (0: only on Ctrl-C)\n"
      "save_packing      also write the settled packing to this file (a checkpoint for from_packing)\n"
      "from_packing      start from a packing written by save_packing: the card may differ only in what\n"
      "                  acts after the settle (w, gamma, theta, mu, mu_r, lift and rest options, law\n"
      "                  parameters); bitwise the same run as from scratch\n\n"
      "Ctrl-C (checked at every check point, 1 ms of simulated time) writes out/checkpoint.bin\n"
      "when out is given and raises KeyboardInterrupt; resume=out continues the run bitwise.\n\n"
      "Card options (SI: a plain number, in the unit shown; the CLI's --flag with '-' as '_';\n"
      "default: the preset's value, here the small preset's):\n";
  for (const cli::repose_card_option& c : cli::repose_card_options()) {
    const std::string unit = c.kind == cli::quantity_kind::number ? "" : std::string(" [") + cli::units_of(c.kind).si_unit + "]";
    doc += fmt::format("  {:<16}  {}{} (default {})\n", python_name(c), c.help, unit, c.default_text);
  }
  m.def("repose", &repose, doc.c_str(), "w"_a = 0.0, py::kw_only(), "preset"_a = "small", "seed"_a = 1, "threads"_a = 0,
        "out"_a = py::none(), "resume"_a = py::none(), "law"_a = "toroidal", "lambda_"_a = py::none(),
        "wall_reading"_a = py::none(), "liquid_convention"_a = "corrected", "liquid"_a = "eq5", "wall_bridges"_a = true,
        "lift_to_fill_top"_a = false, "progress"_a = py::none(), "progress_every"_a = 10.0,
        "checkpoint_every"_a = 300.0, "save_packing"_a = py::none(), "from_packing"_a = py::none());
  m.def("_repose_card_options", [] {
    py::list l;
    for (const cli::repose_card_option& c : cli::repose_card_options()) l.append(python_name(c));
    return l;
  }, "The card keyword arguments of repose() (one per card flag of `capillary repose`).");
}

}  // namespace capillary_py

#else

namespace capillary_py {
void bind_repose(py::module_&) {}
}  // namespace capillary_py

#endif
