// SPDX-License-Identifier: MIT
/// \file
/// \brief The DEM system: spheres in structure-of-arrays storage, walls, a linked-cell
///        Verlet list with contact and bridge history, the rrlinear contact model,
///        capillary bridges through any law of the library, velocity Verlet, OpenMP.
///
/// Reference: docs/dem-model.md (contact model, bridges), docs/theory.md (paper Eqs. 1-7,
///            conventions), docs/dem.md (defaults, deviations, determinism).
///
/// Step (velocity Verlet, the half-kick scheme of LAMMPS fix nve/sphere, docs/dem-model.md section 6):
///     v += dt/2 F/m, w += dt/2 T/I, x += dt v, walls += dt v_wall
///     rebuild the pair list if a particle moved more than skin/2 since the last build
///     F, T = contacts (using the half-step velocities) + bridges + walls + gravity
///     v += dt/2 F/m, w += dt/2 T/I
///
/// Determinism: the half list holds each pair (i, j), i < j, once, sorted by i then j.
/// Every particle's force is summed in one canonical order (its pairs' reactions in pair
/// order, its own pairs in order, walls, gravity) whatever the thread chunks are (see
/// compute_forces()), so results are bitwise identical for any number of threads.
/// Liquid: bridge volumes use the bridge counts N_i of the previous step (docs/dem-model.md section 8),
/// so nothing depends on the order in which pairs are visited.
#pragma once

#include <capillary/bound_law.hpp>
#include <capillary/bridge.hpp>
#include <capillary/constants.hpp>
#include <capillary/errors.hpp>
#include <capillary/fluid.hpp>
#include <capillary/geometry.hpp>
#include <capillary/laws/lian_rupture.hpp>
#include <capillary/laws/toroidal.hpp>
#include <capillary/liquid.hpp>
#include <capillary/units.hpp>

#include <capillary/dem/contact.hpp>
#include <capillary/dem/params.hpp>
#include <capillary/dem/vec3.hpp>
#include <capillary/dem/walls.hpp>

#include <Eigen/Core>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <istream>
#include <limits>
#include <memory>
#include <numeric>
#include <ostream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <type_traits>
#include <vector>

#if defined(_OPENMP)
#  include <omp.h>
#  define CAPILLARY_DEM_PRAGMA(x) _Pragma(#x)
#else
#  define CAPILLARY_DEM_PRAGMA(x)
#endif

namespace capillary::dem {

/// Number of OpenMP threads the next step will use (1 without OpenMP).
inline int max_threads() noexcept {
#if defined(_OPENMP)
  return omp_get_max_threads();
#else
  return 1;
#endif
}

/// Inside a parallel region: this thread's number t and the team size nt (0 and 1 without OpenMP).
struct thread_slot {
  std::ptrdiff_t t, nt;
  static thread_slot current() noexcept {
#if defined(_OPENMP)
    return {omp_get_thread_num(), omp_get_num_threads()};
#else
    return {0, 1};
#endif
  }
};

/// State of one pair (or one particle-wall couple): contact history and liquid bridge.
/// The bridge (a capillary::bridge: volume and presence) is stored unpacked so that the
/// record is 64 bytes for double, aligned to a cache line (the force loop streams one per
/// list pair; the prefilter's read of the flags then brings in the history as well).
template <class S>
struct alignas(8 * sizeof(S)) pair_state {
  contact_history<S> c;          ///< shear spring and rolling moment (zero when apart)
  S volume = S(0);               ///< liquid bridge volume [m^3] (kept after a rupture, as bridge<>)
  unsigned char bridged = 0;     ///< a liquid bridge exists
  unsigned char touching = 0;    ///< surfaces overlap at the last force evaluation
  unsigned char slip = 0;        ///< bit 0: shear slip, bit 1: rolling slip

  /// The liquid bridge as a capillary::bridge.
  bridge<raw<S>> b() const noexcept { return bridge<raw<S>>(volume, bridged != 0); }
  void set_bridge(const bridge<raw<S>>& x) noexcept { volume = x.volume(); bridged = x.exists() ? 1 : 0; }
};
static_assert(sizeof(pair_state<double>) == 64 && sizeof(pair_state<float>) == 32,
              "pair_state is one aligned record (the state blob's format 2 writes it verbatim)");

/// The DEM system. `S`: float type; `Law`: a capillary force law of the library;
/// `Rupture`: a rupture criterion.
template <class S = double, class Law = laws::toroidal, class Rupture = laws::lian_rupture>
class system {
 public:
  using scalar = S;
  using vec = Eigen::Matrix<S, 3, 1>;
  using index = std::uint32_t;
  using policy = raw<S>;
  static_assert(std::is_floating_point_v<S>, "capillary::dem::system needs a float type");
  static_assert(std::is_trivially_copyable_v<Law> && std::is_trivially_copyable_v<Rupture>,
                "laws are serialised byte-wise");

  explicit system(const contact_params& contact = {}, const liquid_params& liquid = {}, const run_params& run = {},
                  const Law& law = {}, const Rupture& rupture = {})
      : contact_(contact), liquid_(liquid), run_(run), law_(law), rupture_(rupture) {
    validate_params();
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
    liq_.push_back(S(0)); share_.push_back(S(0)); nb_prev_.push_back(0); nb_next_.push_back(0); nb_own_.push_back(0);
    // pair list: the new particle has no pairs until the next rebuild
    nl_begin_.push_back(nl_begin_.back());
    in_begin_.push_back(in_begin_.back());
    for (auto& wh : wall_hist_) wh.emplace_back();
    wall_live_valid_ = false;
    list_dirty_ = true;
    forces_valid_ = false;
    prepared_ = false;
    return index(r_.size() - 1);
  }

  /// Adds a wall; returns its index.
  std::size_t add_wall(const wall<S>& w) {
    walls_.push_back(w);
    wall_hist_.emplace_back(size());
    wall_live_valid_ = false;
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
    std::vector<index> map(n, none);
    index k = 0;
    for (std::size_t i = 0; i < n; ++i)
      if (!remove[i]) map[i] = k++;
    if (k == n) return;
    auto compact = [&](auto& a) {
      for (std::size_t i = 0; i < n; ++i)
        if (map[i] != none) a[map[i]] = a[i];
      a.resize(k);
    };
    for (int d = 0; d < 3; ++d) { compact(x_[d]); compact(v_[d]); compact(w_[d]); compact(f_[d]); compact(t_[d]); compact(x0_[d]); }
    compact(r_); compact(rho_); compact(m_); compact(inv_m_); compact(inv_I_); compact(liq_); compact(share_);
    compact(nb_prev_); compact(nb_next_); compact(nb_own_);
    for (auto& wh : wall_hist_) compact(wh);
    wall_live_valid_ = false;
    // pair list: drop pairs with a removed member, renumber (order is preserved)
    std::vector<index> nb(1, 0), nj;
    std::vector<pair_state<S>> nh;
    for (std::size_t i = 0; i < n; ++i) {
      if (map[i] == none) continue;
      for (index p = nl_begin_[i]; p < nl_begin_[i + 1]; ++p) {
        const index j = nl_j_[p];
        if (map[j] == none) continue;
        nj.push_back(map[j]);
        nh.push_back(hist_[p]);
      }
      nb.push_back(index(nj.size()));
    }
    nl_begin_.swap(nb); nl_j_.swap(nj); hist_.swap(nh);
    build_incoming();
    out_.resize(nl_j_.size());
    pc_valid_ = false;
  }

  /// Replaces the contact parameters (validated).
  void set_contact(const contact_params& c) { contact_ = c; validate_params(); prepared_ = false; }
  /// Replaces the liquid parameters (validated). Bridges form at the next contact.
  void set_liquid(const liquid_params& l) { liquid_ = l; validate_params(); prepared_ = false; list_dirty_ = true; }
  /// Replaces the run parameters (dt is checked at the next step).
  void set_run(const run_params& r) { run_ = r; validate_params(); prepared_ = false; list_dirty_ = true; }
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

