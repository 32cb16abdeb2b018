// SPDX-License-Identifier: MIT
/// \file
/// \brief The hollow-cylinder test's phases, its state between steps (part of the
///        checkpoint), what a check point reports and the result of a finished test.
#pragma once

#include <capillary/require_cxx17.hpp>

#include <capillary/dem/analysis/repose_angle.hpp>
#include <capillary/dem/params.hpp>

#include <cstddef>
#include <cstdint>
#include <type_traits>

namespace capillary::dem::scenario {

/// The phases of the test, in order (hollow_cylinder.hpp describes each).
enum class phase : int { generate = 0, settle = 1, wet = 2, lift = 3, rest = 4, done = 5 };

inline const char* to_string(phase p) {
  switch (p) {
    case phase::generate: return "generate";
    case phase::settle: return "settle";
    case phase::wet: return "wet";
    case phase::lift: return "lift";
    case phase::rest: return "rest";
    case phase::done: return "done";
  }
  return "?";
}

/// Scenario state between steps (trivially copyable; part of the checkpoint).
struct cylinder_state {
  phase ph = phase::generate;
  std::uint64_t phase_start_step = 0;  ///< engine step count when the phase began
  std::uint64_t next_check_step = 0;
  std::uint64_t rest_checks = 0;       ///< consecutive check points at rest
  std::uint64_t clear_checks = 0;      ///< consecutive lift check points with the cylinder clear
  std::uint64_t particles_initial = 0;
  std::uint64_t stuck = 0, runaway = 0;
  double packed_mass = 0;              ///< [kg]
  double fill_top = 0;                 ///< max z_top after the dry settle [m]
  double t_settled = 0, t_lift = 0, t_removed = 0, t_end = 0;  ///< simulated times [s]
  std::uint8_t settle_capped = 0, rest_capped = 0;
  /// 1 between the end of the settle and the switch to the test's friction and liquid: a
  /// checkpoint taken then (the packing, save_packing) can start any card with the same packing.
  std::uint8_t post_settle_pending = 0;
  double porosity_core = 0, porosity_bulk = 0, fill_height = 0;  ///< of the settled fill
  std::size_t cylinder = 0, base = 0;  ///< wall indices
};
static_assert(std::is_trivially_copyable_v<cylinder_state>);

/// What a check point reports (progress on stderr, periodic checkpoints).
struct progress_info {
  phase ph;
  std::uint64_t steps;
  double time, kinetic_energy, max_speed, cylinder_bottom;
  std::size_t particles, contacts, bridges;
  std::uint64_t rebuilds = 0;  ///< neighbour-list builds so far (system::rebuilds())
};

/// Result of a finished test.
struct cylinder_result {
  analysis::repose_result angle;
  analysis::repose_options angle_options;
  std::size_t particles_initial = 0, deposit = 0, stuck_to_wall = 0, runaway = 0;
  double packed_mass = 0, fill_top = 0;
  double porosity_core = 0, porosity_bulk = 0, fill_height = 0;  ///< settled fill (analysis/packing.hpp)
  std::uint64_t steps = 0;
  double simulated_s = 0, t_settled = 0, t_lift = 0, t_removed = 0;
  bool settle_capped = false, rest_capped = false;
  std::size_t bridges = 0, wall_bridges = 0;
  double liquid_in_bridges = 0, total_liquid = 0;
  // the liquid model's accounts (system::total_liquid() etc.; docs/liquid-migration.md)
  liquid_model model = liquid_model::eq5;  ///< the liquid model of the card
  double free_liquid = 0;     ///< conserved: sum of the free liquid [m^3] (Eq. 5: 0)
  double initial_liquid = 0;  ///< the liquid the water content gave the packed beads, w m_s / rho_w [m^3]
  double removed_liquid = 0;  ///< conserved: left with removed beads [m^3] (Eq. 5: 0)
  std::uint64_t formations = 0, ruptures = 0;  ///< conserved: bridge formations and ruptures (Eq. 5: 0)
  /// Both models: the energy dissipated by ruptures at the rupture distance since the start
  /// [J] and their count (system::rupture_energy(), system::ruptures()).
  double rupture_energy = 0;
  std::uint64_t criterion_ruptures = 0;
  /// Both models: wall bridges dropped before their rupture distance (a bead below the lifted
  /// cylinder's rim, the cylinder removed) and the work they had left [J]
  /// (system::dropped_energy(), system::drops()).
  double dropped_energy = 0;
  std::uint64_t dropped_bridges = 0;
};

}  // namespace capillary::dem::scenario
