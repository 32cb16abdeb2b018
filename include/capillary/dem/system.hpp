// SPDX-License-Identifier: MIT
/// \file
/// \brief The DEM system: spheres in structure-of-arrays storage, walls, set-up, the
///        velocity-Verlet step and the observables. Capillary bridges through any law of the
///        library, OpenMP threads.
///
/// Reference: docs/dem-model.md (contact model, bridges), docs/theory.md (paper Eqs. 1-7,
///            conventions), docs/dem.md (defaults, deviations, determinism).
/// The parts live beside it: neighbor_list.hpp (cells, the pair list and its records),
/// wall_records.hpp (particle-wall records), interactions.hpp (the pair and wall kernels),
/// kick_drift.hpp (the first half kick and drift, wall motion, liquid shares),
/// force_pass.hpp (every particle's sum in one canonical order, any thread count),
/// threads.hpp (chunks, balancer, sync slots), state_blob.hpp (serialize() /
/// deserialize()), params.hpp (parameters and their checks).
///
/// Step (velocity Verlet, the half-kick scheme of LAMMPS fix nve/sphere, docs/dem-model.md
/// section 6), numbered as in step():
///     (1) walls += dt v_wall
///     (2) v += dt/2 F/m, w += dt/2 T/I, x += dt v
///     (3) rebuild the pair list if a particle moved more than skin/2 since the last build
///     (4) F, T = contacts (using the half-step velocities) + bridges + walls + gravity
///     (5) v += dt/2 F/m, w += dt/2 T/I
///
/// Determinism: results are bitwise identical for any number of threads (force_pass.hpp).
/// Liquid: bridge volumes use the bridge counts N_i of the previous step (docs/dem-model.md
/// section 8), so nothing depends on the order in which pairs are visited. The conserved
/// model (liquid_model::conserved, liquid_conserved.hpp) adds a serial sweep before and after
/// the force pass (docs/liquid-migration.md).
#pragma once

#include <capillary/bound_law.hpp>
#include <capillary/bridge_energy.hpp>
#include <capillary/constants.hpp>
#include <capillary/errors.hpp>
#include <capillary/fluid.hpp>
#include <capillary/geometry.hpp>
#include <capillary/laws/lian_rupture.hpp>
#include <capillary/laws/toroidal.hpp>
#include <capillary/liquid.hpp>
#include <capillary/units.hpp>

#include <capillary/dem/bridge_list.hpp>
#include <capillary/dem/contact.hpp>
#include <capillary/dem/force_pass.hpp>
#include <capillary/dem/interactions.hpp>
#include <capillary/dem/kick_drift.hpp>
#include <capillary/dem/liquid_conserved.hpp>
#include <capillary/dem/neighbor_list.hpp>
#include <capillary/dem/pair_state.hpp>
#include <capillary/dem/params.hpp>
#include <capillary/dem/state_blob.hpp>
#include <capillary/dem/threads.hpp>
#include <capillary/dem/vec3.hpp>
#include <capillary/dem/wall_records.hpp>
#include <capillary/dem/walls.hpp>

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <istream>
#include <limits>
#include <ostream>
#include <type_traits>
#include <vector>

namespace capillary::dem {

/// The DEM system. `S`: float type; `Law`: a capillary force law of the library;
/// `Rupture`: a rupture criterion.
template <class S = double, class Law = laws::toroidal, class Rupture = laws::lian_rupture>
class system : public liquid_accounts<system<S, Law, Rupture>, S> {
  using accounts = liquid_accounts<system, S>;
  friend accounts;
  using accounts::free_, accounts::k_, accounts::liquid_loaded_, accounts::initial_liquid_, accounts::events_,
      accounts::conserved, accounts::conserved_sweeps, accounts::eq6_liquid, accounts::conserved_view;

 public:
  using scalar = S;
  using vec = Eigen::Matrix<S, 3, 1>;
  using index = std::uint32_t;
  using policy = raw<S>;
  static_assert(std::is_floating_point_v<S>, "capillary::dem::system needs a float type");
  static_assert(std::is_trivially_copyable_v<Law> && std::is_trivially_copyable_v<Rupture>,
                "laws are serialised byte-wise");

