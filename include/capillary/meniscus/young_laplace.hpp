// SPDX-License-Identifier: MIT
/// \file
/// \brief Exact axisymmetric pendular liquid bridge (Young-Laplace, gravity neglected) between
///        a sphere and a sphere of another radius, or a sphere and a flat plate, in
///        dimensionless form: `young_laplace_solver`. See docs/meniscus.md for the derivation
///        and the method.
///
/// Units: lengths / r1, pressure * r1 / gamma, force / (gamma r1), volume / r1^3 (problem.hpp).
/// The pieces, bottom up:
///  - arc.hpp: the meridian integrated from the contact line on sphere 1 (psi1, H) to an arc
///    length s (gsl_odeiv2 rk8pd with its variational equations), evaluated as a candidate
///    bridge: the contact angle condition q, the gap h of solid 2 through the end point, the
///    volume V, and the Jacobian J = d(q, h, V)/d(s, psi1, H);
///  - newton.hpp: Newton on (s, psi1, H) for (q, h, V) = (0, gap, volume), with the stability
///    (det J > 0) and geometry checks and the first guesses;
///  - continuation.hpp: following the stable branch in h, and the pseudo-arclength
///    continuation of the fixed-volume curve to the rupture distance (first zero of det J);
///  - profile.hpp: forces, neck, resampling and the quadrature volume of the converged profile.
///
/// Branch: the solver returns the root on the stable branch connected to the small-gap
/// bridge: direct Newton up to the gap 0.25 V^(1/3), beyond it the branch is followed from
/// there in h, so a stable-looking root of another branch is never taken.
#pragma once

#include <capillary/meniscus/continuation.hpp>
#include <capillary/meniscus/profile.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <string>
#include <vector>

namespace capillary::meniscus {

/// The exact solver. Holds the GSL workspaces; reuse one object for many solves (not
/// thread-safe; use one per thread). Costs in profile integrations (docs/performance.md): a
/// solve 5-8 up to h = 0.25 V^(1/3), 20-45 beyond (the branch is followed), a warm-started
/// solve in a sweep ~5, a rupture distance 100-200 (up to ~600 at a symmetric branch point),
/// a gap beyond rupture 100-550.
class young_laplace_solver : private detail::branch_continuation {
 public:
  explicit young_laplace_solver(options o = {})
      : detail::branch_continuation(o), root_(gsl_root_fsolver_alloc(gsl_root_fsolver_brent)) {}

  const options& settings() const noexcept { return opt_; }
  options& settings() noexcept { return opt_; }

  /// Check a dimensionless problem; an empty string when valid. `need_gap`: whether the gap
  /// is part of the problem (not for the rupture distance).
  static std::string check(const problem& p, bool need_gap = true) {
    using detail::pi;
    const auto bad = [](double v) { return !std::isfinite(v); };
    if (!p.wall && (bad(p.radius_ratio) || p.radius_ratio <= 0)) return "radius ratio r2/r1 must be > 0";
    if (need_gap && (bad(p.gap) || p.gap < 0)) return "gap must be >= 0";
    if (bad(p.volume) || p.volume <= 0) return "volume must be > 0";
    if (bad(p.theta1) || p.theta1 < 0 || p.theta1 >= pi / 2) return "theta1 must be in [0, 90) deg";
    if (bad(p.theta2) || p.theta2 < 0 || p.theta2 >= pi / 2) return "theta2 must be in [0, 90) deg";
    if (p.volume > max_volume) return "volume / r1^3 above " + std::to_string(max_volume) + " (not a pendular bridge)";
    return {};
  }
  /// Largest V / r1^3 accepted (the contact line must stay above sphere 1's equator anyway).
  static constexpr double max_volume = 2.0;

  /// Solve the bridge of p.volume at gap p.gap on the stable branch.
  solution solve(const problem& p) {
    solution out;
    out.message = check(p);
    if (!out.message.empty()) return out;
    begin(p);
    detail::bridge_point x;
    detail::arc_shot fs;
    out.state = solve_bridge(p.gap, p.volume, x, fs, out.message);
    if (out.state == status::success) finish(x, fs, out);
    if (out.state == status::no_convergence && integrations_ > opt_.max_integrations)
      out.message = "integration budget (options.max_integrations) exhausted";
    out.integrations = integrations_;
    return out;
  }

