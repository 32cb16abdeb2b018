// SPDX-License-Identifier: MIT
/// \file
/// \brief capillary.repose(): the hollow-cylinder repose-angle test
///        (capillary/dem/scenario/hollow_cylinder.hpp) with the options and the result fields
///        of `capillary repose` (examples/cli/cmd_repose.cpp).
///
/// The card is bound through one table, card_fields(): a keyword argument per CLI card flag
/// (`--fill-height` is `fill_height=`), each a setter on the card. A new card field is one
/// line here; tests/python/test_repose.py fails when the CLI has a card flag this table lacks.
/// Ctrl-C: PyErr_CheckSignals() at every check point of the scenario; on a signal the
/// checkpoint is written (out= given) and KeyboardInterrupt is raised.
#include "arguments.hpp"

#if defined(CAPILLARY_PY_DEM)

#include "law_table.hpp"

#include <capillary/dem/analysis/repose_angle.hpp>
#include <capillary/dem/io/particles.hpp>
#include <capillary/dem/io/repose.hpp>
#include <capillary/dem/scenario/hollow_cylinder.hpp>
#include <capillary/errors.hpp>
#include <capillary/laws.hpp>
#include <capillary/liquid.hpp>

#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <optional>
#include <stdexcept>
#include <sstream>
#include <string>
#include <type_traits>
#include <vector>

#if defined(_OPENMP)
#  include <omp.h>
#endif