  /// Throws capillary::invalid_argument for parameters out of range (validate_params()).
  explicit system(const contact_params& contact = {}, const liquid_params& liquid = {}, const run_params& run = {},
                  const Law& law = {}, const Rupture& rupture = {})
      : contact_(contact), liquid_(liquid), run_(run), law_(law), rupture_(rupture) {
    validate_params(contact_, liquid_, run_);
  }

  // ---- setup ---------------------------------------------------------------------------

  /// Adds a sphere of radius r and density rho at x with velocity v and angular velocity w.
  /// Returns its index (indices are stable until remove_particles()).
  index add_particle(const vec& x, S r, S rho, const vec& v = vec::Zero(), const vec& w = vec::Zero()) {
    check::positive("radius", double(r), "m");
    check::positive("density", double(rho), "kg/m^3");
    for (int k = 0; k < 3; ++k) check::finite("position", double(x[k]), "m");
    const S pi = constants<S>::pi;
    const S m = S(4) / S(3) * pi * r * r * r * rho;
    const S I = S(2) / S(5) * m * r * r;
    x_[0].push_back(x[0]); x_[1].push_back(x[1]); x_[2].push_back(x[2]);
    v_[0].push_back(v[0]); v_[1].push_back(v[1]); v_[2].push_back(v[2]);
    w_[0].push_back(w[0]); w_[1].push_back(w[1]); w_[2].push_back(w[2]);
    for (int k = 0; k < 3; ++k) { f_[k].push_back(S(0)); t_[k].push_back(S(0)); x0_[k].push_back(x[k]); }
    r_.push_back(r); rho_.push_back(rho); m_.push_back(m); inv_m_.push_back(S(1) / m); inv_I_.push_back(S(1) / I);
    liq_.push_back(S(0)); share_.push_back(S(0)); nb_prev_.push_back(0); nb_next_.push_back(0);
    k_.push_back(0);
    // conserved liquid already loaded: the new particle brings its Eq. 6 liquid
    const S liquid = liquid_loaded_ ? eq6_liquid(r_.size() - 1) : S(0);
    free_.push_back(liquid);
    initial_liquid_ += double(liquid);
    list_.add_particle();  // no pairs until the next rebuild
    wall_rec_.add_particle();
    list_dirty_ = true;
    forces_valid_ = false;
    prepared_ = false;
    return index(r_.size() - 1);
  }

  /// Adds a wall; returns its index.
  std::size_t add_wall(const wall<S>& w) {
    walls_.push_back(w);
    wall_rec_.add_wall(size());
    prepared_ = false;
    return walls_.size() - 1;
  }
  /// The walls (change velocity or `active` freely between steps; do not add through here).
  std::vector<wall<S>>& walls() noexcept { return walls_; }
  const std::vector<wall<S>>& walls() const noexcept { return walls_; }

  /// Removes the particles with remove[i] != 0 (e.g. runaway beads). Indices of the others
  /// shift down in order; their contact/bridge history is kept.
  void remove_particles(const std::vector<char>& remove) {
    const std::size_t n = size();
    if (remove.size() != n) throw invalid_argument("remove.size()", double(remove.size()), "== particle count");
    std::vector<index> map(n, neighbor_list<S>::none);
    index k = 0;
    for (std::size_t i = 0; i < n; ++i)
      if (!remove[i]) map[i] = k++;
    if (k == n) return;
    if (liquid_loaded_) this->conserved_remove(remove);
    auto compact = [&](auto& a) {
      for (std::size_t i = 0; i < n; ++i)
        if (map[i] != neighbor_list<S>::none) a[map[i]] = a[i];
      a.resize(k);
    };
    for (int d = 0; d < 3; ++d) { compact(x_[d]); compact(v_[d]); compact(w_[d]); compact(f_[d]); compact(t_[d]); compact(x0_[d]); }
    compact(r_); compact(rho_); compact(m_); compact(inv_m_); compact(inv_I_); compact(liq_); compact(share_);
    compact(nb_prev_); compact(nb_next_); compact(free_); compact(k_);
    wall_rec_.for_each(compact);
    list_.compact(map);
    out_.resize(list_.pairs());
    pc_valid_ = false;
  }