  /// Warm-started solve: `previous` is a successful solution for the same radii, angles and
  /// volume at another gap (e.g. the neighbour in a gap sweep). The stable branch is followed
  /// from it to p.gap (typically 3-6 integrations instead of 5-40); if that fails the call
  /// falls back to solve(p). A previous solution that is not a success is ignored.
  solution solve(const problem& p, const solution& previous) {
    if (previous.state != status::success || !std::isfinite(previous.arc_length) || !std::isfinite(previous.gap))
      return solve(p);
    solution out;
    out.message = check(p);
    if (!out.message.empty()) return out;
    begin(p);
    detail::bridge_point x0{previous.arc_length, previous.psi1, previous.pressure}, x;
    detail::arc_shot f0, fs;
    if ((accept_point(x0, previous.gap, p.volume, f0) || stable_root(previous.gap, p.volume, x0, f0, 8)) &&
        follow(x0, f0, p.gap, p.volume, x, fs)) {
      out.state = status::success;
      finish(x, fs, out);
      out.integrations = integrations_;
      return out;
    }
    const int spent = integrations_;
    out = solve(p);
    out.integrations += spent;
    return out;
  }

  /// Solve at every gap of `gaps` (p.gap ignored; any order, results in the same order) along
  /// the stable branch: ascending gaps, each warm-started from the previous success (see
  /// solve(p, previous)); once a gap is beyond rupture (no_solution), so are all larger ones.
  /// `integrations` of each result counts that gap's own work.
  std::vector<solution> solve_sweep(const problem& p, const std::vector<double>& gaps) {
    std::vector<std::size_t> order(gaps.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return gaps[a] < gaps[b]; });
    std::vector<solution> out(gaps.size());
    solution prev;
    std::string beyond;
    for (std::size_t i : order) {
      problem q = p;
      q.gap = gaps[i];
      if (!beyond.empty() && check(q).empty()) {
        out[i].state = status::no_solution;
        out[i].message = beyond;
        continue;
      }
      solution s = solve(q, prev);
      if (s.state == status::no_solution) beyond = s.message;
      if (s.state == status::success) prev = s;
      out[i] = std::move(s);
    }
    return out;
  }

  /// Largest gap / r1 at which a stable bridge of volume p.volume exists (p.gap ignored).
  /// Returns NaN with `st` set when it cannot be computed.
  double rupture_distance(const problem& p, status* st = nullptr, std::string* message = nullptr) {
    std::string msg = check(p, false);
    status s = status::invalid_input;
    double h = NAN;
    if (msg.empty()) {
      begin(p);
      s = rupture(p.volume, h, msg);
    }
    if (st) *st = s;
    if (message) *message = msg;
    return h;
  }

  /// Integrations spent by the last call.
  int integrations() const noexcept { return integrations_; }

  /// Lowest-level access: the meridian from the contact line on sphere 1 at half-filling angle
  /// psi1 with pressure H, integrated to the arc length s, evaluated as if it were a bridge of
  /// p (forces, neck, contact line at s; volume and gap are those of that profile, not p's).
  /// state no_convergence if the profile cannot be integrated that far (it curls back, enters
  /// sphere 1 or passes sphere 2's radius). Used by tests (e.g. the catenoid H = 0).
  solution profile_at(const problem& p, double psi1, double H, double s) {
    solution out;
    out.message = check(p);
    if (!out.message.empty()) return out;
    begin(p);
    const detail::arc_shot fs = integrate_arc(psi1, H, s, &nodes_);
    out.integrations = integrations_;
    if (!fs.ok) {
      out.state = status::no_convergence;
      out.message = "the profile cannot be integrated to this arc length";
      return out;
    }
    out.state = status::success;
    out.profile = nodes_;
    detail::fill_solution(*this, root_.get(), fs.h, {s, psi1, H}, fs, out);
    return out;
  }

  /// Volume of a computed profile by Gauss-Legendre quadrature (gsl_integration_glfixed, 10
  /// points per integrator step) of pi r^2 dz, minus the two spherical caps: an independent
  /// check of the volume accumulated by the integrator. Needs the integrator's nodes
  /// (profile_samples == 0 and keep_profile).
  double quadrature_volume(const problem& p, const solution& sol) {
    if (sol.profile.size() < 2) return NAN;
    const int spent = integrations_;
    begin(p);
    integrations_ = spent;
    return detail::quadrature_volume(*this, sol);
  }

