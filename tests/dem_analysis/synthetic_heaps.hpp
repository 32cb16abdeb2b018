// SPDX-License-Identifier: MIT
// Synthetic deposits with a known surface z_top(rho, phi), built from spheres, for the
// repose-angle tests.
//
// The surface layer is a polar grid: rings at rho_m = (m + 1/2) s, each with
// n_m = ceil(2 pi rho_m / s) beads at equal azimuth steps and an irrational per-ring phase (so no
// bead sits on a sector boundary). Each surface bead has its top exactly on the surface:
// z = f(rho, phi) - r. Because the arc spacing is <= s and a 30 deg sector is wider than s for
// rho >= 12 s / (2 pi), every (sector, radial bin) beyond that radius holds a surface bead whose rho
// is within s of the bin's inner edge. Optional fill beads (cubic lattice of pitch 2r) lie
// entirely at least one radius below the surface; they must not change metrics A and B.
#pragma once

#include <capillary/constants.hpp>

#include <cmath>
#include <cstddef>
#include <functional>
#include <vector>

namespace synth {

inline constexpr double pi = capillary::constants<double>::pi;

struct beads {
  std::vector<double> x, y, z, r;
  void add(double xi, double yi, double zi, double ri) {
    x.push_back(xi);
    y.push_back(yi);
    z.push_back(zi);
    r.push_back(ri);
  }
  std::size_t size() const { return x.size(); }
  void append(const beads& o) {
    x.insert(x.end(), o.x.begin(), o.x.end());
    y.insert(y.end(), o.y.begin(), o.y.end());
    z.insert(z.end(), o.z.begin(), o.z.end());
    r.insert(r.end(), o.r.begin(), o.r.end());
  }
};

using surface = std::function<double(double rho, double phi)>;

/// Surface layer of beads of radius `rad` on the polar grid of pitch `s`, out to rho < rho_edge,
/// keeping only beads whose top is > 0 (above the base).
inline beads shell(const surface& f, double rho_edge, double s, double rad) {
  beads b;
  const double golden = 0.6180339887498949;
  for (int m = 0;; ++m) {
    const double rho = (m + 0.5) * s;
    if (rho >= rho_edge) break;
    const int nm = int(std::ceil(2 * pi * rho / s));
    const double phase = std::fmod(golden * (m + 1), 1.0) * 2 * pi / nm;
    for (int i = 0; i < nm; ++i) {
      const double ph = phase + 2 * pi * i / nm;
      const double zt = f(rho, ph);
      if (zt <= 0) continue;
      b.add(rho * std::cos(ph), rho * std::sin(ph), zt - rad, rad);
    }
  }
  return b;
}

/// Cubic-lattice fill of pitch 2*rad, every bead entirely >= rad below the surface and above z=0.
inline beads fill(const surface& f, double rho_edge, double rad) {
  beads b;
  const double p = 2 * rad;
  const int nx = int(rho_edge / p) + 1;
  for (int i = -nx; i <= nx; ++i)
    for (int j = -nx; j <= nx; ++j) {
      const double x = i * p + 0.3 * rad, y = j * p + 0.1 * rad;
      const double rho = std::hypot(x, y);
      if (rho >= rho_edge) continue;
      const double top = f(rho, std::atan2(y, x));
      for (int k = 0;; ++k) {
        const double z = rad + k * p;
        if (z + 2 * rad > top) break;
        b.add(x, y, z, rad);
      }
    }
  return b;
}

/// Rotates by `angle` about the z axis, then shifts the axis to (x0, y0).
inline beads transformed(const beads& in, double angle, double x0, double y0) {
  beads b = in;
  const double c = std::cos(angle), s = std::sin(angle);
  for (std::size_t i = 0; i < in.size(); ++i) {
    b.x[i] = c * in.x[i] - s * in.y[i] + x0;
    b.y[i] = s * in.x[i] + c * in.y[i] + y0;
  }
  return b;
}

/// Worst-case change of a least-squares slope over n equally spaced abscissae (spacing d) when
/// every ordinate is perturbed by at most eps: eps * sum|x - xbar| / sum (x - xbar)^2
/// <= eps * (d n^2 / 4) / (d^2 n (n^2 - 1) / 12) = 3 eps n / (d (n^2 - 1)).
inline double slope_bound(double eps, double d, int n) { return 3 * eps * n / (d * (double(n) * n - 1)); }

/// Angle change [deg] of atan(t) for a slope error dt (worst direction).
inline double angle_bound_deg(double t, double dt) {
  return (std::atan(t + dt) - std::atan(t)) * 180 / pi;
}

/// Continuous least-squares slope of f over [a, b] (Simpson, 4000 intervals):
/// slope = 12 / (b - a)^3 * integral (x - (a + b)/2) f(x) dx.
inline double ls_slope(const std::function<double(double)>& f, double a, double b) {
  const int N = 4000;
  const double h = (b - a) / N, m = 0.5 * (a + b);
  double s = 0;
  for (int i = 0; i <= N; ++i) {
    const double x = a + i * h;
    const double w = (i == 0 || i == N) ? 1 : (i % 2 ? 4 : 2);
    s += w * (x - m) * f(x);
  }
  s *= h / 3;
  return 12 * s / std::pow(b - a, 3);
}

}  // namespace synth
