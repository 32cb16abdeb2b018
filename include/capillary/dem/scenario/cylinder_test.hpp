// SPDX-License-Identifier: MIT
/// \file
/// \brief The hollow-cylinder test's card (geometry, beads, procedure, model, seed), its two
///        presets and its checks.
///
/// The procedure that reads these fields: hollow_cylinder.hpp and docs/test-procedure.md.
#pragma once

#include <capillary/require_cxx17.hpp>

#include <capillary/constants.hpp>
#include <capillary/dem/params.hpp>
#include <capillary/dem/viscous_pair.hpp>
#include <capillary/errors.hpp>

#include <cstdint>
#include <cstring>
#include <type_traits>

namespace capillary::dem::scenario {

/// The test card: geometry, material, procedure, model and seed (SI units throughout).
/// Trivially copyable: written verbatim into the checkpoint.
struct cylinder_test {
  // geometry and beads (paper Section 2 and Table 2; docs/test-procedure.md section 1)
  double diameter = 30e-3;        ///< inner diameter D of the hollow cylinder [m]
  double fill_height = 45e-3;     ///< H: height of the fill that sets the default target mass [m]
  double porosity = 0.40;         ///< Table 2; bulk density = (1 - porosity) rho_s
  double target_mass = 0;         ///< [kg]; 0 = (1 - porosity) rho_s pi D^2/4 H
  double r_min = 1.0e-3, r_max = 1.25e-3;  ///< bead radii, uniform in [r_min, r_max] [m]
  double rho_s = 2500;            ///< bead density [kg/m^3]
  double base_radius = 0.15;      ///< beads beyond this distance from the axis are runaway [m]
  // procedure (docs/test-procedure.md sections 2-4)
  double lift_speed = 0.02;       ///< [m/s] (paper: 2.0 cm/s)
  double clearance = 2.0;         ///< lift until bottom edge > fill top + clearance * 2 r_max
  /// Remove the cylinder as soon as it is clear of the deposit (file comment, step 4) instead
  /// of only at fill top + clearance: the same deposit without lifting through empty space
  /// (about a third of the small preset's simulated time).
  bool remove_when_clear = true;
  double settle_damping = 0.7;    ///< local damping during settle and wet settle only
  /// Sliding and rolling friction while the fill settles (step 2). Lower than the test's mu and
  /// mu_r so that the beads pack to Table 2's porosity instead of freezing where they land;
  /// the card's own mu and mu_r hold from the end of the settle on (docs/dem.md, "Packing").
  double settle_fric = 0.075;
  double settle_rr_fric = 0.24;
  double settle_max_time = 2.5;   ///< cap on the dry settle [s] (the rest criterion ends it first)
  double wet_settle_time = 0.1;   ///< wet settle before the lift [s]
  double rest_max_time = 2.0;     ///< cap after the cylinder is removed [s]
  double rest_ke_factor = 1e-6;   ///< at rest: KE < factor * N m_mean g d_mean
  double rest_vmax = 1e-3;        ///< at rest: max |v| below this [m/s]
  double rest_hold = 0.1;         ///< both must hold this long [s]
  double check_interval = 1e-3;   ///< spacing of check points [s]
  double generate_fraction = 0.30;  ///< solid fraction of the random initial column
  std::uint64_t seed = 1;         ///< radii and lattice jitter
  // the model
  contact_params contact{};       ///< rrlinear (docs/dem-model.md; local_damping is set per phase)
  liquid_params liquid{};         ///< w = 0: dry run
  run_params run{};               ///< dt, gravity, skin
  /// Time step from the end of the dry settle on (wet settle, lift, rest) [s]; 0: run.dt
  /// throughout. The settle keeps run.dt, so cards differing only here share a packing.
  double dt_after_settle = 0;

  /// The time step of the phases after the dry settle.
  double post_settle_dt() const { return dt_after_settle > 0 ? dt_after_settle : run.dt; }

