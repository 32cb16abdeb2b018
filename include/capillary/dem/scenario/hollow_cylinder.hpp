// SPDX-License-Identifier: MIT
/// \file
/// \brief The hollow-cylinder (lifted-cylinder) repose-angle test of the paper (docs/test-procedure.md):
///        packing, wetting, lift at 2 cm/s, removal, rest, measurement. This header is the
///        phase machine and includes the rest of the test: cylinder_test.hpp (the card and
///        its presets), random_packing.hpp (the initial beads), cylinder_state.hpp (phases,
///        state, results), checkpoint.hpp (the checkpoint file).
///
/// Procedure (phases, in order; every decision is taken at a check point, every
/// `check_interval` of simulated time counted from the phase start, so a run is a pure function
/// of its card and seed, and a resumed run repeats it bitwise):
///  1. **generate**: radii uniform (number-uniform) in [r_min, r_max] until the next bead would
///     exceed the target mass (default: bulk density (1 - porosity) rho_s times the cylinder
///     volume up to fill_height; paper Table 2 porosity 0.40), placed by random sequential
///     addition in a column of the cylinder (random_packing.hpp); they fall into place
///     (docs/test-procedure.md section 2).
///  2. **settle** dry under gravity with the settle's own friction (`settle_fric`,
///     `settle_rr_fric`: the fill packs to Table 2's porosity) and local damping `settle_damping`
///     (docs/dem-model.md section 4: acceptable for the packing only) until at rest or
///     `settle_max_time`. Then the packing is measured (analysis/packing.hpp), offered to the
///     settled callback (a checkpoint there is a packing that start_from_packing() continues with
///     another card) and the card's mu and mu_r are switched on (docs/dem.md, "Packing").
///  3. **wet** (w > 0 only): the liquid is switched on; bridges form at every touching pair at the
///     next force evaluation (docs/dem-model.md section 7: near contacts 0 < h <= L_r get none). Settle for
///     `wet_settle_time`, still damped.
///  4. **lift**: local damping 0, the cylinder moves up at `lift_speed` until it is clear of the
///     deposit: its bottom edge `clearance` x 2 r_max above the top of every bead whose centre is
///     below it, and every bead whose centre is above it moving with the cylinder (|v - v_wall|
///     < rest_vmax), both for `rest_hold` seconds (`remove_when_clear`); at the latest when the
///     bottom edge is `clearance` x 2 r_max above the top of the settled fill (no deposit bead
///     can be higher). Then every bead whose centre is still inside the cylinder's z range is
///     held by the wall (directly or through bridges): it is counted as stuck to the wall,
///     removed from the system and kept for output (tag 1); the cylinder is deactivated.
///  5. **rest**: run until at rest or `rest_max_time` after the removal.
/// At rest (docs/test-procedure.md section 4, kinetic-energy form): KE_tot < rest_ke_factor N m_mean g d_mean and
/// max |v| < rest_vmax, both holding at every check point for `rest_hold` seconds. Beads farther
/// than `base_radius` from the axis are removed and counted as runaway (during lift and rest).
///
/// Checkpoint: save()/load() write the card, the scenario state, the stuck beads, the engine
/// state (system::serialize) and an opaque record of the caller's as one binary blob ending
/// with an XXH64 checksum of the whole file (checkpoint.hpp); the CLI writes it atomically.
#pragma once

#include <capillary/require_cxx17.hpp>

#include <capillary/dem/analysis/packing.hpp>
#include <capillary/dem/analysis/repose_angle.hpp>
#include <capillary/dem/io/particles.hpp>
#include <capillary/dem/params.hpp>
#include <capillary/dem/scenario/checkpoint.hpp>
#include <capillary/dem/scenario/cylinder_state.hpp>
#include <capillary/dem/scenario/cylinder_test.hpp>
#include <capillary/dem/scenario/random_packing.hpp>
#include <capillary/dem/system.hpp>
#include <capillary/dem/walls.hpp>
#include <capillary/errors.hpp>
#include <capillary/laws/lian_rupture.hpp>
#include <capillary/laws/toroidal.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <functional>
#include <istream>
#include <ostream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace capillary::dem::scenario {

/// The test, run step by step. `Law`, `Rupture`: the bridge force law and rupture criterion.
template <class Law = laws::toroidal, class Rupture = laws::lian_rupture>
class hollow_cylinder {
 public:
  using system_type = dem::system<double, Law, Rupture>;
  using vec = typename system_type::vec;

