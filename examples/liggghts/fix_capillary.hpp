// SPDX-License-Identifier: MIT
/// \file
/// \brief LIGGGHTS fix style `capillary`: liquid-bridge forces of the capillary library
///        between the particles of a group.
///
///     fix ID GROUP capillary law NAME gamma G theta T w W [rho_w R] [lambda L]
///         [rupture NAME] [viscosity ETA] [viscous_min_gap RATIO] [receding_theta TR]
///         [wall_bridges no | wall_bridges yes wall STYLE ARGS [wall ...]]
///         [liquid eq5 | liquid conserved [bridge_max_fraction FX] [bridge_min_fraction FN]]
///     wall xplane|yplane|zplane C        the plane x|y|z = C (both sides)
///     wall zcylinder R CX CY GROUP       inner surface of the cylinder of radius R around the
///                                        z-parallel axis through (CX, CY), for the particles
///                                        of GROUP (the cylinder's extent along z)
///     ... [shear DIM V]                  after a wall: its velocity V [m/s] along DIM, in its
///                                        own surface (a plane: not its normal; the cylinder:
///                                        z), as fix wall/gran's `shear`; only the viscous force
///                                        reads it (default 0)
///     fix_modify ID wall_shear K DIM V   the same for wall K (1, 2, ... in the order given),
///                                        between runs (e.g. when the cylinder starts its lift)
///
/// SI units; theta in degrees. NAME is any law of `capillary laws` (capillary::all_laws),
/// rupture any criterion of capillary::all_rupture_criteria (default: the law's own).
/// Every step (post_force) the fix
///  - gives each particle the liquid V_i = (4/3) pi r_i^3 (rho_s / rho_w) w (Eq. 6, corrected
///    reading; rho_s from the particle's mass and radius) and splits it over its bridges with
///    the bridge count N_i of the previous step (Eq. 5: V = V_i/N_i + V_j/N_j), as capillary::dem;
///  - advances each pair's capillary::bridge (forms on contact, h <= 0; breaks when the gap
///    exceeds the rupture distance) and adds the law's attractive force to f.
/// Per-pair state (whether a capillary::bridge exists, and its volume) is kept in two forms, as
/// LIGGGHTS keeps its own contact history:
///  - between neighbour-list rebuilds, one compact record per bridge in the order of the fix's
///    half neighbour list (the list's position of the partner), so that each step reads last
///    step's bridges and writes this step's in one sequential pass;
///  - at each rebuild (pre_exchange), at the end of each run and before the run's set-up, the
///    records are stored per particle, keyed by the partner's atom tag: that copy migrates with
///    the particle between MPI subdomains (pack_exchange), is reordered with it (copy_arrays,
///    delete_atoms) and is where the first step after a rebuild finds last step's bridges.
/// With `newton off` the half list holds a pair of two local particles once (evaluated once,
/// the force and the bridge count written to both) and a pair with a ghost partner on each of
/// the two ranks, each evaluating it for its own particle; both see the same inputs (the pair
/// is ordered by tag) and stay equal bit for bit. The previous step's counts of ghosts come by
/// forward communication.
///
/// `liquid conserved` (default `liquid eq5`, the paper's model above): the conserved liquid of
/// capillary::dem (include/capillary/dem/liquid_conserved.hpp, docs/liquid-migration.md): each
/// particle carries free liquid F_i (loaded with its Eq. 6 liquid at its first step), a bridge
/// forming at contact takes rule F's draw from the two particles' offers F_i / k_i (k_i: the
/// bridges forming at i in this step), bounded by FX (V_i + V_j) and formed only at >= FN
/// (V_i + V_j) (defaults 0.25, 0.01: liquid_params' bridge_max_fraction, bridge_min_fraction),
/// and at rupture gives it back by rule R (a wall bridge: rule W, from and to its particle).
/// F_i migrates with the particle; ghosts get the offers by forward communication; a pair
/// straddling two ranks is evaluated on both from the same inputs, ordered by tag, and each rank
/// takes the draw from (gives the return to) its own particle only (docs/coupling.md).
///
/// Viscous force and hysteresis (as capillary::dem, include/capillary/dem/interactions.hpp):
/// `viscosity` ETA [Pa s] > 0 adds to every bridge the viscous force of capillary/viscous.hpp
/// (normal lubrication with Pitois et al.'s finite-bridge factor, Goldman et al.'s tangential
/// term, both at max(h, RATIO R*)) from the relative velocity at the mid-gap point and its
/// torques (capillary/dem/viscous_pair.hpp); it needs ghost velocities (`communicate single vel
/// yes`) and dt within the DEM's explicit bound dt c_max / m* <= 0.1 (checked at init).
/// `receding_theta` TR [deg] in [0, theta]: a bridge whose gap grows (dh/dt > 0 at the mid-gap
/// point, that step's alone) has the law's force with TR, otherwise (at rest, approaching) with
/// theta, and the rupture distance is always the one with TR (it ruptures while stretched).
/// Defaults: viscosity 0 (no viscous force), viscous_min_gap 1e-3, receding_theta = theta (no
/// hysteresis): the plain bridge, evaluated by the same expressions as without the keywords.
///
/// Particle-wall bridges (wall_bridges yes): the wall carries no liquid, so a particle-wall
/// bridge holds V_i / N_i; the law's sphere-plate geometry (pair_geometry::sphere_wall) at the
/// gap to the wall's surface, the same hysteresis and viscous force (with the wall's `shear`
/// velocity), counted in N_i; as capillary::dem. LIGGGHTS's
/// `fix wall/gran` keeps its wall geometry private, so the fix is given it with `wall` keywords.
///
/// Global vector (thermo_style custom f_ID[1] ... f_ID[5]): [1] number of particle-particle
/// bridges, [2] liquid held in bridges (particle-wall ones included) [m^3], [3] number of
/// particle-wall bridges, [4] free liquid, sum F_i [m^3] (0 under eq5), [5] total liquid [m^3]
/// ([2] + [4] under conserved; eq5: sum V_i, the liquid the particles carry). Per-atom: under
/// eq5 the vector f_ID, the particle's bridge count this step; under conserved the array
/// f_ID[1] (that count), f_ID[2] (F_i [m^3]).
///
/// Not supported: mesh walls (`fix mesh/surface`) in particle-wall bridges; restart files
/// (bridges start from none after read_restart and form again on contact).
#pragma once

