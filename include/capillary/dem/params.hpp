// SPDX-License-Identifier: MIT
/// \file
/// \brief Parameters of the DEM: the dry contact model (PFC "rolling resistance linear"),
///        the liquid (capillary bridges) and the run (time step, gravity, neighbour skin).
///
/// Reference: docs/dem-model.md §1-§6 (rrlinear: deformability stiffness, incremental shear
///            spring with Coulomb limit, rolling moment kr = ks Rbar^2 with limit
///            mu_r Rbar Fn, dashpots by critical-damping ratio and dp_mode); paper Table 2
///            (mu = 0.25, mu_r = 0.24, E* = 1e6 Pa, kappa* = 2).
/// All values are SI. Every struct is trivially copyable (it is written verbatim into the
/// state blob by system::serialize()). validate_params() checks a set before any system is
/// built (the system checks its own on construction and on every set_*()).
#pragma once

#include <capillary/constants.hpp>
#include <capillary/errors.hpp>
#include <capillary/liquid.hpp>

#include <cmath>
#include <sstream>

namespace capillary::dem {

/// PFC dp_mode: which dashpot components are active (docs/dem-model.md §4).
enum class dashpot_mode : int {
  full = 0,                ///< full normal, full shear
  no_tension = 1,          ///< normal spring + dashpot force not allowed below 0; full shear
  slip_cut = 2,            ///< full normal; no shear dashpot while sliding
  no_tension_slip_cut = 3  ///< 1 and 2 together (default: Itasca's repose-angle example)
};

/// The dry contact model, shared by particle-particle and particle-wall contacts.
struct contact_params {
  double emod = 1.0e6;      ///< effective modulus E* [Pa] (paper Table 2)
  double kratio = 2.0;      ///< normal-to-shear stiffness ratio kappa* = kn/ks (Table 2)
  double fric = 0.25;       ///< sliding friction mu (Table 2)
  double rr_fric = 0.24;    ///< rolling-resistance coefficient mu_r (Table 2)
  double dp_nratio = 0.2;   ///< normal critical-damping ratio beta_n (docs/dem-model.md §4)
  double dp_sratio = 0.2;   ///< shear critical-damping ratio beta_s (docs/dem-model.md §4)
  dashpot_mode dp_mode = dashpot_mode::no_tension_slip_cut;  ///< docs/dem-model.md §4
  double local_damping = 0.0;  ///< PFC local damping alpha (0 during lift and deposition)
  /// Multiplies the rrlinear rolling stiffness kr = ks Rbar^2 (1 = rrlinear; other values
  /// only to reproduce another code's rolling spring, e.g. the LAMMPS benchmark).
  double rr_kr_factor = 1.0;
};

/// Which liquid model the bridges follow (docs/dem-model.md section 7, docs/liquid-migration.md).
enum class liquid_model : int {
  eq5 = 0,       ///< Eq. 5: each bridge holds V_i/N_i + V_j/N_j of the particles' Eq. 6 liquid, every step
  conserved = 1  ///< free liquid per particle, drawn by forming and returned by rupturing bridges
};

/// Liquid: capillary bridges between particles and between particles and walls.
struct liquid_params {
  double w = 0.0;                ///< water content m_w/m_s (0: dry, no bridges)
  double rho_w = 1000.0;         ///< liquid density [kg/m^3]
  /// rho_s of Eq. 6 [kg/m^3]; 0 (default): each particle's own density.
  double rho_s = 0.0;
  double surface_tension = 0.072;  ///< gamma [N/m] (water)
  double contact_angle = 0.0;    ///< theta [rad]
  liquid_convention convention = liquid_convention::corrected;  ///< docs/theory.md erratum E2
  bool wall_bridges = true;      ///< particle-wall bridges (the wall carries no liquid)
  liquid_model model = liquid_model::eq5;  ///< docs/liquid-migration.md
  /// Conserved model: largest bridge, V_max = this x (V_i + V_j) (Eq. 6 liquid of the two
  /// particles; a wall bridge: x V_i), in (0, 1] (docs/liquid-migration.md rule F).
  double bridge_max_fraction = 0.25;
  /// Conserved model: no bridge forms below V_min = this x (V_i + V_j), in [0, bridge_max_fraction]
  /// (a bridge forms only with V > 0 in any case; docs/liquid-migration.md rule F).
  double bridge_min_fraction = 0.01;
  /// Dynamic viscosity eta of the liquid [Pa s]: every bridge adds the normal and tangential
  /// lubrication force of viscous.hpp (viscous_pair.hpp, docs/viscous-bridge.md); 0 (default):
  /// none. The explicit step then needs dt within validate_viscous_dt()'s bound.
  double viscosity = 0.0;
  /// viscous.hpp's min_gap_ratio: below h_min = this x R* the viscous force is that at h_min, in (0, 1).
  double viscous_min_gap_ratio = 1e-3;
  /// Receding contact angle theta_r [rad], in [0, contact_angle] (hysteresis.hpp, docs/hysteresis.md):
  /// a bridge whose gap grows and its rupture distance use it, a forming, resting or approaching
  /// bridge contact_angle (the advancing angle). same_angle (default): equal to contact_angle,
  /// no hysteresis.
  double receding_contact_angle = same_angle;