  explicit hollow_cylinder(const cylinder_test& card = {}, const Law& law = {}, const Rupture& rupture = {})
      : card_(validated(card)), sys_(dry_contact(card), liquid_params{}, card.run, law, rupture), law_(law),
        rupture_(rupture) {}

  const cylinder_test& card() const noexcept { return card_; }
  const cylinder_state& state() const noexcept { return st_; }
  cylinder_state& state() noexcept { return st_; }
  const system_type& engine() const noexcept { return sys_; }
  system_type& engine() noexcept { return sys_; }
  phase current_phase() const noexcept { return st_.ph; }
  bool done() const noexcept { return st_.ph == phase::done; }
  std::uint64_t steps() const noexcept { return sys_.steps(); }
  double time() const noexcept { return sys_.time(); }

  /// Builds the packing and the walls (phase generate -> settle).
  void generate() {
    if (st_.ph != phase::generate) throw std::logic_error("hollow_cylinder::generate: already generated");
    const random_column c = random_packing(card_);
    for (std::size_t k = 0; k < c.r.size(); ++k) sys_.add_particle(vec(c.x[k], c.y[k], c.z[k]), c.r[k], card_.rho_s);
    const double r1 = card_.r_max;
    double top = 0;
    for (std::size_t i = 0; i < sys_.size(); ++i) top = std::max(top, double(sys_.position(2)[i]) + r1);
    st_.base = sys_.add_wall(wall<double>::floor(0.0));
    st_.cylinder = sys_.add_wall(wall<double>::cylinder(0.0, 0.0, 0.5 * card_.diameter, 0.0, top + 4 * r1));
    st_.particles_initial = sys_.size();
    st_.packed_mass = c.mass;
    check_post_settle_dt();
    begin_phase(phase::settle);
  }

  /// Advances by one step, taking any phase decision due first. No-op when done.
  void advance() {
    if (st_.ph == phase::generate) generate();
    if (sys_.steps() >= st_.next_check_step) check_point();
    if (st_.ph == phase::done) return;
    sys_.step();
  }

  /// Runs until done or `stop()` returns true (checked between steps). `on_check` is called at
  /// every check point. Returns true when done.
  bool run(const std::function<bool()>& stop = {},
           const std::function<void(const progress_info&)>& on_check = {}) {
    on_check_ = on_check;
    while (!done()) {
      if (stop && stop()) break;
      advance();
    }
    on_check_ = {};
    return done();
  }

  /// Called at every phase transition with the phase just entered (frames for output).
  void set_phase_callback(std::function<void(phase)> f) { on_phase_ = std::move(f); }
  /// Called once when the fill has settled, before the card's friction and liquid are switched
  /// on: save() there writes a packing that start_from_packing() can continue with another card.
  void set_settled_callback(std::function<void()> f) { on_settled_ = std::move(f); }

  /// Continues a packing written by save() in the settled callback with `card`, which may differ
  /// from the packing's card only in what acts after the settle (friction mu and mu_r, liquid,
  /// lift, removal, rest cap, lift damping): the run is then bitwise the one `card` gives from
  /// scratch. Returns the packing's caller's record (save()). Throws checkpoint_error when the
  /// file is not such a packing or a field of the packing part differs (the message names it).
  std::string start_from_packing(std::istream& is, const cylinder_test& card) {
    validate(card);
    std::string record = load(is);
    if (st_.post_settle_pending != 1 || st_.ph != phase::settle)
      throw checkpoint_error("checkpoint: not a settled packing (write one with the settled callback)");
    const char* field = packing_mismatch(card_, card);
    if (field)
      throw checkpoint_error(std::string("packing: the card's ") + field +
                             " differs from the packing's; only what acts after the settle may differ (mu, mu_r, "
                             "liquid, lift, removal, rest cap, lift damping, law parameters)");
    card_ = card;
    // this object's law and criterion, not the packing's (the same type, maybe other parameters)
    const auto differ = [](const auto& x, const auto& y) { return std::memcmp(&x, &y, sizeof x) != 0; };
    if (differ(sys_.law(), law_)) sys_.set_law(law_);
    if (differ(sys_.rupture(), rupture_)) sys_.set_rupture(rupture_);
    check_post_settle_dt();
    apply_post_settle();
    return record;
  }

