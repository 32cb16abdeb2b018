// The restitution coefficient of a wet normal collision against the Stokes number, from a
// test-side integration of two spheres with the library's viscous bridge force
// (capillary::viscous_bridge, normal lubrication only, no capillary force) and the DEM's
// contact (rrlinear, dem/contact.hpp, with its normal dashpot), compared with the
// lubrication-only rebound model of Davis, Serayssol & Hinch (1986), Barnocky & Davis (1988)
// and Ennis, Tardos & Pfeffer (1991) (docs/bibliography.md):
//   the approach from the gap h0 to the contact loses (6 pi eta R*^2 / m*) L of speed, the
//   contact returns e_dry of what arrives, the separation back to h0 loses the same again, so
//   e_wet = e_dry (1 - L/St) - L/St,  i.e.  e_wet / e_dry = 1 - St_c / St,
//   St = m* v0 / (6 pi eta R*^2),  St_c = (1 + 1/e_dry) L,  L = ln(h0 / h_r)
// (h_r the gap where the approach ends; e_wet = 0 for St <= St_c: the pair stays together).
//
// The library's force is that model with two identifications, derived here:
//   - the lubrication integral of a finite bridge is L = integral_{h_min}^{h0} X(s)^2/s ds
//     (Pitois et al.'s factor X, closed form in tests/core/viscous.test.cpp), plus X(h_min)^2
//     for the film between h_min and contact where the force is frozen at h_min
//     (integral_0^{h_min} X(h_min)^2 / h_min ds). For a wide bridge (X -> 1) that is
//     ln(h0/h_min) + 1 = ln(h0 / (h_min/e)): the regularised force is the published model with
//     the rebound gap h_r = h_min / e;
//   - during the contact (overlap) the frozen lubrication coefficient c X(h_min)^2 / h_min acts
//     as a second linear dashpot, so e_dry is the restitution of the linear spring-dashpot with
//     damping ratio (c_n + c X(h_min)^2 / h_min) / (2 sqrt(m* kn)): e = exp(-pi b / sqrt(1 - b^2)).
// With these the model is exact for the integrated system; the test demands agreement to
// 1e-3 relative on e_wet/e_dry (+ 2e-4 absolute near St_c, where e_wet -> 0). The one error
// source beyond round-off is RK4 stepping across the jump of the contact dashpot's force at
// the onset of contact, O(dt c_n / m*) = 7e-5 at dt = 2e-8 s; measured: 3e-5.
//
// The figure docs/figures/wet-restitution.png is drawn by scripts/plot_wet_restitution.py from
// the CSV this test writes when CAPILLARY_WET_RESTITUTION_CSV names a file.
#include <capillary/constants.hpp>
#include <capillary/dem/contact.hpp>
#include <capillary/dem/params.hpp>
#include <capillary/viscous.hpp>

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <memory>