  /// Replaces the contact parameters (validated).
  void set_contact(const contact_params& c) { validate(c); contact_ = c; prepared_ = false; }
  /// Replaces the liquid parameters (validated). Bridges form at the next contact.
  void set_liquid(const liquid_params& l) { validate(l); liquid_ = l; prepared_ = false; list_dirty_ = true; }
  /// Replaces the run parameters (dt is checked at the next step).
  void set_run(const run_params& r) { validate(r); run_ = r; prepared_ = false; list_dirty_ = true; }
  /// Replaces the force law / rupture criterion.
  void set_law(const Law& l) { law_ = l; prepared_ = false; }
  void set_rupture(const Rupture& r) { rupture_ = r; prepared_ = false; list_dirty_ = true; }

  const contact_params& contact() const noexcept { return contact_; }
  const liquid_params& liquid() const noexcept { return liquid_; }
  const run_params& run_parameters() const noexcept { return run_; }
  const Law& law() const noexcept { return law_; }
  const Rupture& rupture() const noexcept { return rupture_; }

  /// Critical time step sqrt(m_min / kn_max), kn_max = pi E* r_max (the particle-wall
  /// stiffness of the largest particle, twice any particle-particle kn; docs/dem-model.md section 6).
  S critical_dt() const {
    if (size() == 0) return std::numeric_limits<S>::infinity();
    const S m_min = *std::min_element(m_.begin(), m_.end());
    const S r_max = *std::max_element(r_.begin(), r_.end());
    return std::sqrt(m_min / (constants<S>::pi * S(contact_.emod) * r_max));
  }
  /// The time step c * critical_dt() (c = dt_recommended_fraction by default).
  S recommended_dt(double c = dt_recommended_fraction) const { return S(c) * critical_dt(); }

  /// Validates dt, builds the list and evaluates the initial forces if needed (step() calls
  /// it; call it explicitly to get the setup forces, e.g. before reading contact counts).
  void prepare() {
    if (!prepared_) {
      validate_dt(run_.dt, double(critical_dt()));
      coeffs_ = make_contact_coeffs<S>(contact_, run_.dt);
      pc_valid_ = false;
      validate_viscous_dt(run_.dt, liquid_, min_mass_per_radius(m_, r_));
      fluid_ = advancing_fluid<S>(liquid_);
      kernel_ = bind(law_, fluid_);
      fluid_r_ = receding_fluid<S>(liquid_);  // hysteresis and viscosity (interactions.hpp)
      kernel_r_ = bind(law_, fluid_r_);
      for (std::size_t i = 0; i < size(); ++i) liq_[i] = wet() ? eq6_liquid(i) : S(0);
      wall_rec_.resize(size());
      if (conserved() && wet() && !liquid_loaded_) this->load_conserved_liquid();
      prepared_ = true;
    }
    if (list_dirty_) build_list();
    if (!forces_valid_) compute_forces(false);
  }

  // ---- running ---------------------------------------------------------------------------