  /// The particles now: deposit beads tag 0, then (once removed) the stuck beads tag 1.
  io::particle_frame frame() const {
    io::particle_frame f;
    const std::size_t n = sys_.size(), ns = stuck_.r.size();
    f.step = sys_.steps();
    f.time = sys_.time();
    f.resize(n + ns);
    for (std::size_t i = 0; i < n; ++i) {
      f.x[i] = sys_.position(0)[i];
      f.y[i] = sys_.position(1)[i];
      f.z[i] = sys_.position(2)[i];
      f.r[i] = sys_.radius()[i];
      f.vx[i] = sys_.velocity(0)[i];
      f.vy[i] = sys_.velocity(1)[i];
      f.vz[i] = sys_.velocity(2)[i];
    }
    for (std::size_t k = 0; k < ns; ++k) {
      const std::size_t i = n + k;
      f.x[i] = stuck_.x[k];
      f.y[i] = stuck_.y[k];
      f.z[i] = stuck_.z[k];
      f.r[i] = stuck_.r[k];
      f.vx[i] = stuck_.vx[k];
      f.vy[i] = stuck_.vy[k];
      f.vz[i] = stuck_.vz[k];
      f.tag[i] = 1;
    }
    return f;
  }

  /// The repose-angle measurement of the deposit (any phase; meaningful when done()).
  cylinder_result result(const analysis::repose_options& base = {}) const {
    cylinder_result r;
    r.angle_options = base;
    r.angle_options.axis_x = 0;
    r.angle_options.axis_y = 0;
    r.angle_options.base_z = 0;
    r.angle = analysis::measure_repose_angle(sys_.position(0), sys_.position(1), sys_.position(2), sys_.radius(),
                                             r.angle_options);
    r.particles_initial = std::size_t(st_.particles_initial);
    r.deposit = sys_.size();
    r.stuck_to_wall = std::size_t(st_.stuck);
    r.runaway = std::size_t(st_.runaway);
    r.packed_mass = st_.packed_mass;
    r.fill_top = st_.fill_top;
    r.porosity_core = st_.porosity_core;
    r.porosity_bulk = st_.porosity_bulk;
    r.fill_height = st_.fill_height;
    r.steps = sys_.steps();
    r.simulated_s = sys_.time();
    r.t_settled = st_.t_settled;
    r.t_lift = st_.t_lift;
    r.t_removed = st_.t_removed;
    r.settle_capped = st_.settle_capped != 0;
    r.rest_capped = st_.rest_capped != 0;
    r.bridges = sys_.bridges();
    r.wall_bridges = sys_.wall_bridges();
    r.liquid_in_bridges = sys_.liquid_in_bridges();
    r.total_liquid = sys_.total_liquid();
    r.model = card_.liquid.model;
    r.free_liquid = sys_.free_liquid();
    r.initial_liquid = sys_.conserved_liquid_loaded() ? sys_.initial_liquid()
                                                      : card_.liquid.w * st_.packed_mass / card_.liquid.rho_w;
    r.removed_liquid = sys_.liquid_removed();
    r.formations = sys_.bridge_formations();
    r.ruptures = sys_.bridge_ruptures();
    r.rupture_energy = sys_.rupture_energy();
    r.criterion_ruptures = sys_.ruptures();
    r.dropped_energy = sys_.dropped_energy();
    r.dropped_bridges = sys_.drops();
    return r;
  }

  /// Writes the complete state (checkpoint.hpp: card, scenario state, stuck beads, engine)
  /// with `caller_record`, bytes of the caller's own that load() returns as they are. The law
  /// and rupture names go into the header, so that a reader can pick the types before loading.
  void save(std::ostream& os, std::string_view caller_record = {}) const {
    write_checkpoint(os, names(), card_, st_, stuck_, sys_, caller_record);
  }

  /// Restores a state written by save() and returns its caller's record. Reads `is` to its
  /// end; refuses a file whose checksum does not match (checkpoint_error "checkpoint is
  /// corrupt: ...") before it reads any record.
  std::string load(std::istream& is) {
    std::string record = read_checkpoint(is, names(), card_, st_, stuck_, sys_);
    validate(card_);
    // Recomputes the per-particle liquid (not part of the engine blob) so that result() of a
    // finished run reads the right total; forces are restored, so the continuation is unchanged.
    if (sys_.size() > 0) sys_.prepare();
    return record;
  }

