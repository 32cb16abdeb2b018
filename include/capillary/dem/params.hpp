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
/// state blob by system::serialize()).
#pragma once

#include <capillary/liquid.hpp>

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
};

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

}  // namespace capillary::dem