  /// One velocity-Verlet step, (1) to (5) of the file comment. Throws
  /// capillary::invalid_argument for an unstable dt. The threads run (2), then after one
  /// barrier (the largest displacement decides (3)) the force pass (4) with the second half
  /// kick (5) fused into it (force_pass.hpp), all in one parallel region; a rebuild leaves
  /// the region, rebuilds and runs (4) and (5) in a region of its own (compute_forces()).
  void step() {
    prepare();
    const std::ptrdiff_t n = std::ptrdiff_t(size());
    const S dt = S(run_.dt);
    const S half_skin = S(0.5) * S(run_.skin);
    const S limit = half_skin * half_skin;
    move_walls(walls_, dt);  // (1) walls += dt v_wall
    const drift_view<S> particles = drift();
    const pass_data pass = begin_force_pass(true);
    bool rebuild = false;
    const bool sweeps = conserved_sweeps();
    std::ptrdiff_t team = 1;
    const int want = n >= parallel_min_particles ? max_threads() : 1;
    (void)want;  // unused without OpenMP
    CAPILLARY_DEM_PRAGMA(omp parallel num_threads(want) if (want > 1))
    {
      const auto [t, nt] = thread_slot::current();
      if (t == 0) team = nt;
      busy_clock busy(nt > 1 && partition_.balancing());  // the balancer's input
      const auto [lo, hi] = partition_.chunk(t, nt, n);
      // (2) v += dt/2 F/m, w += dt/2 T/I, x += dt v, and V_i/N_i of Eq. 5 for this step
      work_.sync.maxd2(std::size_t(t)) = half_kick_and_drift(particles, lo, hi, dt);
      update_shares(lo, hi);
      busy.pause();
      CAPILLARY_DEM_PRAGMA(omp barrier)
      busy.resume();
      // (3) a particle moved more than skin/2 since the last build: the list needs a rebuild
      if (work_.sync.team_maxd2(work_.sync.maxd2(std::size_t(t)), nt) > limit) {
        if (t == 0) rebuild = true;
      } else {
        if (sweeps) {  // conserved liquid: the candidates and offers of this pass, serially
          if (t == 0) conserved_candidates(conserved_view());
          CAPILLARY_DEM_PRAGMA(omp barrier)
        }
        force_pass(pass, t, nt, lo, hi, busy);  // (4) F, T; (5) v += dt/2 F/m, w += dt/2 T/I
        busy.pause();
        work_.sync.busy(std::size_t(t)) = busy.seconds();
      }
    }
    if (rebuild) {
      build_list();          // (3) the list at the new positions
      compute_forces(true);  // (4) F, T; (5) v += dt/2 F/m, w += dt/2 T/I
    } else {
      end_force_pass();
      if (team > 1) partition_.balance(int(team), size(), [&](std::size_t t) { return work_.sync.busy(t); });
    }
    ++steps_;
    time_ += run_.dt;
  }

  /// n steps.
  void run(std::uint64_t n) { for (std::uint64_t k = 0; k < n; ++k) step(); }

  // ---- threads (thread_partition: the results do not depend on the chunks) ----------------

  /// Sizes the chunks by measured speed (default) or keeps them equal.
  void balance_threads(bool on) { partition_.set_balancing(on); }
  /// Fixes the chunks: bounds = {0, b_1, ..., n} (nondecreasing, one entry per thread + 1)
  /// and switches balancing off; an empty vector returns to equal chunks. Used when the
  /// team has bounds.size() - 1 threads and the system bounds.back() particles.
  void set_thread_split(const std::vector<std::size_t>& bounds) { partition_.fix(bounds); }
  /// The chunk bounds of the last balanced or fixed split (empty: equal chunks).
  std::vector<std::size_t> thread_split() const { return partition_.split(); }

  // ---- state -------------------------------------------------------------------------

  std::size_t size() const noexcept { return r_.size(); }
  std::uint64_t steps() const noexcept { return steps_; }
  double time() const noexcept { return time_; }
  std::uint64_t rebuilds() const noexcept { return rebuilds_; }

  /// Structure-of-arrays access; component d = 0, 1, 2 for x, y, z.
  const std::vector<S>& position(int d) const { return x_[d]; }
  const std::vector<S>& velocity(int d) const { return v_[d]; }
  const std::vector<S>& angular_velocity(int d) const { return w_[d]; }
  const std::vector<S>& force(int d) const { return f_[d]; }
  const std::vector<S>& torque(int d) const { return t_[d]; }
  const std::vector<S>& radius() const { return r_; }
  const std::vector<S>& mass() const { return m_; }
  const std::vector<S>& density() const { return rho_; }
  /// Liquid carried by each particle, V_i (Eq. 6, corrected) [m^3] (valid after prepare()).
  const std::vector<S>& liquid_per_particle_volume() const { return liq_; }
  /// Liquid bridges of each particle at the end of the last step (N_i, walls included).
  const std::vector<std::uint32_t>& bridge_counts() const { return nb_prev_; }
  vec position_of(index i) const { return {x_[0][i], x_[1][i], x_[2][i]}; }
  vec velocity_of(index i) const { return {v_[0][i], v_[1][i], v_[2][i]}; }
  vec angular_velocity_of(index i) const { return {w_[0][i], w_[1][i], w_[2][i]}; }
  /// Sets position / velocity / angular velocity of particle i (forces are kept).
  void set_position(index i, const vec& x) { for (int d = 0; d < 3; ++d) x_[d][i] = x[d]; }
  void set_velocity(index i, const vec& v) { for (int d = 0; d < 3; ++d) v_[d][i] = v[d]; }
  void set_angular_velocity(index i, const vec& w) { for (int d = 0; d < 3; ++d) w_[d][i] = w[d]; }