  // ---- running ---------------------------------------------------------------------------

  /// One velocity-Verlet step. Throws capillary::invalid_argument for an unstable dt.
  /// One parallel region: drift, one barrier for the largest displacement, then the force
  /// pass (without a rebuild; a rebuild leaves the region, rebuilds and runs the forces).
  void step() {
    prepare();
    const std::ptrdiff_t n = std::ptrdiff_t(size());
    const S dt = S(run_.dt), hdt = S(0.5) * dt;
    for (auto& w : walls_) {
      w.px += dt * w.vx; w.py += dt * w.vy; w.pz += dt * w.vz;
      w.z_bottom += dt * w.vz; w.z_top += dt * w.vz;
    }
    const S half_skin = S(0.5) * S(run_.skin);
    const S limit = half_skin * half_skin;
    begin_force_pass();
    bool rebuild = false;
    std::ptrdiff_t team = 1;
    const int want = n >= parallel_min ? max_threads() : 1;
    (void)want;
    CAPILLARY_DEM_PRAGMA(omp parallel num_threads(want) if (want > 1))
    {
      const auto [t, nt] = thread_slot::current();
      if (t == 0) team = nt;
      const bool timed = nt > 1 && balance_on_;  // balance() needs each thread's busy time
      const clock::time_point t_start = timed ? clock::now() : clock::time_point{};
      const auto [lo, hi] = chunk(t, nt);
      S* xs = x_[0].data(); S* ys = x_[1].data(); S* zs = x_[2].data();
      S* vxs = v_[0].data(); S* vys = v_[1].data(); S* vzs = v_[2].data();
      S* wxs = w_[0].data(); S* wys = w_[1].data(); S* wzs = w_[2].data();
      const S* fxs = f_[0].data(); const S* fys = f_[1].data(); const S* fzs = f_[2].data();
      const S* txs = t_[0].data(); const S* tys = t_[1].data(); const S* tzs = t_[2].data();
      const S* im = inv_m_.data(); const S* iI = inv_I_.data();
      const S* x0 = x0_[0].data(); const S* y0 = x0_[1].data(); const S* z0 = x0_[2].data();
      S maxd2 = 0;
      for (std::ptrdiff_t i = lo; i < hi; ++i) {
        const S a = hdt * im[i], b = hdt * iI[i];
        vxs[i] += a * fxs[i]; vys[i] += a * fys[i]; vzs[i] += a * fzs[i];
        wxs[i] += b * txs[i]; wys[i] += b * tys[i]; wzs[i] += b * tzs[i];
        xs[i] += dt * vxs[i]; ys[i] += dt * vys[i]; zs[i] += dt * vzs[i];
        const S dx = xs[i] - x0[i], dy = ys[i] - y0[i], dz = zs[i] - z0[i];
        const S d2 = dx * dx + dy * dy + dz * dz;
        maxd2 = d2 > maxd2 ? d2 : maxd2;
      }
      update_shares(lo, hi);
      sync_.maxd2(std::size_t(t)) = maxd2;
      const clock::time_point t_drift = timed ? clock::now() : clock::time_point{};
      CAPILLARY_DEM_PRAGMA(omp barrier)
      const clock::time_point t_force = timed ? clock::now() : clock::time_point{};
      for (std::ptrdiff_t k = 0; k < nt; ++k) maxd2 = sync_.maxd2(std::size_t(k)) > maxd2 ? sync_.maxd2(std::size_t(k)) : maxd2;
      if (maxd2 > limit) {
        if (t == 0) rebuild = true;
      } else {
        const double waited = force_pass(true, t, nt);
        if (timed)  // this thread's own work: the drift and the force pass, not the waits
          sync_.busy(std::size_t(t)) = seconds(t_drift - t_start) + seconds(clock::now() - t_force) - waited;
      }
    }
    if (rebuild) {
      build_list();
      compute_forces(true);
    } else {
      end_force_pass();
      if (team > 1) balance(int(team));
    }
    ++steps_;
    time_ += run_.dt;
  }

  /// n steps.
  void run(std::uint64_t n) {
    for (std::uint64_t k = 0; k < n; ++k) step();
  }

  // ---- threads -------------------------------------------------------------------------
  // Each thread of a step owns a contiguous range of particles (its chunk). The result does
  // not depend on where the chunks end (force_pass()), so they are sized to the measured
  // speed of each thread: every balance_window steps without a rebuild, chunk t is set in
  // proportion to (its particles / its busy seconds), the waits not counted. On a host
  // whose cores run at different speeds (the project's VM: up to 1.5x apart) equal chunks
  // leave the fast thread idle at the end of every step.

  /// Sizes the chunks by measured speed (default) or keeps them equal.
  void balance_threads(bool on) {
    balance_on_ = on;
    split_.clear();
  }
  /// Fixes the chunks: bounds = {0, b_1, ..., n} (nondecreasing, one entry per thread + 1)
  /// and switches balancing off; an empty vector returns to equal chunks. Used when the
  /// team has bounds.size() - 1 threads and the system bounds.back() particles.
  void set_thread_split(const std::vector<std::size_t>& bounds) {
    for (std::size_t k = 1; k < bounds.size(); ++k)
      if (bounds[k] < bounds[k - 1]) throw invalid_argument("thread split bound", double(bounds[k]), "nondecreasing");
    if (!bounds.empty() && bounds.front() != 0) throw invalid_argument("first thread split bound", double(bounds.front()), "0");
    split_.assign(bounds.begin(), bounds.end());
    balance_on_ = false;
  }
  /// The chunk bounds of the last balanced or fixed split (empty: equal chunks).
  std::vector<std::size_t> thread_split() const { return {split_.begin(), split_.end()}; }
  /// Steps of measurement between two re-sizings of the chunks.
  static constexpr int balance_window = 8;

  /// Validates dt, builds the list and evaluates the initial forces if needed (step() calls
  /// it; call it explicitly to get the setup forces, e.g. before reading contact counts).
  void prepare() {
    if (!prepared_) {
      validate_dt();
      coeffs_ = make_coeffs();
      pc_valid_ = false;
      fluid_ = fluid<policy>{S(liquid_.surface_tension), S(liquid_.contact_angle)};
      kernel_ = bind(law_, fluid_);
      for (std::size_t i = 0; i < size(); ++i)
        liq_[i] = wet() ? liquid_per_particle<policy>(r_[i], S(liquid_.w), solid_density(i), S(liquid_.rho_w)) : S(0);
      for (auto& wh : wall_hist_) wh.resize(size());
      wall_live_valid_ = false;
      prepared_ = true;
    }
    if (list_dirty_) build_list();
    if (!forces_valid_) compute_forces(false);
  }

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
  std::size_t pairs() const noexcept { return nl_j_.size(); }
  /// Touching particle-particle pairs at the last force evaluation.
  std::size_t contacts() const { return count_pairs([](const pair_state<S>& h) { return h.touching != 0; }); }
  /// Particle-particle liquid bridges.
  std::size_t bridges() const { return count_pairs([](const pair_state<S>& h) { return h.bridged != 0; }); }
  /// Touching particle-wall couples (all walls).
  std::size_t wall_contacts() const { return count_walls([](const pair_state<S>& h) { return h.touching != 0; }); }
  /// Particle-wall liquid bridges (all walls).
  std::size_t wall_bridges() const { return count_walls([](const pair_state<S>& h) { return h.bridged != 0; }); }
  /// Whether particle i touches / is bridged to wall k.
  bool wall_contact(std::size_t k, index i) const { return wall_hist_[k][i].touching != 0; }
  bool wall_bridge(std::size_t k, index i) const { return wall_hist_[k][i].bridged != 0; }
  /// Total liquid held in bridges (particle-particle and particle-wall) [m^3]. Not conserved
  /// under Eq. 5 (docs/dem-model.md section 7): compare with total_liquid().
  double liquid_in_bridges() const {
    double v = 0;
    for (const auto& h : hist_)
      if (h.bridged) v += double(h.volume);
    for (const auto& wh : wall_hist_)
      for (const auto& h : wh)
        if (h.bridged) v += double(h.volume);
    return v;
  }
  /// Total liquid carried by the particles, sum V_i [m^3].
  double total_liquid() const {
    double v = 0;
    for (const S x : liq_) v += double(x);
    return v;
  }
  /// Neighbour-search cutoff beyond r_i + r_j: the largest rupture distance plus the skin (a
  /// wet list then keeps only the pairs within the skin and the bridged ones, build_list()).
  S list_margin() const { return max_rupture_distance() + S(run_.skin); }
  /// The largest rupture distance any bridge can have (both particles' liquid, N = 1 each).
  S max_rupture_distance() const {
    if (!wet() || size() == 0) return S(0);
    const S r_max = *std::max_element(r_.begin(), r_.end());
    const S rho_max = liquid_.rho_s > 0 ? S(liquid_.rho_s) : *std::max_element(rho_.begin(), rho_.end());
    const S v_max = S(2) * liquid_per_particle<policy>(r_max, S(liquid_.w), rho_max, S(liquid_.rho_w));
    const fluid<policy> fl{S(liquid_.surface_tension), S(liquid_.contact_angle)};
    // the criterion may depend on the radii (not Lian's): evaluate at the largest pair
    return rupture_.template distance<policy>(pair_geometry<policy>::spheres(r_max, r_max, S(0)), fl, v_max);
  }