  /// D = 30 mm, H = 45 mm: about 3,200 beads (docs/test-procedure.md section 6, the scaled case).
  static cylinder_test small() { return cylinder_test{}; }
  /// The paper's test at full size: D = 62 mm bore (docs/test-procedure.md section 1), 400 g of beads (~26,500),
  /// fill about 88 mm.
  static cylinder_test paper() {
    cylinder_test c;
    c.diameter = 62e-3;
    c.fill_height = 88e-3;
    c.target_mass = 0.400;
    return c;
  }
  double bulk_density() const { return (1 - porosity) * rho_s; }
  double mass_target() const {
    return target_mass > 0 ? target_mass
                           : bulk_density() * constants<double>::pi * 0.25 * diameter * diameter * fill_height;
  }
};
static_assert(std::is_trivially_copyable_v<cylinder_test>);

/// Validates a card, its contact, liquid and run parameters included (throws
/// capillary::invalid_argument naming the parameter).
inline void validate(const cylinder_test& c) {
  check::positive("diameter", c.diameter, "m");
  check::positive("fill_height", c.fill_height, "m");
  check::in_range("porosity", c.porosity, 0.0, 1.0, false);
  check::non_negative("target_mass", c.target_mass, "kg");
  check::positive("r_min", c.r_min, "m");
  check::in_range("r_max", c.r_max, c.r_min, 1e300, false, "m");
  if (!(2 * c.r_max < 0.5 * c.diameter)) throw invalid_argument("r_max", c.r_max, "(0, D/4)", "m");
  check::positive("rho_s", c.rho_s, "kg/m^3");
  check::in_range("base_radius", c.base_radius, 0.5 * c.diameter, 1e300, false, "m");
  check::positive("lift_speed", c.lift_speed, "m/s");
  check::non_negative("clearance", c.clearance);
  check::in_range("settle_damping", c.settle_damping, 0.0, 1.0, false);
  check::non_negative("settle_fric", c.settle_fric);
  check::non_negative("settle_rr_fric", c.settle_rr_fric);
  check::positive("settle_max_time", c.settle_max_time, "s");
  check::non_negative("wet_settle_time", c.wet_settle_time, "s");
  check::positive("rest_max_time", c.rest_max_time, "s");
  check::positive("rest_ke_factor", c.rest_ke_factor);
  check::positive("rest_vmax", c.rest_vmax, "m/s");
  check::non_negative("rest_hold", c.rest_hold, "s");
  check::positive("check_interval", c.check_interval, "s");
  check::in_range("generate_fraction", c.generate_fraction, 0.01, 0.35, true);
  check::positive("dt", c.run.dt, "s");
  if (c.check_interval < c.run.dt) throw invalid_argument("check_interval", c.check_interval, "[dt, inf)", "s");
  check::non_negative("dt_after_settle", c.dt_after_settle, "s");
  if (c.check_interval < c.post_settle_dt())
    throw invalid_argument("check_interval", c.check_interval, "[dt_after_settle, inf)", "s");
  validate_params(c.contact, c.liquid, c.run);  // the engine's own checks
  // the viscous force's time-step bound (the engine checks it when the liquid is switched on,
  // after the settle: refused here before the run starts); the lightest bead per radius is
  // the smallest, m/r = (4/3) pi rho_s r_min^2
  validate_viscous_dt(c.post_settle_dt(), c.liquid, 4.0 / 3.0 * constants<double>::pi * c.rho_s * c.r_min * c.r_min);
}

/// The first card field that the generation and settle read and that differs between a and b
/// (nullptr: the same packing; hollow_cylinder::start_from_packing() refuses the others).
inline const char* packing_mismatch(const cylinder_test& a, const cylinder_test& b) {
  const auto ne = [](double x, double y) { return std::memcmp(&x, &y, sizeof x) != 0; };
  if (ne(a.diameter, b.diameter)) return "diameter";
  if (ne(a.mass_target(), b.mass_target())) return "target mass";
  if (ne(a.r_min, b.r_min)) return "r_min";
  if (ne(a.r_max, b.r_max)) return "r_max";
  if (ne(a.rho_s, b.rho_s)) return "rho_s";
  if (a.seed != b.seed) return "seed";
  if (ne(a.settle_damping, b.settle_damping)) return "settle_damping";
  if (ne(a.settle_max_time, b.settle_max_time)) return "settle_max_time";
  if (ne(a.settle_fric, b.settle_fric)) return "settle_fric";
  if (ne(a.settle_rr_fric, b.settle_rr_fric)) return "settle_rr_fric";
  if (ne(a.rest_ke_factor, b.rest_ke_factor)) return "rest_ke_factor";
  if (ne(a.rest_vmax, b.rest_vmax)) return "rest_vmax";
  if (ne(a.rest_hold, b.rest_hold)) return "rest_hold";
  if (ne(a.check_interval, b.check_interval)) return "check_interval";
  if (ne(a.generate_fraction, b.generate_fraction)) return "generate_fraction";
  const contact_params &p = a.contact, &q = b.contact;
  if (ne(p.emod, q.emod)) return "emod";
  if (ne(p.kratio, q.kratio)) return "kratio";
  if (ne(p.dp_nratio, q.dp_nratio)) return "beta_n";
  if (ne(p.dp_sratio, q.dp_sratio)) return "beta_s";
  if (p.dp_mode != q.dp_mode) return "dp_mode";
  if (ne(p.rr_kr_factor, q.rr_kr_factor)) return "rr_kr_factor";
  if (ne(a.run.dt, b.run.dt)) return "dt";
  if (ne(a.run.gx, b.run.gx) || ne(a.run.gy, b.run.gy) || ne(a.run.gz, b.run.gz)) return "gravity";
  if (ne(a.run.skin, b.run.skin)) return "skin";
  return nullptr;
}

}  // namespace capillary::dem::scenario