namespace capillary_py {

namespace {

namespace cli = capillary_cli;
namespace sc = capillary::dem::scenario;
namespace an = capillary::dem::analysis;
namespace dio = capillary::dem::io;
namespace fs = std::filesystem;
using T = sc::cylinder_test;

/// A card option: the CLI flag without "--", '-' as '_', and its setter (SI value).
struct card_field {
  const char* name;
  const char* help;
  void (*apply)(T&, double);
};

// The card options of `capillary repose` (cmd_repose.cpp), in its order.
const std::vector<card_field>& card_fields() {
  static const std::vector<card_field> f = {
      {"diameter", "inner diameter D of the cylinder [m] (small 0.030, paper 0.062)", [](T& c, double v) { c.diameter = v; }},
      {"fill_height", "fill height H that sets the target mass [m]", [](T& c, double v) { c.fill_height = v; }},
      {"mass", "target mass of beads [kg] (overrides fill_height)", [](T& c, double v) { c.target_mass = v; }},
      {"porosity", "porosity of the fill (bulk density (1 - n) rho_s)", [](T& c, double v) { c.porosity = v; }},
      {"r_min", "smallest bead radius [m]", [](T& c, double v) { c.r_min = v; }},
      {"r_max", "largest bead radius [m]", [](T& c, double v) { c.r_max = v; }},
      {"rho_s", "bead density [kg/m^3]", [](T& c, double v) { c.rho_s = v; }},
      {"lift_speed", "lift speed [m/s]", [](T& c, double v) { c.lift_speed = v; }},
      {"dt", "time step [s]", [](T& c, double v) { c.run.dt = v; }},
      {"g", "gravitational acceleration (downwards) [m/s^2]", [](T& c, double v) { c.run.gz = -v; }},
      {"skin", "Verlet skin [m]", [](T& c, double v) { c.run.skin = v; }},
      {"mu", "sliding friction", [](T& c, double v) { c.contact.fric = v; }},
      {"mu_r", "rolling-resistance coefficient", [](T& c, double v) { c.contact.rr_fric = v; }},
      {"emod", "effective modulus E* [Pa]", [](T& c, double v) { c.contact.emod = v; }},
      {"kratio", "normal-to-shear stiffness ratio", [](T& c, double v) { c.contact.kratio = v; }},
      {"beta_n", "normal critical-damping ratio", [](T& c, double v) { c.contact.dp_nratio = v; }},
      {"beta_s", "shear critical-damping ratio", [](T& c, double v) { c.contact.dp_sratio = v; }},
      {"dp_mode", "PFC dashpot mode 0-3",
       [](T& c, double v) {
         capillary::check::in_range("dp-mode", v, 0, 3, true);
         if (v != std::floor(v)) throw capillary::invalid_argument("dp-mode", v, "{0, 1, 2, 3}");
         c.contact.dp_mode = capillary::dem::dashpot_mode(int(v));
       }},
      {"local_damping", "local damping during lift and rest", [](T& c, double v) { c.contact.local_damping = v; }},
      {"settle_damping", "local damping during the packing settle", [](T& c, double v) { c.settle_damping = v; }},
      {"gamma", "surface tension [N/m]", [](T& c, double v) { c.liquid.surface_tension = v; }},
      {"theta", "contact angle [rad]", [](T& c, double v) { c.liquid.contact_angle = v; }},
      {"rho_w", "liquid density [kg/m^3]", [](T& c, double v) { c.liquid.rho_w = v; }},
      {"settle_max", "cap on the dry settle [s]", [](T& c, double v) { c.settle_max_time = v; }},
      {"wet_settle", "wet settle before the lift [s]", [](T& c, double v) { c.wet_settle_time = v; }},
      {"rest_max", "cap on the rest phase after removal [s]", [](T& c, double v) { c.rest_max_time = v; }},
      {"base_radius", "beads beyond this radius are runaway [m]", [](T& c, double v) { c.base_radius = v; }},
  };
  return f;
}

// The JSON of the card, as cmd_repose.cpp's card_json().
cli::json card_json(const T& c, const std::string& preset, const cli::json& law) {
  const auto& k = c.contact;
  const auto& l = c.liquid;
  return cli::json{
      {"preset", preset},
      {"w", l.w},
      {"seed", c.seed},
      {"law", law},
      {"geometry",
       {{"diameter_m", c.diameter},
        {"fill_height_m", c.fill_height},
        {"target_mass_kg", c.mass_target()},
        {"porosity", c.porosity},
        {"r_min_m", c.r_min},
        {"r_max_m", c.r_max},
        {"rho_s_kg_per_m3", c.rho_s},
        {"base_radius_m", c.base_radius}}},
      {"procedure",
       {{"lift_speed_m_per_s", c.lift_speed},
        {"clearance_2rmax", c.clearance},
        {"remove_when_clear", c.remove_when_clear},
        {"settle_damping", c.settle_damping},
        {"settle_max_s", c.settle_max_time},
        {"wet_settle_s", c.wet_settle_time},
        {"rest_max_s", c.rest_max_time},
        {"rest_ke_factor", c.rest_ke_factor},
        {"rest_vmax_m_per_s", c.rest_vmax},
        {"rest_hold_s", c.rest_hold},
        {"check_interval_s", c.check_interval}}},
      {"contact",
       {{"model", "rrlinear"},
        {"emod_Pa", k.emod},
        {"kratio", k.kratio},
        {"mu", k.fric},
        {"mu_r", k.rr_fric},
        {"beta_n", k.dp_nratio},
        {"beta_s", k.dp_sratio},
        {"dp_mode", int(k.dp_mode)},
        {"local_damping", k.local_damping},
        {"rr_kr_factor", k.rr_kr_factor}}},
      {"liquid",
       {{"w", l.w},
        {"rho_w_kg_per_m3", l.rho_w},
        {"gamma_N_per_m", l.surface_tension},
        {"theta_rad", l.contact_angle},
        {"convention", l.convention == capillary::liquid_convention::printed ? "printed" : "corrected"},
        {"wall_bridges", l.wall_bridges},
        {"bridges_at_start", "touching pairs only (h <= 0)"}}},
      {"run", {{"dt_s", c.run.dt}, {"g_m_per_s2", {c.run.gx, c.run.gy, c.run.gz}}, {"skin_m", c.run.skin}}},
      {"measurement",
       {{"sectors", 12},
        {"bin_width", "mean bead diameter"},
        {"window", {0.15, 0.85}},
        {"silhouette_planes", 6},
        {"base_quantile", 0.98}}}};
}

// The result JSON, as cmd_repose.cpp's run_test() prints it.
cli::json result_json(const sc::cylinder_result& r, const T& card, double wall_s, const cli::json& card_j) {
  const an::repose_result& a = r.angle;
  cli::json j = {
      {"alpha_deg", a.alpha_deg},
      {"alpha_std_deg", a.alpha_std_deg},
      {"alpha_silhouette_deg", a.silhouette_valid ? cli::json(a.alpha_silhouette_deg) : cli::json(nullptr)},
      {"alpha_height_deg", a.height_valid ? cli::json(a.alpha_height_deg) : cli::json(nullptr)},
      {"alpha_pooled_deg", a.alpha_pooled_deg},
      {"alpha_silhouette_std_deg", a.silhouette_valid ? cli::json(a.alpha_silhouette_std_deg) : cli::json(nullptr)},
      {"particles", r.particles_initial},
      {"deposit", r.deposit},
      {"stuck_to_wall", r.stuck_to_wall},
      {"runaway", r.runaway},
      {"steps", r.steps},
      {"simulated_s", r.simulated_s},
      {"wall_s", wall_s},
      {"seed", card.seed},
      {"threads", capillary::dem::max_threads()},
      {"window",
       {{"H_heap_m", a.window.H_heap},
        {"z_lo_m", a.window.z_lo},
        {"z_hi_m", a.window.z_hi},
        {"fraction", {a.window.lo_fraction, a.window.hi_fraction}},
        {"rho_min_m", a.window.rho_min},
        {"rho_max_m", a.window.rho_max},
        {"bin_width_m", a.window.bin_width},
        {"sectors_used", a.sectors_used},
        {"flanks_used", a.flanks_used},
        {"R_base_m", a.R_base},
        {"R_top_m", a.R_top}}},
      {"phases",
       {{"packed_mass_kg", r.packed_mass},
        {"fill_top_m", r.fill_top},
        {"t_settled_s", r.t_settled},
        {"settle_capped", r.settle_capped},
        {"t_lift_s", r.t_lift},
        {"t_removed_s", r.t_removed},
        {"rest_capped", r.rest_capped}}},
      {"liquid",
       {{"bridges", r.bridges},
        {"wall_bridges", r.wall_bridges},
        {"liquid_in_bridges_m3", r.liquid_in_bridges},
        {"total_liquid_m3", r.total_liquid}}},
      {"card", card_j}};
  if (!a.warnings.empty()) j["warnings"] = a.warnings;
  return j;
}


/// Calls f(law, rupture) with the law called `name` and its default rupture criterion (one
/// instantiation per law, as cmd_repose.cpp).
template <class F>
void with_law(const std::string& name, F&& f) {
  const cli::law_entry& entry = cli::find_law(name);  // bad_input listing the valid laws
  capillary::for_each_type(capillary::all_laws{}, [&](auto law) {
    using L = decltype(law);
    if (entry.name != L::name) return;
    capillary::for_each_type(capillary::all_rupture_criteria{}, [&](auto crit) {
      if constexpr (std::is_same_v<typename L::default_rupture, decltype(crit)>) f(law, crit);
    });
  });
}

struct run_options {
  std::string preset, out, resume;
  py::object progress;  ///< None: a line on stderr; False: silent; a callable: called with a dict
  double progress_every = 10, checkpoint_every = 300;
};

void write_frame(const fs::path& dir, const std::string& name, const dio::particle_frame& f) {
  dio::write_file_atomically((dir / ("particles_" + name + ".csv")).string(),
                             [&](std::ostream& os) { dio::write_particles_csv(os, f); });
  dio::write_file_atomically((dir / ("particles_" + name + ".vtk")).string(),
                             [&](std::ostream& os) { dio::write_particles_vtk(os, f, "capillary repose " + name); });
}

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
  d["wall_s"] = wall_s;
  return d;
}

template <class L, class C>
py::object run_test(const run_options& o, sc::hollow_cylinder<L, C>& h, bool resumed) {
  using clock = std::chrono::steady_clock;
  const auto t0 = clock::now();
  const double wall_before = h.state().wall_seconds;
  const auto elapsed = [&] { return std::chrono::duration<double>(clock::now() - t0).count(); };
  const std::string dir = o.out.empty() ? o.resume : o.out;
  const bool have_dir = !dir.empty();
  if (have_dir) {
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec) cli::fail("cannot create out directory '" + dir + "': " + ec.message());
  }
  const fs::path d(dir);
  const cli::json law_json = {{"name", L::name}, {"parameters", cli::detail::parameters_of(h.engine().law())},
                              {"rupture", C::name}};
  const cli::json card = card_json(h.card(), o.preset, law_json);
  const auto save_checkpoint = [&] {
    h.state().wall_seconds = wall_before + elapsed();
    dio::write_file_atomically((d / "checkpoint.bin").string(), [&](std::ostream& os) { h.save(os); }, true);
  };
  sc::phase last = h.current_phase();
  h.set_phase_callback([&](sc::phase p) {
    if (have_dir && last == sc::phase::settle && p != sc::phase::settle) write_frame(d, "packed", h.frame());
    if (have_dir && p == sc::phase::rest) write_frame(d, "removed", h.frame());
    last = p;
  });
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
    if (!resumed) h.generate();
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
  if (!h.done()) {  // interrupted (Ctrl-C, or the progress callback raised)
    if (have_dir) {
      save_checkpoint();
      if (line) print("capillary.repose: interrupted; checkpoint written to " + (d / "checkpoint.bin").string() + "\n");
    } else {
      warn("interrupted without out=: no checkpoint written");
    }
    if (!pending) throw std::runtime_error("capillary.repose: the run stopped without a reason");
    py::error_already_set e = std::move(*pending);
    pending.reset();
    throw e;
  }
  const sc::cylinder_result r = h.result();
  cli::json j = result_json(r, h.card(), wall_before + elapsed(), card);
  if (j.contains("warnings"))
    for (const auto& m : j["warnings"]) warn(m.get<std::string>());
  if (resumed) j["resumed"] = true;
  if (have_dir) {
    j["out"] = dir;
    write_frame(d, "final", h.frame());
    dio::write_file_atomically((d / "profile.csv").string(),
                               [&](std::ostream& os) { dio::write_profile_csv(os, r.angle, r.angle_options); });
    dio::write_file_atomically((d / "fits.csv").string(),
                               [&](std::ostream& os) { dio::write_fits_csv(os, r.angle, r.angle_options); });
    dio::write_file_atomically((d / "result.json").string(), [&](std::ostream& os) { os << j.dump(2) << '\n'; });
    save_checkpoint();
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
                  const py::object& wall_reading, const std::string& convention, bool wall_bridges,
                  bool lift_to_fill_top, const py::object& progress, double progress_every, double checkpoint_every,
                  const py::kwargs& card_options) {
  if (threads < 0) throw capillary::invalid_argument("threads", threads, "[0, inf)");
  run_options o;
  o.out = out.is_none() ? std::string() : py::str(out).cast<std::string>();
  o.resume = resume.is_none() ? std::string() : py::str(resume).cast<std::string>();
  o.progress = progress;
  o.progress_every = progress_every;
  o.checkpoint_every = checkpoint_every;
  const thread_scope ts(threads);
  py::object result;
  if (!o.resume.empty()) {
    if (card_options.size() > 0) warn("card options ignored with resume= (the checkpoint holds the card)");
    const fs::path p = fs::path(o.resume) / "checkpoint.bin";
    std::ifstream is(p, std::ios::binary);
    if (!is) cli::fail("cannot open " + p.string() + " (resume=DIR needs DIR/checkpoint.bin)");
    std::stringstream blob;
    blob << is.rdbuf();
    sc::checkpoint_header hdr;
    try {
      hdr = sc::read_checkpoint_header(blob);
    } catch (const sc::checkpoint_error& e) {
      cli::fail(p.string() + ": " + e.what());
    }
    o.preset = "resumed";
    with_law(hdr.law, [&](auto law_tag, auto crit) {
      sc::hollow_cylinder<decltype(law_tag), decltype(crit)> h;
      try {
        h.load(blob);
      } catch (const sc::checkpoint_error& e) {
        cli::fail(p.string() + ": " + e.what());
      }
      result = run_test(o, h, true);
    });
    return result;
  }
  if (preset != "small" && preset != "paper") cli::fail("invalid preset = '" + preset + "': valid values are small, paper");
  if (convention != "corrected" && convention != "printed")
    cli::fail("invalid convention = '" + convention + "': valid values are corrected, printed");
  o.preset = preset;
  T card = preset == "paper" ? T::paper() : T::small();
  for (const auto& [key, value] : card_options) {
    const std::string name = py::str(key);
    const card_field* f = nullptr;
    std::string valid;
    for (const card_field& c : card_fields()) {
      if (name == c.name) f = &c;
      valid += (valid.empty() ? "" : ", ") + std::string(c.name);
    }
    if (!f) cli::fail("invalid card option '" + name + "': valid options are " + valid);
    f->apply(card, py::cast<double>(value));
  }
  card.seed = seed;
  card.liquid.w = w;
  card.liquid.convention =
      convention == "printed" ? capillary::liquid_convention::printed : capillary::liquid_convention::corrected;
  card.liquid.wall_bridges = wall_bridges;
  card.remove_when_clear = !lift_to_fill_top;
  capillary::check::in_range("water content w", w, 0.0, 1.0, true);
  if (capillary::exceeds_toroidal_range(w))
    warn(fmt::format("w = {} is above the paper's 0-5 % range of the toroidal approximation", w));
  sc::validate(card);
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
  with_law(law, [&](auto law_tag, auto crit) {
    using L = decltype(law_tag);
    using C = decltype(crit);
    const L configured = cli::detail::make_law<L>(lo);
    // The engine validates the contact/liquid/run parameters on construction.
    capillary::dem::system<double, L, C> probe(card.contact, card.liquid, card.run, configured, crit);
    (void)probe;
    sc::hollow_cylinder<L, C> h(card, configured, crit);
    result = run_test(o, h, false);
  });
  return result;
}

}  // namespace

