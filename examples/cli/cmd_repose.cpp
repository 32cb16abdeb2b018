// SPDX-License-Identifier: MIT
/// \file
/// \brief `capillary repose`: the hollow-cylinder repose-angle test (docs/test-procedure.md)
///        with capillary::dem, one JSON object on stdout.
///
/// Run directory (`--out DIR`):
///   checkpoint.bin                 engine + scenario state (written atomically: temp + rename)
///                                  on SIGINT/SIGTERM and every --checkpoint-every wall seconds
///   particles_<frame>.csv / .vtk   frames: packed (end of the dry settle), removed (cylinder
///                                  removed), final, and t<time> every --frame-every seconds
///   profile.csv, fits.csv          mean profile z(rho) and every fitted line (metrics A, B)
///   result.json                    the JSON object printed on stdout
///   deposit.png                    side view + profile (render_deposit.py, matplotlib; found as
///                                  deposit_renderer.hpp says)
/// SIGINT/SIGTERM: the flag is checked between steps; the checkpoint is written, a JSON object
/// with "status": "interrupted" is printed and the exit code is 128 + the signal number (130 for
/// SIGINT, 143 for SIGTERM). `--resume DIR` continues from DIR/checkpoint.bin (card, law and
/// state from the file) and ends bitwise identical to the uninterrupted run.
#include "command.hpp"
#include "capillary_commit.hpp"
#include "deposit_renderer.hpp"
#include "law_table.hpp"
#include "quantity_parse.hpp"
#include "repose_card.hpp"
#include "repose_run.hpp"

#include <capillary/dem/analysis/repose_angle.hpp>
#include <capillary/dem/io/particles.hpp>
#include <capillary/dem/scenario/hollow_cylinder.hpp>
#include <capillary/errors.hpp>

#include <fmt/format.h>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <deque>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <utility>

#if defined(_OPENMP)
#  include <omp.h>
#endif