  // ---- checkpoint ------------------------------------------------------------------------

  /// Writes the complete state (parameters, particles, walls, pair list with contact and
  /// bridge history, forces, counters) as a binary blob. deserialize() of it continues
  /// bitwise identically. Same build (scalar type, endianness) only.
  void serialize(std::ostream& os) const {
    put(os, magic); put(os, std::uint32_t(sizeof(S)));
    put(os, contact_); put(os, liquid_); put(os, run_); put(os, law_); put(os, rupture_);
    put(os, steps_); put(os, time_); put(os, rebuilds_);
    put(os, std::uint8_t(list_dirty_)); put(os, std::uint8_t(forces_valid_));
    for (int d = 0; d < 3; ++d) { put_vec(os, x_[d]); put_vec(os, v_[d]); put_vec(os, w_[d]); put_vec(os, f_[d]); put_vec(os, t_[d]); put_vec(os, x0_[d]); }
    put_vec(os, r_); put_vec(os, rho_); put_vec(os, m_); put_vec(os, inv_m_); put_vec(os, inv_I_);
    put_vec(os, nb_prev_);
    put_vec(os, walls_);
    for (const auto& wh : wall_hist_) put_vec(os, wh);
    put_vec(os, nl_begin_); put_vec(os, nl_j_); put_vec(os, hist_);
    put(os, magic);
    if (!os) throw std::runtime_error("capillary::dem::system::serialize: write failed");
  }

  /// Restores a state written by serialize() (replaces everything, parameters included).
  void deserialize(std::istream& is) {
    const std::uint64_t m0 = get<std::uint64_t>(is);
    const bool v1 = m0 == magic_v1;  // format 1: the same blob with the 72-byte pair record
    if (!v1 && m0 != magic) throw std::runtime_error("capillary::dem: not a DEM state blob");
    if (get<std::uint32_t>(is) != sizeof(S)) throw std::runtime_error("capillary::dem: state blob has another scalar type");
    contact_ = get<contact_params>(is); liquid_ = get<liquid_params>(is); run_ = get<run_params>(is);
    law_ = get<Law>(is); rupture_ = get<Rupture>(is);
    steps_ = get<std::uint64_t>(is); time_ = get<double>(is);
    rebuilds_ = get<std::uint64_t>(is);
    list_dirty_ = get<std::uint8_t>(is) != 0; forces_valid_ = get<std::uint8_t>(is) != 0;
    for (int d = 0; d < 3; ++d) { get_vec(is, x_[d]); get_vec(is, v_[d]); get_vec(is, w_[d]); get_vec(is, f_[d]); get_vec(is, t_[d]); get_vec(is, x0_[d]); }
    get_vec(is, r_); get_vec(is, rho_); get_vec(is, m_); get_vec(is, inv_m_); get_vec(is, inv_I_);
    get_vec(is, nb_prev_);
    get_vec(is, walls_);
    wall_hist_.assign(walls_.size(), {});
    for (auto& wh : wall_hist_) get_hist(is, wh, v1);
    wall_live_valid_ = false;
    get_vec(is, nl_begin_); get_vec(is, nl_j_); get_hist(is, hist_, v1);
    if (get<std::uint64_t>(is) != m0 || !is) throw std::runtime_error("capillary::dem: truncated DEM state blob");
    const std::size_t n = size();
    liq_.assign(n, S(0)); share_.assign(n, S(0)); nb_next_.assign(n, 0); nb_own_.assign(n, 0);
    out_.assign(nl_j_.size(), {});
    build_incoming();
    validate_params();
    prepared_ = false;
    pc_valid_ = false;
  }

 private:
  static constexpr index none = std::numeric_limits<index>::max();
  /// Systems smaller than this run their loops on one thread (a parallel region costs more
  /// than it saves; the result does not depend on it).
  static constexpr std::ptrdiff_t parallel_min = 256;
  /// Format tag of the state blob, "2CAPDEM1" (format 2: 64-byte pair_state). Format 1
  /// ("1CAPDEM1", pair_state with a capillary::bridge member, pair_state_v1) is still read.
  static constexpr std::uint64_t magic = 0x314d454450414332ull;
  static constexpr std::uint64_t magic_v1 = 0x314d454450414331ull;
  /// The pair record of format 1 (written verbatim before 2026-12-13).
  struct pair_state_v1 {
    contact_history<S> c;
    bridge<raw<S>> b;
    unsigned char touching = 0;
    unsigned char slip = 0;
  };
  /// Reads a pair-record array of format 2, or of format 1 (converted).
  static void get_hist(std::istream& is, std::vector<pair_state<S>>& h, bool v1) {
    if (!v1) { get_vec(is, h); return; }
    std::vector<pair_state_v1> old;
    get_vec(is, old);
    h.resize(old.size());
    for (std::size_t k = 0; k < old.size(); ++k) {
      h[k] = pair_state<S>{};
      h[k].c = old[k].c;
      h[k].set_bridge(old[k].b);
      h[k].touching = old[k].touching;
      h[k].slip = old[k].slip;
    }
  }

  /// Result of a pair whose particles lie in different thread chunks, for i's owner (j's
  /// owner evaluates it and uses f2, t2 at once).
  struct pair_out {
    v3<S> f2{S(0), S(0), S(0)};  ///< force on j
    v3<S> t1{S(0), S(0), S(0)};  ///< torque on i
    std::uint32_t bridged = 0;
  };

  /// One cache line per thread: the pass number it has published its cross-chunk pairs for,
  /// and its part of the drift's largest displacement.
  struct alignas(64) sync_slot {
    std::atomic<std::uint64_t> pass{0};
    S maxd2 = S(0);
    double busy = 0;  ///< seconds of own work in the last step (balance())
  };
  /// The threads' slots. Scratch: a copy of the system starts with fresh slots.
  class sync_slots {
   public:
    sync_slots() = default;
    sync_slots(const sync_slots&) {}
    sync_slots& operator=(const sync_slots&) { return *this; }
    void ensure(std::size_t n) {
      if (n > n_) { p_.reset(new sync_slot[n]); n_ = n; }
    }
    void signal(std::size_t t, std::uint64_t pass) noexcept { p_[t].pass.store(pass, std::memory_order_release); }
    void wait(std::size_t t, std::uint64_t pass) const noexcept {
      for (unsigned spins = 0; p_[t].pass.load(std::memory_order_acquire) != pass; ++spins)
        if (spins > 1000) std::this_thread::yield();  // the other thread may be preempted
    }
    S& maxd2(std::size_t t) noexcept { return p_[t].maxd2; }
    double& busy(std::size_t t) noexcept { return p_[t].busy; }
   private:
    std::unique_ptr<sync_slot[]> p_;
    std::size_t n_ = 0;
  };

