// SPDX-License-Identifier: MIT
/// \file
/// \brief The card and the JSON of the hollow-cylinder repose test, shared by `capillary repose`
///        (cmd_repose.cpp) and capillary.repose() (python/src/repose.cpp), so that both accept
///        the same card options and print the same fields.
///
/// - repose_card_options(): every card option, once: the CLI flag (`--fill-height`; Python
///   `fill_height=`), its kind (the unit of a plain number), help, default and its setter;
/// - finish_repose_card(): the settings every run has (w, seed, convention, bridges), checked;
/// - repose_card_json(), repose_packing_json(), repose_result_json(): the JSON objects;
/// - wall_seconds_record(), wall_seconds_of(): the wall-clock time kept in a checkpoint.
#pragma once

#include "diagnostics.hpp"
#include "law_table.hpp"
#include "quantity_parse.hpp"

#include <capillary/dem/analysis/repose_angle.hpp>
#include <capillary/dem/scenario/hollow_cylinder.hpp>
#include <capillary/constants.hpp>
#include <capillary/errors.hpp>
#include <capillary/laws.hpp>
#include <capillary/liquid.hpp>

#include <fmt/format.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <vector>

namespace capillary_cli {

/// One card option of the repose test.
struct repose_card_option {
  const char* flag;          ///< without "--", words joined by '-' (Python: by '_')
  quantity_kind kind;        ///< what a plain number means (SI unit: units_of(kind).si_unit)
  const char* help;          ///< one line
  const char* default_text;  ///< the small preset's value, as the CLI's help shows it
  void (*apply)(capillary::dem::scenario::cylinder_test&, double);  ///< sets the SI value
};

/// Every card option, in the order of `capillary repose --help`.
inline const std::vector<repose_card_option>& repose_card_options() {
  using T = capillary::dem::scenario::cylinder_test;
  using k = quantity_kind;
  static const std::vector<repose_card_option> table = {
      {"diameter", k::length, "Inner diameter D of the cylinder", "30mm (paper: 62mm)",
       [](T& c, double v) { c.diameter = v; }},
      {"fill-height", k::length, "Fill height H that sets the target mass", "45mm",
       [](T& c, double v) { c.fill_height = v; }},
      {"mass", k::mass, "Target mass of beads (overrides --fill-height)", "from D, H, porosity",
       [](T& c, double v) { c.target_mass = v; }},
      {"porosity", k::number, "Porosity of the fill (bulk density (1 - n) rho_s)", "0.40",
       [](T& c, double v) { c.porosity = v; }},
      {"r-min", k::length, "Smallest bead radius", "1mm", [](T& c, double v) { c.r_min = v; }},
      {"r-max", k::length, "Largest bead radius", "1.25mm", [](T& c, double v) { c.r_max = v; }},
      {"rho-s", k::mass_density, "Bead density", "2500kg/m3", [](T& c, double v) { c.rho_s = v; }},
      {"lift-speed", k::speed, "Lift speed", "0.02m/s", [](T& c, double v) { c.lift_speed = v; }},
      {"dt", k::time, "Time step", "1e-5s", [](T& c, double v) { c.run.dt = v; }},
      {"dt-after-settle", k::time, "Time step from the end of the dry settle on (wet settle, lift, rest)",
       "--dt", [](T& c, double v) {
         if (!(v > 0)) throw capillary::invalid_argument("dt-after-settle", v, "(0, inf)", "s");
         c.dt_after_settle = v;
       }},
      {"g", k::acceleration, "Gravitational acceleration (downwards)", "9.81m/s2",
       [](T& c, double v) { c.run.gz = -v; }},
      {"skin", k::length, "Verlet skin", "0.45mm", [](T& c, double v) { c.run.skin = v; }},
      {"mu", k::number, "Sliding friction (Table 2)", "0.25", [](T& c, double v) { c.contact.fric = v; }},
      {"mu-r", k::number, "Rolling-resistance coefficient (Table 2)", "0.24",
       [](T& c, double v) { c.contact.rr_fric = v; }},
      {"emod", k::pressure, "Effective modulus E* (Table 2)", "1e6Pa", [](T& c, double v) { c.contact.emod = v; }},
      {"kratio", k::number, "Normal-to-shear stiffness ratio (Table 2)", "2",
       [](T& c, double v) { c.contact.kratio = v; }},
      {"beta-n", k::number, "Normal critical-damping ratio", "0.2", [](T& c, double v) { c.contact.dp_nratio = v; }},
      {"beta-s", k::number, "Shear critical-damping ratio", "0.2", [](T& c, double v) { c.contact.dp_sratio = v; }},
      {"dp-mode", k::number, "PFC dashpot mode 0-3", "3",
       [](T& c, double v) {
         capillary::check::in_range("dp-mode", v, 0, 3, true);
         if (v != std::floor(v)) throw capillary::invalid_argument("dp-mode", v, "{0, 1, 2, 3}");
         c.contact.dp_mode = capillary::dem::dashpot_mode(int(v));
       }},
      {"local-damping", k::number, "Local damping during lift and rest", "0",
       [](T& c, double v) { c.contact.local_damping = v; }},
      {"settle-damping", k::number, "Local damping during the packing settle", "0.7",
       [](T& c, double v) { c.settle_damping = v; }},
      {"settle-mu", k::number, "Sliding friction while the fill settles", "0.075",
       [](T& c, double v) { c.settle_fric = v; }},
      {"settle-mu-r", k::number, "Rolling-resistance coefficient while the fill settles", "0.24",
       [](T& c, double v) { c.settle_rr_fric = v; }},
      {"gamma", k::surface_tension, "Surface tension", "72mN/m",
       [](T& c, double v) { c.liquid.surface_tension = v; }},
      {"theta", k::angle, "Contact angle", "0deg", [](T& c, double v) { c.liquid.contact_angle = v; }},
      {"rho-w", k::mass_density, "Liquid density", "1000kg/m3", [](T& c, double v) { c.liquid.rho_w = v; }},
      {"viscosity", k::viscosity,
       "Liquid viscosity: the viscous force of every bridge (docs/viscous-bridge.md; needs dt within its bound)",
       "0 (off)", [](T& c, double v) { c.liquid.viscosity = v; }},
      {"viscous-min-gap", k::number, "Gap below which the viscous force is held, as a fraction of R*", "1e-3",
       [](T& c, double v) { c.liquid.viscous_min_gap_ratio = v; }},
      {"receding-angle", k::angle,
       "Receding contact angle of stretched bridges and rupture, <= --theta (docs/hysteresis.md)",
       "--theta (no hysteresis)", [](T& c, double v) { c.liquid.receding_contact_angle = v; }},
      {"settle-max", k::time, "Cap on the dry settle", "2.5s", [](T& c, double v) { c.settle_max_time = v; }},
      {"wet-settle", k::time, "Wet settle before the lift", "0.1s",
       [](T& c, double v) { c.wet_settle_time = v; }},
      {"rest-max", k::time, "Cap on the rest phase after removal", "2s",
       [](T& c, double v) { c.rest_max_time = v; }},
      {"rest-hold", k::time,
       "How long a criterion must hold: at rest (settle, rest) and clear of the deposit (lift)", "0.1s",
       [](T& c, double v) { c.rest_hold = v; }},
      {"base-radius", k::length, "Beads beyond this radius are runaway", "150mm",
       [](T& c, double v) { c.base_radius = v; }},
  };
  return table;
}

/// Applies the settings every run has and validates the card (bad input: the library's
/// invalid_argument or bad_input). Returns a warning to give, or "" (w above the paper's range).
inline std::string finish_repose_card(capillary::dem::scenario::cylinder_test& card, std::uint64_t seed, double w,
                                      const std::string& convention, bool wall_bridges, bool lift_to_fill_top,
                                      const std::string& liquid = "eq5") {
  if (convention != "corrected" && convention != "printed")
    fail("invalid convention = '" + convention + "': valid values are corrected, printed");
  if (liquid != "eq5" && liquid != "conserved")
    fail("invalid liquid = '" + liquid + "': valid values are eq5, conserved");
  card.liquid.model = liquid == "conserved" ? capillary::dem::liquid_model::conserved : capillary::dem::liquid_model::eq5;
  card.seed = seed;
  card.liquid.w = w;
  card.liquid.convention =
      convention == "printed" ? capillary::liquid_convention::printed : capillary::liquid_convention::corrected;
  card.liquid.wall_bridges = wall_bridges;
  card.remove_when_clear = !lift_to_fill_top;
  capillary::check::in_range("water content w", w, 0.0, 1.0, true);
  capillary::dem::scenario::validate(card);
  if (capillary::exceeds_toroidal_range(w))
    return fmt::format("w = {} is above the paper's 0-5 % range of the toroidal approximation", w);
  return {};
}


/// "eq5" or "conserved".
inline const char* liquid_model_name(capillary::dem::liquid_model m) {
  return m == capillary::dem::liquid_model::conserved ? "conserved" : "eq5";
}

/// {"name", "parameters", "rupture"} of the test's law.
template <class L, class C>
json repose_law_json(const L& law) {
  return json{{"name", L::name}, {"parameters", detail::parameters_of(law)}, {"rupture", C::name}};
}

/// The card as the result's "card" object.
inline json repose_card_json(const capillary::dem::scenario::cylinder_test& c, const std::string& preset,
                             const json& law) {
  const auto& k = c.contact;
  const auto& l = c.liquid;
  const bool conserved = l.model == capillary::dem::liquid_model::conserved;
  return json{
      {"preset", preset},
      {"w", l.w},
      {"seed", c.seed},
      {"law", law},
      {"geometry",
       {{"diameter_m", c.diameter},
        {"fill_height_m", c.fill_height},
        {"target_mass_kg", c.mass_target()},
        {"porosity", c.porosity},
        {"r_min_m", c.r_min},
        {"r_max_m", c.r_max},
        {"rho_s_kg_per_m3", c.rho_s},
        {"base_radius_m", c.base_radius}}},
      {"procedure",
       {{"lift_speed_m_per_s", c.lift_speed},
        {"clearance_2rmax", c.clearance},
        {"remove_when_clear", c.remove_when_clear},
        {"settle_damping", c.settle_damping},
        {"settle_mu", c.settle_fric},
        {"settle_mu_r", c.settle_rr_fric},
        {"settle_max_s", c.settle_max_time},
        {"wet_settle_s", c.wet_settle_time},
        {"rest_max_s", c.rest_max_time},
        {"rest_ke_factor", c.rest_ke_factor},
        {"rest_vmax_m_per_s", c.rest_vmax},
        {"rest_hold_s", c.rest_hold},
        {"check_interval_s", c.check_interval}}},
      {"contact",
       {{"model", "rrlinear"},
        {"emod_Pa", k.emod},
        {"kratio", k.kratio},
        {"mu", k.fric},
        {"mu_r", k.rr_fric},
        {"beta_n", k.dp_nratio},
        {"beta_s", k.dp_sratio},
        {"dp_mode", int(k.dp_mode)},
        {"local_damping", k.local_damping},
        {"rr_kr_factor", k.rr_kr_factor}}},
      {"liquid",
       {{"model", liquid_model_name(l.model)},
        {"w", l.w},
        {"rho_w_kg_per_m3", l.rho_w},
        {"gamma_N_per_m", l.surface_tension},
        {"theta_rad", l.contact_angle},
        {"theta_deg", l.contact_angle / capillary::constants<double>::deg},
        {"receding_theta_rad", capillary::dem::receding_angle(l)},
        {"receding_theta_deg", capillary::dem::receding_angle(l) / capillary::constants<double>::deg},
        {"viscosity_Pa_s", l.viscosity},
        {"viscous_min_gap_ratio", l.viscous_min_gap_ratio},
        {"liquid_convention", l.convention == capillary::liquid_convention::printed ? "printed" : "corrected"},
        {"wall_bridges", l.wall_bridges},
        {"bridge_max_fraction", conserved ? json(l.bridge_max_fraction) : json(nullptr)},
        {"bridge_min_fraction", conserved ? json(l.bridge_min_fraction) : json(nullptr)},
        {"bridges_at_start", "touching pairs only (h <= 0)"}}},
      {"run", {{"dt_s", c.run.dt}, {"dt_after_settle_s", c.post_settle_dt()}, {"g_m_per_s2", {c.run.gx, c.run.gy, c.run.gz}}, {"skin_m", c.run.skin}}},
      {"measurement",
       {{"sectors", 12},
        {"bin_width", "mean bead diameter"},
        {"window", {0.15, 0.85}},
        {"silhouette_planes", 6},
        {"base_quantile", 0.98}}}};
}

/// The settled fill (at the end of the dry settle), as the result of a packing-only run.
inline json repose_packing_json(const capillary::dem::scenario::cylinder_state& st) {
  return json{{"porosity_core", st.porosity_core}, {"porosity_bulk", st.porosity_bulk},
              {"fill_height_m", st.fill_height},   {"fill_top_m", st.fill_top},
              {"t_settled_s", st.t_settled},       {"settle_capped", st.settle_capped != 0}};
}

/// The result's "liquid" object, the same keys for both models (examples/cli/README.md). Eq. 5
/// has no free liquid (free_m3 null; total_liquid_m3 is the Eq. 6 liquid the beads carry,
/// initial_m3 that of the beads at the start of the wet phase, removed_m3 null); conserved:
/// total = free + in bridges = initial - removed up to round-off.
inline json repose_liquid_json(const capillary::dem::scenario::cylinder_result& r) {
  const bool conserved = r.model == capillary::dem::liquid_model::conserved;
  const auto opt = [&](double v) { return conserved ? json(v) : json(nullptr); };
  return json{{"model", liquid_model_name(r.model)},
              {"bridges", r.bridges},
              {"wall_bridges", r.wall_bridges},
              {"free_m3", opt(r.free_liquid)},
              {"in_bridges_m3", r.liquid_in_bridges},
              {"total_liquid_m3", r.total_liquid},
              {"initial_m3", r.initial_liquid},
              {"removed_m3", opt(r.removed_liquid)},
              {"formations", conserved ? json(r.formations) : json(nullptr)},
              {"ruptures", conserved ? json(r.ruptures) : json(nullptr)},
              {"rupture_energy_J", r.rupture_energy},
              {"criterion_ruptures", r.criterion_ruptures},
              {"dropped_energy_J", r.dropped_energy},
              {"dropped_bridges", r.dropped_bridges}};
}

/// Where and how a finished run was computed, besides its result.
struct repose_run_info {
  double wall_s = 0;          ///< wall-clock seconds of the whole run (a shared packing included)
  double wall_s_packing = 0;  ///< of which the shared packing (from_packing), else 0
  std::uint64_t seed = 0;
  int threads = 1;
  const char* commit = "";
};

/// The result of a finished run. Its keys are the same for every run: "resumed" (false),
/// "out" and "png" (null) are set by the callers when they apply; the analysis' warnings are
/// in "warnings" (an empty list when none), and the caller gives them to the user as well.
inline json repose_result_json(const capillary::dem::scenario::cylinder_result& r, const repose_run_info& info,
                               const json& card) {
  const capillary::dem::analysis::repose_result& a = r.angle;
  json j = {
      {"status", "finished"},
      {"alpha_deg", a.alpha_deg},
      {"alpha_std_deg", a.alpha_std_deg},
      {"alpha_silhouette_deg", a.silhouette_valid ? json(a.alpha_silhouette_deg) : json(nullptr)},
      {"alpha_height_deg", a.height_valid ? json(a.alpha_height_deg) : json(nullptr)},
      {"alpha_pooled_deg", a.alpha_pooled_deg},
      {"alpha_silhouette_std_deg", a.silhouette_valid ? json(a.alpha_silhouette_std_deg) : json(nullptr)},
      {"particles", r.particles_initial},
      {"deposit", r.deposit},
      {"stuck_to_wall", r.stuck_to_wall},
      {"runaway", r.runaway},
      {"steps", r.steps},
      {"simulated_s", r.simulated_s},
      {"wall_s", info.wall_s},
      {"wall_s_packing", info.wall_s_packing},
      {"seed", info.seed},
      {"threads", info.threads},
      {"commit", info.commit},
      {"window",
       {{"H_heap_m", a.window.H_heap},
        {"z_lo_m", a.window.z_lo},
        {"z_hi_m", a.window.z_hi},
        {"fraction", {a.window.lo_fraction, a.window.hi_fraction}},
        {"rho_min_m", a.window.rho_min},
        {"rho_max_m", a.window.rho_max},
        {"bin_width_m", a.window.bin_width},
        {"sectors_used", a.sectors_used},
        {"flanks_used", a.flanks_used},
        {"R_base_m", a.R_base},
        {"R_top_m", a.R_top}}},
      {"packing",
       {{"porosity_core", r.porosity_core},
        {"porosity_bulk", r.porosity_bulk},
        {"fill_height_m", r.fill_height},
        {"fill_top_m", r.fill_top},
        {"settle_capped", r.settle_capped}}},
      {"phases",
       {{"packed_mass_kg", r.packed_mass},
        {"fill_top_m", r.fill_top},
        {"t_settled_s", r.t_settled},
        {"settle_capped", r.settle_capped},
        {"t_lift_s", r.t_lift},
        {"t_removed_s", r.t_removed},
        {"rest_capped", r.rest_capped}}},
      {"liquid", repose_liquid_json(r)},
      {"warnings", a.warnings},
      {"resumed", false},
      {"out", nullptr},
      {"png", nullptr},
      {"card", card}};
  return j;
}

/// The record the CLI keeps in a checkpoint (hollow_cylinder::save()'s caller record): the
/// wall-clock seconds of the invocations so far, as the text "wall_s <seconds>" (%.17g, so
/// that it reads back to the same double).
inline std::string wall_seconds_record(double seconds) { return fmt::format("wall_s {:.17g}", seconds); }
/// The seconds of a record written by wall_seconds_record(); 0 for any other record (a
/// checkpoint written through the library without one: its earlier wall time is unknown).
inline double wall_seconds_of(const std::string& record) {
  const std::string tag = "wall_s ";
  if (record.compare(0, tag.size(), tag) != 0) return 0;
  char* end = nullptr;
  const double s = std::strtod(record.c_str() + tag.size(), &end);
  return end != nullptr && *end == '\0' && std::isfinite(s) && s >= 0 ? s : 0;
}

}  // namespace capillary_cli