  // ---- observables ---------------------------------------------------------------------

  /// Translational kinetic energy sum m v^2 / 2 [J].
  double kinetic_energy() const {
    double e = 0;
    for (std::size_t i = 0; i < size(); ++i)
      e += 0.5 * double(m_[i]) * (double(v_[0][i]) * v_[0][i] + double(v_[1][i]) * v_[1][i] + double(v_[2][i]) * v_[2][i]);
    return e;
  }
  /// Rotational kinetic energy sum I w^2 / 2 [J].
  double rotational_energy() const {
    double e = 0;
    for (std::size_t i = 0; i < size(); ++i)
      e += 0.5 / double(inv_I_[i]) * (double(w_[0][i]) * w_[0][i] + double(w_[1][i]) * w_[1][i] + double(w_[2][i]) * w_[2][i]);
    return e;
  }
  /// Total linear momentum [kg m/s].
  Eigen::Vector3d momentum() const {
    Eigen::Vector3d p = Eigen::Vector3d::Zero();
    for (std::size_t i = 0; i < size(); ++i)
      for (int d = 0; d < 3; ++d) p[d] += double(m_[i]) * double(v_[d][i]);
    return p;
  }
  /// Largest particle speed [m/s].
  double max_speed() const {
    double m = 0;
    for (std::size_t i = 0; i < size(); ++i)
      m = std::max(m, std::sqrt(double(v_[0][i]) * v_[0][i] + double(v_[1][i]) * v_[1][i] + double(v_[2][i]) * v_[2][i]));
    return m;
  }

  /// Pairs in the neighbour list (each pair once).
  std::size_t pairs() const noexcept { return list_.pairs(); }
  /// Touching particle-particle pairs at the last force evaluation.
  std::size_t contacts() const { return count_pairs([](const pair_state<S>& h) { return h.touching != 0; }); }
  /// Particle-particle liquid bridges.
  std::size_t bridges() const { return count_pairs([](const pair_state<S>& h) { return h.bridged != 0; }); }
  /// Touching particle-wall couples (all walls).
  std::size_t wall_contacts() const { return wall_rec_.count([](const pair_state<S>& h) { return h.touching != 0; }); }
  /// Particle-wall liquid bridges (all walls).
  std::size_t wall_bridges() const { return wall_rec_.count([](const pair_state<S>& h) { return h.bridged != 0; }); }
  /// Whether particle i touches / is bridged to wall k.
  bool wall_contact(std::size_t k, index i) const { return wall_rec_.hist[k][i].touching != 0; }
  bool wall_bridge(std::size_t k, index i) const { return wall_rec_.hist[k][i].bridged != 0; }
  /// Energy dissipated by bridge ruptures since the start of the run [J]: per rupture (at the
  /// criterion's distance L_r; particle pairs and walls) the work of the capillary force from
  /// contact to L_r at the bridge's volume at rupture, W(0) = integral_0^{L_r} F(s, V) ds
  /// (bridge_energy.hpp; docs/dem-model.md, "Energy dissipated by ruptures"). Bookkeeping only:
  /// it changes no force. Bitwise the same for any thread count; kept by serialize().
  double rupture_energy() const noexcept { return rupture_energy_; }
  /// Bridge ruptures since the start of the run (particle pairs and walls; the ones that
  /// rupture_energy() counts).
  std::uint64_t ruptures() const noexcept { return ruptures_; }
  /// Energy released by particle-wall bridges dropped before their rupture distance since the
  /// start of the run [J]: a bead leaving the wall's extent (below the lifted cylinder's rim)
  /// or the wall switched off (the cylinder removed) ends its bridge at gap h < L_r; per drop
  /// the work the bridge would still have done, W(max(h, 0)) = integral_{max(h,0)}^{L_r} F ds
  /// at its volume (the fluid as for rupture_energy()). Not counted in rupture_energy(); bridges
  /// of removed particles are counted in neither. Bitwise the same for any thread count.
  double dropped_energy() const noexcept { return dropped_energy_; }
  /// Wall bridges dropped before their rupture distance since the start (dropped_energy()).
  std::uint64_t drops() const noexcept { return drops_; }
  // liquid_in_bridges(), total_liquid(), free_liquid() and the conserved model's accessors:
  // the base liquid_accounts (liquid_conserved.hpp)
  /// Neighbour-search cutoff beyond r_i + r_j: the largest rupture distance plus the skin (a
  /// wet list then keeps only the pairs within the skin and the bridged ones, neighbor_list).
  S list_margin() const { return this->max_rupture_distance() + S(run_.skin); }
  // max_rupture_distance(): liquid_accounts (liquid_conserved.hpp)