 private:
  static checkpoint_header names() { return {Law::name, Rupture::name}; }
  static const cylinder_test& validated(const cylinder_test& c) {
    validate(c);
    return c;
  }
  static contact_params dry_contact(const cylinder_test& c) {
    contact_params p = c.contact;
    p.local_damping = c.settle_damping;
    p.fric = c.settle_fric;
    p.rr_fric = c.settle_rr_fric;
    return p;
  }
  /// A post-settle time step beyond the stability bound of these beads is refused before the
  /// run starts (the engine would refuse it only when the settle ends).
  void check_post_settle_dt() const {
    if (card_.dt_after_settle > 0) validate_dt(card_.dt_after_settle, double(sys_.critical_dt()), "dt_after_settle");
  }
  /// The time step of the current phase: the card's dt while the fill is generated and
  /// settles, its post-settle dt after (cylinder_test::dt_after_settle).
  double phase_dt() const {
    return st_.ph == phase::generate || st_.ph == phase::settle ? card_.run.dt : card_.post_settle_dt();
  }
  std::uint64_t steps_for(double t) const {
    return std::uint64_t(std::llround(std::max(t, 0.0) / phase_dt()));
  }
  void begin_phase(phase p) {
    st_.ph = p;
    st_.phase_start_step = sys_.steps();
    st_.next_check_step = sys_.steps();  // first check at the phase start (stepped over in advance)
    st_.next_check_step += steps_for(card_.check_interval);
    st_.rest_checks = 0;
    st_.clear_checks = 0;
    if (on_phase_) on_phase_(p);
  }
  double phase_time() const { return double(sys_.steps() - st_.phase_start_step) * phase_dt(); }

  bool at_rest_now() const {
    const std::size_t n = sys_.size();
    if (n == 0) return true;
    double msum = 0, rsum = 0;
    for (std::size_t i = 0; i < n; ++i) {
      msum += sys_.mass()[i];
      rsum += sys_.radius()[i];
    }
    const double g = std::sqrt(card_.run.gx * card_.run.gx + card_.run.gy * card_.run.gy + card_.run.gz * card_.run.gz);
    const double ke_limit = card_.rest_ke_factor * double(n) * (msum / double(n)) * g * (2 * rsum / double(n));
    return sys_.kinetic_energy() < ke_limit && sys_.max_speed() < card_.rest_vmax;
  }
  /// A condition true at `checks` consecutive check points (at least one) has held for rest_hold.
  bool held(std::uint64_t checks) const {
    return checks > 0 && double(checks) * card_.check_interval >= card_.rest_hold - 1e-12;
  }
  bool rest_held() {
    st_.rest_checks = at_rest_now() ? st_.rest_checks + 1 : 0;
    return held(st_.rest_checks);
  }

  void remove_runaway() {
    const std::size_t n = sys_.size();
    std::vector<char> rm(n, 0);
    std::size_t k = 0;
    const double R2 = card_.base_radius * card_.base_radius;
    for (std::size_t i = 0; i < n; ++i) {
      const double x = sys_.position(0)[i], y = sys_.position(1)[i];
      if (x * x + y * y > R2) {
        rm[i] = 1;
        ++k;
      }
    }
    if (k) {
      sys_.remove_particles(rm);
      st_.runaway += k;
    }
  }

  /// The lifted cylinder is clear of the deposit: its bottom edge is clearance x 2 r_max above
  /// the top of every bead whose centre is below it, and every bead whose centre is above it
  /// moves with it (|v - v_wall| < rest_vmax: held by the wall, so counted as stuck whenever
  /// the cylinder is removed).
  bool clear_of_deposit(const wall<double>& cyl) const {
    const double zb = cyl.z_bottom, gap = card_.clearance * 2 * card_.r_max;
    const double v2max = card_.rest_vmax * card_.rest_vmax;
    for (std::size_t i = 0; i < sys_.size(); ++i) {
      const double z = sys_.position(2)[i];
      if (z >= zb) {
        const double dx = sys_.velocity(0)[i] - cyl.vx, dy = sys_.velocity(1)[i] - cyl.vy,
                     dz = sys_.velocity(2)[i] - cyl.vz;
        if (!(dx * dx + dy * dy + dz * dz < v2max)) return false;
      } else if (!(z + double(sys_.radius()[i]) + gap <= zb)) {
        return false;
      }
    }
    return true;
  }

  void remove_cylinder() {
    wall<double>& cyl = sys_.walls()[st_.cylinder];
    const std::size_t n = sys_.size();
    std::vector<char> rm(n, 0);
    for (std::size_t i = 0; i < n; ++i) {
      if (double(sys_.position(2)[i]) >= cyl.z_bottom) {
        rm[i] = 1;
        stuck_.x.push_back(sys_.position(0)[i]);
        stuck_.y.push_back(sys_.position(1)[i]);
        stuck_.z.push_back(sys_.position(2)[i]);
        stuck_.r.push_back(sys_.radius()[i]);
        stuck_.vx.push_back(sys_.velocity(0)[i]);
        stuck_.vy.push_back(sys_.velocity(1)[i]);
        stuck_.vz.push_back(sys_.velocity(2)[i]);
        stuck_.tag.push_back(1);
        ++st_.stuck;
      }
    }
    sys_.remove_particles(rm);
    cyl.vz = 0;
    cyl.active = false;
  }