  bool wet() const noexcept { return liquid_.w > 0; }
  /// rho_s of Eq. 6: the particle's density unless liquid_params::rho_s overrides it.
  S solid_density(std::size_t i) const noexcept { return liquid_.rho_s > 0 ? S(liquid_.rho_s) : rho_[i]; }

  void validate_params() const {
    check::positive("emod", contact_.emod, "Pa");
    check::positive("kratio", contact_.kratio);
    check::non_negative("fric", contact_.fric);
    check::non_negative("rr_fric", contact_.rr_fric);
    check::in_range("dp_nratio", contact_.dp_nratio, 0.0, 1.0, false);
    check::in_range("dp_sratio", contact_.dp_sratio, 0.0, 1.0, false);
    check::in_range("dp_mode", double(int(contact_.dp_mode)), 0.0, 3.0, true);
    check::in_range("local_damping", contact_.local_damping, 0.0, 1.0, false);
    check::non_negative("rr_kr_factor", contact_.rr_kr_factor);
    check::in_range("water content w", liquid_.w, 0.0, 1.0, true);
    check::positive("rho_w", liquid_.rho_w, "kg/m^3");
    check::non_negative("rho_s", liquid_.rho_s, "kg/m^3");
    check::non_negative("surface_tension", liquid_.surface_tension, "N/m");
    check::in_range("contact_angle", liquid_.contact_angle, 0.0, constants<double>::pi / 2, false, "rad");
    check::non_negative("skin", run_.skin, "m");
    check::finite("gx", run_.gx, "m/s^2"); check::finite("gy", run_.gy, "m/s^2"); check::finite("gz", run_.gz, "m/s^2");
  }

  void validate_dt() const {
    const double dtc = double(critical_dt());
    const double hi = dt_max_fraction * dtc;
    if (!(std::isfinite(run_.dt) && run_.dt > 0 && run_.dt <= hi)) {
      std::ostringstream r;
      r.precision(6);
      r << "(0, " << hi << "] (" << dt_max_fraction << " x the critical step sqrt(m_min/kn_max) = " << dtc
        << " s; recommended " << dt_recommended_fraction * dtc << ")";
      throw invalid_argument("dt", run_.dt, r.str(), "s");
    }
  }

  contact_coeffs<S> make_coeffs() const {
    contact_coeffs<S> c;
    c.emod_pi = constants<S>::pi * S(contact_.emod);
    c.inv_kratio = S(1) / S(contact_.kratio);
    c.sqrt_inv_kratio = std::sqrt(c.inv_kratio);
    c.mu = S(contact_.fric);
    c.mu_r = S(contact_.rr_fric);
    c.two_beta_n = S(2) * S(contact_.dp_nratio);
    c.two_beta_s = S(2) * S(contact_.dp_sratio);
    c.kr_factor = S(contact_.rr_kr_factor);
    const int mode = int(contact_.dp_mode);
    c.no_tension = (mode & 1) != 0;
    c.slip_cut = (mode & 2) != 0;
    c.dt = S(run_.dt);
    return c;
  }

  template <class P>
  std::size_t count_pairs(P pred) const {
    return std::size_t(std::count_if(hist_.begin(), hist_.end(), pred));
  }
  template <class P>
  std::size_t count_walls(P pred) const {
    std::size_t c = 0;
    for (const auto& wh : wall_hist_) c += std::size_t(std::count_if(wh.begin(), wh.end(), pred));
    return c;
  }

  // ---- neighbour list ----------------------------------------------------------------

  /// Linked cells (counting sort by cell), then for each i its partners j > i within
  /// r_i + r_j + margin, sorted by j; history carried over by merging old and new lists.
  void build_list() {
    const std::size_t n = size();
    const S margin = list_margin();
    std::vector<index> new_begin(n + 1, 0);
    if (n > 0) {
      const S r_max = *std::max_element(r_.begin(), r_.end());
      S cell = S(2) * r_max + margin;
      S lo[3], hi[3];
      for (int d = 0; d < 3; ++d) {
        lo[d] = *std::min_element(x_[d].begin(), x_[d].end());
        hi[d] = *std::max_element(x_[d].begin(), x_[d].end());
      }
      long nc[3];
      for (;;) {
        double total = 1;
        for (int d = 0; d < 3; ++d) {
          nc[d] = std::max(1L, long(std::floor((hi[d] - lo[d]) / cell)) + 1);
          total *= double(nc[d]);
        }
        if (total <= 4.0 * double(n) + 64.0) break;
        cell *= S(1.26);  // a few particles far away: coarser cells instead of a huge grid
      }
      const S inv_cell = S(1) / cell;
      const std::size_t ncell = std::size_t(nc[0] * nc[1] * nc[2]);
      cell_of_.resize(n);
      for (std::size_t i = 0; i < n; ++i) {
        long c[3];
        for (int d = 0; d < 3; ++d) c[d] = std::min(nc[d] - 1, std::max(0L, long((x_[d][i] - lo[d]) * inv_cell)));
        cell_of_[i] = index((c[2] * nc[1] + c[1]) * nc[0] + c[0]);
      }
      cell_start_.assign(ncell + 1, 0);
      for (std::size_t i = 0; i < n; ++i) ++cell_start_[cell_of_[i] + 1];
      for (std::size_t c = 0; c < ncell; ++c) cell_start_[c + 1] += cell_start_[c];
      cell_items_.resize(n);
      {
        std::vector<index> fill(cell_start_.begin(), cell_start_.end() - 1);
        for (std::size_t i = 0; i < n; ++i) cell_items_[fill[cell_of_[i]]++] = index(i);
      }
      const long nx = nc[0], ny = nc[1], nz = nc[2];
      auto scan = [&](std::size_t i, auto&& emit) {
        const long c = long(cell_of_[i]);
        const long cx = c % nx, cy = (c / nx) % ny, cz = c / (nx * ny);
        const S xi = x_[0][i], yi = x_[1][i], zi = x_[2][i], ri = r_[i] + margin;
        for (long kz = std::max(0L, cz - 1); kz <= std::min(nz - 1, cz + 1); ++kz)
          for (long ky = std::max(0L, cy - 1); ky <= std::min(ny - 1, cy + 1); ++ky)
            for (long kx = std::max(0L, cx - 1); kx <= std::min(nx - 1, cx + 1); ++kx) {
              const std::size_t cc = std::size_t((kz * ny + ky) * nx + kx);
              for (index q = cell_start_[cc]; q < cell_start_[cc + 1]; ++q) {
                const index j = cell_items_[q];
                if (j <= i) continue;
                const S dx = x_[0][j] - xi, dy = x_[1][j] - yi, dz = x_[2][j] - zi;
                const S cut = ri + r_[j];
                if (dx * dx + dy * dy + dz * dz < cut * cut) emit(j);
              }
            }
      };
      const std::ptrdiff_t sn = std::ptrdiff_t(n);
      CAPILLARY_DEM_PRAGMA(omp parallel for schedule(static) if (sn >= parallel_min))
      for (std::ptrdiff_t i = 0; i < sn; ++i) {
        index cnt = 0;
        scan(std::size_t(i), [&](index) { ++cnt; });
        new_begin[std::size_t(i) + 1] = cnt;
      }
      for (std::size_t i = 0; i < n; ++i) new_begin[i + 1] += new_begin[i];
      new_j_.resize(new_begin[n]);
      CAPILLARY_DEM_PRAGMA(omp parallel for schedule(static) if (sn >= parallel_min))
      for (std::ptrdiff_t i = 0; i < sn; ++i) {
        index k = new_begin[std::size_t(i)];
        scan(std::size_t(i), [&](index j) { new_j_[k++] = j; });
        std::sort(new_j_.begin() + new_begin[std::size_t(i)], new_j_.begin() + new_begin[std::size_t(i) + 1]);
      }
      // carry the history: merge the old (sorted) list of i with the new one
      new_hist_.assign(new_j_.size(), pair_state<S>{});
      const bool have_old = nl_begin_.size() == n + 1;
      if (have_old) {
        CAPILLARY_DEM_PRAGMA(omp parallel for schedule(static) if (sn >= parallel_min))
        for (std::ptrdiff_t i = 0; i < sn; ++i) {
          index a = nl_begin_[std::size_t(i)];
          const index ae = nl_begin_[std::size_t(i) + 1];
          for (index p = new_begin[std::size_t(i)]; p < new_begin[std::size_t(i) + 1]; ++p) {
            const index j = new_j_[p];
            while (a < ae && nl_j_[a] < j) ++a;
            if (a < ae && nl_j_[a] == j) new_hist_[p] = hist_[a];
          }
        }
      }
      if (margin > S(run_.skin)) drop_unbridged_beyond_skin(new_begin);
    } else {
      new_j_.clear();
      new_hist_.clear();
    }
    nl_begin_.swap(new_begin);
    nl_j_.swap(new_j_);
    hist_.swap(new_hist_);
    for (int d = 0; d < 3; ++d) x0_[d] = x_[d];
    build_incoming();
    out_.resize(nl_j_.size());
    pc_valid_ = false;
    list_dirty_ = false;
    ++rebuilds_;
  }