void bind_repose(py::module_& m) {
  using namespace pybind11::literals;
  std::string doc =
      "repose(w, *, preset='small', seed=1, threads=0, out=None, resume=None, law='toroidal', lambda_=None,\n"
      "       wall_reading=None, convention='corrected', wall_bridges=True, lift_to_fill_top=False,\n"
      "       progress=None, progress_every=10.0, checkpoint_every=300.0, **card) -> dict\n\n"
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
      "convention        Eq. 6 liquid convention, 'corrected' or 'printed'\n"
      "wall_bridges      particle-wall bridges\n"
      "lift_to_fill_top  remove the cylinder only once its bottom is clear of the settled fill's top\n"
      "progress          None: a progress line on stderr every progress_every wall seconds; False:\n"
      "                  silent; a callable: called with a dict (phase, steps, time_s, particles,\n"
      "                  contacts, bridges, kinetic_energy_J, max_speed_m_per_s, cylinder_bottom_m, wall_s)\n"
      "checkpoint_every  write out/checkpoint.bin every this many wall seconds (0: only on Ctrl-C)\n\n"
      "Ctrl-C (checked at every check point, 1 ms of simulated time) writes out/checkpoint.bin\n"
      "when out is given and raises KeyboardInterrupt; resume=out continues the run bitwise.\n\n"
      "Card options (SI; the CLI's --flag with '-' as '_'):\n";
  for (const card_field& c : card_fields()) doc += fmt::format("  {:<16}  {}\n", c.name, c.help);
  m.def("repose", &repose, doc.c_str(), "w"_a = 0.0, py::kw_only(), "preset"_a = "small", "seed"_a = 1, "threads"_a = 0,
        "out"_a = py::none(), "resume"_a = py::none(), "law"_a = "toroidal", "lambda_"_a = py::none(),
        "wall_reading"_a = py::none(), "convention"_a = "corrected", "wall_bridges"_a = true,
        "lift_to_fill_top"_a = false, "progress"_a = py::none(), "progress_every"_a = 10.0,
        "checkpoint_every"_a = 300.0);
  m.def("_repose_card_options", [] {
    py::list l;
    for (const card_field& c : card_fields()) l.append(c.name);
    return l;
  }, "The card keyword arguments of repose() (one per card flag of `capillary repose`).");
}

}  // namespace capillary_py

#else

namespace capillary_py {
void bind_repose(py::module_&) {}
}  // namespace capillary_py

#endif