  void check_point() {
    st_.next_check_step = sys_.steps() + steps_for(card_.check_interval);
    const double t_phase = phase_time();
    switch (st_.ph) {
      case phase::settle: {
        const bool rest = rest_held();
        if (rest || t_phase >= card_.settle_max_time - 1e-12) {
          st_.settle_capped = rest ? 0 : 1;
          finish_settle();
        }
        break;
      }
      case phase::wet:
        if (t_phase >= card_.wet_settle_time - 1e-12) start_lift();
        break;
      case phase::lift: {
        remove_runaway();
        const wall<double>& cyl = sys_.walls()[st_.cylinder];
        st_.clear_checks = card_.remove_when_clear && clear_of_deposit(cyl) ? st_.clear_checks + 1 : 0;
        if (held(st_.clear_checks) || cyl.z_bottom >= st_.fill_top + card_.clearance * 2 * card_.r_max) {
          st_.t_removed = sys_.time();
          remove_cylinder();
          begin_phase(phase::rest);
        }
        break;
      }
      case phase::rest: {
        remove_runaway();
        const bool rest = rest_held();
        if (rest || t_phase >= card_.rest_max_time - 1e-12) {
          st_.rest_capped = rest ? 0 : 1;
          st_.t_end = sys_.time();
          begin_phase(phase::done);
        }
        break;
      }
      case phase::generate:
      case phase::done: break;
    }
    if (on_check_) {
      progress_info p{st_.ph, sys_.steps(), sys_.time(), sys_.kinetic_energy(), sys_.max_speed(),
                      sys_.walls().size() > st_.cylinder ? double(sys_.walls()[st_.cylinder].z_bottom) : 0.0,
                      sys_.size(), sys_.contacts(), sys_.bridges(), sys_.rebuilds()};
      on_check_(p);
    }
  }

  /// The fill has settled: measure it, offer the packing (on_settled_), then switch to the
  /// card's friction and liquid.
  void finish_settle() {
    st_.t_settled = sys_.time();
    double top = 0;
    for (std::size_t i = 0; i < sys_.size(); ++i)
      top = std::max(top, double(sys_.position(2)[i]) + double(sys_.radius()[i]));
    st_.fill_top = top;
    analysis::packing_options po;
    po.bore_radius = 0.5 * card_.diameter;
    try {
      const analysis::packing_result pk = analysis::measure_packing(sys_.position(0), sys_.position(1),
                                                                    sys_.position(2), sys_.radius(), po);
      st_.porosity_core = pk.porosity_core;
      st_.porosity_bulk = pk.porosity_bulk;
      st_.fill_height = pk.fill_height;
    } catch (const invalid_argument&) {  // a fill too shallow for a core: no porosity figures
      st_.porosity_core = st_.porosity_bulk = st_.fill_height = 0;
    }
    st_.post_settle_pending = 1;
    if (on_settled_) on_settled_();
    apply_post_settle();
  }
  /// From the settle's friction to the card's (still damped until the lift), liquid on.
  void apply_post_settle() {
    st_.post_settle_pending = 0;
    contact_params c = card_.contact;
    c.local_damping = card_.settle_damping;
    sys_.set_contact(c);
    if (card_.post_settle_dt() != card_.run.dt) {  // (dt_after_settle: the engine steps with it from here)
      run_params r = card_.run;
      r.dt = card_.post_settle_dt();
      sys_.set_run(r);
    }
    if (card_.liquid.w > 0) {
      sys_.set_liquid(card_.liquid);
      begin_phase(phase::wet);
    } else {
      start_lift();
    }
  }

  void start_lift() {
    contact_params c = card_.contact;  // local damping 0 (or the card's value) from here on
    sys_.set_contact(c);
    sys_.walls()[st_.cylinder].vz = card_.lift_speed;
    st_.t_lift = sys_.time();
    begin_phase(phase::lift);
  }

  cylinder_test card_;
  system_type sys_;
  Law law_;
  Rupture rupture_;
  cylinder_state st_{};
  io::particle_frame stuck_;
  std::function<void(const progress_info&)> on_check_;
  std::function<void(phase)> on_phase_;
  std::function<void()> on_settled_;
};

}  // namespace capillary::dem::scenario
