// Generator of the numeric tables of docs/theory.md (hidden test: not run by ctest).
//
//   cmake --build <build> --target core_tests && <build>/tests/core/core_tests "[.theory_table]"
//
// prints Markdown tables to stdout; paste them into docs/theory.md. Inputs: the worked inputs of docs/theory.md
// (water, gamma = 0.072 N/m, theta = 0, rho_s = 2500, rho_w = 1000 kg/m^3, g = 9.81 m/s^2,
// R_min = 1 mm, lambda = 0.1, N_avg = 6).
#include <capillary/constants.hpp>
#include <capillary/bond.hpp>
#include <capillary/laws/toroidal.hpp>
#include <capillary/liquid.hpp>
#include <capillary/repose.hpp>

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>

namespace theory_table_test {  // one namespace per file: tests/CMakeLists.txt builds each target as one unit

using capillary::bond_convention;
using capillary::raw;
using R = raw<double>;

TEST_CASE("theory tables for docs/theory.md", "[.theory_table]") {
  const double pi = capillary::constants<double>::pi;
  const auto inputs = [](double w) { return capillary::bond_inputs<R>{0.072, 0.0, 1e-3, 2500, 1000, 9.81, w}; };

  std::printf("### Bond number and repose angle, both conventions (Eqs. 11-14)\n\n");
  std::printf("| w [%%] | X printed | Bo printed | alpha printed [deg] | X consistent | Bo consistent | "
              "alpha consistent [deg] | Bo ratio c/p | alpha c - p [deg] |\n");
  std::printf("|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n");
  for (double w_pct : {0.1, 0.25, 0.5, 1.0, 2.0, 3.0, 5.0}) {
    const auto in = inputs(w_pct / 100);
    const auto p = capillary::bond_number(in, bond_convention::printed);
    const auto c = capillary::bond_number(in, bond_convention::consistent);
    const double ap = capillary::repose_angle_deg(p.bond), ac = capillary::repose_angle_deg(c.bond);
    std::printf("| %.2f | %.4f | %.4f | %.2f | %.4f | %.4f | %.2f | %.3f | %.2f |\n", w_pct, p.x, p.bond, ap, c.x,
                c.bond, ac, c.bond / p.bond, ac - ap);
  }
  std::printf("\nDry (w = 0): Bo = %.1f, alpha = %.2f deg in both conventions. Saturation "
              "(X -> inf): Bo -> 3 gamma cos(theta)/(2 R^2 rho_s g) = %.4f, alpha -> %.2f deg.\n\n",
              capillary::bond_number(inputs(0), bond_convention::printed).bond,
              capillary::repose_angle_deg(inputs(0)),
              3 * 0.072 / (2 * 1e-6 * 2500 * 9.81),
              capillary::repose_angle_deg(3 * 0.072 / (2 * 1e-6 * 2500 * 9.81)));

  std::printf("### Bridge volume behind each convention (R_min = 1 mm, N_avg = 6)\n\n");
  std::printf("| w [%%] | V Eq. 11 [m^3] | V implied by printed X [m^3] | V/R^3 (Eq. 11) | F_max printed [N] | "
              "F_max consistent [N] | W [N] |\n|---:|---:|---:|---:|---:|---:|---:|\n");
  for (double w_pct : {0.1, 0.5, 1.0, 2.0, 5.0}) {
    const auto in = inputs(w_pct / 100);
    const auto p = capillary::bond_number(in, bond_convention::printed);
    const auto c = capillary::bond_number(in, bond_convention::consistent);
    std::printf("| %.2f | %.4e | %.4e | %.4f | %.4e | %.4e | %.4e |\n", w_pct, c.bridge_volume, p.bridge_volume,
                c.bridge_volume / 1e-9, p.f_max, c.f_max, c.weight);
  }

  std::printf("\n### Eq. 6 double division (r = 1 mm, w = 1 %%)\n\n");
  std::printf("| N_i | V_i corrected [m^3] | V_i printed [m^3] | share V_i/N_i, corrected | share, printed (= V_i/N_i^2) |\n"
              "|---:|---:|---:|---:|---:|\n");
  for (double N : {1.0, 2.0, 4.0, 6.0}) {
    const double vc = capillary::liquid_per_particle<R>(1e-3, 0.01, 2500, 1000);
    const double vp = capillary::liquid_per_particle<R>(1e-3, 0.01, 2500, 1000, capillary::liquid_convention::printed, N);
    std::printf("| %.0f | %.4e | %.4e | %.4e | %.4e |\n", N, vc, vp, capillary::wall_bridge_volume<R>(vc, N),
                capillary::wall_bridge_volume<R>(vp, N));
  }

  std::printf("\n### Eq. 3 typesetting: 2V/(pi R h^2) vs the printed 2V/(pi R h)^2 (R = 1 mm, h = 0.1 mm, "
              "V = Eq. 11 at w = 1 %%)\n\n");
  {
    const double V = capillary::bond_number(inputs(0.01), bond_convention::consistent).bridge_volume;
    const double Rr = 1e-3, h = 1e-4;
    const double ok = 2 * V / (pi * Rr * h * h);
    const double printed_m = 2 * V / ((pi * Rr * h) * (pi * Rr * h));
    // Same numbers in millimetres: V in mm^3, R and h in mm.
    const double Vmm = V * 1e9, Rmm = 1.0, hmm = 0.1;
    const double ok_mm = 2 * Vmm / (pi * Rmm * hmm * hmm);
    const double printed_mm = 2 * Vmm / ((pi * Rmm * hmm) * (pi * Rmm * hmm));
    std::printf("| reading | value with SI inputs (m) | value with inputs in mm |\n|---|---:|---:|\n");
    std::printf("| 2V/(pi R h^2) (used) | %.6g | %.6g |\n", ok, ok_mm);
    std::printf("| 2V/(pi R h)^2 (printed) | %.6g | %.6g |\n\n", printed_m, printed_mm);
  }

  std::printf("### Particle-wall readings of Eq. 3 (r = 1 mm, theta = 0, V = wall bridge of Eq. 5 with N_i = 6)\n\n");
  std::printf("| w [%%] | V [m^3] | h | F harmonic (R = 2r) [N] | F printed (R = r inside) [N] | printed/harmonic |\n"
              "|---:|---:|---|---:|---:|---:|\n");
  for (double w_pct : {0.1, 1.0, 5.0}) {
    const double Vi = capillary::liquid_per_particle<R>(1e-3, w_pct / 100, 2500, 1000);
    const double V = capillary::wall_bridge_volume<R>(Vi, 6);
    const capillary::fluid<R> f{0.072, 0.0};
    for (double h : {0.0, 4e-4}) {
      const auto g = capillary::pair_geometry<R>::sphere_wall(1e-3, h);
      const double Fh = capillary::laws::toroidal{0.1, capillary::laws::wall_reading::harmonic}.force(g, f, V);
      const double Fp = capillary::laws::toroidal{0.1, capillary::laws::wall_reading::printed}.force(g, f, V);
      std::printf("| %.1f | %.4e | %s | %.4e | %.4e | %.3f |\n", w_pct, V, h == 0 ? "0 (Eq. 4 min gap)" : "0.4 mm", Fh, Fp,
                  Fp / Fh);
    }
  }
  std::printf("\n### Eq. 14 as printed (no g), evaluated with SI numbers\n\n");
  std::printf("Without g the base of Bo^0.32 is g Bo in m/s^2 (SI); its value, and alpha, change with the unit system.\n\n");
  std::printf("| w [%%] | alpha Eq. 14 with g, printed X [deg] | alpha Eq. 14 as printed (SI numbers) [deg] | "
              "same with lengths in mm [deg] |\n|---:|---:|---:|---:|\n");
  for (double w_pct : {0.1, 1.0, 5.0}) {
    const auto in = inputs(w_pct / 100);
    const double bo = capillary::bond_number(in, bond_convention::printed).bond;
    // Eq. 14 as printed = Eq. 13 of (g Bo); in mm: g = 9810 mm/s^2, the base scales by 1000.
    std::printf("| %.1f | %.2f | %.2f | %.2f |\n", w_pct, capillary::repose_angle_deg(bo),
                capillary::repose_angle_deg(9.81 * bo), capillary::repose_angle_deg(9810 * bo));
  }
  std::printf("\n");
  SUCCEED();
}

}  // namespace theory_table_test
