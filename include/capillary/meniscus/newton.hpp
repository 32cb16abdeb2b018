// SPDX-License-Identifier: MIT
/// \file
/// \brief Newton on the three bridge conditions: a bridge at gap h and volume V is a root of
///        (q, h, V) = (0, gap, volume) in the unknowns (s, psi1, H), accepted only if it is
///        stable (det J > 0) and its meridian stays outside solid 2. First guesses from the
///        geometric filling of the gap and the toroidal approximation (docs/meniscus.md).
#pragma once

#include <capillary/meniscus/arc.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <vector>

namespace capillary::meniscus::detail {

/// Solve the 3x3 system A x = b (Gaussian elimination with partial pivoting); false if singular.
inline bool solve3(const double (&A)[3][3], std::array<double, 3> b, double* x) {
  double M[3][4];
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) M[i][j] = A[i][j];
    M[i][3] = b[i];
  }
  for (int c = 0; c < 3; ++c) {
    int piv = c;
    for (int i = c + 1; i < 3; ++i)
      if (std::abs(M[i][c]) > std::abs(M[piv][c])) piv = i;
    if (!(std::abs(M[piv][c]) > 0)) return false;
    if (piv != c)
      for (int j = 0; j < 4; ++j) std::swap(M[c][j], M[piv][j]);
    for (int i = c + 1; i < 3; ++i) {
      const double f = M[i][c] / M[c][c];
      for (int j = c; j < 4; ++j) M[i][j] -= f * M[c][j];
    }
  }
  for (int i = 2; i >= 0; --i) {
    double v = M[i][3];
    for (int j = i + 1; j < 3; ++j) v -= M[i][j] * x[j];
    x[i] = v / M[i][i];
  }
  return std::isfinite(x[0]) && std::isfinite(x[1]) && std::isfinite(x[2]);
}

/// Roots of the bridge conditions, one gap at a time. `h_` is the gap being solved (it seeds
/// the first guesses and is the gap reported); the profile of the last accepted root is in
/// `nodes_`.
class bridge_newton : public arc_integrator {
 public:
  using arc_integrator::arc_integrator;

 protected:
  static constexpr double psi_max = 1.52;  // contact line just above the equator of sphere 1

  /// Natural scale of H for a bridge with contact radius sin psi1 (used to limit steps).
  static double pressure_scale(double psi, double H) noexcept { return std::abs(H) + 1 / std::sin(psi); }

  bool acceptable(const arc_shot& f) const noexcept { return f.ok && f.volume > 0 && f.volume < 30 * p_.volume; }

  /// Shot at x with its nodes in `trial_` (swapped into nodes_ when the point is accepted).
  arc_shot shoot_arc(const bridge_point& x) { return integrate_arc(x.psi, x.H, x.s, &trial_); }

  /// Geometric first guess of psi1 for volume V at the current gap (liquid filling the gap
  /// between the two surfaces out to the contact radius, parabolic surfaces).
  double psi_guess(double V) const noexcept {
    const double k = p_.wall ? 1.0 : 1.0 + 1.0 / rho_;
    const double a2 = 2 * (-h_ + std::sqrt(h_ * h_ + k * V / pi)) / k;
    const double a = std::min(1.1 * std::sqrt(std::max(a2, 1e-300)), 0.95);
    return std::asin(a);
  }

  /// Toroidal first guess at the current gap: for contact angle psi1 on sphere 1, the
  /// meridian as a circular arc of radius rm meeting both solids at their contact angles
  /// (the toroidal approximation): the pressure 1/rn - 1/rm and the arc length of the arc.
  bridge_point toroidal_guess(double psi1) const noexcept {
    const double rc = std::sin(psi1), zc = -(1 - std::cos(psi1));
    double psi2 = 0, z2 = h_;
    if (!p_.wall) {
      psi2 = std::asin(std::min(rc / rho_, 1.0));
      z2 = h_ + rho_ * (1 - std::cos(psi2));
    }
    const double c = std::max(std::cos(p_.theta1 + psi1) + std::cos(p_.theta2 + psi2), 0.05);
    const double rm = (z2 - zc) / c;
    const double rn = std::max(rc - rm * (1 - std::sin(p_.theta1 + psi1)), 0.1 * rc);
    const double turn = (pi - psi1 - p_.theta1) - (psi2 + p_.theta2);  // alpha turns by this
    return {std::max(rm * turn, 0.5 * (z2 - zc)), psi1, 1 / rn - 1 / rm};
  }