  /// The value of receding_contact_angle that means "equal to contact_angle".
  static constexpr double same_angle = -1.0;
};

/// The receding contact angle theta_r of l [rad] (contact_angle unless set).
inline double receding_angle(const liquid_params& l) noexcept {
  return l.receding_contact_angle == liquid_params::same_angle ? l.contact_angle : l.receding_contact_angle;
}
/// Whether l's bridges have contact-angle hysteresis (theta_r != theta_a).
inline bool has_hysteresis(const liquid_params& l) noexcept { return receding_angle(l) != l.contact_angle; }

/// The run.
struct run_params {
  double dt = 1.0e-5;        ///< time step [s]; must be <= dt_max_fraction * sqrt(m_min / kn_max)
  double gx = 0.0, gy = 0.0, gz = -9.81;  ///< gravity [m/s^2]
  double skin = 0.45e-3;     ///< Verlet skin [m]; list cutoff = r_i + r_j + max rupture distance + skin
};

/// Largest accepted dt / sqrt(m_min / kn_max) (docs/dem-model.md §6: use <= 0.2, refuse > 0.5).
inline constexpr double dt_max_fraction = 0.5;
/// Recommended dt / sqrt(m_min / kn_max) (docs/dem-model.md §6: 1e-5 s is 0.17 for the paper's beads).
inline constexpr double dt_recommended_fraction = 0.17;

/// Checks the contact parameters; throws capillary::invalid_argument naming the first
/// parameter out of its range.
inline void validate(const contact_params& c) {
  check::positive("emod", c.emod, "Pa");
  check::positive("kratio", c.kratio);
  check::non_negative("fric", c.fric);
  check::non_negative("rr_fric", c.rr_fric);
  check::in_range("dp_nratio", c.dp_nratio, 0.0, 1.0, false);
  check::in_range("dp_sratio", c.dp_sratio, 0.0, 1.0, false);
  check::in_range("dp_mode", double(int(c.dp_mode)), 0.0, 3.0, true);
  check::in_range("local_damping", c.local_damping, 0.0, 1.0, false);
  check::non_negative("rr_kr_factor", c.rr_kr_factor);
}
/// Checks the liquid parameters (as validate(const contact_params&)).
inline void validate(const liquid_params& l) {
  check::in_range("water content w", l.w, 0.0, 1.0, true);
  check::positive("rho_w", l.rho_w, "kg/m^3");
  check::non_negative("rho_s", l.rho_s, "kg/m^3");
  check::non_negative("surface_tension", l.surface_tension, "N/m");
  check::in_range("contact_angle", l.contact_angle, 0.0, constants<double>::pi / 2, false, "rad");
  check::in_range("liquid model", double(int(l.model)), 0.0, 1.0, true);
  if (!(l.bridge_max_fraction > 0 && l.bridge_max_fraction <= 1))
    throw invalid_argument("bridge_max_fraction", l.bridge_max_fraction, "(0, 1]");
  check::in_range("bridge_min_fraction", l.bridge_min_fraction, 0.0, l.bridge_max_fraction, true);
  check::non_negative("viscosity", l.viscosity, "Pa s");
  if (!(l.viscous_min_gap_ratio > 0 && l.viscous_min_gap_ratio < 1))
    throw invalid_argument("viscous_min_gap_ratio", l.viscous_min_gap_ratio, "(0, 1)");
  if (l.receding_contact_angle != liquid_params::same_angle)
    check::in_range("receding_contact_angle", l.receding_contact_angle, 0.0, l.contact_angle, true, "rad");
}
/// Checks the run parameters except dt, whose limit depends on the particles (the system
/// checks it before its first step).
inline void validate(const run_params& r) {
  check::non_negative("skin", r.skin, "m");
  check::finite("gx", r.gx, "m/s^2");
  check::finite("gy", r.gy, "m/s^2");
  check::finite("gz", r.gz, "m/s^2");
}
/// Checks dt against the stability limit: 0 < dt <= dt_max_fraction x critical_dt (the
/// system's critical_dt() = sqrt(m_min / kn_max), known once the particles are added); `name`
/// is the parameter the error names.
inline void validate_dt(double dt, double critical_dt, const char* name = "dt") {
  const double hi = dt_max_fraction * critical_dt;
  if (!(std::isfinite(dt) && dt > 0 && dt <= hi)) {
    std::ostringstream r;
    r.precision(6);
    r << "(0, " << hi << "] (" << dt_max_fraction << " x the critical step sqrt(m_min/kn_max) = " << critical_dt
      << " s; recommended " << dt_recommended_fraction * critical_dt << ")";
    throw invalid_argument(name, dt, r.str(), "s");
  }
}
/// The three checks in this order: what capillary::dem::system's constructor throws for
/// these parameters.
inline void validate_params(const contact_params& c, const liquid_params& l, const run_params& r) {
  validate(c);
  validate(l);
  validate(r);
}

}  // namespace capillary::dem