  // ---- checkpoint ------------------------------------------------------------------------

  /// Writes the complete state (parameters, particles, walls, pair list with contact and
  /// bridge history, forces, counters) as a binary blob (state_blob.hpp). deserialize() of
  /// it continues bitwise identically. Same build (scalar type, endianness) only.
  void serialize(std::ostream& os) const { blob::write_state(os, *this); }

  /// Restores a state written by serialize() (replaces everything, parameters included).
  void deserialize(std::istream& is) {
    blob::read_state(is, *this);
    const std::size_t n = size();
    liq_.assign(n, S(0)); share_.assign(n, S(0)); nb_next_.assign(n, 0); k_.assign(n, 0);
    wall_rec_.invalidate();
    out_.assign(list_.pairs(), {});
    list_.build_incoming();
    validate_params(contact_, liquid_, run_);
    prepared_ = false;
    pc_valid_ = false;
  }

 private:
  template <class Archive, class System>
  friend void blob::state_fields(Archive&, System&);
  template <class System>
  friend void blob::check_state(const System&);
  template <class System>
  friend std::vector<bridge_info> bridge_list(const System&);
  using pass_data = force_pass_data<S, bound_law<Law, policy>, Rupture>;

  bool wet() const noexcept { return liquid_.w > 0; }
  /// rho_s of Eq. 6: the particle's density unless liquid_params::rho_s overrides it.
  S solid_density(std::size_t i) const noexcept { return liquid_.rho_s > 0 ? S(liquid_.rho_s) : rho_[i]; }

  template <class P>
  std::size_t count_pairs(P pred) const { return std::size_t(std::count_if(list_.hist.begin(), list_.hist.end(), pred)); }

  // ---- the parts of a step -------------------------------------------------------------

  drift_view<S> drift() noexcept {
    return {{x_[0].data(), x_[1].data(), x_[2].data()}, {v_[0].data(), v_[1].data(), v_[2].data()},
            {w_[0].data(), w_[1].data(), w_[2].data()}, {f_[0].data(), f_[1].data(), f_[2].data()},
            {t_[0].data(), t_[1].data(), t_[2].data()}, inv_m_.data(), inv_I_.data(),
            {x0_[0].data(), x0_[1].data(), x0_[2].data()}};
  }
  /// V_i/N_i of Eq. 5 for this step's bridges, particles [lo, hi) (kick_drift.hpp).
  void update_shares(std::ptrdiff_t lo, std::ptrdiff_t hi) noexcept {
    if (wet() && !conserved())
      dem::update_shares(liq_.data(), nb_prev_.data(), share_.data(),
                         liquid_.convention == liquid_convention::printed, lo, hi);
  }

  /// Rebuilds the neighbour list at the current positions (neighbor_list::build()).
  void build_list() {
    list_.build(x_, r_, list_margin(), S(run_.skin));
    for (int d = 0; d < 3; ++d) x0_[d] = x_[d];
    out_.resize(list_.pairs());
    pc_valid_ = false;
    list_dirty_ = false;
    ++rebuilds_;
  }

  particle_view<S> view() const noexcept {
    return {{x_[0].data(), x_[1].data(), x_[2].data()}, {v_[0].data(), v_[1].data(), v_[2].data()},
            {w_[0].data(), w_[1].data(), w_[2].data()}, r_.data(), m_.data(), inv_m_.data(), share_.data(),
            liq_.data()};
  }