 private:
  void begin(const problem& p) {
    arc_integrator::begin(p);
    h_ = p.gap;
    fold_.valid = false;
  }

  /// The stable bridge at gap ht, on the branch connected to contact. Up to the gap
  /// h_safe = 0.25 V^(1/3) the direct Newton from the toroidal guess is used alone (one stable
  /// root there). Beyond it, the solution at h_safe is followed to ht (follow()), so that a
  /// stable-looking root of another branch (which exists for theta >= 40 deg, also beyond
  /// rupture) is never returned. If that fails, the rupture continuation (which visits the
  /// connected branch up to its end) decides no_solution (ht > h_r) or gives the nearest
  /// point below ht, from which the branch is followed again.
  status solve_bridge(double ht, double Vt, detail::bridge_point& x, detail::arc_shot& fs, std::string& msg) {
    const double h_safe = 0.25 * std::cbrt(Vt);
    if (ht <= h_safe) {
      if (direct(ht, Vt, x, fs)) return status::success;
    } else {
      detail::bridge_point x0;
      detail::arc_shot f0;
      if (direct(h_safe, Vt, x0, f0, 1e-7) && follow(x0, f0, ht, Vt, x, fs)) return status::success;
    }
#ifdef CAPILLARY_MENISCUS_DEBUG
    std::fprintf(stderr, "solve: direct Newton + follow failed at h %g V %g: via the rupture path\n", ht, Vt);
#endif
    double hr = NAN;
    std::vector<curve_point> path;
    // (from the same start as rupture_distance(), so that both give the same h_r)
    const status rs = rupture(Vt, hr, msg, &path);
    h_ = ht;
    // h_r is located to ~1e-10 relative: a gap up to 1e-9 beyond it is solved at the rupture
    // point (the limit of the stable branch; solution.gap then reports h_r).
    if (rs == status::success && ht > hr && ht <= hr * (1 + 1e-9) && solve_on_fold_segment(hr, Vt, x, fs)) {
      msg.clear();
      return status::success;
    }
    if (rs == status::success && ht > hr) {
      msg = "gap beyond rupture (no bridge of this volume; rupture distance " + std::to_string(hr) + ")";
      return status::no_solution;
    }
    if (path.empty()) {
      if (msg.empty()) msg = "no stable bridge found";
      return status::no_convergence;
    }
    // nearest visited point at or below ht (the path increases in h), else the first one
    std::size_t k = 0;
    for (std::size_t i = 0; i < path.size(); ++i)
      if (path[i].fs.h <= ht) k = i;
    if (follow(path[k].x, path[k].fs, ht, Vt, x, fs) || solve_on_fold_segment(ht, Vt, x, fs)) {
      msg.clear();
      return status::success;
    }
    // Right below a symmetric branch point the corrector may land on either branch, and the
    // stable root cannot always be isolated (the corrector's noise in h is ~1e-9 there):
    // within 1e-8 of h_r (where the force differs from its value at h_r by ~1e-8 relative, h
    // growing through the branch point) take the rupture point (solution.gap reports h_r).
    if (rs == status::success && hr - ht <= 1e-8 * hr && solve_on_fold_segment(hr, Vt, x, fs)) {
      msg.clear();
      return status::success;
    }
    msg = "could not follow the stable branch to this gap";
    return status::no_convergence;
  }

  /// Outputs from the converged root x (profile nodes in nodes_), then the options' extras.
  void finish(const detail::bridge_point& x, const detail::arc_shot& fs, solution& out) {
    out.profile = nodes_;
    detail::fill_solution(*this, root_.get(), h_, x, fs, out);
    if (opt_.cross_check) out.volume_quadrature = quadrature_volume(p_, out);
    if (opt_.profile_samples > 1) detail::resample_profile(*this, opt_.profile_samples, out);
    if (!opt_.keep_profile) out.profile.clear();
  }

  gsl::handle<gsl_root_fsolver> root_;  // locates the neck
};

}  // namespace capillary::meniscus