#include <liggghts/fix.h>

#include <capillary/bridge.hpp>
#include <capillary/fluid.hpp>
#include <capillary/units.hpp>
#include <capillary/viscous.hpp>

#include <functional>
#include <string>
#include <vector>

namespace capillary_liggghts {

class FixCapillary : public LAMMPS_NS::Fix {
 public:
  using policy = capillary::raw<double>;
  using geometry = capillary::pair_geometry<policy>;
  using fluid = capillary::fluid<policy>;
  using law_fn = std::function<double(const geometry&, const fluid&, double)>;

  /// Largest number of bridges one particle can hold (the per-particle record is fixed-size
  /// so that it travels in LIGGGHTS's exchange buffers); exceeding it stops with an error.
  static constexpr int max_partners = 32;
  /// Walls that take part in particle-wall bridges (the `wall` keyword).
  static constexpr int max_walls = 8;

  FixCapillary(LAMMPS_NS::LAMMPS* lmp, int narg, char** arg);
  ~FixCapillary() override;

  int setmask() override;
  void init() override;
  void init_list(int id, LAMMPS_NS::NeighList* list) override;
  void setup(int vflag) override;
  void setup_pre_exchange() override;
  void pre_exchange() override;
  void post_force(int vflag) override;
  void post_run() override;
  void set_arrays(int i) override;

  double compute_vector(int n) override;

  void grow_arrays(int nmax) override;
  void copy_arrays(int i, int j, int delflag) override;
  int pack_exchange(int i, double* buf) override;
  int unpack_exchange(int nlocal, double* buf) override;
  int pack_comm(int n, int* list, double* buf, int pbc_flag, int* pbc) override;
  void unpack_comm(int n, int first, double* buf) override;

 private:
  /// The bridges one particle holds: partner tags and their capillary::bridge values (the form
  /// that travels with the particle; valid when records_valid_ is false).
  struct partner_list {
    int n = 0;
    int tag[max_partners];
    capillary::bridge<policy> bridge[max_partners];
  };