  /// Wet lists: the cell search reaches r_i + r_j + largest rupture distance + skin so that
  /// every bridged pair is found; of the pairs found, those farther apart than r_i + r_j +
  /// skin that carry no bridge are dropped. They cannot touch before the next rebuild (each
  /// particle moves less than skin/2 until then), and a bridge forms only at contact, so they
  /// would contribute nothing: the forces are the same bits, with the list of a dry run plus
  /// the stretched bridges (bench bed at w = 1 %: 4.17 pairs per particle as dry, not 6.62).
  void drop_unbridged_beyond_skin(std::vector<index>& begin) {
    const std::size_t n = size();
    const S skin = S(run_.skin);
    index k = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const S xi = x_[0][i], yi = x_[1][i], zi = x_[2][i], ri = r_[i] + skin;
      const index b = begin[i], e = begin[i + 1];
      begin[i] = k;
      for (index p = b; p < e; ++p) {
        const index j = new_j_[p];
        const S dx = x_[0][j] - xi, dy = x_[1][j] - yi, dz = x_[2][j] - zi;
        const S cut = ri + r_[j];
        if (new_hist_[p].bridged || dx * dx + dy * dy + dz * dz < cut * cut) {
          new_j_[k] = j;
          new_hist_[k] = new_hist_[p];
          ++k;
        }
      }
    }
    begin[n] = k;
    new_j_.resize(k);
    new_hist_.resize(k);
  }

  /// For each j, the pairs (i, j) in increasing pair order and their i (a counting sort;
  /// deterministic).
  void build_incoming() {
    const std::size_t n = size();
    in_begin_.assign(n + 1, 0);
    for (const index j : nl_j_) ++in_begin_[j + 1];
    for (std::size_t i = 0; i < n; ++i) in_begin_[i + 1] += in_begin_[i];
    in_pair_.resize(nl_j_.size());
    in_i_.resize(nl_j_.size());
    most_pairs_ = 0;
    for (std::size_t i = 0; i < n; ++i) most_pairs_ = std::max(most_pairs_, index(nl_begin_[i + 1] - nl_begin_[i]));
    std::vector<index> fill(in_begin_.begin(), in_begin_.end() - 1);
    for (std::size_t i = 0; i < n; ++i)
      for (index p = nl_begin_[i]; p < nl_begin_[i + 1]; ++p) {
        const index q = fill[nl_j_[p]]++;
        in_pair_[q] = p;
        in_i_[q] = index(i);
      }
  }

  // ---- forces ------------------------------------------------------------------------

  using clock = std::chrono::steady_clock;
  static double seconds(clock::duration d) noexcept { return std::chrono::duration<double>(d).count(); }

  /// The particles [lo, hi) of thread t of nt: split_ when it fits this team and size, else equal.
  std::pair<std::ptrdiff_t, std::ptrdiff_t> chunk(std::ptrdiff_t t, std::ptrdiff_t nt) const noexcept {
    const std::ptrdiff_t n = std::ptrdiff_t(size());
    if (split_.size() == std::size_t(nt) + 1 && split_.back() == std::size_t(n))
      return {std::ptrdiff_t(split_[std::size_t(t)]), std::ptrdiff_t(split_[std::size_t(t) + 1])};
    return {n * t / nt, n * (t + 1) / nt};
  }

  /// After a step of nt threads without a rebuild: adds their busy times and, every
  /// balance_window steps, sizes chunk t in proportion to its particles per busy second.
  void balance(int nt) {
    if (!balance_on_) return;
    const std::size_t m = std::size_t(nt), n = size();
    if (busy_sum_.size() != m) { busy_sum_.assign(m, 0.0); busy_steps_ = 0; }
    for (std::size_t t = 0; t < m; ++t) busy_sum_[t] += sync_.busy(t);
    if (++busy_steps_ < balance_window) return;
    std::vector<double> speed(m);
    double total = 0;
    for (std::size_t t = 0; t < m; ++t) {
      const auto [lo, hi] = chunk(std::ptrdiff_t(t), nt);
      speed[t] = busy_sum_[t] > 0 ? double(hi - lo) / busy_sum_[t] : 0.0;
      total += speed[t];
    }
    busy_sum_.assign(m, 0.0);
    busy_steps_ = 0;
    if (!(total > 0) || !std::isfinite(total)) return;
    // no chunk below a quarter of the equal share: a thread that was preempted for a
    // whole window is not starved for the next one
    const double floor_share = 0.25 / double(m);
    std::vector<double> share(m);
    double sum = 0;
    for (std::size_t t = 0; t < m; ++t) sum += share[t] = std::max(speed[t] / total, floor_share);
    split_.assign(m + 1, 0);
    double acc = 0;
    for (std::size_t t = 0; t + 1 < m; ++t) {
      acc += share[t] / sum;
      split_[t + 1] = std::min(n, std::max(split_[t], std::size_t(acc * double(n) + 0.5)));
    }
    split_[m] = n;
  }

  /// share_[i] for particles lo..hi-1: what each bridge of particle i receives from it,
  /// the term V_i/N_i of Eq. 5 with the previous step's bridge count (a new bridge counts
  /// itself: N >= 1; the printed convention's V_i is itself divided by N_i, docs/theory.md erratum E2). Once
  /// per particle and step instead of twice per bridge.
  void update_shares(std::ptrdiff_t lo, std::ptrdiff_t hi) noexcept {
    if (!wet()) return;
    const bool printed = liquid_.convention == liquid_convention::printed;
    for (std::ptrdiff_t i = lo; i < hi; ++i) {
      const S ni = S(std::max<std::uint32_t>(nb_prev_[std::size_t(i)], 1u));
      const S vi = printed ? liq_[std::size_t(i)] / ni : liq_[std::size_t(i)];
      share_[std::size_t(i)] = vi / ni;  // Eq. 5
    }
  }
  /// Bridge volume of pair (i, j), Eq. 5: V = V_i/N_i + V_j/N_j.
  S pair_volume(index i, index j) const noexcept { return share_[i] + share_[j]; }
  /// Particle-wall bridge volume: V = V_i/N_i (the wall carries no liquid).
  S wall_volume(index i) const noexcept { return share_[i]; }

  /// Centre separation x_j - x_i of a pair and its square.
  struct separation {
    v3<S> d;
    S d2;
  };

  /// Result of one pair: force on j (f2), torques on i and j, bridge flag.
  struct pair_result {
    v3<S> f2, t1, t2;
    std::uint32_t bridged;
  };

