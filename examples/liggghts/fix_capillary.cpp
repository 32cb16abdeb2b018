// SPDX-License-Identifier: MIT
/// \file
/// \brief Implementation of the LIGGGHTS fix style `capillary` (fix_capillary.hpp).
#include "fix_capillary.hpp"

#include "law_table.hpp"  // examples/cli: the run-time table built from capillary::all_laws

#include <capillary/constants.hpp>
#include <capillary/geometry.hpp>
#include <capillary/liquid.hpp>
#include <capillary/rupture_reach.hpp>
#include <capillary/viscous.hpp>

#include <capillary/dem/params.hpp>
#include <capillary/dem/vec3.hpp>
#include <capillary/dem/viscous_pair.hpp>

#include <liggghts/atom.h>
#include <liggghts/comm.h>
#include <liggghts/error.h>
#include <liggghts/force.h>
#include <liggghts/group.h>
#include <liggghts/memory.h>
#include <liggghts/neigh_list.h>
#include <liggghts/neigh_request.h>
#include <liggghts/neighbor.h>
#include <liggghts/update.h>

#include <mpi.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <limits>
#include <sstream>
#include <utility>

using namespace LAMMPS_NS;
using namespace LAMMPS_NS::FixConst;

namespace capillary_liggghts {

namespace {

/// Neighbour entries carry special-bond bits in their top two bits (LAMMPS convention).
constexpr int neighbour_mask = 0x3FFFFFFF;

/// Full-string conversion of a keyword's value; false when the text is not a finite number.
bool parse_number(const char* text, double& value) {
  char* end = nullptr;
  value = std::strtod(text, &end);
  return end != text && *end == '\0' && std::isfinite(value);
}

}  // namespace

FixCapillary::FixCapillary(LAMMPS* lmp, int narg, char** arg) : Fix(lmp, narg, arg) {
  if (!atom->radius_flag || !atom->rmass_flag)
    error->all(FLERR, "fix capillary needs per-particle radius and mass (atom_style granular/sphere)");
  parse(narg, arg);
  if (moving_ && !(atom->omega_flag && atom->torque_flag))
    error->all(FLERR, "fix capillary: viscosity and receding_theta need per-particle omega and torque (atom_style "
                      "granular/sphere)");

  vector_flag = 1;
  size_vector = 5;
  global_freq = 1;
  extvector = 1;
  peratom_flag = 1;
  size_peratom_cols = conserved_ ? 2 : 0;  // conserved: the bridge count and F_i
  peratom_freq = 1;
  comm_forward = 1;   // eq5: the previous step's bridge counts; conserved: the offers
  create_attribute = 1;  // set_arrays() for particles created later (no liquid loaded yet)

  grow_arrays(atom->nmax);
  atom->add_callback(0);
  register_contact_distance();
  for (int i = 0; i < atom->nlocal; ++i) count_prev_[std::size_t(i)] = count_now_[i] = 0.0;
}

FixCapillary::~FixCapillary() {
  atom->delete_callback(id, 0);
  memory->destroy(count_now_);
  memory->destroy(out_);
}

void FixCapillary::parse(int narg, char** arg) {
  auto stop = [this](const std::string& message) { error->all(FLERR, ("fix capillary: " + message).c_str()); };
  auto number = [&](const char* keyword, const char* text) {
    double v = 0;
    if (!parse_number(text, v)) stop(std::string(keyword) + " = '" + text + "' is not a number");
    return v;
  };
  bool have_gamma = false, have_theta = false, have_w = false;
  bool have_lambda = false, have_receding = false;
  double gamma = 0, theta_deg = 0, lambda = 0, receding_deg = 0;
  double viscosity = 0, min_gap_ratio = capillary::viscous_bridge{}.min_gap_ratio;
  bool wall_bridges = false;
  bool have_max_fraction = false, have_min_fraction = false;
  for (int a = 3; a < narg; a += 2) {
    const std::string key = arg[a];
    if (a + 1 >= narg) stop("keyword " + key + " needs a value");
    const char* value = arg[a + 1];
    if (key == "law") {
      law_name_ = value;
    } else if (key == "gamma") {
      gamma = number("gamma", value);
      have_gamma = true;
    } else if (key == "theta") {
      theta_deg = number("theta", value);
      have_theta = true;
    } else if (key == "w") {
      w_ = number("w", value);
      have_w = true;
    } else if (key == "rho_w") {
      rho_w_ = number("rho_w", value);
    } else if (key == "lambda") {
      lambda = number("lambda", value);
      have_lambda = true;
    } else if (key == "rupture") {
      rupture_name_ = value;
    } else if (key == "viscosity") {
      viscosity = number("viscosity", value);
    } else if (key == "viscous_min_gap") {
      min_gap_ratio = number("viscous_min_gap", value);
    } else if (key == "receding_theta") {
      receding_deg = number("receding_theta", value);
      have_receding = true;
    } else if (key == "wall_bridges") {
      const std::string v = value;
      if (v != "yes" && v != "no") stop("wall_bridges = '" + v + "': valid values are yes, no");
      wall_bridges = v == "yes";
    } else if (key == "liquid") {
      const std::string v = value;
      if (v != "eq5" && v != "conserved") stop("liquid = '" + v + "': valid values are eq5, conserved");
      conserved_ = v == "conserved";
    } else if (key == "bridge_max_fraction") {
      f_max_ = number("bridge_max_fraction", value);
      have_max_fraction = true;
    } else if (key == "bridge_min_fraction") {
      f_min_ = number("bridge_min_fraction", value);
      have_min_fraction = true;
    } else if (key == "wall") {
      // wall xplane|yplane|zplane C  or  wall zcylinder R CX CY GROUP
      const std::string style = value;
      liquid_wall wl;
      if (style == "xplane" || style == "yplane" || style == "zplane") {
        if (a + 2 >= narg) stop("wall " + style + " needs its position C");
        wl.kind = liquid_wall::plane;
        wl.dim = style[0] - 'x';
        wl.c = number("wall plane position", arg[a + 2]);
        a += 1;
      } else if (style == "zcylinder") {
        if (a + 5 >= narg) stop("wall zcylinder needs R CX CY GROUP");
        wl.kind = liquid_wall::zcylinder;
        wl.radius = number("wall zcylinder R", arg[a + 2]);
        wl.cx = number("wall zcylinder CX", arg[a + 3]);
        wl.cy = number("wall zcylinder CY", arg[a + 4]);
        if (!(wl.radius > 0)) stop("wall zcylinder R = " + std::string(arg[a + 2]) + " m: must be > 0");
        const int g = group->find(arg[a + 5]);
        if (g < 0) stop("wall zcylinder GROUP = '" + std::string(arg[a + 5]) + "': no such group");
        wl.groupbit = group->bitmask[g];
        a += 4;
      } else {
        stop("wall = '" + style + "': valid wall styles are xplane, yplane, zplane, zcylinder");
      }
      if (a + 2 < narg && std::string(arg[a + 2]) == "shear") {  // wall ... shear DIM V
        if (a + 4 >= narg) stop("wall " + style + " shear needs DIM and V");
        set_shear(wl, arg[a + 3], arg[a + 4], "wall " + style + " shear");
        a += 3;
      }
      if (int(walls_.size()) == max_walls) stop("more than " + std::to_string(max_walls) + " walls");
      walls_.push_back(wl);
    } else {
      stop("unknown keyword '" + key +
           "': valid keywords are law, gamma, theta, w, rho_w, lambda, rupture, viscosity, viscous_min_gap, "
           "receding_theta, wall_bridges, wall, liquid, bridge_max_fraction, bridge_min_fraction");
    }
  }
  if (wall_bridges && walls_.empty())
    stop("wall_bridges yes needs the walls' geometry: one 'wall' keyword per wall (wall zplane C, wall zcylinder R "
         "CX CY GROUP)");
  if (!wall_bridges && !walls_.empty()) stop("keyword wall given with wall_bridges no (the walls would be ignored)");
  if (law_name_.empty()) stop("keyword law is required (a law of `capillary laws`)");
  if (!have_gamma) stop("keyword gamma is required (surface tension, N/m)");
  if (!have_theta) stop("keyword theta is required (contact angle, degrees)");
  if (!have_w) stop("keyword w is required (water content, mass of liquid / mass of solid)");
  if (!(gamma > 0)) stop("gamma = " + std::to_string(gamma) + " N/m: must be > 0");
  if (!(theta_deg >= 0 && theta_deg < 90)) stop("theta = " + std::to_string(theta_deg) + " deg: valid range is [0, 90)");
  if (!(w_ > 0 && w_ <= 1)) stop("w = " + std::to_string(w_) + ": valid range is (0, 1]");
  if (!(rho_w_ > 0)) stop("rho_w = " + std::to_string(rho_w_) + " kg/m^3: must be > 0");
  if (have_lambda && !(lambda >= 0)) stop("lambda = " + std::to_string(lambda) + ": must be >= 0");
  if (!(viscosity >= 0)) stop("viscosity = " + std::to_string(viscosity) + " Pa s: must be >= 0 (0: no viscous force)");
  // capillary::dem's ranges (liquid_params: viscous_min_gap_ratio in (0, 1), receding angle in [0, theta])
  if (!(min_gap_ratio > 0 && min_gap_ratio < 1))
    stop("viscous_min_gap = " + std::to_string(min_gap_ratio) + ": valid range is (0, 1) (h_min / R*)");
  // capillary::dem's ranges (liquid_params: bridge_max_fraction in (0, 1], bridge_min_fraction
  // in [0, bridge_max_fraction]), meaningful under the conserved model only
  if ((have_max_fraction || have_min_fraction) && !conserved_)
    stop(std::string(have_max_fraction ? "bridge_max_fraction" : "bridge_min_fraction") +
         " given with liquid eq5: the bounds belong to liquid conserved");
  if (!(f_max_ > 0 && f_max_ <= 1))
    stop("bridge_max_fraction = " + std::to_string(f_max_) + ": valid range is (0, 1]");
  if (!(f_min_ >= 0 && f_min_ <= f_max_))
    stop("bridge_min_fraction = " + std::to_string(f_min_) + ": valid range is [0, bridge_max_fraction = " +
         std::to_string(f_max_) + "]");
  if (!have_receding) receding_deg = theta_deg;
  if (!(receding_deg >= 0 && receding_deg <= theta_deg))
    stop("receding_theta = " + std::to_string(receding_deg) + " deg: valid range is [0, theta = " +
         std::to_string(theta_deg) + "]");
  fluid_ = fluid{gamma, theta_deg * capillary::constants<double>::deg};
  // as capillary::dem's receding_fluid(): theta_r as the contact angle, and the viscosity
  fluid_receding_ = fluid{gamma, receding_deg == theta_deg ? fluid_.contact_angle
                                                            : receding_deg * capillary::constants<double>::deg};
  fluid_receding_.viscosity = viscosity;
  hysteresis_ = fluid_receding_.contact_angle != fluid_.contact_angle;
  viscous_.min_gap_ratio = min_gap_ratio;
  moving_ = hysteresis_ || viscosity > 0;

  try {
    const capillary_cli::law_entry& law = capillary_cli::find_law(law_name_);
    capillary_cli::law_options options;
    if (have_lambda) {
      if (!law.default_parameters.contains("lambda")) stop("lambda: law '" + law_name_ + "' has no parameter lambda");
      options.lambda = lambda;
    }
    force_ = law.configure(options).force;
    if (rupture_name_.empty()) rupture_name_ = law.default_rupture;
  } catch (const std::exception& e) {
    stop(std::string("law: ") + e.what());
  }
  try {
    rupture_ = capillary_cli::find_rupture(rupture_name_).distance;
  } catch (const std::exception& e) {
    stop(std::string("rupture: ") + e.what());
  }
}

void FixCapillary::set_shear(liquid_wall& wl, const char* dim, const char* value, const std::string& what) const {
  const std::string d = dim;
  const int k = d == "x" ? 0 : d == "y" ? 1 : d == "z" ? 2 : -1;
  const auto stop = [&](const std::string& m) { error->all(FLERR, ("fix capillary: " + what + " " + m).c_str()); };
  if (k < 0) stop("DIM = '" + d + "': valid values are x, y, z");
  // in the wall's own surface: the fix keeps the wall where it is
  if (wl.kind == liquid_wall::plane && k == wl.dim)
    stop("DIM = " + d + ": along the plane's normal (the plane would move); valid: the other two");
  if (wl.kind == liquid_wall::zcylinder && k != 2) stop("DIM = " + d + ": the cylinder moves along its axis only: z");
  double v = 0;
  if (!parse_number(value, v)) stop("V = '" + std::string(value) + "' is not a number");
  wl.velocity[0] = wl.velocity[1] = wl.velocity[2] = 0.0;
  wl.velocity[k] = v;
}

int FixCapillary::modify_param(int narg, char** arg) {
  if (narg < 1 || std::string(arg[0]) != "wall_shear") return 0;
  if (narg < 4) error->all(FLERR, "fix capillary: fix_modify wall_shear needs K DIM V");
  char* end = nullptr;
  const long k = std::strtol(arg[1], &end, 10);
  if (end == arg[1] || *end != '\0' || k < 1 || k > long(walls_.size()))
    error->all(FLERR, ("fix capillary: fix_modify wall_shear K = '" + std::string(arg[1]) +
                       "': valid range is 1.." + std::to_string(walls_.size()) + " (the walls in the order given)")
                          .c_str());
  set_shear(walls_[std::size_t(k - 1)], arg[2], arg[3], "fix_modify wall_shear " + std::string(arg[1]));
  return 4;
}

int FixCapillary::setmask() { return PRE_EXCHANGE | POST_FORCE; }

void FixCapillary::init() {
  if (force->newton_pair)
    error->all(FLERR, "fix capillary requires 'newton off' (each rank evaluates the pairs of its own particles)");
  register_contact_distance();  // takes effect at the next run (the pair cutoff is set already)
  check_viscous();
  // A half list: with newton off it holds each pair of two local particles once and each
  // pair of a local particle and a ghost on the local particle's rank (so on both ranks of a
  // pair that straddles them), which is what post_force() evaluates.
  const int request = neighbor->request(this);
  neighbor->requests[request]->pair = 0;
  neighbor->requests[request]->fix = 1;
  neighbor->requests[request]->half = 1;
  neighbor->requests[request]->full = 0;
}

void FixCapillary::init_list(int /*id*/, NeighList* list) { list_ = list; }

void FixCapillary::check_viscous() const {
  // a ghost partner's v and omega enter the gap rate and the mid-gap velocity
  if (moving_ && !comm->ghost_velocity)
    error->all(FLERR, "fix capillary: viscosity > 0 or receding_theta < theta needs the ghost particles' velocities: "
                      "'communicate single vel yes' before the run");
  if (!(fluid_receding_.viscosity > 0)) return;
  // capillary::dem's explicit bound dt c_max / m* <= 0.1 (docs/viscous-bridge.md), with
  // m* / R* >= min_i m_i / r_i over the fix's particles
  double local = std::numeric_limits<double>::infinity(), q = 0;
  for (int i = 0; i < atom->nlocal; ++i)
    if (atom->mask[i] & groupbit) local = std::min(local, atom->rmass[i] / atom->radius[i]);
  MPI_Allreduce(&local, &q, 1, MPI_DOUBLE, MPI_MIN, world);
  capillary::dem::liquid_params l;
  l.viscosity = fluid_receding_.viscosity;
  l.viscous_min_gap_ratio = viscous_.min_gap_ratio;
  try {
    capillary::dem::validate_viscous_dt(update->dt, l, q);
  } catch (const std::exception& e) {
    error->all(FLERR, (std::string("fix capillary: ") + e.what() +
                       " (LIGGGHTS timestep; fix capillary keywords viscosity and viscous_min_gap)")
                          .c_str());
  }
}

void FixCapillary::setup(int vflag) {
  reach_ = max_rupture_distance();
  check_cutoff();
  post_force(vflag);
}

double FixCapillary::liquid_of(int i) const {
  const double r = atom->radius[i];
  const double rho_s = atom->rmass[i] / (4.0 / 3.0 * capillary::constants<double>::pi * r * r * r);
  // Eq. 6 (corrected reading): V_i = (4/3) pi r_i^3 (rho_s / rho_w) w
  return capillary::liquid_per_particle<policy>(r, w_, rho_s, rho_w_);
}

double FixCapillary::max_rupture_distance() const {
  // largest radius, largest V_i, minus the smallest radius
  double local[3] = {0.0, 0.0, -std::numeric_limits<double>::infinity()}, global[3] = {0.0, 0.0, 0.0};
  for (int i = 0; i < atom->nlocal; ++i) {
    if (!(atom->mask[i] & groupbit)) continue;
    local[0] = std::max(local[0], atom->radius[i]);
    local[1] = std::max(local[1], liquid_of(i));
    local[2] = std::max(local[2], -atom->radius[i]);
  }
  MPI_Allreduce(local, global, 3, MPI_DOUBLE, MPI_MAX, world);
  if (global[0] <= 0) return 0.0;
  const double r_max = global[0], r_min = -global[2], v_max = 2.0 * global[1];
  // both particles' liquid, each with N = 1 (Eq. 5), at both ends of the pair radius
  // (capillary/rupture_reach.hpp: a criterion may rise or fall with it)
  return capillary::longest_rupture_distance<policy>(
      [&](const geometry& g) { return rupture_(g, fluid_receding_, v_max); }, r_min, r_max);
}

void FixCapillary::register_contact_distance() {
  double rmin_local = std::numeric_limits<double>::infinity(), rmin = 0;
  for (int i = 0; i < atom->nlocal; ++i)
    if (atom->mask[i] & groupbit) rmin_local = std::min(rmin_local, atom->radius[i]);
  MPI_Allreduce(&rmin_local, &rmin, 1, MPI_DOUBLE, MPI_MIN, world);
  if (!std::isfinite(rmin)) return;  // no particles yet: check_cutoff() tells at the run
  // LIGGGHTS widens the granular pair cutoff (and so the neighbour cutoff) to radsum times this
  // factor; r_i + r_j + L_r <= (r_i + r_j) (1 + L_r,max / (2 r_min)) for every pair. The
  // 1e-9 keeps the check's comparison of the two products clear of rounding.
  const double factor = (1.0 + max_rupture_distance() / (2.0 * rmin)) * (1.0 + 1e-9);
  neighbor->register_contact_dist_factor(factor);
}

void FixCapillary::check_cutoff() const {
  double rmax_local = 0.0, rmax = 0.0;
  for (int i = 0; i < atom->nlocal; ++i)
    if (atom->mask[i] & groupbit) rmax_local = std::max(rmax_local, atom->radius[i]);
  MPI_Allreduce(&rmax_local, &rmax, 1, MPI_DOUBLE, MPI_MAX, world);
  const double needed = 2.0 * rmax + max_rupture_distance();
  // A pair is in a list built with cutoff c at any step until the next rebuild if its centre
  // distance is below c - skin (each particle moves at most skin/2 before a rebuild).
  const double guaranteed = neighbor->cutneighmax - neighbor->skin;
  if (needed > guaranteed) {
    std::ostringstream m;
    m.precision(6);
    m << "fix capillary: neighbour cutoff too short for the bridges: a bridge reaches a centre distance of "
      << needed << " m (2 r_max = " << 2.0 * rmax << " m + largest rupture distance " << needed - 2.0 * rmax
      << " m), the neighbour list only guarantees pairs within " << guaranteed
      << " m (cutoff - skin); define fix capillary after the particles exist (it widens the cutoff from their radii and "
         "liquid when defined and at each run for the next one), or raise the pair cutoff by at least "
      << needed - guaranteed << " m";
    error->all(FLERR, m.str().c_str());
  }
  if (neighbor->every != 1 || neighbor->delay != 0)
    error->all(FLERR, "fix capillary needs 'neigh_modify every 1 delay 0' (bridges must stay in the list)");
}

void FixCapillary::setup_pre_exchange() { store_by_tag(); }

void FixCapillary::pre_exchange() { store_by_tag(); }

void FixCapillary::post_run() { store_by_tag(); }

void FixCapillary::post_force(int /*vflag*/) {
  if (!conserved_) comm->forward_comm_fix(this);  // count_prev_ of the ghosts

  double** x = atom->x;
  double** f = atom->f;
  double** torque = atom->torque;
  const double* radius = atom->radius;
  const int* tag = atom->tag;
  const int* mask = atom->mask;
  const int nlocal = atom->nlocal;
  const int nall = nlocal + atom->nghost;

  // Eq. 5 with the previous step's count: what each bridge of particle i receives from it
  // (a new bridge counts itself, N >= 1), once per particle
  share_.resize(std::size_t(nall));
  if (!conserved_)
    for (int i = 0; i < nall; ++i)
      if (mask[i] & groupbit) share_[std::size_t(i)] = liquid_of(i) / std::max(count_prev_[std::size_t(i)], 1.0);

  bridges_ = 0.0;
  wall_bridges_ = 0.0;
  liquid_ = 0.0;
  for (int i = 0; i < nlocal; ++i) count_now_[i] = 0.0;

  // Last step's bridges: in list order if the list is the one they were recorded in, else by
  // partner tag (the first step after a rebuild, or of a run)
  if (records_valid_ && records_build_ != neighbor->ncalls) store_by_tag();  // rebuilt without pre_exchange
  const bool in_list_order = records_valid_;
  std::swap(records_old_, records_);
  records_.record.clear();
  records_.first.assign(std::size_t(list_->inum) + 1, 0);
  records_.owner.assign(list_->ilist, list_->ilist + list_->inum);
  if (conserved_) {
    load_free_liquid();
    conserved_offers(in_list_order);  // before any draw: the offers of the step's start
  }

  for (int ii = 0; ii < list_->inum; ++ii) {
    const int i = list_->ilist[ii];
    records_.first[std::size_t(ii)] = int(records_.record.size());
    if (!(mask[i] & groupbit)) continue;
    previous_bridges prev = previous_of(ii, i, in_list_order);
    const double share_i = share_[std::size_t(i)];
    const int* jlist = list_->firstneigh[i];
    for (int jj = 0; jj < list_->numneigh[i]; ++jj) {
      const int j = jlist[jj] & neighbour_mask;
      if (!(mask[j] & groupbit)) continue;
      // the half list gives a pair of two local particles once (written to both) and a pair
      // with a ghost to each rank for its own particle
      const bool j_local = j < nlocal;
      const double dx = x[j][0] - x[i][0], dy = x[j][1] - x[i][1], dz = x[j][2] - x[i][2];
      const double rsq = dx * dx + dy * dy + dz * dz;
      const double radsum = radius[i] + radius[j];
      const double reach = radsum + reach_;
      // beyond any bridge: the common case, no look-up (conserved: a bridge gone this far
      // ruptures below and returns its liquid; the look-up in list order is a cursor step)
      if (!conserved_ && rsq > reach * reach) continue;
      double had_volume = 0.0;
      const bool had = prev.pair(jj, tag[j], had_volume);
      if (!had && rsq > radsum * radsum) continue;  // apart and no bridge
      // order the pair by tag, so that the two ranks (or the two particles) holding it
      // evaluate exactly the same expression
      const bool i_first = tag[i] < tag[j];
      const int lo = i_first ? i : j, hi = i_first ? j : i;
      if (rsq <= 0.0) {
        // coincident centres: no force; a conserved bridge keeps its liquid (and is counted)
        if (conserved_ && had) {
          records_.record.push_back({jj, j, had_volume});
          count_bridge(i);
          if (j_local) count_bridge(j);
          if (j_local || i_first) {
            bridges_ += 1.0;
            liquid_ += had_volume;
          }
        }
        continue;
      }
      const double dist = std::sqrt(rsq);
      const double gap = dist - radsum;
      const geometry g = geometry::spheres(radius[lo], radius[hi], gap);
      double V = 0.0;
      if (conserved_) {
        if (!conserved_pair(lo, hi, had, had_volume, g, gap, V)) continue;
      } else {
        const double share_j = share_[std::size_t(j)];
        V = (i_first ? share_i : share_j) + (i_first ? share_j : share_i);  // Eq. 5
        capillary::bridge<policy> b(V, had);
        // touching (h <= 0): the bridge forms or holds whatever L_r is, so the criterion is
        // evaluated only for separated surfaces (as capillary::dem)
        // the rupture distance with theta_r (theta without hysteresis), as capillary::dem
        b.update(gap, gap > 0.0 ? rupture_(g, fluid_receding_, V) : 0.0);
        if (!b.exists()) continue;
      }
      records_.record.push_back({jj, j, V});
      count_bridge(i);
      if (j_local) count_bridge(j);
      if (moving_) {
        // n from the lower tag to the higher: both ranks of a pair evaluate the same expressions
        const double inv = 1.0 / dist;
        const double n[3] = {inv * (x[hi][0] - x[lo][0]), inv * (x[hi][1] - x[lo][1]), inv * (x[hi][2] - x[lo][2])};
        double f2[3], t1[3], t2[3];
        moving_bridge_force(g, V, n, lo, hi, nullptr, f2, t1, t2);
        for (int c = 0; c < 3; ++c) {
          if (i == hi || j_local) {
            f[hi][c] += f2[c];
            torque[hi][c] += t2[c];
          }
          if (i == lo || j_local) {
            f[lo][c] -= f2[c];
            torque[lo][c] += t1[c];
          }
        }
      } else {
        // attractive: pulls i towards j (and j towards i)
        const double scale = force_(g, fluid_, V) / dist;
        f[i][0] += scale * dx;
        f[i][1] += scale * dy;
        f[i][2] += scale * dz;
        if (j_local) {
          f[j][0] -= scale * dx;
          f[j][1] -= scale * dy;
          f[j][2] -= scale * dz;
        }
      }
      // each bridge counted once: a local pair where it is evaluated, a pair with a ghost by
      // the lower-tag particle's owner
      if (j_local || i_first) {
        bridges_ += 1.0;
        liquid_ += V;
      }
    }
    for (int w = 0; w < int(walls_.size()); ++w) {
      double had_volume = 0.0;
      const bool had = prev.wall(-(w + 1), had_volume);
      wall_bridge(i, w, had, had_volume, share_i);
    }
  }
  records_.first[std::size_t(list_->inum)] = int(records_.record.size());
  records_valid_ = true;
  records_build_ = neighbor->ncalls;
  for (int i = 0; i < nlocal; ++i) count_prev_[std::size_t(i)] = count_now_[i];
  if (conserved_)
    for (int i = 0; i < nlocal; ++i) {
      out_[i][0] = count_now_[i];
      out_[i][1] = std::isnan(free_[std::size_t(i)]) ? 0.0 : free_[std::size_t(i)];
    }
}

FixCapillary::previous_bridges FixCapillary::previous_of(int ii, int i, bool in_list_order) const {
  // last step's records of this list entry: [c, end), walked with jj
  previous_bridges p{nullptr, nullptr, nullptr, &partners_[std::size_t(i)], in_list_order};
  if (in_list_order) {
    p.begin = p.c = records_old_.record.data() + records_old_.first[std::size_t(ii)];
    p.end = records_old_.record.data() + records_old_.first[std::size_t(ii) + 1];
  }
  return p;
}

bool FixCapillary::previous_bridges::pair(int jj, int tag, double& volume) {
  if (in_list_order) {
    while (c < end && c->key >= 0 && c->key < jj) ++c;
    if (!(c < end && c->key == jj)) return false;
    volume = c->volume;
    return true;
  }
  for (int k = 0; k < by_tag->n; ++k)
    if (by_tag->tag[k] == tag) {
      volume = by_tag->bridge[k].volume();
      return true;
    }
  return false;
}

bool FixCapillary::previous_bridges::wall(int key, double& volume) const {
  if (in_list_order) {
    for (const bridge_record* e = begin; e < end; ++e)
      if (e->key == key) {
        volume = e->volume;
        return true;
      }
    return false;
  }
  for (int k = 0; k < by_tag->n; ++k)
    if (by_tag->tag[k] == key) {
      volume = by_tag->bridge[k].volume();
      return true;
    }
  return false;
}

void FixCapillary::count_bridge(int i) {
  if (count_now_[i] >= double(max_partners))
    error->one(FLERR, "fix capillary: a particle has more than 32 bridges");
  count_now_[i] += 1.0;
}

void FixCapillary::append(int i, int key, const capillary::bridge<policy>& b) {
  partner_list& now = partners_[std::size_t(i)];
  if (now.n == max_partners) error->one(FLERR, "fix capillary: a particle has more than 32 bridges");
  now.tag[now.n] = key;
  now.bridge[now.n] = b;
  ++now.n;
}

void FixCapillary::store_by_tag() {
  if (!records_valid_) return;
  // The records' indices are those of the list they were found in: no particle has moved in
  // the arrays since (copy_arrays and pack_exchange come after this, see there).
  const int* tag = atom->tag;
  const int nlocal = atom->nlocal;
  for (int i = 0; i < nlocal; ++i) partners_[std::size_t(i)].n = 0;
  for (std::size_t ii = 0; ii < records_.owner.size(); ++ii) {
    const int i = records_.owner[ii];
    for (int e = records_.first[ii]; e < records_.first[ii + 1]; ++e) {
      const bridge_record& r = records_.record[std::size_t(e)];
      const capillary::bridge<policy> b(r.volume, true);
      if (r.key < 0) {
        append(i, r.key, b);  // wall -(k+1)
        continue;
      }
      append(i, tag[r.partner], b);
      if (r.partner < nlocal) append(r.partner, tag[i], b);
    }
  }
  records_valid_ = false;
}

bool FixCapillary::wall_gap(int i, int k, double& gap, double n[3]) const {
  const liquid_wall& wl = walls_[std::size_t(k)];
  const double* xi = atom->x[i];
  double dist = 0;  // centre to surface
  n[0] = n[1] = n[2] = 0.0;
  if (wl.kind == liquid_wall::plane) {
    const double d = xi[wl.dim] - wl.c;  // LIGGGHTS's primitive planes act on both sides
    dist = std::abs(d);
    n[wl.dim] = d > 0 ? -1.0 : 1.0;
  } else {
    if (!(atom->mask[i] & wl.groupbit)) return false;  // outside the cylinder's extent: no bridge
    const double dx = xi[0] - wl.cx, dy = xi[1] - wl.cy, rho = std::sqrt(dx * dx + dy * dy);
    dist = wl.radius - rho;
    if (!(dist > 0)) return false;  // centre outside the cylinder
    if (rho > 0) {
      n[0] = dx / rho;
      n[1] = dy / rho;
    } else {
      n[0] = 1.0;
    }
  }
  gap = dist - atom->radius[i];
  return true;
}

void FixCapillary::wall_bridge(int i, int k, bool had, double had_volume, double share_i) {
  double gap = 0, n[3];  // unit normal towards the wall
  if (!wall_gap(i, k, gap, n)) {
    // the wall no longer acts on the particle: under conserved a rupture (rule W), all its
    // liquid back to the particle
    if (conserved_ && had) free_[std::size_t(i)] += had_volume;
    return;
  }
  const double ri = atom->radius[i];
  if (!had && gap > 0) return;  // apart and no bridge
  const geometry g = geometry::sphere_wall(ri, gap);
  double V = 0.0;
  if (conserved_) {
    if (!conserved_wall(i, had, had_volume, g, gap, V)) return;
  } else {
    // the wall carries no liquid: the bridge holds particle i's share only (Eq. 5 with V_j = 0)
    V = share_i;
    capillary::bridge<policy> b(V, had);
    b.update(gap, gap > 0.0 ? rupture_(g, fluid_receding_, V) : 0.0);
    if (!b.exists()) return;
  }
  records_.record.push_back({-(k + 1), -1, V});
  count_bridge(i);
  const liquid_wall& wl = walls_[std::size_t(k)];
  double** f = atom->f;
  if (moving_) {
    // the particle is body 1, the wall (moving at its `shear` velocity) body 2: the particle
    // gets -f2 and t1
    double f2[3], t1[3], t2[3];
    moving_bridge_force(g, V, n, i, -1, wl.velocity, f2, t1, t2);
    for (int c = 0; c < 3; ++c) {
      f[i][c] -= f2[c];
      atom->torque[i][c] += t1[c];
    }
  } else {
    const double F = force_(g, fluid_, V);  // attractive: pulls i towards the wall
    f[i][0] += F * n[0];
    f[i][1] += F * n[1];
    f[i][2] += F * n[2];
  }
  wall_bridges_ += 1.0;
  liquid_ += V;
}

void FixCapillary::moving_bridge_force(const geometry& g, double V, const double n[3], int body1, int body2,
                                       const double* wall_velocity, double f2[3], double t1[3], double t2[3]) const {
  using capillary::dem::v3;
  const auto vec = [](const double* a) { return v3<double>{a[0], a[1], a[2]}; };
  const v3<double> nrm{n[0], n[1], n[2]};
  const double gap = g.separation;
  // the relative motion at the mid-gap point (capillary/dem/viscous_pair.hpp)
  const v3<double> v1 = vec(atom->v[body1]), w1 = vec(atom->omega[body1]);
  const double r1 = atom->radius[body1];
  const capillary::dem::bridge_motion<double> m =
      body2 >= 0 ? capillary::dem::pair_motion(v1, w1, r1, vec(atom->v[body2]), vec(atom->omega[body2]),
                                               atom->radius[body2], nrm, gap)
                 : capillary::dem::wall_motion(v1, w1, r1, vec(wall_velocity), nrm, gap);
  // capillary::dem's add_bridge_force(): theta_r while dh/dt > 0, theta otherwise
  const fluid& angle = hysteresis_ && m.gap_rate > 0.0 ? fluid_receding_ : fluid_;
  v3<double> force = v3<double>{0.0, 0.0, 0.0} - force_(g, angle, V) * nrm;  // attractive: 2 towards 1
  v3<double> torque1{0.0, 0.0, 0.0}, torque2{0.0, 0.0, 0.0};
  if (fluid_receding_.viscosity > 0) {
    const capillary::dem::viscous_result<double> v =
        capillary::dem::viscous_force(viscous_, g, fluid_receding_, V, nrm, m);
    force += v.f2;
    torque1 -= m.a1 * v.nxt;
    torque2 -= m.a2 * v.nxt;
  }
  const auto out = [](const v3<double>& a, double* o) {
    o[0] = a.x;
    o[1] = a.y;
    o[2] = a.z;
  };
  out(force, f2);
  out(torque1, t1);
  out(torque2, t2);
}

void FixCapillary::stale_records(const char* what) const {
  // store_by_tag() must run before particles move in the arrays; LIGGGHTS calls it through
  // pre_exchange, setup_pre_exchange and post_run. A fix whose own pre_exchange moves particles
  // and runs before this one's would break that.
  error->one(FLERR, (std::string("fix capillary: particles ") + what +
                     " before the bridges were stored by partner (a fix moving or deleting particles in its pre_exchange: "
                     "define fix capillary before it)")
                        .c_str());
}

double FixCapillary::compute_vector(int n) {
  // [4] free liquid, [5] total: of this rank's particles of the group (summed on request)
  double free = 0.0, carried = 0.0;
  for (int i = 0; i < atom->nlocal; ++i) {
    if (!(atom->mask[i] & groupbit)) continue;
    if (conserved_) {
      if (!std::isnan(free_[std::size_t(i)])) free += free_[std::size_t(i)];
    } else {
      carried += liquid_of(i);  // Eq. 5: the particles carry V_i
    }
  }
  double local[5] = {bridges_, liquid_, wall_bridges_, free, conserved_ ? free + liquid_ : carried};
  double global[5] = {0.0, 0.0, 0.0, 0.0, 0.0};
  MPI_Allreduce(local, global, 5, MPI_DOUBLE, MPI_SUM, world);
  return global[n < 0 || n > 4 ? 0 : n];
}

void FixCapillary::grow_arrays(int nmax) {
  partners_.resize(std::size_t(nmax));
  count_prev_.resize(std::size_t(nmax), 0.0);
  memory->grow(count_now_, nmax, "capillary:count_now");
  vector_atom = count_now_;
  free_.resize(std::size_t(nmax), std::numeric_limits<double>::quiet_NaN());
  offer_.resize(std::size_t(nmax), 0.0);
  if (conserved_) {
    memory->grow(out_, nmax, 2, "capillary:out");
    array_atom = out_;
  }
  nmax_ = nmax;
}

void FixCapillary::copy_arrays(int i, int j, int /*delflag*/) {
  if (records_valid_) stale_records("reordered");
  partners_[std::size_t(j)] = partners_[std::size_t(i)];
  count_prev_[std::size_t(j)] = count_prev_[std::size_t(i)];
  count_now_[j] = count_now_[i];
  free_[std::size_t(j)] = free_[std::size_t(i)];
  if (conserved_) {
    out_[j][0] = out_[i][0];
    out_[j][1] = out_[i][1];
  }
}

void FixCapillary::set_arrays(int i) {
  // a particle created after the fix: no bridges; its liquid is loaded at its first step
  partners_[std::size_t(i)].n = 0;
  count_prev_[std::size_t(i)] = count_now_[i] = 0.0;
  free_[std::size_t(i)] = std::numeric_limits<double>::quiet_NaN();
  if (conserved_) out_[i][0] = out_[i][1] = 0.0;
}

int FixCapillary::pack_exchange(int i, double* buf) {
  if (records_valid_) stale_records("sent to another process");
  const partner_list& p = partners_[std::size_t(i)];
  int m = 0;
  buf[m++] = count_prev_[std::size_t(i)];
  buf[m++] = count_now_[i];
  buf[m++] = free_[std::size_t(i)];  // NaN (not loaded) travels as it is
  buf[m++] = double(p.n);
  for (int k = 0; k < p.n; ++k) {
    buf[m++] = double(p.tag[k]);  // tags are ints: exact in a double
    buf[m++] = p.bridge[k].volume();
  }
  return m;
}

int FixCapillary::unpack_exchange(int nlocal, double* buf) {
  partner_list& p = partners_[std::size_t(nlocal)];
  int m = 0;
  count_prev_[std::size_t(nlocal)] = buf[m++];
  count_now_[nlocal] = buf[m++];
  free_[std::size_t(nlocal)] = buf[m++];
  if (conserved_) {
    out_[nlocal][0] = count_now_[nlocal];
    out_[nlocal][1] = std::isnan(free_[std::size_t(nlocal)]) ? 0.0 : free_[std::size_t(nlocal)];
  }
  p.n = int(buf[m++]);
  for (int k = 0; k < p.n; ++k) {
    p.tag[k] = int(buf[m++]);
    p.bridge[k] = capillary::bridge<policy>(buf[m++], true);  // only existing bridges are stored
  }
  return m;
}

int FixCapillary::pack_comm(int n, int* list, double* buf, int /*pbc_flag*/, int* /*pbc*/) {
  // eq5: the previous step's counts; conserved: this step's offers (conserved_offers())
  const std::vector<double>& v = conserved_ ? offer_ : count_prev_;
  for (int k = 0; k < n; ++k) buf[k] = v[std::size_t(list[k])];
  return 1;  // values per particle (LIGGGHTS's Comm sends n times this)
}

void FixCapillary::unpack_comm(int n, int first, double* buf) {
  std::vector<double>& v = conserved_ ? offer_ : count_prev_;
  for (int k = 0; k < n; ++k) v[std::size_t(first + k)] = buf[k];
}

}  // namespace capillary_liggghts