  /// One bridge of one step, in the order of the neighbour list it was found in (valid until
  /// the next rebuild; only existing bridges are recorded).
  struct bridge_record {
    int key;        // the partner's position jj in i's neighbour list, or -(k+1) for wall k
    int partner;    // the partner's index (local or ghost) in this list; -1 for a wall
    double volume;  // the bridge's liquid [m^3]
  };

  /// A step's bridges, list entry by list entry: entry ii (particle owner[ii]) holds
  /// record[first[ii]] .. record[first[ii + 1] - 1], pairs first (ascending jj), then walls.
  struct bridge_records {
    std::vector<bridge_record> record;
    std::vector<int> first;
    std::vector<int> owner;
  };

  /// A wall's geometry for particle-wall bridges (LIGGGHTS's `fix wall/gran` keeps its own
  /// geometry private, so the fix is given it again): a plane x|y|z = c acting on both sides
  /// (as LIGGGHTS's primitive planes), or the inner surface of a cylinder with axis parallel to
  /// z through (cx, cy), acting on the particles of a group (the cylinder's extent along z).
  struct liquid_wall {
    enum kind_t { plane, zcylinder } kind = plane;
    int dim = 2;
    double c = 0, radius = 0, cx = 0, cy = 0;
    int groupbit = 0;
    double velocity[3] = {0.0, 0.0, 0.0};  // `shear`: in the wall's surface
  };

  void parse(int narg, char** arg);
  /// `fix_modify ID wall_shear K DIM V`: sets wall K's velocity (LIGGGHTS calls it with the
  /// arguments after ID; returns how many it used, 0 for another keyword).
  int modify_param(int narg, char** arg) override;
  /// Sets wall wl's `shear` velocity: DIM x|y|z within its surface, V a number (errors name
  /// the keyword `what`).
  void set_shear(liquid_wall& wl, const char* dim, const char* value, const std::string& what) const;
  /// The force f2 of an existing bridge on body 2 and the torques t1, t2 on bodies 1 and 2
  /// (particles `body1`, `body2`; body2 = -1: a wall moving at wall_velocity, its `shear`),
  /// unit normal n from 1 to 2, when
  /// hysteresis or viscosity is on: the law's force with the angle of the gap rate (theta_r while
  /// dh/dt > 0, else theta) and the viscous force (capillary/dem/viscous_pair.hpp), as
  /// capillary::dem's add_bridge_force(). Body 1 gets -f2.
  void moving_bridge_force(const geometry& g, double V, const double n[3], int body1, int body2,
                           const double* wall_velocity, double f2[3], double t1[3], double t2[3]) const;
  /// The previous step's bridges of one list entry: in the records kept in list order (walked
  /// with ascending jj) or in the particle's partner list by tag.
  struct previous_bridges {
    const bridge_record* c;      // cursor in the records of the entry, [c, end)
    const bridge_record* begin;
    const bridge_record* end;
    const partner_list* by_tag;  // used when the records are stale (begin == end then)
    bool in_list_order;
    /// Whether the pair with list position jj and partner tag `tag` had a bridge, and its volume.
    bool pair(int jj, int tag, double& volume);
    /// The same for wall key -(k+1).
    bool wall(int key, double& volume) const;
  };
  previous_bridges previous_of(int ii, int i, bool in_list_order) const;

  // ---- liquid conserved (fix_capillary_conserved.cpp) ----
  /// Loads the conserved liquid of particles that have none yet (their first step): F_i = V_i.
  void load_free_liquid();
  /// The serial sweep before the force pass (liquid_conserved.hpp's conserved_candidates()):
  /// counts at each local particle k_i, the touching pairs and wall contacts without a bridge
  /// last step, sets offer_i = max(F_i, 0) / k_i and sends the offers to the ghosts.
  void conserved_offers(bool in_list_order);
  /// The bridge of pair (lo, hi), ordered by tag, touching or bridged last step (`had`, with
  /// volume had_volume): forms by rule F from the offers (taking the draw from the local one(s)
  /// of the two), holds, or ruptures by rule R (returning the liquid to the local one(s)).
  /// Returns whether the bridge exists, and its volume V.
  bool conserved_pair(int lo, int hi, bool had, double had_volume, const geometry& g, double gap, double& V);
  /// The same for particle i and a wall (rule W): `had`, had_volume as above.
  bool conserved_wall(int i, bool had, double had_volume, const geometry& g, double gap, double& V);