  /// Evaluates pair p = (i, j): contact (rrlinear) and bridge; updates the pair's history.
  /// Depends only on the state at the start of the force evaluation, so it gives the same
  /// bits wherever and by whichever thread it is evaluated.
  CAPILLARY_DEM_INLINE pair_result pair_force(const contact_coeffs<S>& cc, bool liquid_on, index i, index j,
                                              pair_state<S>& h, const contact_pair_base<S>& pc) noexcept {
    const S* xs = x_[0].data(); const S* ys = x_[1].data(); const S* zs = x_[2].data();
    const v3<S> d{xs[j] - xs[i], ys[j] - ys[i], zs[j] - zs[i]};
    return pair_force(cc, liquid_on, i, j, h, pc, d, norm2(d));
  }
  /// The same with the centre separation d = x_j - x_i and d2 = |d|^2 already computed (the
  /// prefilter has them, in the same expression).
  CAPILLARY_DEM_INLINE pair_result pair_force(const contact_coeffs<S>& cc, bool liquid_on, index i, index j,
                                              pair_state<S>& h, const contact_pair_base<S>& pc, const v3<S>& d,
                                              S d2) noexcept {
    const S ri = r_[i], rj = r_[j], rsum = ri + rj;
    const v3<S> zero{S(0), S(0), S(0)};
    if (d2 > rsum * rsum && !h.bridged) {  // apart, no bridge: the common case
      if (h.touching) { h.c = contact_history<S>{}; h.touching = 0; h.slip = 0; }
      return {zero, zero, zero, 0};
    }
    const S dist = std::sqrt(d2);
    const v3<S> nrm = (S(1) / dist) * d;
    const S gap = dist - rsum;
    pair_result res{zero, zero, zero, 0};
    if (gap < S(0)) {
      const S delta = -gap;
      const S a1 = ri - S(0.5) * delta, a2 = rj - S(0.5) * delta;
      const v3<S> vi{v_[0][i], v_[1][i], v_[2][i]}, wi{w_[0][i], w_[1][i], w_[2][i]};
      const v3<S> vj{v_[0][j], v_[1][j], v_[2][j]}, wj{w_[0][j], w_[1][j], w_[2][j]};
      // vc = (v_j + w_j x (x_c - x_j)) - (v_i + w_i x (x_c - x_i)), x_c - x_i = a1 n, x_c - x_j = -a2 n
      const v3<S> vc = (vj - vi) - cross(a1 * wi + a2 * wj, nrm);
      const contact_result<S> c = rrlinear(cc, expand_pair_coeffs(cc, pc), nrm, delta, vc, wj - wi, h.c);
      res.f2 = c.f2;
      res.t1 = -(a1 * c.nxs) - h.c.mr;
      res.t2 = h.c.mr - a2 * c.nxs;
      h.touching = 1;
      h.slip = (unsigned char)((c.slip ? 1 : 0) | (c.rr_slip ? 2 : 0));
    } else if (h.touching) {
      h.c = contact_history<S>{};
      h.touching = 0;
      h.slip = 0;
    }
    if (liquid_on) {
      const pair_geometry<policy> g = pair_geometry<policy>::spheres(ri, rj, gap);
      bridge<policy> b = h.b();
      b.set_volume(pair_volume(i, j));
      // touching (h <= 0): the bridge forms or holds whatever L_r >= 0 is, so the rupture
      // criterion (a cube root for Lian) is evaluated only for separated surfaces
      b.update(gap, gap > S(0) ? rupture_.template distance<policy>(g, fluid_, b.volume()) : S(0));
      h.set_bridge(b);
      if (b.exists()) {
        const S fc = kernel_.force(g, b.volume());
        res.f2 -= fc * nrm;  // attractive: pulls j towards i
        res.bridged = 1;
      }
    } else if (h.bridged) {
      h.set_bridge(bridge<policy>{});
    }
    return res;
  }

  /// The body-pair contact constants of list pair (i, j) (deformability kn = pi E* min(r)^2
  /// / (r_i + r_j), docs/dem-model.md section 2; m_c = m_i m_j / (m_i + m_j); Rbar = r_i r_j / (r_i + r_j)).
  contact_pair_base<S> pair_base(const contact_coeffs<S>& cc, index i, index j) const noexcept {
    const S ri = r_[i], rj = r_[j], rsum = ri + rj;
    const S rmin = ri < rj ? ri : rj;
    const S inv_rsum = S(1) / rsum;
    const S kn = cc.emod_pi * rmin * rmin * inv_rsum;
    const S mc = S(1) / (inv_m_[i] + inv_m_[j]);  // m_i m_j / (m_i + m_j)
    const S rbar = ri * rj * inv_rsum;
    return make_pair_base(kn, mc, rbar);
  }

  /// Fills pc_ for the current list and coefficients (after a rebuild or a parameter change).
  void build_pair_coeffs() {
    const std::ptrdiff_t n = std::ptrdiff_t(size());
    pc_.resize(nl_j_.size());
    const contact_coeffs<S> cc = coeffs_;
    CAPILLARY_DEM_PRAGMA(omp parallel for schedule(static) if (n >= parallel_min))
    for (std::ptrdiff_t i = 0; i < n; ++i)
      for (index p = nl_begin_[std::size_t(i)]; p < nl_begin_[std::size_t(i) + 1]; ++p)
        pc_[p] = pair_base(cc, index(i), nl_j_[p]);
    pc_valid_ = true;
  }

  /// Forces, torques and bridge counts; then (when `kick`) the second half kick. Opens its
  /// own parallel region (step() runs force_pass() inside the drift's region instead).
  void compute_forces(bool kick) {
    const std::ptrdiff_t n = std::ptrdiff_t(size());
    begin_force_pass();
    const int want = n >= parallel_min ? max_threads() : 1;
    (void)want;
    CAPILLARY_DEM_PRAGMA(omp parallel num_threads(want) if (want > 1))
    {
      const auto [t, nt] = thread_slot::current();
      const auto [lo, hi] = chunk(t, nt);
      update_shares(lo, hi);
      CAPILLARY_DEM_PRAGMA(omp barrier)
      force_pass(kick, t, nt);
    }
    end_force_pass();
  }

  /// Serial set-up of a force pass (derived per-pair constants, wall history pointers, the
  /// pass number the threads signal with).
  void begin_force_pass() {
    if (!pc_valid_) build_pair_coeffs();
    whs_.resize(walls_.size());
    for (std::size_t k = 0; k < walls_.size(); ++k) whs_[k] = wall_hist_[k].data();
    if (!wall_live_valid_) {
      wall_live_.assign(walls_.size(), {});
      for (std::size_t k = 0; k < walls_.size(); ++k) {
        wall_live_[k].resize(wall_hist_[k].size());
        for (std::size_t i = 0; i < wall_hist_[k].size(); ++i)
          wall_live_[k][i] = (unsigned char)(wall_hist_[k][i].touching | wall_hist_[k][i].bridged);
      }
      wall_live_valid_ = true;
    }
    wls_.resize(walls_.size());
    for (std::size_t k = 0; k < walls_.size(); ++k) wls_[k] = wall_live_[k].data();
    sync_.ensure(std::size_t(max_threads()));
    scratch_.resize(std::size_t(max_threads()));
    for (auto& sc : scratch_)
      if (sc.size() < most_pairs_) sc.resize(most_pairs_);
    scratch_d_.resize(std::size_t(max_threads()));
    for (auto& sc : scratch_d_)
      if (sc.size() < most_pairs_) sc.resize(most_pairs_);
    ++pass_;
  }
  void end_force_pass() {
    nb_prev_.swap(nb_next_);
    forces_valid_ = true;
  }

