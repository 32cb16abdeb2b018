// SPDX-License-Identifier: MIT
/// \file
/// \brief Continuation along the stable branch of bridges at fixed volume: following it in
///        the gap h (follow), and pseudo-arclength continuation of the fixed-volume curve to
///        the first zero of det J, the rupture distance (rupture).
///
/// At fixed volume the roots of (q, h, V) form a curve in (s, psi1, H) along which h rises
/// from contact. det J > 0 on the stable branch, which is continuously connected to the
/// small-gap bridge; the stable branch ends at the first zero of det J: a fold (h maximal),
/// or, for a mirror-symmetric bridge (equal spheres, equal angles, theta >~ 40 deg), the
/// branch point where an asymmetric family bifurcates while h still grows
/// (docs/meniscus.md, "Branch selection and rupture").
#pragma once

#include <capillary/meniscus/newton.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace capillary::meniscus::detail {

/// The stable branch at fixed volume, followed in h or along its arc length.
class branch_continuation : public bridge_newton {
 public:
  using bridge_newton::bridge_newton;

 protected:
  /// A point of the fixed-volume curve {q = 0, V = Vt} in the scaled space
  /// (s / s0, psi1 / psi0, H / Hs0), with its unit tangent and g = dh/dsigma along it.
  struct curve_point {
    bridge_point x;
    double t[3] = {0, 0, 0};
    double g = 0;
    double d = 0;             ///< det d(q, h, V)/d(s, psi1, H), normalised by the row norms
    arc_shot fs;
  };
  struct curve_scale {
    double k[3];  // s0, psi0, Hs0
  };
  /// Corrector: minimum-norm Newton on (q, V - Vt) from the predictor x; tangent oriented
  /// along t_prev.
  bool curve_eval(double Vt, const curve_scale& sc, bridge_point x, const double* t_prev,
                  curve_point& c) {
    for (int it = 0; it < 10; ++it) {
      const arc_shot f = integrate_arc(x.psi, x.H, x.s, nullptr);
      if (!acceptable(f)) return false;
      double a[3], b[3];  // scaled gradients of q and V
      for (int j = 0; j < 3; ++j) {
        a[j] = f.J[0][j] * sc.k[j];
        b[j] = f.J[2][j] * sc.k[j] / Vt;
      }
      const double ev = (f.volume - Vt) / Vt;
      if ((std::abs(f.q) <= 1e-13 && std::abs(ev) <= 1e-13) || it == 9) {
        if (std::abs(f.q) > 1e-9 || std::abs(ev) > 1e-9) return false;
        double t[3] = {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
        const double n = std::sqrt(t[0] * t[0] + t[1] * t[1] + t[2] * t[2]);
        if (!(n > 0)) return false;
        const double sg = (t[0] * t_prev[0] + t[1] * t_prev[1] + t[2] * t_prev[2]) < 0 ? -1.0 : 1.0;
        c.g = 0;
        for (int j = 0; j < 3; ++j) {
          c.t[j] = sg * t[j] / n;
          c.g += f.J[1][j] * sc.k[j] * c.t[j];
        }
        c.x = x;
        c.fs = f;
        double rn[3] = {0, 0, 0};
        for (int i = 0; i < 3; ++i)
          for (int j = 0; j < 3; ++j) rn[i] += (f.J[i][j] * sc.k[j]) * (f.J[i][j] * sc.k[j]);
        c.d = f.det() * sc.k[0] * sc.k[1] * sc.k[2] / std::sqrt(rn[0] * rn[1] * rn[2]);
        return true;
      }
      // minimum-norm step: d = -[a b] (G^-1) (q, ev), G the Gram matrix
      const double aa = a[0] * a[0] + a[1] * a[1] + a[2] * a[2], bb = b[0] * b[0] + b[1] * b[1] + b[2] * b[2];
      const double ab = a[0] * b[0] + a[1] * b[1] + a[2] * b[2], G = aa * bb - ab * ab;
      if (!(G > 0)) return false;
      const double la = (bb * f.q - ab * ev) / G, lb = (aa * ev - ab * f.q) / G;
      x.s -= (la * a[0] + lb * b[0]) * sc.k[0];
      x.psi -= (la * a[1] + lb * b[1]) * sc.k[1];
      x.H -= (la * a[2] + lb * b[2]) * sc.k[2];
      if (!(x.psi > 0 && x.psi < psi_max && x.s > 0)) return false;
    }
    return false;
  }

  /// Rupture distance at volume V: the gap of the fold of the fixed-volume family, where the
  /// stable branch ends (h maximal along the curve {q = 0, V(s, psi1, H) = V}; there the
  /// determinant of d(q, h, V)/d(s, psi1, H) vanishes). The curve is followed by
  /// pseudo-arclength continuation (tangent predictor, minimum-norm Newton corrector, one
  /// integration per iteration) from a stable bridge at h = 0.25 V^(1/3) (or at contact).
  /// g = dh/dsigma (analytic) is positive on the stable branch and the normalised det J is
  /// tracked; the first point with det J <= 0 brackets the end of the stable branch, which is
  /// then located by Illinois regula falsi on det J. The stable points visited (increasing h)
  /// are returned in `path`.
  status rupture(double V, double& h_out, std::string& msg, std::vector<curve_point>* path = nullptr) {
    arc_shot fs;
    bridge_point x;
    // Lian et al.'s (1993) estimate of the rupture distance, (1 + theta/2) V^(1/3) with theta
    // the mean contact angle: the scale of the first continuation step
    const double h_lian = (1 + 0.25 * (p_.theta1 + p_.theta2)) * std::cbrt(V);
    bool ok = direct(0.25 * std::cbrt(V), V, x, fs);
    if (!ok) ok = direct(0.0, V, x, fs);
    if (!ok) {
      msg = "no stable bridge of this volume found at contact or at h = 0.25 V^(1/3)";
      return status::no_convergence;
    }
    const curve_scale sc{{x.s, x.psi, pressure_scale(x.psi, x.H)}};
    curve_point lo;
    {
      const double up[3] = {0, 0, 0};
      if (!curve_eval(V, sc, x, up, lo)) {
        msg = "could not start the continuation";
        return status::no_convergence;
      }
      if (lo.g < 0) {
        for (double& v : lo.t) v = -v;
        lo.g = -lo.g;
      }
    }
    std::vector<curve_point> pts{lo};
    double ds = std::max(0.3 * (h_lian - lo.fs.h) / lo.g, 1e-3);
    curve_point hi;
    double s_hi = 0;
    bool bracketed = false;
    for (int k = 0; k < 200 && !bracketed; ++k) {
      const bridge_point pred{lo.x.s + ds * lo.t[0] * sc.k[0], lo.x.psi + ds * lo.t[1] * sc.k[1],
                                      lo.x.H + ds * lo.t[2] * sc.k[2]};
      curve_point nx;
      const bool converged = curve_eval(V, sc, pred, lo.t, nx);
      bool eok = converged;
      if (eok) {  // the corrector must stay near the predictor and the tangent turn little
        const double c0 = (nx.x.s - pred.s) / sc.k[0], c1 = (nx.x.psi - pred.psi) / sc.k[1],
                     c2 = (nx.x.H - pred.H) / sc.k[2];
        eok = std::sqrt(c0 * c0 + c1 * c1 + c2 * c2) <= 0.1 * ds &&
              nx.t[0] * lo.t[0] + nx.t[1] * lo.t[1] + nx.t[2] * lo.t[2] > 0.95;
        // h along the step must follow the trapezoidal rule of g (no fold pair jumped over)
        const double dh_trap = 0.5 * (lo.g + nx.g) * ds;
        eok = eok && std::abs(nx.fs.h - lo.fs.h - dh_trap) <= 0.05 * std::abs(lo.g * ds) + 1e-12 * h_lian;
        // the normalised det must change little per step: near-symmetric bridges turn sharply
        // near the would-be branch point and a large step jumps to the other branch. At a true
        // branch point det flips over any step, so steps below 1e-4 are exempt.
        eok = eok && (std::abs(nx.d - lo.d) <= 0.2 || ds < 1e-4);
        // g < 0 with det > 0: a fold and a branch point (two sign changes of det) inside the
        // step; shorten it to find the first
        if (nx.g <= 0 && nx.d > 0) eok = false;
        // a true branch point: det flips over any step, however short
        if (!eok && ds < 1e-6 && nx.d <= 0) eok = true;
      }
#ifdef CAPILLARY_MENISCUS_DEBUG
      std::fprintf(stderr, "rupture: ds %g from s %g psi %g H %g h %g g %g: ok %d -> h %g g %g\n", ds, lo.x.s, lo.x.psi,
                   lo.x.H, lo.fs.h, lo.g, eok, nx.fs.h, nx.g);
#endif
      if (!eok) {
        ds *= 0.3;
        if (ds < 1e-9) break;
        continue;
      }
      if (nx.d <= 0) {  // past the fold (g < 0 too) or a branch point (g > 0)
        hi = nx;
        s_hi = ds;
        bracketed = true;
      } else {
        // secant estimate of the distance to the fold; do not step more than twice as far
        const double est = ds * nx.g / std::max(lo.g - nx.g, 1e-300);
        lo = nx;
        pts.push_back(nx);
        ds = std::min(2 * ds, std::max(ds, 1.5 * est));
      }
    }
    if (path) *path = pts;
    if (!bracketed) {
      msg = "could not follow the bridge family to its fold";
      return status::no_convergence;
    }
    // Illinois on the normalised det(sigma), sigma in [0, s_hi] from lo along lo's tangent
    // (the corrector brings each predictor back to the curve). At a fold det ~ g ~ sigma and
    // h is stationary; at a symmetry-breaking branch point det changes sign while h still
    // grows, so sigma is refined to 1e-9 of the step.
    double sa = 0, ga = lo.d, sb = s_hi, gb = hi.d;
    double h_a = lo.fs.h;
    curve_point last_stable = lo;
    int side = 0;
    for (int k = 0; k < 100 && sb - sa > 1e-9 * s_hi; ++k) {
      const double sm = (sa * gb - sb * ga) / (gb - ga);
      const bridge_point pred{lo.x.s + sm * lo.t[0] * sc.k[0], lo.x.psi + sm * lo.t[1] * sc.k[1],
                                      lo.x.H + sm * lo.t[2] * sc.k[2]};
      curve_point c;
      if (!curve_eval(V, sc, pred, lo.t, c)) break;
#ifdef CAPILLARY_MENISCUS_DEBUG
      std::fprintf(stderr, "rupture: illinois sigma %.15g: h %.14g g %g det %g\n", sm, c.fs.h, c.g, c.d);
#endif
      if (c.d > 0) {
        sa = sm;
        ga = c.d;
        h_a = c.fs.h;
        last_stable = c;
        if (side == -1) gb *= 0.5;
        side = -1;
      } else {
        sb = sm;
        gb = c.d;
        if (side == 1) ga *= 0.5;
        side = 1;
      }
      if (std::abs(c.d) < 1e-15) break;
    }
    if (path && last_stable.fs.h > pts.back().fs.h) path->push_back(last_stable);  // the rupture point
    fold_ = {true, lo, sc, sa, h_a, last_stable.x};
    h_out = h_a;
    return status::success;
  }

  /// The last piece of the stable branch found by rupture(): from the continuation point lo
  /// along its tangent, sigma in [0, sigma_r] (scaled space sc) up to the rupture point h_r.
  struct fold_segment {
    bool valid = false;
    curve_point lo;
    curve_scale sc{{1, 1, 1}};
    double sigma_r = 0, h_r = NAN;
    bridge_point x_r;  ///< the rupture point itself (last point with det J > 0)
  };

  /// The stable root at ht in [lo.h, h_r] on the fold segment, where h(sigma) is monotone but
  /// dx/dh blows up (fold): secant/bisection on sigma for h(sigma) = ht, each point brought
  /// back to the curve by the corrector, then polished (and its profile kept) by Newton.
  bool solve_on_fold_segment(double ht, double Vt, bridge_point& x, arc_shot& fs) {
    const fold_segment& F = fold_;
    if (!F.valid || !(ht >= F.lo.fs.h && ht <= F.h_r)) return false;
    if (ht == F.h_r) {  // the rupture point found by the continuation
      x = F.x_r;
      return accept_point(x, ht, Vt, fs);
    }
    double sa = 0, fa = F.lo.fs.h - ht, sb = F.sigma_r, fb = F.h_r - ht;
    curve_point best = F.lo;
    double best_err = std::abs(fa);
    bool bisect = false;
    for (int k = 0; k < 100 && best_err > 1e-14 * ht + 1e-300; ++k) {
      double sm = (fb - fa) != 0 ? sa - fa * (sb - sa) / (fb - fa) : 0.5 * (sa + sb);
      if (!(sm > sa && sm < sb) || k % 3 == 2 || bisect) sm = 0.5 * (sa + sb);  // keep the bracket shrinking
      bisect = false;
      const bridge_point pred{F.lo.x.s + sm * F.lo.t[0] * F.sc.k[0], F.lo.x.psi + sm * F.lo.t[1] * F.sc.k[1],
                                      F.lo.x.H + sm * F.lo.t[2] * F.sc.k[2]};
      curve_point c;
      const bool ok = curve_eval(Vt, F.sc, pred, F.lo.t, c);
      // a point that is not on the stable side (next to a symmetric branch point the
      // corrector may land on the asymmetric branch) counts as beyond the target
      const double fm = ok && c.d > 0 ? c.fs.h - ht : INFINITY;
      if (std::isfinite(fm) && std::abs(fm) < best_err) {
        best_err = std::abs(fm);
        best = c;
      }
      if (fm < 0) {
        sa = sm;
        fa = fm;
      } else {
        sb = sm;
        fb = std::isfinite(fm) ? fm : fb;
        bisect = !std::isfinite(fm);
      }
      if (sb - sa <= 1e-15 * F.sigma_r) break;
    }
    x = best.x;
    h_ = ht;
    fs = shoot_arc(x);  // the profile of the root (no Newton step: J is nearly singular here)
#ifdef CAPILLARY_MENISCUS_DEBUG
    std::fprintf(stderr, "fold segment: ht %.15g lo.h %.15g h_r %.15g best_err %g: h %.15g det %g q %g dV %g\n", ht,
                 F.lo.fs.h, F.h_r, best_err, fs.h, fs.det(), fs.q, fs.volume / Vt - 1);
#endif
    // (1e-9 on h: next to a symmetric branch point the corrector noise is ~1e-10 in h; h grows
    // through it, so the force is off by the same order. solution.gap reports the h solved.)
    if (!acceptable(fs) || std::abs(fs.h - ht) > 1e-9 * ht || std::abs(fs.volume - Vt) > 1e-10 * Vt ||
        std::abs(fs.q) > 1e-10 || !(fs.det() > 0))
      return false;
    nodes_.swap(trial_);
    h_ = fs.h;
    return outside_solid2(fs.h);
  }

  /// Follow the stable branch at fixed volume Vt from the root x0 (shot f0, gap f0.h) to the
  /// gap ht: predictor from the tangent dx/dh = J^-1 (0, 1, 0) (and the curvature from the
  /// previous point once there is one), Newton corrector, adaptive step in h. A step is
  /// accepted only if the first correction is small against the predicted move and the
  /// corrector converges quickly (so it cannot jump to another branch or over a fold), and the
  /// root is stable (det J > 0, profile outside solid 2). On success x, fs hold the root at
  /// ht; on failure x, fs hold the last stable point reached.
  bool follow(const bridge_point& x0, const arc_shot& f0, double ht, double Vt,
              bridge_point& x, arc_shot& fs) {
    if (f0.h == ht) {  // already there (e.g. the rupture point): the profile at full accuracy
      x = x0;
      return accept_point(x, ht, Vt, fs) || stable_root(ht, Vt, x, fs);
    }
    bridge_point cur = x0, prev{};
    arc_shot fcur = f0;
    double h = f0.h, h_prev = NAN;
    double dh = ht - h;
    x = cur;
    fs = fcur;
    for (int k = 0; k < 100; ++k) {
      if (h == ht) {
        x = cur;
        fs = fcur;
        return true;
      }
      const double hn = std::abs(ht - h) <= std::abs(dh) ? ht : h + dh;
      double d[3];  // tangent dx/dh at fixed q and V
      if (!solve3(fcur.J, {0.0, 1.0, 0.0}, d)) return false;
      const double step = hn - h;
      bridge_point pred{cur.s + d[0] * step, cur.psi + d[1] * step, cur.H + d[2] * step};
      if (std::isfinite(h_prev)) {  // quadratic term through the previous point (Hermite)
        const double e = h_prev - h, w = (step / e) * (step / e);
        pred.s += w * (prev.s - cur.s - d[0] * e);
        pred.psi += w * (prev.psi - cur.psi - d[1] * e);
        pred.H += w * (prev.H - cur.H - d[2] * e);
      }
      const double k0 = cur.s, k1 = cur.psi, k2 = pressure_scale(cur.psi, cur.H);
      const double move = std::sqrt(std::pow((pred.s - cur.s) / k0, 2) + std::pow((pred.psi - cur.psi) / k1, 2) +
                                    std::pow((pred.H - cur.H) / k2, 2));
      bool ok = pred.psi > 0 && pred.psi < psi_max && pred.s > 0;
      arc_shot fn;
      bridge_point xn = pred;
      if (ok) {  // first Newton correction within 20 % of the predicted move
        h_ = hn;
        {
          const loosen_scope ls(*this, hn == ht ? 1.0 : 1e3);  // as the corrector below
          fn = integrate_arc(pred.psi, pred.H, pred.s, nullptr);
        }
        double c[3];
        ok = acceptable(fn) && solve3(fn.J, {-fn.q, hn - fn.h, Vt - fn.volume}, c) &&
             std::sqrt(std::pow(c[0] / k0, 2) + std::pow(c[1] / k1, 2) + std::pow(c[2] / k2, 2)) <= 0.2 * move + 1e-9;
        if (ok) {
          xn = {pred.s + c[0], pred.psi + c[1], pred.H + c[2]};
          // intermediate points only carry the predictor: 1e-7 is enough there
          ok = stable_root(hn, Vt, xn, fn, 5, hn == ht ? 1e-12 : 1e-7, 1);
        }
      }
#ifdef CAPILLARY_MENISCUS_DEBUG
      std::fprintf(stderr, "follow: %g -> %g: %d\n", h, hn, int(ok));
#endif
      if (ok) {
        prev = cur;
        h_prev = h;
        cur = xn;
        fcur = fn;
        h = hn;
        x = cur;
        fs = fcur;
        dh = 2 * step;
      } else {
        dh = 0.3 * step;
        // near a fold the steps shrink without end: leave that to the rupture continuation
        if (std::abs(dh) < 1e-4 * std::cbrt(Vt)) return false;
      }
    }
    return false;
  }

  fold_segment fold_;  // of the last rupture() call
};

}  // namespace capillary::meniscus::detail