  /// Stops with an error when the viscous force needs what the run lacks: ghost velocities, or
  /// a time step within the explicit bound.
  void check_viscous() const;
  /// Enters bridge b with partner `key` (a tag, or a wall's key) in i's partner list by tag.
  void append(int i, int key, const capillary::bridge<policy>& b);
  /// Counts one more bridge of local particle i this step (N_i), within max_partners.
  void count_bridge(int i);
  /// Stores the records of the last step per particle by partner tag (partners_) and marks
  /// the records stale; nothing to do when they are stale already.
  void store_by_tag();
  /// Stops with an error: particles were `what` while the records still held their old indices.
  void stale_records(const char* what) const;
  /// Particle i's bridge with wall k (formed on contact, broken beyond the rupture distance,
  /// volume V_i / N_i); adds its force to f and records it. `had`: it existed last step.
  void wall_bridge(int i, int k, bool had, double had_volume, double share_i);
  /// Particle i's surface gap to wall k and the unit normal towards the wall; false when the
  /// wall does not act on it (outside a cylinder's group, or its centre outside the cylinder).
  bool wall_gap(int i, int k, double& gap, double n[3]) const;
  /// V_i of local or ghost particle i (Eq. 6, corrected reading).
  double liquid_of(int i) const;
  /// The largest rupture distance any bridge can reach: the largest particle's liquid with
  /// N = 1 on both sides, at the smallest and the largest radius (a criterion may fall with R,
  /// as Willett's Eq. 15 does, or rise).
  double max_rupture_distance() const;
  /// Widens LIGGGHTS's contact distance factor so that every bridge stays in the lists.
  void register_contact_distance();
  /// Stops with an error when the neighbour list cannot hold the longest bridge.
  void check_cutoff() const;

  std::string law_name_, rupture_name_;
  law_fn force_, rupture_;
  fluid fluid_{0.0, 0.0};           // theta (the advancing angle): the force of a bridge at rest
  fluid fluid_receding_{0.0, 0.0};  // theta_r and the viscosity: the rupture, a stretched bridge's
                                    // force and the viscous force (capillary::dem's bridge_model::fl)
  bool hysteresis_ = false;         // theta_r != theta
  capillary::viscous_bridge viscous_;  // its min_gap_ratio
  bool moving_ = false;             // hysteresis_ or viscosity > 0: the bridges read the velocities
  double w_ = 0, rho_w_ = 1000.0;

  LAMMPS_NS::NeighList* list_ = nullptr;
  std::vector<partner_list> partners_;  // per local particle, by tag (see records_valid_)
  bridge_records records_;              // this step's bridges in list order
  bridge_records records_old_;          // the previous step's (post_force only)
  bool records_valid_ = false;          // records_ hold the last step's bridges (else partners_)
  LAMMPS_NS::bigint records_build_ = -1;  // neighbor->ncalls when records_ were written
  std::vector<double> share_;           // V_i / max(N_i, 1) of local and ghost particles this step
  std::vector<double> count_prev_;      // N_i of the previous step (local + ghost, forward comm)
  double* count_now_ = nullptr;         // N_i of this step (per-atom output vector)
  int nmax_ = 0;
  std::vector<liquid_wall> walls_;
  double bridges_ = 0, wall_bridges_ = 0, liquid_ = 0;  // this rank's share of the global vector
  double reach_ = 0;  // max_rupture_distance() at the run's setup: no bridge spans more

  // liquid conserved
  bool conserved_ = false;
  double f_max_ = 0.25, f_min_ = 0.01;  // bridge_max_fraction, bridge_min_fraction
  std::vector<double> free_;            // F_i of local particles (NaN: not loaded yet); migrates
  std::vector<double> offer_;           // F_i / k_i of local and ghost particles this step
  std::vector<int> k_;                  // k_i of local particles this step
  double** out_ = nullptr;              // the per-atom array under conserved: count, F_i
};

}  // namespace capillary_liggghts