namespace wet_restitution_test {  // one namespace per file: tests/CMakeLists.txt builds each target as one unit

namespace {
constexpr double pi = capillary::constants<double>::pi;
constexpr double r = 1.0e-3, rho = 2500.0;  // the paper's glass beads
const double m = 4.0 / 3.0 * pi * r * r * r * rho, m_red = m / 2, Rs = r / 2;
constexpr double eta = 1.0e-3;              // water
constexpr double h0 = 20e-6;                // the gap the bridge (and the lubrication) starts at
constexpr double beta = 0.1;                // the contact's normal damping ratio
using G = capillary::pair_geometry<capillary::raw<double>>;

/// One collision of two equal spheres approaching at relative speed v0 from gap h0, with a
/// bridge of volume V throughout; returns the relative speed at h0 after the rebound over v0
/// (0 if the pair does not get back to h0).
double wet_restitution(double V, double v0, double viscosity) {
  namespace dem = capillary::dem;
  dem::contact_params cp;
  cp.dp_nratio = beta;
  cp.dp_sratio = beta;
  cp.dp_mode = dem::dashpot_mode::full;
  const double dt = 2e-8;
  const auto cc = dem::make_contact_coeffs<double>(cp, dt);
  const double kn = cc.emod_pi * r * r / (2 * r);  // the DEM's pair stiffness (dem/interactions.hpp)
  const auto pc = dem::make_pair_coeffs(cc, kn, m_red, Rs);
  capillary::fluid<capillary::raw<double>> f{0.072, 0.0};
  f.viscosity = viscosity;
  const capillary::viscous_bridge visc{};
  dem::contact_history<double> hist;
  auto accel = [&](double h, double u) {
    double F = visc.normal_force(G::spheres(r, r, h), f, V, u);
    if (h < 0) {
      const dem::v3<double> n{1, 0, 0}, vc{u, 0, 0}, dw{0, 0, 0};
      F += dem::rrlinear(cc, pc, n, -h, vc, dw, hist).f2.x;
    }
    return F / m_red;
  };
  double h = h0, u = -v0;
  bool touched = false;
  long k_contact = 0;
  for (long k = 0; k < 50000000; ++k) {
    const double k1h = u, k1u = accel(h, u);
    const double k2h = u + 0.5 * dt * k1u, k2u = accel(h + 0.5 * dt * k1h, u + 0.5 * dt * k1u);
    const double k3h = u + 0.5 * dt * k2u, k3u = accel(h + 0.5 * dt * k2h, u + 0.5 * dt * k2u);
    const double k4h = u + dt * k3u, k4u = accel(h + dt * k3h, u + dt * k3u);
    const double h_new = h + dt / 6 * (k1h + 2 * k2h + 2 * k3h + k4h);
    const double u_new = u + dt / 6 * (k1u + 2 * k2u + 2 * k3u + k4u);
    if (h_new < 0) touched = true;
    if (touched && h_new >= h0) {
      // Speed at h0 by linear interpolation within the step (the step moves ~1e-3 h0).
      const double t = (h0 - h) / (h_new - h);
      return (u + t * (u_new - u)) / v0;
    }
    // Captured: lubrication alone stops the pair only asymptotically (u ~ h_stop - h), so a
    // pair still short of h0 twenty approach times h0/v0 after the contact counts as stopped.
    if (touched && h_new > 0 && h_new < h0 && (k - k_contact) * dt > 20 * h0 / v0) return 0.0;
    if (h_new < 0) k_contact = k;
    h = h_new;
    u = u_new;
  }
  FAIL("collision did not finish");
  return -1;
}

/// L = integral_{h_min}^{h0} X^2/s ds + X(h_min)^2 (closed form of the integral from
/// tests/core/viscous.test.cpp: G(s) = ln s - 2 asinh(s/b) + ln(s^2 + b^2)/2, b^2 = V/(pi R*)).
double lubrication_log(double V, double h_min) {
  const double b = std::sqrt(V / (pi * Rs));
  auto Gs = [&](double s) { return std::log(s) - 2 * std::asinh(s / b) + 0.5 * std::log(s * s + b * b); };
  const double Xm = 1 - h_min / std::sqrt(h_min * h_min + b * b);
  return Gs(h0) - Gs(h_min) + Xm * Xm;
}

/// Restitution of the contact with the frozen lubrication coefficient as a second dashpot.
double contact_restitution(double V, double h_min) {
  const double kn = pi * 1.0e6 * r / 2;
  const double c_n = 2 * beta * std::sqrt(m_red * kn);
  const double b = std::sqrt(V / (pi * Rs));
  const double Xm = 1 - h_min / std::sqrt(h_min * h_min + b * b);
  const double c_visc = 6 * pi * eta * Rs * Rs * Xm * Xm / h_min;
  const double be = (c_n + c_visc) / (2 * std::sqrt(m_red * kn));
  return std::exp(-pi * be / std::sqrt(1 - be * be));
}
}  // namespace

TEST_CASE("wet normal collision: restitution against the Stokes number (lubrication rebound model)",
          "[dem][viscous][restitution]") {
  const double h_min = capillary::viscous_bridge{}.min_gap_ratio * Rs;
  const double c = 6 * pi * eta * Rs * Rs;
  std::unique_ptr<std::ofstream> csv;
  if (const char* path = std::getenv("CAPILLARY_WET_RESTITUTION_CSV")) {
    csv = std::make_unique<std::ofstream>(path);
    *csv << "volume_m3,v0_m_per_s,stokes,stokes_critical,e_contact,e_wet,e_wet_model,L,ln_h0_over_hmin\n";
    csv->precision(10);
  }
  for (double V : {1e-9, 1e-11}) {  // a wide bridge (X ~ 1) and a narrow one (X(h0) = 0.76)
    const double L = lubrication_log(V, h_min);
    const double e_c = contact_restitution(V, h_min);
    const double st_c = (1 + 1 / e_c) * L;
    for (double ratio : {1.1, 1.25, 1.5, 2.0, 3.0, 5.0, 8.0, 14.0, 25.0, 50.0}) {
      const double st = ratio * st_c;
      const double v0 = st * c / m_red;
      const double e_wet = wet_restitution(V, v0, eta);
      const double model = e_c * (1 - st_c / st);
      CAPTURE(V, st, st_c, e_c, e_wet, model);
      CHECK(std::abs(e_wet / e_c - model / e_c) <= 1e-3 * std::abs(model / e_c) + 2e-4);
      if (csv)
        *csv << V << ',' << v0 << ',' << st << ',' << st_c << ',' << e_c << ',' << e_wet << ',' << model << ','
             << L << ',' << std::log(h0 / h_min) << '\n';
    }
    // Below the critical Stokes number the pair does not separate again.
    CHECK(wet_restitution(V, 0.8 * st_c * c / m_red, eta) == 0.0);
  }
}

TEST_CASE("wet normal collision: eta = 0 is the dry contact", "[dem][viscous][restitution]") {
  // Without viscosity the viscous force is exactly 0: the rebound is the linear spring-dashpot's,
  // e = exp(-pi beta / sqrt(1 - beta^2)) = 0.7292 for beta = 0.1 (tests/dem/contact.test.cpp).
  const double e = wet_restitution(1e-11, 0.05, 0.0);
  const double expected = std::exp(-pi * beta / std::sqrt(1 - beta * beta));
  CHECK(std::abs(e - expected) <= 1e-3 * expected);
}

}  // namespace wet_restitution_test