  /// The force pass of thread t of nt (all threads of the team call it; nt = 1: serial).
  ///
  /// Canonical order of every particle's sum: reactions of its pairs (i', j) in increasing
  /// pair order, then its own pairs (j, k) in increasing order, then the walls in order,
  /// then gravity. The particles are split into one contiguous chunk per thread. Each thread
  /// first evaluates the pairs (i, j) whose j is in its chunk and whose i lies in an earlier
  /// chunk (they are the first terms of j's sum), stores them for i's owner and signals
  /// (release). It then walks its chunk in order: a particle's sum receives the reactions
  /// of its chunk's earlier particles as they are evaluated (scatter), then its own pairs;
  /// after that it is complete, so walls, gravity and the kick follow at once. Before the
  /// first particle with a pair reaching into a later chunk, a thread waits (acquire) for
  /// the later threads' signals: only those particles' velocities are read by other threads,
  /// and they are kicked after the wait. No barrier is needed; the order above holds for any
  /// chunking, hence any thread count gives the same bits, and one thread is a plain serial
  /// scatter loop.
  /// Returns the seconds this thread spent waiting for the others (0 for nt = 1).
  double force_pass(bool kick, std::ptrdiff_t t, std::ptrdiff_t nt) noexcept {
    const contact_coeffs<S> cc = coeffs_;
    const bool liquid_on = wet();
    const index* begin = nl_begin_.data(); const index* js = nl_j_.data();
    const index* ib = in_begin_.data(); const index* ip = in_pair_.data(); const index* ii = in_i_.data();
    pair_state<S>* hs = hist_.data();
    const contact_pair_base<S>* pcs = pc_.data();
    pair_out* out = out_.data();
    S* fx = f_[0].data(); S* fy = f_[1].data(); S* fz = f_[2].data();
    S* tx = t_[0].data(); S* ty = t_[1].data(); S* tz = t_[2].data();
    S* vx = v_[0].data(); S* vy = v_[1].data(); S* vz = v_[2].data();
    S* wx = w_[0].data(); S* wy = w_[1].data(); S* wz = w_[2].data();
    const S* ms = m_.data(); const S* iI = inv_I_.data(); const S* im = inv_m_.data();
    std::uint32_t* nbn = nb_next_.data();
    const S g[3] = {S(run_.gx), S(run_.gy), S(run_.gz)};
    const S alpha = S(contact_.local_damping);
    const S hdt = S(0.5) * S(run_.dt);
    const std::size_t nw = walls_.size();
    const wall<S>* ws = walls_.data();
    const bool wall_liquid = liquid_on && liquid_.wall_bridges;
    pair_state<S>* const* whs = whs_.data();
    unsigned char* const* wls = wls_.data();
    const S* xs = x_[0].data(); const S* ys = x_[1].data(); const S* zs = x_[2].data();
    const S* rs = r_.data();
    index* cand = scratch_[std::size_t(t)].data();
    separation* cand_d = scratch_d_[std::size_t(t)].data();
    const auto [lo_, hi_] = chunk(t, nt);
    const index lo = index(lo_), hi = index(hi_);
    const index p_lo = begin[lo];
    double waited_s = 0;
    // the pairs from earlier chunks (evaluated here, kept for their first particle's owner),
    // which start each sum of this chunk
    for (index j = lo; j < hi; ++j) {
      v3<S> F{S(0), S(0), S(0)}, T{S(0), S(0), S(0)};
      std::uint32_t nb = 0;
      for (index q = ib[j]; q < ib[j + 1] && ip[q] < p_lo; ++q) {
        const index p = ip[q];
        const pair_result r = pair_force(cc, liquid_on, ii[q], j, hs[p], pcs[p]);
        out[p] = pair_out{r.f2, r.t1, r.bridged};
        if (!(r.bridged | hs[p].touching)) continue;
        F += r.f2;
        T += r.t2;
        nb += r.bridged;
      }
      fx[j] = F.x; fy[j] = F.y; fz[j] = F.z;
      tx[j] = T.x; ty[j] = T.y; tz[j] = T.z;
      nbn[j] = nb;
    }
    if (nt > 1) sync_.signal(std::size_t(t), pass_);
    bool waited = nt == 1 || t == nt - 1;
    for (index i = lo; i < hi; ++i) {
      if (!waited && begin[i + 1] > begin[i] && js[begin[i + 1] - 1] >= hi) {
        const clock::time_point w0 = clock::now();
        for (std::ptrdiff_t k = t + 1; k < nt; ++k) sync_.wait(std::size_t(k), pass_);
        waited_s = seconds(clock::now() - w0);
        waited = true;
      }
      // prefilter without a data-dependent branch: the pairs that are apart and unbridged
      // (about half of them) contribute nothing and are dropped here, so the evaluation loop
      // below does not mispredict on them; a pair that has just separated is cleared here,
      // as pair_force() would. Pairs reaching into a later chunk are kept (their result is in
      // out[]).
      index nc = 0;
      {
        const S xi = xs[i], yi = ys[i], zi = zs[i], ri = rs[i];
        for (index p = begin[i]; p < begin[i + 1]; ++p) {
          const index j = js[p];
          const S dx = xs[j] - xi, dy = ys[j] - yi, dz = zs[j] - zi;
          const S d2 = dx * dx + dy * dy + dz * dz;
          const S rsum = ri + rs[j];
          // keep = not apart (also for NaN, as pair_force()), bridged, or in a later chunk;
          // integer arithmetic, so that the compiler emits no branch
          const unsigned keep = unsigned(!(d2 > rsum * rsum)) | unsigned(hs[p].bridged) | unsigned(j >= hi);
          cand[nc] = p;
          cand_d[nc] = separation{{dx, dy, dz}, d2};
          nc += keep;
          if (hs[p].touching & (keep ^ 1u)) { hs[p].c = contact_history<S>{}; hs[p].touching = 0; hs[p].slip = 0; }
        }
      }
      v3<S> F{fx[i], fy[i], fz[i]}, T{tx[i], ty[i], tz[i]};
      std::uint32_t nb = nbn[i];
      for (index c = 0; c < nc; ++c) {
        const index p = cand[c];
        const index j = js[p];
        if (j < hi) {
          const pair_result r = pair_force(cc, liquid_on, i, j, hs[p], pcs[p], cand_d[c].d, cand_d[c].d2);
          if (r.bridged | hs[p].touching) {
            F -= r.f2;
            T += r.t1;
            fx[j] += r.f2.x; fy[j] += r.f2.y; fz[j] += r.f2.z;
            tx[j] += r.t2.x; ty[j] += r.t2.y; tz[j] += r.t2.z;
            nb += r.bridged;
            nbn[j] += r.bridged;
          }
        } else {
          const pair_out& o = out[p];
          if (o.bridged | hs[p].touching) {
            F -= o.f2;
            T += o.t1;
            nb += o.bridged;
          }
        }
      }
      for (std::size_t k = 0; k < nw; ++k) nb += wall_force(cc, ws[k], whs[k][i], wls[k][i], i, wall_liquid, F, T);
      const S mi = ms[i];
      F.x += mi * g[0]; F.y += mi * g[1]; F.z += mi * g[2];
      if (alpha > S(0)) {  // PFC local damping: F -= alpha |F| sign(v), per component
        F.x -= alpha * std::abs(F.x) * sgn(vx[i]); F.y -= alpha * std::abs(F.y) * sgn(vy[i]);
        F.z -= alpha * std::abs(F.z) * sgn(vz[i]);
        T.x -= alpha * std::abs(T.x) * sgn(wx[i]); T.y -= alpha * std::abs(T.y) * sgn(wy[i]);
        T.z -= alpha * std::abs(T.z) * sgn(wz[i]);
      }
      fx[i] = F.x; fy[i] = F.y; fz[i] = F.z;
      tx[i] = T.x; ty[i] = T.y; tz[i] = T.z;
      nbn[i] = nb;
      if (kick) {
        const S a = hdt * im[i], b = hdt * iI[i];
        vx[i] += a * F.x; vy[i] += a * F.y; vz[i] += a * F.z;
        wx[i] += b * T.x; wy[i] += b * T.y; wz[i] += b * T.z;
      }
    }
    return waited_s;
  }

