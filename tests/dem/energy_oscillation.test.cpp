// The energy invariant of a wet pair: two spheres held by a liquid bridge, with the elastic
// normal contact of capillary::dem (rrlinear, dem/contact.hpp) and no damping, oscillate
// between contact (overlap) and a largest gap below the rupture distance. Integrated here with
// velocity Verlet (the DEM's scheme, docs/dem-model.md), the sum
//   kinetic + elastic (kn delta^2 / 2) + capillary (-W(h), bridge_energy.hpp)
// must stay constant up to the integrator's error: bounded (no growth from period to period)
// and shrinking as dt^2 (velocity Verlet is second order and symplectic; its energy error on
// a smooth force is O(dt^2) and does not accumulate).
//
// Rupture: the force jumps from F(h_r) to 0 at the rupture distance, and no integrator
// conserves energy across a jump it does not resolve. The pair starts at rest at 0.6 h_r with
// the bridge present (formed at an earlier contact), so by energy conservation it never gets
// beyond 0.6 h_r; the test checks that the largest gap reached stays below h_r, i.e. the
// force is continuous (kinks at contact and at the Eq. 4 clamp only) along the whole path.
#include <capillary/constants.hpp>
#include <capillary/bridge_energy.hpp>
#include <capillary/dem/contact.hpp>
#include <capillary/dem/params.hpp>
#include <capillary/laws.hpp>

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