  /// Forces, torques and bridge counts; then (when `kick`) the second half kick. Opens its
  /// own parallel region (step() runs force_pass() inside the drift's region instead).
  void compute_forces(bool kick) {
    const std::ptrdiff_t n = std::ptrdiff_t(size());
    const pass_data pass = begin_force_pass(kick);
    if (conserved_sweeps()) conserved_candidates(conserved_view());
    const int want = n >= parallel_min_particles ? max_threads() : 1;
    (void)want;
    CAPILLARY_DEM_PRAGMA(omp parallel num_threads(want) if (want > 1))
    {
      const auto [t, nt] = thread_slot::current();
      const auto [lo, hi] = partition_.chunk(t, nt, n);
      update_shares(lo, hi);
      CAPILLARY_DEM_PRAGMA(omp barrier)
      busy_clock untimed(false);
      force_pass(pass, t, nt, lo, hi, untimed);
    }
    end_force_pass();
  }

  /// The liquid side of the interactions (interactions.hpp's bridge_model) as the force pass
  /// and bridge_list() read it; `on`: bridges on.
  bridge_model<S, bound_law<Law, policy>, Rupture> liquid_model(bool on) const noexcept {
    return {kernel_,    rupture_,   fluid_r_,  on, conserved(), liquid_.bridge_max_fraction, liquid_.bridge_min_fraction,
            kernel_r_,  has_hysteresis(liquid_), liquid_.viscosity > 0, viscous_bridge{liquid_.viscous_min_gap_ratio}};
  }

  /// Serial set-up of a force pass (derived per-pair constants, wall records, scratch, the
  /// pass number the threads signal with); returns what the threads read.
  pass_data begin_force_pass(bool kick) {
    if (!pc_valid_) {  // per-pair contact constants, after a rebuild or a parameter change
      fill_pair_coeffs(list_.start, list_.partner, view(), coeffs_, pc_);
      pc_valid_ = true;
    }
    wall_rec_.prepare_pass();
    work_.begin(std::size_t(max_threads()), list_.most_pairs);
    const bool liquid_on = wet();
    return pass_data{view(), {f_[0].data(), f_[1].data(), f_[2].data()}, {t_[0].data(), t_[1].data(), t_[2].data()},
                     {v_[0].data(), v_[1].data(), v_[2].data()}, {w_[0].data(), w_[1].data(), w_[2].data()},
                     inv_I_.data(), nb_next_.data(),
                     list_.start.data(), list_.partner.data(), list_.in_start.data(), list_.in_pair.data(),
                     list_.in_i.data(), list_.hist.data(), pc_.data(), out_.data(),
                     coeffs_, liquid_model(liquid_on), liquid_model(liquid_on && liquid_.wall_bridges),
                     {S(run_.gx), S(run_.gy), S(run_.gz)}, S(contact_.local_damping), S(0.5) * S(run_.dt), kick,
                     walls_.data(), walls_.size(), wall_rec_.records(), wall_rec_.live(),
                     work_.cand.data(), work_.cand_i.data(), work_.cand_d.data(), work_.ev.data(), work_.cbeg.data(),
                     work_.batch.data(), work_.ruptures.data(), std::uint64_t(list_.pairs()),
                     std::uint64_t(size()), &work_.sync, work_.pass};
  }
  void end_force_pass() {
    log_ruptures();
    if (conserved_sweeps()) conserved_settle(conserved_view(), liquid_.bridge_max_fraction, events_);
    nb_prev_.swap(nb_next_);
    forces_valid_ = true;
  }