namespace cli_repose {  // named, not anonymous: the CLI files are compiled as one unit (CMakeLists.txt)

namespace cli = capillary_cli;
namespace sc = capillary::dem::scenario;
namespace an = capillary::dem::analysis;
namespace dio = capillary::dem::io;
namespace fs = std::filesystem;
using cli::quantity_kind;

/// Exit code after SIGINT/SIGTERM: 128 + signal (the shell convention).
volatile std::sig_atomic_t g_signal = 0;
extern "C" void on_signal(int s) { g_signal = s; }

/// A model/procedure parameter given on the command line, applied over the preset.
struct override_slot {
  double value = 0;
  CLI::Option* opt = nullptr;
  std::function<void(sc::cylinder_test&, double)> apply;
  std::string name;
};

struct options {
  double w = 0;
  std::string preset = "small";
  std::uint64_t seed = 1;
  int threads = 0;
  std::string out, resume, law = "toroidal", convention = "corrected", wall_reading, liquid = "eq5";
  double lambda = 0.1;
  CLI::Option* lambda_opt = nullptr;
  CLI::Option* seed_opt = nullptr;
  CLI::Option* w_opt = nullptr;
  bool no_wall_bridges = false, no_render = false, lift_to_fill_top = false, packing_only = false;
  std::string save_packing, from_packing;
  double frame_every = 0, checkpoint_every = 300, progress_every = 10;
  std::uint64_t stop_at_step = 0;  ///< testing: behave as if SIGINT arrived before this step
  std::deque<override_slot> overrides;
};

int run_test(const options& o, cli::repose_run& h, bool resumed, const std::string& preset,
             bool from_packing = false) {
  using clock = std::chrono::steady_clock;
  const auto t0 = clock::now();
  const double wall_before = h.wall_seconds();
  // the part of wall_before spent on a shared packing (--from-packing): included in wall_s
  const double packing_wall_s = from_packing ? wall_before : 0.0;
  const auto elapsed = [&] { return std::chrono::duration<double>(clock::now() - t0).count(); };
  const cli::run_directory d(o.out.empty() ? o.resume : o.out, "--out");
  const bool have_dir = d.enabled();
  const cli::json card = cli::repose_card_json(h.card(), preset, h.law_json());

  const auto save_checkpoint = [&] {
    h.set_wall_seconds(wall_before + elapsed());
    d.write_checkpoint(h);
  };

  sc::phase last = h.current_phase();
  h.set_phase_callback([&](sc::phase p) {
    std::cerr << fmt::format("capillary repose: phase {} at t = {:.4f} s (step {}), {} beads\n", sc::to_string(p),
                             h.time(), h.steps(), h.particles());
    if (last == sc::phase::settle && p != sc::phase::settle) d.write_frame(h, "packed");
    if (p == sc::phase::rest) d.write_frame(h, "removed");
    last = p;
  });

  bool settled_now = false;
  cli::json packing_json;
  h.set_settled_callback([&] {
    settled_now = true;
    packing_json = cli::repose_packing_json(h.state());
    d.write_packing_profiles(h);
    if (!o.save_packing.empty()) {
      h.set_wall_seconds(wall_before + elapsed());  // the packing's own cost, for wall_s_packing
      dio::write_file_atomically(o.save_packing, [&](std::ostream& os) { h.save(os); }, true);
      std::cerr << "capillary repose: packing written to " << o.save_packing << '\n';
    }
  });

  // Handlers first: a signal during the packing generation stops the run at its first step.
  g_signal = 0;
  auto old_int = std::signal(SIGINT, on_signal);
  auto old_term = std::signal(SIGTERM, on_signal);
  if (!resumed && !from_packing) h.generate();
  if (from_packing) {  // the packing's frame and profiles (no step taken since)
    d.write_frame(h, "packed");
    d.write_packing_profiles(h);
  }
  if (resumed)
    std::cerr << fmt::format("capillary repose: resumed in phase {} at t = {:.4f} s (step {}), {} beads\n",
                             sc::to_string(h.current_phase()), h.time(), h.steps(), h.particles());
  else
    std::cerr << fmt::format("capillary repose: {} beads, {:.4g} kg, w = {}, liquid {}, law {}, {} thread(s)\n",
                             h.particles(), h.state().packed_mass, h.card().liquid.w,
                             cli::liquid_model_name(h.card().liquid.model), h.law_name(), capillary::dem::max_threads());

  double last_progress = 0, last_ckpt = 0;
  std::uint64_t steps_at_progress = h.steps(), rebuilds_at_progress = h.list_builds();
  double next_frame = o.frame_every > 0 ? std::floor(h.time() / o.frame_every + 1) * o.frame_every : 0;
  const std::uint64_t stop_at = o.stop_at_step;
  const bool packing_only = o.packing_only;
  h.run([&h, stop_at, &settled_now, packing_only] {
          if (stop_at > 0 && h.steps() >= stop_at && g_signal == 0) g_signal = SIGINT;
          return g_signal != 0 || (packing_only && settled_now);
        },
        [&](const sc::progress_info& p) {
          const double now = elapsed();
          if (now - last_progress >= o.progress_every) {
            const double rate = double(p.steps - steps_at_progress) * double(p.particles) /
                                std::max(now - last_progress, 1e-9);
            std::cerr << fmt::format(
                "capillary repose: {} t = {:.3f} s, step {}, {} beads, {} contacts, {} bridges, KE = {:.3g} J, "
                "max|v| = {:.3g} m/s, cylinder bottom {:.1f} mm; {:.0f} s wall, {:.3g} particle-steps/s, "
                "{} list builds in {} steps\n",
                sc::to_string(p.ph), p.time, p.steps, p.particles, p.contacts, p.bridges, p.kinetic_energy,
                p.max_speed, p.cylinder_bottom * 1e3, wall_before + now, rate, p.rebuilds - rebuilds_at_progress,
                p.steps - steps_at_progress);
            last_progress = now;
            steps_at_progress = p.steps;
            rebuilds_at_progress = p.rebuilds;
          }
          if (have_dir && o.checkpoint_every > 0 && now - last_ckpt >= o.checkpoint_every) {
            save_checkpoint();
            last_ckpt = now;
          }
          if (have_dir && o.frame_every > 0 && p.time >= next_frame - 1e-12) {
            d.write_frame(h, fmt::format("t{:08.4f}", p.time));
            next_frame += o.frame_every;
          }
        });
  std::signal(SIGINT, old_int);
  std::signal(SIGTERM, old_term);
  h.set_phase_callback({});
  h.set_settled_callback({});

  if (packing_only && settled_now && g_signal == 0) {
    cli::json j = {{"status", "packed"}, {"packing", packing_json}, {"particles", h.particles()},
                   {"steps", h.steps()}, {"wall_s", wall_before + elapsed()}, {"card", card}};
    if (have_dir) {
      d.write_frame(h, "packed");
      dio::write_file_atomically(d.file("packing.json"), [&](std::ostream& os) { os << cli::with_version(j).dump(2) << '\n'; });
    }
    cli::print_json(j);
    return 0;
  }
  if (!h.done()) {  // interrupted
    const int sig = int(g_signal);
    cli::json j = {{"status", "interrupted"},
                   {"signal", sig},
                   {"phase", sc::to_string(h.current_phase())},
                   {"steps", h.steps()},
                   {"simulated_s", h.time()},
                   {"wall_s", wall_before + elapsed()},
                   {"checkpoint", nullptr},
                   {"resume", nullptr}};
    if (have_dir) {
      save_checkpoint();
      j["checkpoint"] = d.file("checkpoint.bin");
      j["resume"] = "capillary repose --resume " + d.path();  // for a person to read, not a shell
      std::cerr << "capillary repose: interrupted; checkpoint written to " << d.file("checkpoint.bin") << '\n';
    } else {
      cli::warn("interrupted without --out: no checkpoint written");
    }
    cli::print_json(j);
    return 128 + sig;
  }

  const sc::cylinder_result r = h.result();
  const double wall_s = wall_before + elapsed();
  const an::repose_result& a = r.angle;
  cli::json j = cli::repose_result_json(
      r, {wall_s, packing_wall_s, h.card().seed, capillary::dem::max_threads(), CAPILLARY_COMMIT}, card);
  for (const std::string& m : a.warnings) cli::warn(m);
  if (resumed) j["resumed"] = true;
  if (have_dir) {
    j["out"] = d.path();
    h.set_wall_seconds(wall_s);
    d.write_results(h, r, j);
    if (!o.no_render) {
      const std::string title = fmt::format(
          "w = {:g} %: alpha A = {:.1f} +- {:.1f} deg, B = {:.1f} deg, C = {:.1f} deg; {} beads, {} stuck",
          h.card().liquid.w * 100, a.alpha_deg, a.alpha_std_deg, a.alpha_silhouette_deg, a.alpha_height_deg,
          r.deposit, r.stuck_to_wall);
      const auto [drawn, why] = cli::render_deposit(d.path(), title);
      if (drawn) j["png"] = d.file("deposit.png");
      else cli::warn(why);
    }
  }
  cli::print_json(j);
  return 0;
}

cli::run_callback setup(CLI::App& sub) {
  auto o = std::make_shared<options>();
  sub.footer(
      "The hollow-cylinder test: beads (radii uniform in [r_min, r_max]) up to the target mass are\n"
      "packed in the cylinder and settled, wetted (w > 0: bridges at every contact), the cylinder is\n"
      "lifted at 2 cm/s and removed once clear; the deposit runs to rest and its angle is measured\n"
      "(metric A sector fit = alpha_deg, B silhouette, C height/base; 15-85 % height window).\n"
      "Presets: small (D = 30 mm, H = 45 mm, ~3,200 beads, minutes), paper (D = 62 mm, 400 g,\n"
      "~26,500 beads, hours). Example: capillary repose --w 1% --out run_w1\n"
      "Deprecated spelling (still accepted, with a warning): --convention (--liquid-convention).");
  o->w_opt = cli::add_quantity(sub, "--w", o->w, quantity_kind::fraction, "Water content m_w/m_s, [0, 1]");
  sub.add_option("--preset", o->preset, "Geometry preset")->check(CLI::IsMember({"small", "paper"}))->default_str("small");
  o->seed_opt = sub.add_option("--seed", o->seed, "Seed of the packing (radii and positions)")->default_str("1");
  sub.add_option("--threads", o->threads, "OpenMP threads (0: OMP_NUM_THREADS or all cores)")->default_str("0");
  sub.add_option("--out", o->out, "Run directory: frames, profile, fits, PNG, checkpoint");
  sub.add_option("--resume", o->resume, "Continue the run in DIR from DIR/checkpoint.bin");
  sub.add_option("--law", o->law, "Bridge force law (capillary laws), with its default rupture criterion")
      ->default_str("toroidal");
  o->lambda_opt =
      cli::add_quantity(sub, "--lambda", o->lambda, quantity_kind::number, "Law parameter lambda (Eq. 4)", "0.1");
  sub.add_option("--wall-reading", o->wall_reading, "Particle-wall reading of Eq. 3: harmonic or printed");
  sub.add_option(cli::with_deprecated(sub, "--liquid-convention", "--convention"), o->convention,
                 "Eq. 6 convention of the liquid per bridge (docs/theory.md E2)")
      ->check(CLI::IsMember({"corrected", "printed"}))
      ->default_str("corrected");
  sub.add_option("--liquid", o->liquid,
                 "Liquid model: eq5 (each bridge holds V_i/N_i + V_j/N_j of Eq. 6, every step) or conserved "
                 "(free liquid per bead, drawn by forming and returned by rupturing bridges; "
                 "docs/liquid-migration.md)")
      ->check(CLI::IsMember({"eq5", "conserved"}))
      ->default_str("eq5");
  sub.add_flag("--no-wall-bridges", o->no_wall_bridges, "No particle-wall bridges");
  sub.add_flag("--lift-to-fill-top", o->lift_to_fill_top,
               "Remove the cylinder only when its bottom is clearance above the settled fill's top "
               "(default: as soon as it is clear of the deposit)");
  cli::add_quantity(sub, "--frame-every", o->frame_every, quantity_kind::time,
                    "Also write a frame every this much simulated time (0: phase frames only)", "0");
  cli::add_quantity(sub, "--checkpoint-every", o->checkpoint_every, quantity_kind::time,
                    "Write checkpoint.bin every this much wall-clock time (0: only on a signal)", "300s");
  cli::add_quantity(sub, "--progress", o->progress_every, quantity_kind::time,
                    "Progress line on stderr every this much wall-clock time", "10s");
  sub.add_flag("--no-render", o->no_render, "Do not draw deposit.png (render_deposit.py, python3 + matplotlib)");
  sub.add_option("--save-packing", o->save_packing,
                 "Also write the settled packing to FILE (a checkpoint that --from-packing continues)");
  sub.add_option("--from-packing", o->from_packing,
                 "Start from a packing written by --save-packing: the card may differ only in what acts after "
                 "the settle (--w, --gamma, --theta, --mu, --mu-r, lift and rest options, law parameters); "
                 "bitwise the same run as from scratch");
  sub.add_flag("--packing-only", o->packing_only,
               "Stop when the fill has settled: print its porosity and fill height (packing.json, packing.csv)");
  sub.add_option("--stop-at-step", o->stop_at_step,
                 "Testing: act as if SIGINT arrived at this step (checkpoint, exit 130)");

  for (const cli::repose_card_option& c : cli::repose_card_options()) {
    o->overrides.push_back({});
    override_slot& s = o->overrides.back();
    s.apply = c.apply;
    s.name = std::string("--") + c.flag;
    s.opt = cli::add_quantity(sub, s.name, s.value, c.kind, c.help, c.default_text);
  }

  return [o]() -> int {
#if defined(_OPENMP)
    if (o->threads > 0) omp_set_num_threads(o->threads);
#endif
    if (o->threads < 0) throw capillary::invalid_argument("threads", o->threads, "[0, inf)");
    if (!o->resume.empty()) {
      for (const override_slot& s : o->overrides)
        if (s.opt->count()) cli::warn(s.name + " ignored with --resume (the checkpoint holds the card)");
      if (o->w_opt->count() || o->seed_opt->count() || o->lambda_opt->count())
        cli::warn("--w/--seed/--lambda ignored with --resume (the checkpoint holds the card)");
      if (o->liquid != "eq5") cli::warn("--liquid ignored with --resume (the checkpoint holds the card)");
      const fs::path p = fs::path(o->resume) / "checkpoint.bin";
      std::ifstream is(p, std::ios::binary);
      if (!is) cli::fail("cannot open " + p.string() + " (--resume DIR needs DIR/checkpoint.bin)");
      std::stringstream blob;
      blob << is.rdbuf();
      std::unique_ptr<cli::repose_run> h;
      try {
        h = cli::load_repose_run(blob);
      } catch (const sc::checkpoint_error& e) {
        cli::fail(p.string() + ": " + e.what());
      }
      if (h->done()) std::cerr << "capillary repose: the checkpoint is of a finished run; re-measuring it\n";
      return run_test(*o, *h, true, "resumed");
    }
    if (!o->w_opt->count()) cli::fail("--w is required (the water content, e.g. --w 0 or --w 1%)");
    sc::cylinder_test card = o->preset == "paper" ? sc::cylinder_test::paper() : sc::cylinder_test::small();
    for (const override_slot& s : o->overrides)
      if (s.opt->count()) s.apply(card, s.value);
    const std::string w_warning = cli::finish_repose_card(card, o->seed, o->w, o->convention,
                                                          !o->no_wall_bridges, o->lift_to_fill_top, o->liquid);
    if (!w_warning.empty()) cli::warn(w_warning);
    cli::law_options lo;
    if (o->lambda_opt->count()) lo.lambda = o->lambda;
    if (!o->wall_reading.empty()) lo.wall = cli::wall_reading_from(o->wall_reading);
    const std::unique_ptr<cli::repose_run> h = cli::make_repose_run(o->law, lo, card);
    if (o->from_packing.empty()) return run_test(*o, *h, false, o->preset);
    std::ifstream is(o->from_packing, std::ios::binary);
    if (!is) cli::fail("cannot open --from-packing " + o->from_packing);
    std::stringstream blob;
    blob << is.rdbuf();
    try {
      h->start_from_packing(blob, card);
    } catch (const sc::checkpoint_error& e) {
      cli::fail(o->from_packing + ": " + e.what());
    }
    return run_test(*o, *h, false, o->preset, true);
  };
}

const cli::register_command reg{"repose",
                                "Hollow-cylinder repose-angle test with the DEM (dry or wet), one JSON object", setup};

}  // namespace cli_repose