namespace energy_oscillation_test {  // one namespace per file: tests/CMakeLists.txt builds each target as one unit

namespace {
constexpr double pi = capillary::constants<double>::pi;
constexpr double r = 1.0e-3, rho = 2500.0;  // the paper's glass beads (Table 2)
const double m = 4.0 / 3.0 * pi * r * r * r * rho;
constexpr double V = 1.0e-11;  // V/R^3 = 0.01
const capillary::fluid<capillary::raw<double>> water{0.072, 20 * pi / 180};

using G = capillary::pair_geometry<capillary::raw<double>>;

struct drift {
  double max_rel;       ///< max |E - E0| / W(0) over the run
  double max_rel_first; ///< the same over the first half of the run
  double max_gap;       ///< largest gap reached
  double h_r;           ///< rupture distance
  int contacts;         ///< number of contact phases (impacts)
};

/// Two spheres on the x axis, sphere 1 at -x, sphere 2 at +x (symmetric), released at rest at
/// gap h0; n_steps of velocity Verlet with step dt; energy sampled every `every` steps.
template <class Law>
drift oscillate(const Law& law, double h0_over_hr, double dt, int n_steps, int every) {
  namespace dem = capillary::dem;
  dem::contact_params cp;
  cp.dp_nratio = 0;  // undamped: no normal or shear dashpot
  cp.dp_sratio = 0;
  cp.dp_mode = dem::dashpot_mode::full;
  const auto cc = dem::make_contact_coeffs<double>(cp, dt);
  // Deformability stiffness of the DEM for a pair (dem/interactions.hpp): pi E* rmin^2 / (r1 + r2).
  const double kn = cc.emod_pi * r * r / (2 * r);
  const double mc = m / 2;
  const auto pc = dem::make_pair_coeffs(cc, kn, mc, r / 2);
  const typename Law::default_rupture rupture{};
  const double h_r = rupture.distance(G::spheres(r, r, 0.0), water, V);

  // Gap h = 2 x - 2 r, sphere 2 at +x with velocity u, sphere 1 mirrored.
  double x = r + 0.5 * h0_over_hr * h_r, u = 0;
  dem::contact_history<double> hist;
  // Force on sphere 2 along +x: elastic contact (rrlinear, delta = -h) minus the bridge's pull.
  auto force = [&](double xx, double uu) {
    const double h = 2 * xx - 2 * r;
    double f = -law.force(G::spheres(r, r, h), water, V);
    if (h < 0) {
      const dem::v3<double> n{1, 0, 0}, vc{2 * uu, 0, 0}, dw{0, 0, 0};
      f += dem::rrlinear(cc, pc, n, -h, vc, dw, hist).f2.x;
    }
    return f;
  };
  auto energy = [&](double xx, double uu) {
    const double h = 2 * xx - 2 * r;
    const double elastic = h < 0 ? 0.5 * kn * h * h : 0.0;
    return 2 * 0.5 * m * uu * uu + elastic - capillary::bridge_energy(law, G::spheres(r, r, h), water, V);
  };
  const double W0 = capillary::bridge_energy(law, G::spheres(r, r, 0.0), water, V);
  const double E0 = energy(x, u);
  drift d{0, 0, 0, h_r, 0};
  double f = force(x, u);
  bool touching = false;
  for (int k = 1; k <= n_steps; ++k) {
    // Velocity Verlet (kick-drift-kick); the force depends on the velocity only through the
    // dashpots, which are off.
    u += 0.5 * dt * f / m;
    x += dt * u;
    f = force(x, u);
    u += 0.5 * dt * f / m;
    const double h = 2 * x - 2 * r;
    d.max_gap = std::max(d.max_gap, h);
    if (h < 0 && !touching) ++d.contacts;
    touching = h < 0;
    if (k % every == 0) {
      const double e = std::abs(energy(x, u) - E0) / W0;
      d.max_rel = std::max(d.max_rel, e);
      if (k <= n_steps / 2) d.max_rel_first = d.max_rel;
    }
  }
  return d;
}

/// The checks shared by every law: stays bridged, several impacts, bounded, second order.
template <class Law>
void check_energy_invariant(const Law& law, int every) {
  // About 4.5 ms per period (free flight under ~3e-4 N, then a contact of pi sqrt(m*/kn) =
  // 0.18 ms); 0.1 s is ~20 periods. dt = 1e-6 s resolves the contact with 180 steps.
  const double T = 0.1;
  const drift a = oscillate(law, 0.6, 1e-6, int(T / 1e-6), every);
  const drift b = oscillate(law, 0.6, 0.5e-6, int(T / 0.5e-6), 2 * every);
  CAPTURE(Law::name, a.max_rel, b.max_rel, a.max_rel_first, b.max_rel_first, a.max_gap, a.h_r, a.contacts);
  REQUIRE(a.contacts >= 8);
  REQUIRE(a.max_gap < a.h_r);  // never stretched to rupture: the force stays continuous
  REQUIRE(a.max_gap < 0.61 * a.h_r);
  // Bounded: the largest error of the whole run is that of its first half (within 30 %): it
  // oscillates, it does not grow.
  CHECK(a.max_rel <= 1.3 * a.max_rel_first);
  CHECK(b.max_rel <= 1.3 * b.max_rel_first);
  // Small: the velocity-Verlet energy error of an oscillator is ~(omega dt)^2 / 8 of its
  // energy; omega dt = sqrt(kn / m*) dt = 0.017 here, i.e. ~4e-5 of the contact's energy.
  CHECK(a.max_rel < 1e-3);
  // Second order: halving dt divides the error by 4 (3 to 5 allows for the sampling of the
  // maximum and the kinks at contact and at the Eq. 4 clamp, which cost O(dt^3) per crossing).
  const double ratio = a.max_rel / b.max_rel;
  CAPTURE(ratio);
  CHECK(ratio > 3.0);
  CHECK(ratio < 5.0);
}
}  // namespace

TEST_CASE("wet pair oscillation conserves kinetic + elastic + capillary energy: toroidal (closed form)",
          "[dem][energy][capillary]") {
  check_energy_invariant(capillary::laws::toroidal{}, 1);
}

TEST_CASE("wet pair oscillation conserves kinetic + elastic + capillary energy: willett_numeric (quadrature)",
          "[dem][energy][capillary]") {
  check_energy_invariant(capillary::laws::willett_numeric{}, 25);
}

}  // namespace energy_oscillation_test