  /// The energy of this pass's ruptures (docs/dem-model.md, "Energy dissipated by ruptures"),
  /// summed serially in the order of the events' keys (pairs in list order, then walls), so
  /// that the total does not depend on the threads: per rupture the bridge energy from contact
  /// to the rupture distance, W(0) = integral_0^{L_r} F(s, V) ds (bridge_energy.hpp), with the
  /// bridge's volume V at rupture and the law bound to the fluid the rupture criterion reads
  /// (the receding angle with hysteresis).
  void log_ruptures() {
    std::size_t count = 0;
    for (const auto& r : work_.ruptures) count += r.size();
    if (count == 0) return;
    auto& all = rupture_scratch_;
    all.clear();
    for (const auto& r : work_.ruptures) all.insert(all.end(), r.begin(), r.end());
    std::sort(all.begin(), all.end(), [](const auto& a, const auto& b) { return a.key < b.key; });
    for (const rupture_event<S>& e : all) {
      // a rupture at L_r: W(0); a wall bridge dropped at gap h < L_r: W(max(h, 0)), the work it had left
      ++(e.dropped ? drops_ : ruptures_);
      if (!(e.volume > S(0))) continue;
      const S h = e.gap > S(0) ? e.gap : S(0);  // 0 for every rupture event
      const pair_geometry<policy> g =
          e.wall ? pair_geometry<policy>::sphere_wall(e.r1, h) : pair_geometry<policy>::spheres(e.r1, e.r2, h);
      (e.dropped ? dropped_energy_ : rupture_energy_) += double(bridge_energy(kernel_r_.law(), g, fluid_r_, e.volume, rupture_));
    }
  }

  // ---- storage ---------------------------------------------------------------------------

  contact_params contact_;
  liquid_params liquid_;
  run_params run_;
  Law law_;
  Rupture rupture_;
  contact_coeffs<S> coeffs_{};
  fluid<policy> fluid_{};
  bound_law<Law, policy> kernel_{};  ///< law_ bound to fluid_ (prepare(); derived, not serialised)
  fluid<policy> fluid_r_{};          ///< receding angle and viscosity (receding_fluid(); derived)
  bound_law<Law, policy> kernel_r_{};  ///< law_ bound to fluid_r_ (derived, not serialised)

  // particles (structure of arrays): position, velocity, angular velocity, force, torque,
  // position at the last list build
  std::vector<S> x_[3], v_[3], w_[3], f_[3], t_[3], x0_[3];
  std::vector<S> r_, rho_, m_, inv_m_, inv_I_, liq_;
  std::vector<S> share_;  ///< V_i / N_i of Eq. 5 for this step (update_shares(); derived, not serialised)
  std::vector<std::uint32_t> nb_prev_, nb_next_;  ///< bridge counts N_i: last step's, this step's

  std::vector<wall<S>> walls_;
  wall_records<S> wall_rec_;  ///< per wall: one record per particle

  neighbor_list<S> list_;
  std::vector<contact_pair_base<S>> pc_;  ///< per list pair, derived (not serialised)
  std::vector<pair_out<S>> out_;          ///< per list pair: cross-chunk results
  force_pass_workspace<S> work_;          ///< the threads' slots and scratch
  thread_partition partition_;  ///< thread chunks (derived, not serialised)

  std::uint64_t steps_ = 0, rebuilds_ = 0;
  double time_ = 0;
  double rupture_energy_ = 0;      ///< energy dissipated by ruptures since the start [J]
  std::uint64_t ruptures_ = 0;     ///< ruptures since the start (pairs and walls)
  double dropped_energy_ = 0;      ///< energy of wall bridges dropped before L_r since the start [J]
  std::uint64_t drops_ = 0;        ///< wall bridges dropped before L_r since the start
  std::vector<rupture_event<S>> rupture_scratch_;  ///< log_ruptures()' merged list
  bool list_dirty_ = true, forces_valid_ = false, prepared_ = false, pc_valid_ = false;
};

/// The force pass of the default engine, system<double> (toroidal law, Lian rupture).
using default_force_pass_data = force_pass_data<double, bound_law<laws::toroidal, raw<double>>, laws::lian_rupture>;

#if defined(CAPILLARY_DEM_DEFAULT_FORCE_PASS_COMPILED)
// Compiled once elsewhere (explicit instantiation, e.g. the project's capillary_dem_default
// library): a translation unit that steps a system<double> then only calls it. It is the largest
// function of the engine to optimise; the result is the same code, so the same bits.
extern template void force_pass(const default_force_pass_data&, std::ptrdiff_t, std::ptrdiff_t, std::ptrdiff_t,
                                std::ptrdiff_t, busy_clock&) noexcept;
#endif

}  // namespace capillary::dem