  /// Damped Newton on (s, psi1, H) for q = 0, h = ht, V = Vt (analytic 3x3 Jacobian, one
  /// integration per iteration). On success x is the root and fs its shot (profile in nodes_).
  /// Does not check the branch.
  bool newton3(double ht, double Vt, bridge_point& x, arc_shot& fs, int max_it = 40, double tol = 1e-12,
               int max_halvings = 10) {
    const double hs = std::cbrt(Vt);
    // Far from the root the profile needs no full accuracy: ODE tolerances x 1000 until the
    // residual is below 1e-3 (or for the whole solve when tol >= 1e-7), then the set ones.
    const bool loose_all = tol >= 1e-7;
    const loosen_scope ls(*this, 1e3);
    fs = shoot_arc(x);
    if (!acceptable(fs)) return false;
    nodes_.swap(trial_);
    const auto norm = [&](const arc_shot& f) {
      const double a = f.q, b = (f.h - ht) / hs, c = (f.volume - Vt) / Vt;
      return std::sqrt(a * a + b * b + c * c);
    };
    double r = norm(fs);
    double noise = 1e-6;  // residual noise of a loose shot (the comparison margin)
    for (int it = 0; it < max_it; ++it) {
      if (r <= tol && (loosen_ == 1 || loose_all)) return true;
      // switch to the set tolerances: the next step is computed from the loose shot and
      // accepted against its residual with the noise margin; later ones without margin
      if (!loose_all && loosen_ != 1 && r <= 1e-3) loosen_ = 1;
      double d[3];
      if (!solve3(fs.J, {-fs.q, ht - fs.h, Vt - fs.volume}, d)) return false;
      double lam = 1;
      const double Hs = pressure_scale(x.psi, x.H);
      if (std::abs(d[1]) > 0.3 * x.psi) lam = 0.3 * x.psi / std::abs(d[1]);
      if (x.psi + lam * d[1] > psi_max) lam = std::max(0.5 * (psi_max - x.psi) / d[1], 0.0);
      if (lam * std::abs(d[2]) > 0.5 * Hs) lam = 0.5 * Hs / std::abs(d[2]);
      if (lam * std::abs(d[0]) > 0.5 * x.s) lam = 0.5 * x.s / std::abs(d[0]);
      if (!(lam > 0)) return false;
      bool moved = false;
      for (int k = 0; k <= max_halvings; ++k, lam *= 0.5) {
        const bridge_point xn{x.s + lam * d[0], x.psi + lam * d[1], x.H + lam * d[2]};
        arc_shot fn = shoot_arc(xn);
        if (!acceptable(fn)) continue;
        const double rn = norm(fn);
        if (rn < r + noise || rn <= tol) {
          x = xn;
          fs = fn;
          r = rn;
          nodes_.swap(trial_);
          moved = true;
          if (loosen_ == 1) noise = 0;
          break;
        }
      }
      if (!moved) return (loosen_ == 1 || loose_all) && r <= std::max(tol, 1e-10);  // noise level: keep x
      if ((loosen_ == 1 || loose_all) && r <= 1e-10 && std::abs(lam * d[1]) <= 1e-13 * x.psi &&
          std::abs(lam * d[2]) <= 1e-13 * Hs)
        return true;
    }
    return false;
  }

  /// Whether the converged profile (nodes_) stays outside solid 2 up to its contact line (a
  /// root of (q, h, V) whose meridian crossed solid 2 earlier is not a bridge).
  bool outside_solid2(double h) const noexcept {
    for (std::size_t k = 0; k + 1 < nodes_.size(); ++k) {
      const profile_point& n = nodes_[k];
      const double tol = 1e-9 * n.r + 1e-12;
      if (p_.wall ? (n.z > h + tol) : (std::hypot(n.r, n.z - h - rho_) - rho_ < -tol)) return false;
    }
    return true;
  }

  /// A point already converged elsewhere (e.g. on the continuation curve): one shot at the
  /// set tolerances, accepted if its residual is below 1e-10 and it is a stable bridge.
  bool accept_point(const bridge_point& x, double ht, double Vt, arc_shot& fs) {
    h_ = ht;
    fs = shoot_arc(x);
    if (!acceptable(fs) || !(fs.det() > 0)) return false;
    const double a = fs.q, b = (fs.h - ht) / std::cbrt(Vt), c = (fs.volume - Vt) / Vt;
    if (!(std::sqrt(a * a + b * b + c * c) <= 1e-10)) return false;
    nodes_.swap(trial_);
    h_ = fs.h;
    return outside_solid2(fs.h);
  }

  /// A stable bridge at (ht, Vt) by Newton from x: converged, on the stable side of the fold
  /// (det d(q, h, V)/d(s, psi1, H) > 0) and outside solid 2.
  bool stable_root(double ht, double Vt, bridge_point& x, arc_shot& fs, int max_it = 40, double tol = 1e-12,
                   int max_halvings = 10) {
    h_ = ht;
    const bool conv = newton3(ht, Vt, x, fs, max_it, tol, max_halvings);
#ifdef CAPILLARY_MENISCUS_DEBUG
    std::fprintf(stderr, "stable_root h %g: conv %d det %g outside %d (s %g psi %g H %g)\n", ht, conv, fs.det(),
                 conv ? int(outside_solid2(ht)) : -1, x.s, x.psi, x.H);
#endif
    return conv && fs.det() > 0 && outside_solid2(ht);
  }

  /// Direct solve: Newton from the toroidal guess at the geometric filling angle (and at
  /// 1.3 and 0.8 times it when that fails or lands on the unstable branch).
  /// `tol`: residual at which Newton stops (1e-7 for a start point that only seeds follow()).
  bool direct(double ht, double Vt, bridge_point& x, arc_shot& fs, double tol = 1e-12) {
    h_ = ht;
    const double psi_g = psi_guess(Vt);
    for (double m : {1.0, 1.3, 0.8}) {
      x = toroidal_guess(std::min(m * psi_g, psi_max));
      if (stable_root(ht, Vt, x, fs, 40, tol)) return true;
    }
    return false;
  }

  double h_ = 0;                              // gap of the current root / guess
  std::vector<profile_point> nodes_, trial_;  // profile of the accepted / trial shot
};

}  // namespace capillary::meniscus::detail