  static S sgn(S v) noexcept { return v > S(0) ? S(1) : (v < S(0) ? S(-1) : S(0)); }

  /// Particle i against wall w; adds force and torque on i, returns 1 if bridged. `live` is
  /// h.touching | h.bridged, kept up to date here (so that h is read only near the wall).
  CAPILLARY_DEM_INLINE std::uint32_t wall_force(const contact_coeffs<S>& cc, const wall<S>& w, pair_state<S>& h,
                                                unsigned char& live, index i, bool liquid_on, v3<S>& F,
                                                v3<S>& T) const noexcept {
    const S xi = x_[0][i], yi = x_[1][i], zi = x_[2][i], ri = r_[i];
    S dist;          // centre to wall surface
    S rho = S(0);    // cylinder: distance of the centre from the axis
    bool in_range = w.active;
    if (w.kind == wall_kind::plane) {
      dist = (xi - w.px) * w.nx + (yi - w.py) * w.ny + (zi - w.pz) * w.nz;
      in_range = in_range && dist > S(0);
    } else {
      const S dx = xi - w.px, dy = yi - w.py, rho2 = dx * dx + dy * dy;
      // far from the surface with nothing to clear: done without the square root.
      // rho^2 < (R - r_i)^2 (1 - 64 eps) keeps the gap above 30 eps (R - r_i), far beyond
      // the rounding of the exact test below when r_i < R/2, so both agree.
      const S lim = w.radius - ri;
      if (!live && ri < S(0.5) * w.radius && rho2 < lim * lim * (S(1) - S(64) * std::numeric_limits<S>::epsilon()))
        return 0;
      rho = std::sqrt(rho2);
      dist = w.radius - rho;
      in_range = in_range && zi >= w.z_bottom && zi <= w.z_top && dist > S(0);
    }
    const S gap = dist - ri;
    if (!in_range || (gap > S(0) && !(live && h.bridged))) {
      if (live) { h = pair_state<S>{}; live = 0; }
      return 0;
    }
    // unit normal from the particle towards the wall (the cylinder's divisions only for
    // particles within reach)
    v3<S> nrm{-w.nx, -w.ny, -w.nz};
    if (w.kind != wall_kind::plane) {
      const S dx = xi - w.px, dy = yi - w.py;
      nrm = rho > S(0) ? v3<S>{dx / rho, dy / rho, S(0)} : v3<S>{S(1), S(0), S(0)};
    }
    if (gap < S(0)) {
      const S delta = -gap, a1 = ri - S(0.5) * delta;
      const v3<S> vi{v_[0][i], v_[1][i], v_[2][i]}, wi{w_[0][i], w_[1][i], w_[2][i]};
      const v3<S> vw{w.vx, w.vy, w.vz};
      const v3<S> vc = vw - (vi + a1 * cross(wi, nrm));
      // particle-wall: A = pi r_i^2, L = r_i -> kn = pi E* r_i; Rbar = r_i; m_c = m_i
      const S kn = cc.emod_pi * ri;
      const contact_result<S> res = rrlinear(cc, kn, m_[i], ri, nrm, delta, vc, -wi, h.c);
      F -= res.f2;
      T -= a1 * res.nxs + h.c.mr;
      h.touching = 1;
      h.slip = (unsigned char)((res.slip ? 1 : 0) | (res.rr_slip ? 2 : 0));
    } else if (h.touching) {
      h.c = contact_history<S>{};
      h.touching = 0;
      h.slip = 0;
    }
    if (!liquid_on) {
      h.set_bridge(bridge<policy>{});
      live = h.touching;
      return 0;
    }
    const pair_geometry<policy> g = pair_geometry<policy>::sphere_wall(ri, gap);
    bridge<policy> b = h.b();
    b.set_volume(wall_volume(i));
    b.update(gap, gap > S(0) ? rupture_.template distance<policy>(g, fluid_, b.volume()) : S(0));
    h.set_bridge(b);
    live = (unsigned char)(h.touching | h.bridged);
    if (!b.exists()) return 0;
    const S fc = kernel_.force(g, b.volume());
    F += fc * nrm;  // attractive: towards the wall
    return 1;
  }

  // ---- serialisation helpers -----------------------------------------------------------
  template <class T>
  static void put(std::ostream& os, const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    os.write(reinterpret_cast<const char*>(&v), sizeof(T));
  }
  template <class T>
  static T get(std::istream& is) {
    static_assert(std::is_trivially_copyable_v<T>);
    T v;
    is.read(reinterpret_cast<char*>(&v), sizeof(T));
    if (!is) throw std::runtime_error("capillary::dem: truncated DEM state blob");
    return v;
  }
  template <class T>
  static void put_vec(std::ostream& os, const std::vector<T>& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    put(os, std::uint64_t(v.size()));
    os.write(reinterpret_cast<const char*>(v.data()), std::streamsize(v.size() * sizeof(T)));
  }
  template <class T>
  static void get_vec(std::istream& is, std::vector<T>& v) {
    const std::uint64_t n = get<std::uint64_t>(is);
    if (n > (std::uint64_t(1) << 40)) throw std::runtime_error("capillary::dem: corrupt DEM state blob");
    v.resize(std::size_t(n));
    is.read(reinterpret_cast<char*>(v.data()), std::streamsize(n * sizeof(T)));
    if (!is) throw std::runtime_error("capillary::dem: truncated DEM state blob");
  }

  contact_params contact_;
  liquid_params liquid_;
  run_params run_;
  Law law_;
  Rupture rupture_;
  contact_coeffs<S> coeffs_{};
  fluid<policy> fluid_{};
  bound_law<Law, policy> kernel_{};  ///< law_ bound to fluid_ (prepare(); derived, not serialised)

  std::vector<S> x_[3], v_[3], w_[3], f_[3], t_[3], x0_[3];
  std::vector<S> r_, rho_, m_, inv_m_, inv_I_, liq_;
  std::vector<S> share_;  ///< V_i / N_i of Eq. 5 for this step (update_shares(); derived, not serialised)
  std::vector<std::uint32_t> nb_prev_, nb_next_, nb_own_;

  std::vector<wall<S>> walls_;
  std::vector<std::vector<pair_state<S>>> wall_hist_;

  std::vector<index> nl_begin_{0}, nl_j_;
  std::vector<pair_state<S>> hist_;
  std::vector<contact_pair_base<S>> pc_;  ///< per list pair, derived (not serialised)
  std::vector<index> in_begin_{0}, in_pair_, in_i_;
  std::vector<pair_out> out_;
  // scratch of build_list()
  std::vector<index> cell_of_, cell_start_, cell_items_, new_j_;
  std::vector<pair_state<S>> new_hist_;
  std::vector<pair_state<S>*> whs_;
  /// Per wall and particle: touching | bridged of its wall record (1 byte instead of the
  /// 64-byte record for the ~90 % of particles nowhere near a wall; derived, rebuilt from
  /// wall_hist_ after anything but a force pass changed it).
  std::vector<std::vector<unsigned char>> wall_live_;
  std::vector<unsigned char*> wls_;
  bool wall_live_valid_ = false;
  sync_slots sync_;
  std::vector<std::vector<index>> scratch_;  ///< per thread: the pairs kept by the prefilter
  std::vector<std::vector<separation>> scratch_d_;  ///< per thread: their centre separations
  index most_pairs_ = 0;                     ///< most list pairs of one particle
  std::uint64_t pass_ = 0;  ///< force passes so far (the threads' signal value)
  // thread chunks (derived, not serialised: the results do not depend on them)
  std::vector<std::size_t> split_;  ///< chunk bounds (empty: equal chunks)
  std::vector<double> busy_sum_;    ///< per thread: busy seconds in the current window
  int busy_steps_ = 0;
  bool balance_on_ = true;

  std::uint64_t steps_ = 0, rebuilds_ = 0;
  double time_ = 0;
  bool list_dirty_ = true, forces_valid_ = false, prepared_ = false, pc_valid_ = false;
};

}  // namespace capillary::dem
