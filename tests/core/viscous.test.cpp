// The viscous force of a bridge (viscous.hpp): the finite-bridge factor against an independent
// integration of the Reynolds equation, the approach of two spheres under the normal force
// against its closed-form solution, the regularisation, the tangential term, eta = 0 by default.
#include <capillary/constants.hpp>
#include <capillary/viscous.hpp>
#include <capillary/units/boost_units.hpp>

#include "support/approx.hpp"

#include <cmath>
#include <functional>

namespace viscous_test {  // one namespace per file: tests/CMakeLists.txt builds each target as one unit

using capillary::fluid;
using capillary::pair_geometry;
using capillary::raw;
using capillary::viscous_bridge;

namespace {
constexpr double pi = capillary::constants<double>::pi;
using G = pair_geometry<raw<double>>;
using Fl = fluid<raw<double>>;

/// Composite Simpson of f on [a, b], n (even) intervals.
double simpson(const std::function<double(double)>& f, double a, double b, int n) {
  const double dx = (b - a) / n;
  double s = f(a) + f(b);
  for (int i = 1; i < n; ++i) s += (i % 2 == 1 ? 4.0 : 2.0) * f(a + i * dx);
  return s * dx / 3;
}
}  // namespace

// Reynolds lubrication, written out independently of the header: two surfaces with the gap
// z(r) = h + r^2/(2 R*) approach at speed v; the liquid between them out to the wetted radius
// r_w has volume V = integral_0^{r_w} z 2 pi r dr, and the pressure vanishes at r_w. Mass
// balance through the circle of radius r: pi r^2 v = -(2 pi r z^3 / (12 eta)) dp/dr, so
// dp/dr = -6 eta v r / z^3, and the force, integral_0^{r_w} p 2 pi r dr, is (order of
// integration swapped) 6 pi eta v integral_0^{r_w} r^3 / z^3 dr. Here r_w is found by bisection
// on the Simpson-integrated volume (exact: the integrand is a cubic in r) and the force by
// Simpson in r (2e5 intervals, a smooth integrand: error << 1e-10). The header's closed form 6 pi eta R*^2 v X^2 / h must match.
TEST_CASE("viscous: the normal force is the Reynolds force of the wetted area", "[core][viscous]") {
  const viscous_bridge visc{};
  const double eta = 1e-3, v = 0.01;
  for (const auto& c : {G::spheres(1e-3, 1e-3, 20e-6), G::spheres(1e-3, 1.5e-3, 5e-6), G::sphere_wall(1e-3, 50e-6)})
    for (double V : {1e-12, 1e-11, 1e-10}) {
      const double Rs = c.wall ? c.r1 : c.r1 * c.r2 / (c.r1 + c.r2);
      const double h = c.separation;
      auto z = [&](double r) { return h + r * r / (2 * Rs); };
      auto volume = [&](double rw) { return simpson([&](double r) { return z(r) * 2 * pi * r; }, 0, rw, 100); };
      double lo = 0, hi = 10 * Rs;
      for (int k = 0; k < 80; ++k) (volume(0.5 * (lo + hi)) < V ? lo : hi) = 0.5 * (lo + hi);
      const double rw = 0.5 * (lo + hi);
      const double reynolds = 6 * pi * eta * v * simpson([&](double r) { return std::pow(r / z(r), 3); }, 0, rw, 200000);
      Fl f{0.072, 0.0};
      f.viscosity = eta;
      // Approach: gap rate -v; the force on 2 is repulsive (+).
      const double F = visc.normal_force(c, f, V, -v);
      CAPTURE(c.r1, c.r2, c.wall, h, V, rw);
      CHECK_THAT(F, test::within_rel(reynolds, 1e-9));
    }
}

// The approach of two spheres under the normal viscous force alone (no capillary force, no
// contact). With u = dh/dt and the reduced mass m*, m* du/dt = F_n = -c X(h)^2 u / h,
// c = 6 pi eta R*^2. Dividing by u = dh/dt: du/dh = -(c/m*) X^2 / h, so
//   u(h) = u0 + (c/m*) integral_h^{h0} X(s)^2 / s ds.
// With X = 1 - s/sqrt(s^2 + b^2), b^2 = V/(pi R*): X^2/s = 1/s - 2/sqrt(s^2 + b^2) + s/(s^2 + b^2),
// whose antiderivative is G(s) = ln s - 2 asinh(s/b) + ln(s^2 + b^2)/2. For a bridge much wider
// than the gap (b >> h0, X -> 1) this is the plain Reynolds result v(h) = v0 - (c/m*) ln(h0/h)
// for the approach speed v = -u. Below h_min the coefficient is frozen at h_min: u changes
// linearly in h there, du/dh = -(c/m*) X(h_min)^2 / h_min.
// The test integrates the ODE in time with classical RK4 (dt = 1e-4 of the time scale h0/v0:
// local error O(dt^5), ~1e-12 relative over the run) using the library's normal_force, and
// compares u at the recorded gaps with the closed form.
TEST_CASE("viscous: approach of two spheres against the closed-form solution", "[core][viscous]") {
  const viscous_bridge visc{};
  const double r = 1e-3, rho = 2500, eta = 1e-3;
  const double m = 4.0 / 3.0 * pi * r * r * r * rho, m_red = m / 2;
  const double Rs = r / 2, c = 6 * pi * eta * Rs * Rs, h_min = visc.min_gap_ratio * Rs;
  Fl f{0.072, 0.0};
  f.viscosity = eta;
  const double h0 = 20e-6;
  for (double V : {1e-11, 1e-9, 1.0}) {  // narrow, wide, and effectively unbounded bridges
    const double b = std::sqrt(V / (pi * Rs));
    auto Gs = [&](double s) { return std::log(s) - 2 * std::asinh(s / b) + 0.5 * std::log(s * s + b * b); };
    auto X = [&](double s) { return 1 - s / std::sqrt(s * s + b * b); };
    // Initial approach speed such that the spheres reach h_min with ~30 % of it and then
    // cross the regularised range to contact (h = 0, where the run stops) with speed left.
    const double loss_to_hmin = (c / m_red) * (Gs(h0) - Gs(h_min));
    const double v0 = loss_to_hmin / 0.7;
    auto accel = [&](double h, double u) { return visc.normal_force(G::spheres(r, r, h), f, V, u) / m_red; };
    // Tolerance: 1e-8 relative above h_min; 1e-7 below it, where one RK4 step has straddled the
    // kink of the coefficient at h_min (its local error there is O(dt^2), not O(dt^5);
    // measured 3e-8).
    double h = h0, u = -v0;
    const double dt = 1e-4 * h0 / v0;
    int checked_open = 0, checked_reg = 0;
    for (int k = 0; k < 1000000 && h > 0; ++k) {
      // RK4 on (h, u)
      const double k1h = u, k1u = accel(h, u);
      const double k2h = u + 0.5 * dt * k1u, k2u = accel(h + 0.5 * dt * k1h, u + 0.5 * dt * k1u);
      const double k3h = u + 0.5 * dt * k2u, k3u = accel(h + 0.5 * dt * k2h, u + 0.5 * dt * k2u);
      const double k4h = u + dt * k3u, k4u = accel(h + dt * k3h, u + dt * k3u);
      h += dt / 6 * (k1h + 2 * k2h + 2 * k3h + k4h);
      u += dt / 6 * (k1u + 2 * k2u + 2 * k3u + k4u);
      if (k % 100 != 0) continue;
      double expected, tol = 1e-8;
      if (h >= h_min) {
        expected = -v0 + (c / m_red) * (Gs(h0) - Gs(h));
        ++checked_open;
        if (V == 1.0) {
          // X = 1 to 1e-6 here: the plain Reynolds logarithm.
          CHECK_THAT(-u, test::within_rel(v0 - (c / m_red) * std::log(h0 / h), 1e-5));
        }
      } else {
        expected = -v0 + loss_to_hmin + (c / m_red) * X(h_min) * X(h_min) / h_min * (h_min - h);
        tol = 1e-7;
        ++checked_reg;
      }
      CAPTURE(V, h, u, expected, (u - expected) / expected);
      CHECK_THAT(u, test::within_rel(expected, tol));
    }
    CAPTURE(V);
    CHECK(checked_open > 20);
    CHECK(checked_reg > 5);
  }
}

TEST_CASE("viscous: regularisation, tangential term, signs and limits", "[core][viscous]") {
  const viscous_bridge visc{};
  const double r = 1e-3, Rs = r / 2, V = 1e-11, eta = 2e-3;
  Fl f{0.072, 0.3};
  f.viscosity = eta;
  const double h_min = 1e-3 * Rs;
  // Below h_min (overlap included) the force is that at h_min.
  const double at_min = visc.normal_force(G::spheres(r, r, h_min), f, V, -0.1);
  CHECK(at_min > 0);
  CHECK(visc.normal_force(G::spheres(r, r, 0.3 * h_min), f, V, -0.1) == at_min);
  CHECK(visc.normal_force(G::spheres(r, r, -5e-6), f, V, -0.1) == at_min);
  // Opposes the motion: attractive while separating, linear in the rate and in eta.
  CHECK(visc.normal_force(G::spheres(r, r, 1e-5), f, V, 0.1) < 0);
  CHECK_THAT(visc.normal_force(G::spheres(r, r, 1e-5), f, V, 0.3),
             test::within_rel(3 * visc.normal_force(G::spheres(r, r, 1e-5), f, V, 0.1), 1e-15));
  // Tangential: Goldman et al. 1967, F_t = -6 pi eta R* v_t ((8/15) ln(R*/h) + 0.9588), evaluated here.
  const double h = 1e-5, vt = 0.02;
  const double goldman = -6 * pi * eta * Rs * vt * (8.0 / 15.0 * std::log(Rs / h) + 0.9588);
  CHECK_THAT(visc.tangential_force(G::spheres(r, r, h), f, V, vt), test::within_rel(goldman, 1e-14));
  CHECK(visc.tangential_force(G::spheres(r, r, -1e-6), f, V, vt) ==
        visc.tangential_force(G::spheres(r, r, h_min), f, V, vt));
  // Wall: R* = r1.
  const double goldman_wall = -6 * pi * eta * r * vt * (8.0 / 15.0 * std::log(r / h) + 0.9588);
  CHECK_THAT(visc.tangential_force(G::sphere_wall(r, h), f, V, vt), test::within_rel(goldman_wall, 1e-14));
  // No liquid or no viscosity: exactly 0.
  CHECK(visc.normal_force(G::spheres(r, r, h), f, 0.0, -0.1) == 0.0);
  CHECK(visc.tangential_force(G::spheres(r, r, h), f, 0.0, vt) == 0.0);
  const Fl inviscid{0.072, 0.3};  // the two-member fluid of every existing caller
  CHECK(inviscid.viscosity == 0.0);
  CHECK(visc.normal_force(G::spheres(r, r, h), inviscid, V, -0.1) == 0.0);
  CHECK(visc.tangential_force(G::spheres(r, r, h), inviscid, V, vt) == 0.0);
}

TEST_CASE("viscous: invalid viscosity and minimum gap are refused", "[core][viscous]") {
  Fl f{0.072, 0.3};
  f.viscosity = -1e-3;
  CHECK_THROWS_WITH(capillary::validate(f), Catch::Contains("invalid viscosity = -0.001 Pa s"));
  CHECK_THROWS_WITH(capillary::validate(viscous_bridge{}, f), Catch::Contains("invalid viscosity"));
  f.viscosity = 1e-3;
  CHECK_NOTHROW(capillary::validate(viscous_bridge{}, f));
  CHECK_THROWS_WITH(capillary::validate(viscous_bridge{0.0}, f), Catch::Contains("invalid min_gap_ratio = 0"));
  CHECK_THROWS_WITH(capillary::validate(viscous_bridge{1.5}, f), Catch::Contains("valid range is (0, 1)"));
}

TEST_CASE("viscous: si<double> gives the same newtons, eta in Pa s", "[core][viscous][units]") {
  using S = capillary::si<double>;
  using namespace capillary::units;
  fluid<S> fs{millinewtons_per_meter(72.0), degrees(20.0)};
  fs.viscosity = millipascal_seconds(1.0);
  const auto gs = pair_geometry<S>::spheres(millimeters(1.0), millimeters(1.0), micrometers(10.0));
  const S::velocity u = -0.05 * meters_per_second;
  const S::force Fn = viscous_bridge{}.normal_force(gs, fs, nanoliters(10.0), u);
  const S::force Ft = viscous_bridge{}.tangential_force(gs, fs, nanoliters(10.0), u);
  Fl f{0.072, 20 * pi / 180};
  f.viscosity = 1e-3;
  CHECK_THAT(Fn.value(), test::within_rel(viscous_bridge{}.normal_force(G::spheres(1e-3, 1e-3, 1e-5), f, 1e-11, -0.05), 1e-14));
  CHECK_THAT(Ft.value(), test::within_rel(viscous_bridge{}.tangential_force(G::spheres(1e-3, 1e-3, 1e-5), f, 1e-11, -0.05), 1e-14));
}

}  // namespace viscous_test
