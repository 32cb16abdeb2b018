// SPDX-License-Identifier: MIT
/// \file
/// \brief Exact axisymmetric pendular liquid bridge (Young-Laplace, gravity neglected) between
///        a sphere and a sphere of another radius, or a sphere and a flat plate, in
///        dimensionless form. See docs/meniscus.md for the derivation and the method.
///
/// Units: lengths / r1, pressure * r1 / gamma, force / (gamma r1), volume / r1^3.
/// Frame: the axis of symmetry is z; sphere 1 (radius 1) has its top at z = 0 (centre at
/// z = -1); sphere 2 (radius rho = r2/r1) has its bottom at z = h (centre at h + rho); a plate
/// is the plane z = h. The meridian (r(s), z(s)), s the arc length from the contact line on
/// sphere 1, alpha the angle of the tangent with the r axis:
///
///     dr/ds = cos(alpha),  dz/ds = sin(alpha),  dalpha/ds = H - sin(alpha)/r,   (Young-Laplace)
///     dV/ds = pi r^2 sin(alpha)                                                  (volume)
///
/// with H = dp r1/gamma (the Laplace pressure, negative = suction). Boundary conditions:
/// contact on sphere 1 at half-filling angle psi1: r = sin psi1, z = -(1 - cos psi1),
/// alpha = pi - psi1 - theta1; on sphere 2 the meniscus must meet the sphere at angle theta2
/// (alpha2 = psi2 + theta2), on a plate alpha2 = theta2. The axial force is a first integral:
///
///     F/(gamma r1) = 2 pi r sin(alpha) - pi r^2 H    (the same at every section)
///
/// which the solver evaluates at the neck (alpha = pi/2) and at the contact line on sphere 1
/// (2 pi sin psi1 sin(psi1 + theta1) - pi sin^2 psi1 H): two evaluations whose agreement
/// measures the integration error.
///
/// Method (docs/meniscus.md): a bridge is a root of three conditions in three unknowns. From
/// (psi1, H) the meridian is integrated (gsl_odeiv2 rk8pd with its variational equations) to
/// the arc length s; there q = alpha - psi2(r) - theta2 must vanish (psi2 = asin(r / rho), 0
/// for a plate), the solid 2 through that point has its bottom at h(s, psi1, H), and the
/// volume is V(s, psi1, H). Newton on (s, psi1, H) for (q, h, V) = (0, gap, volume) uses the
/// analytic 3x3 Jacobian J (one integration per iteration, no event location).
///
/// Branch: at fixed volume the roots form a curve in (s, psi1, H) along which h rises from
/// contact to a maximum. det J > 0 on the stable branch, which is continuously connected to
/// the small-gap bridge; the stable branch ends at the first zero of det J (the rupture
/// distance): a fold (h maximal), or, for a mirror-symmetric bridge (equal spheres, equal
/// angles, theta >~ 40 deg), the branch point where an asymmetric family bifurcates while h
/// still grows. The solver returns the root on that branch: direct Newton up to the gap
/// 0.25 V^(1/3), beyond it the branch is followed from there in h (tangent predictor), so a
/// stable-looking root of another branch is never taken. The rupture distance comes from
/// pseudo-arclength continuation of the fixed-volume curve to the zero of det J.
#pragma once

#include <capillary/meniscus/gsl.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

namespace capillary::meniscus {

/// A dimensionless problem: lengths / r1, volume / r1^3.
struct problem {
  double radius_ratio = 1;  ///< r2 / r1 (> 0); ignored for a wall
  bool wall = false;        ///< true: sphere 1 against a flat plate
  double gap = 0;           ///< surface-to-surface gap h / r1 (>= 0)
  double volume = 0;        ///< liquid volume V / r1^3 (> 0)
  double theta1 = 0;        ///< contact angle on sphere 1 [rad], [0, pi/2)
  double theta2 = 0;        ///< contact angle on sphere 2 or the plate [rad], [0, pi/2)
};

/// Tolerances and budgets. Defaults give forces to ~1e-9 relative (tests/meniscus).
struct options {
  double ode_eps_rel = 1e-11;     ///< gsl_odeiv2 control, relative
  double ode_eps_abs = 1e-12;     ///< gsl_odeiv2 control, absolute, scaled per component
  double pressure_eps_rel = 1e-12;  ///< unused (former shooting method; kept for source compatibility)
  double angle_eps_rel = 1e-11;   ///< unused (former shooting method; kept for source compatibility)
  int max_iterations = 200;       ///< unused (former shooting method; kept for source compatibility)
  int max_integrations = 20000;   ///< profile integrations per call (a budget: no_convergence when spent)
  int profile_samples = 0;        ///< 0: the integrator's nodes; n > 1: n points uniform in s
  bool cross_check = false;       ///< also compute the volume by gsl_integration quadrature
  bool keep_profile = true;       ///< store the meridian profile in the result
};

/// A point of the meridian: arc length s, radius r, height z, tangent angle alpha.
struct profile_point {
  double s, r, z, alpha;
};

/// Dimensionless solution. Fields are NaN unless `state == status::success`.
struct solution {
  status state = status::invalid_input;
  std::string message;
  double gap = NAN;                 ///< h / r1 solved (the request; h_r if that is within 1e-8 of h_r)
  double pressure = NAN;            ///< H = dp r1 / gamma (negative: suction)
  double psi1 = NAN, psi2 = NAN;    ///< half-filling angles [rad] (psi2 = 0 on a plate)
  double contact_radius1 = NAN;     ///< radius of the contact line on sphere 1 (= sin psi1)
  double contact_radius2 = NAN;     ///< radius of the contact line on the second solid
  double neck_radius = NAN;         ///< radius where dr/ds = 0 (neck; a bulge if H > 0), else min radius
  bool has_neck = false;            ///< whether the profile has a stationary radius
  double force = NAN;               ///< F / (gamma r1) evaluated at the neck (or mid-arc section)
  double force_contact_line = NAN;  ///< F / (gamma r1) evaluated at the contact line on sphere 1
  double force_contact_line2 = NAN; ///< F / (gamma r1) at the contact line on the second solid
  double volume = NAN;              ///< V / r1^3 integrated along the profile
  double volume_quadrature = NAN;   ///< V / r1^3 by gsl_integration (options.cross_check)
  double arc_length = NAN;          ///< length of the meridian
  int integrations = 0;             ///< number of profile integrations spent
  std::vector<profile_point> profile;
};

namespace detail {

constexpr double pi = 3.141592653589793238462643383279502884;

/// Young-Laplace right-hand side; state y = {r, z, alpha, V}.
struct young_laplace_rhs {
  double H = 0;
  int operator()(double, const double* y, double* f) const noexcept {
    const double r = y[0] > 1e-300 ? y[0] : 1e-300;
    const double ca = std::cos(y[2]), sa = std::sin(y[2]);
    f[0] = ca;
    f[1] = sa;
    f[2] = H - sa / r;
    f[3] = pi * y[0] * y[0] * sa;
    return GSL_SUCCESS;
  }
};

/// The same system augmented with its variational equations: y[4..7] = d{r,z,alpha,V}/dH,
/// y[8..11] = d{r,z,alpha,V}/dpsi1 at fixed arc length (used for Newton steps).
struct young_laplace_sensitivity_rhs {
  const young_laplace_rhs* base;
  int operator()(double t, const double* y, double* f) const noexcept {
    (*base)(t, y, f);
    const double r = y[0] > 1e-300 ? y[0] : 1e-300;
    const double ca = std::cos(y[2]), sa = std::sin(y[2]);
    for (int k = 0; k < 2; ++k) {
      const double* v = y + 4 + 4 * k;
      double* g = f + 4 + 4 * k;
      g[0] = -sa * v[2];
      g[1] = ca * v[2];
      g[2] = (k == 0 ? 1.0 : 0.0) - ca * v[2] / r + sa * v[0] / (r * r);
      g[3] = pi * (2 * y[0] * sa * v[0] + y[0] * y[0] * ca * v[2]);
    }
    return GSL_SUCCESS;
  }
};

/// How an integration from contact line 1 ended.
enum class shot_end { contact, shallow, steep, failure };

/// One integrated profile for given (psi1, H).
struct shot {
  shot_end end = shot_end::failure;
  double residual = NAN;  ///< signed distance to solid 2 at the contact event / L (1e3 on a miss)
  double s = 0;
  std::array<double, 4> y{};  ///< state at the contact event
  double psi2 = 0;
  double volume = NAN;             ///< liquid volume (caps removed)
  double dres_dH = NAN, dres_dpsi = NAN;  ///< residual sensitivities
  double dV_dH = NAN, dV_dpsi = NAN;      ///< volume sensitivities
};

/// A profile integrated from contact line 1 (psi1, H) to a given arc length s, evaluated as a
/// candidate bridge: the contact condition q = alpha - psi2(r) - theta2 at s, the gap h of
/// the solid 2 through that point and the volume V; J = d(q, h, V)/d(s, psi1, H).
struct arc_shot {
  bool ok = false;
  double q = NAN, h = NAN, volume = NAN, psi2 = 0, s = 0;
  std::array<double, 4> y{};
  double J[3][3] = {{NAN, NAN, NAN}, {NAN, NAN, NAN}, {NAN, NAN, NAN}};
  /// det J: > 0 on the stable branch, 0 at the fold (rupture).
  double det() const noexcept {
    return J[0][0] * (J[1][1] * J[2][2] - J[1][2] * J[2][1]) - J[0][1] * (J[1][0] * J[2][2] - J[1][2] * J[2][0]) +
           J[0][2] * (J[1][0] * J[2][1] - J[1][1] * J[2][0]);
  }
};
/// Unknowns of a bridge: contact arc length s on solid 2, half-filling angle psi1, pressure H.
struct bridge_point {
  double s = 0, psi = 0, H = 0;
};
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

}  // namespace detail

/// The exact solver. Holds the GSL workspaces; reuse one object for many solves (not
/// thread-safe; use one per thread). Typical cost (docs/performance.md; one profile
/// integration ~12 us): a solve 5-8 integrations up to h = 0.25 V^(1/3), 20-45 beyond (the
/// branch is followed), a warm-started solve in a sweep ~5, a rupture distance 100-200 (2-5 ms;
/// up to ~600 at a symmetric branch point), a gap beyond rupture 100-550.
class young_laplace_solver {
 public:
  explicit young_laplace_solver(options o = {})
      : opt_(o),
        step_(gsl_odeiv2_step_alloc(gsl_odeiv2_step_rk8pd, 4)),
        step12_(gsl_odeiv2_step_alloc(gsl_odeiv2_step_rk8pd, 12)),
        evolve12_(gsl_odeiv2_evolve_alloc(12)),
        root_event_(gsl_root_fsolver_alloc(gsl_root_fsolver_brent)) {
    sys_ = gsl::make_system(rhs_, 4);
    sys12_ = gsl::make_system(sens_, 12);
  }

  const options& settings() const noexcept { return opt_; }
  options& settings() noexcept { return opt_; }

  /// Check a dimensionless problem; an empty string when valid. `need_gap`: whether the gap
  /// is part of the problem (not for the rupture distance).
  static std::string check(const problem& p, bool need_gap = true) {
    const auto bad = [](double v) { return !std::isfinite(v); };
    if (!p.wall && (bad(p.radius_ratio) || p.radius_ratio <= 0)) return "radius ratio r2/r1 must be > 0";
    if (need_gap && (bad(p.gap) || p.gap < 0)) return "gap must be >= 0";
    if (bad(p.volume) || p.volume <= 0) return "volume must be > 0";
    if (bad(p.theta1) || p.theta1 < 0 || p.theta1 >= detail::pi / 2) return "theta1 must be in [0, 90) deg";
    if (bad(p.theta2) || p.theta2 < 0 || p.theta2 >= detail::pi / 2) return "theta2 must be in [0, 90) deg";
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
    const status st = solve_bridge(p.gap, p.volume, x, fs, out.message);
    if (st == status::success) {
      out.state = st;
      finish_arc(x, fs, out);
    } else {
      out.state = st;
    }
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
      finish_arc(x, fs, out);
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

  /// Lowest-level access: integrate the profile from contact angle psi1 with pressure H for
  /// the current problem (set by the last solve/rupture/set_problem) up to solid 2. Returns
  /// false if the profile misses solid 2. Used by tests (e.g. the catenoid H = 0).
  bool shoot_profile(const problem& p, double psi1, double H, solution& out) {
    begin(p);
    out = solution{};
    h_ = p.gap;
    rhs_.H = H;
    detail::shot sh = integrate(psi1, true, &out.profile);
    if (sh.end != detail::shot_end::contact) return false;
    fill(psi1, H, sh, out);
    out.state = status::success;
    return true;
  }

  /// Diagnostic: integrate from (psi1, H) at the gap of p and return the shooting residual
  /// (signed distance to solid 2 at the contact event, / sin psi1; 1e3 on a miss), the
  /// volume up to the event, and their derivatives with respect to H.
  detail::shot probe(const problem& p, double psi1, double H) {
    begin(p);
    rhs_.H = H;
    return integrate(psi1, false, nullptr);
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
    rhs_.H = sol.pressure;
    gsl_integration_glfixed_table* table = gsl_integration_glfixed_table_alloc(10);
    if (!table) return NAN;
    struct integrand {
      young_laplace_solver* self;
      const profile_point* node;
      double operator()(double s) const {
        std::array<double, 4> y{node->r, node->z, node->alpha, 0.0};
        self->step_to(node->s, s - node->s, y.data());
        return detail::pi * y[0] * y[0] * std::sin(y[2]);
      }
    } f{this, nullptr};
    gsl_function g = gsl::make_function(f);
    double v = 0;
    for (std::size_t k = 0; k + 1 < sol.profile.size(); ++k) {
      f.node = &sol.profile[k];
      v += gsl_integration_glfixed(&g, sol.profile[k].s, sol.profile[k + 1].s, table);
    }
    gsl_integration_glfixed_table_free(table);
    return v - caps(sol.psi1, sol.psi2);
  }

 private:
  // ---- problem state ------------------------------------------------------------------
  void begin(const problem& p) {
    p_ = p;
    h_ = p.gap;
    integrations_ = 0;
    rho_ = p.wall ? INFINITY : p.radius_ratio;
    fold_.valid = false;
  }
  double caps(double psi1, double psi2) const noexcept {
    // Spherical caps of height a = R (1 - cos psi) = 2 R sin^2(psi/2): pi a^2 (3R - a) / 3.
    const double a1 = 2 * std::sin(psi1 / 2) * std::sin(psi1 / 2);
    double v = detail::pi * a1 * a1 * (3 - a1) / 3;
    if (!p_.wall) {
      const double a2 = 2 * rho_ * std::sin(psi2 / 2) * std::sin(psi2 / 2);
      v += detail::pi * a2 * a2 * (3 * rho_ - a2) / 3;
    }
    return v;
  }

  // ---- profile integration --------------------------------------------------------------
  /// One explicit rk8pd step of size ds from (s, y) (in place).
  void step_to(double s, double ds, double* y) {
    std::array<double, 4> err{};
    if (ds == 0) return;
    gsl_odeiv2_step_apply(step_.get(), s, ds, y, err.data(), nullptr, nullptr, &sys_);
  }
  /// The same for the augmented (12-component) system.
  void step12_to(double s, double ds, double* y) {
    std::array<double, 12> err{};
    if (ds == 0) return;
    gsl_odeiv2_step_apply(step12_.get(), s, ds, y, err.data(), nullptr, nullptr, &sys12_);
  }

  /// Angle of the point (r, z) seen from the centre of sphere 2, from the downward axis
  /// (0 for a plate), and its derivative along the meridian.
  double psi2_of(const double* y) const noexcept {
    return p_.wall ? 0.0 : std::atan2(y[0], h_ + rho_ - y[1]);
  }
  /// Contact event q = alpha - psi2(r, z) - theta2 (decreasing through 0 at the contact
  /// line) and dq/ds. q = 0 is the point where the meridian would meet solid 2 at angle
  /// theta2; the shooting residual is the signed distance to solid 2 there. For theta2 = 0 the
  /// event is the closest approach to the sphere, so the residual is continuous through the
  /// tangency that a crossing test would turn into a jump.
  void contact_event(const double* y, double& q, double& dq) const noexcept {
    const double ca = std::cos(y[2]), sa = std::sin(y[2]);
    const double r = y[0] > 1e-300 ? y[0] : 1e-300;
    const double dalpha = rhs_.H - sa / r;
    if (p_.wall) {
      q = y[2] - p_.theta2;
      dq = dalpha;
      return;
    }
    const double w = h_ + rho_ - y[1];
    q = y[2] - std::atan2(y[0], w) - p_.theta2;
    dq = dalpha - (w * ca + y[0] * sa) / (y[0] * y[0] + w * w);
  }

  /// Integrate from contact line 1 (psi1) with the current H until the contact event, with
  /// the sensitivities to H and psi1.
  detail::shot integrate(double psi1, bool record, std::vector<profile_point>* nodes) {
    using detail::pi;
    ++integrations_;
    detail::shot out;
    if (integrations_ > opt_.max_integrations) return out;  // budget spent: failure
    const double L = std::sin(psi1);  // size of the bridge
    const double big = 1e30;          // sensitivities do not limit the step
    const double scale[12] = {L, L, 1.0, std::max(p_.volume, 1e-30), big, big, big, big, big, big, big, big};
    gsl::handle<gsl_odeiv2_control> control(
        gsl_odeiv2_control_scaled_new(opt_.ode_eps_abs, opt_.ode_eps_rel, 1.0, 0.0, scale, 12));
    gsl_odeiv2_step_reset(step12_.get());
    gsl_odeiv2_evolve_reset(evolve12_.get());
    double y[12] = {L, -2 * std::sin(psi1 / 2) * std::sin(psi1 / 2), pi - psi1 - p_.theta1, 0.0,
                    0, 0, 0, 0,
                    std::cos(psi1), -std::sin(psi1), -1.0, 0.0};
    double s = 0, ds = 0.05 * L;
    const double s_max = 4 * (h_ + 2 * L + 0.5) + 10 * L;
    double q, dq;
    contact_event(y, q, dq);
    if (record && nodes) nodes->push_back({0.0, y[0], y[1], y[2]});
    for (int n = 0; n < 4000; ++n) {
      double y_prev[12];
      std::copy(y, y + 12, y_prev);
      const double s_prev = s, q_prev = q;
      const int rc =
          gsl_odeiv2_evolve_apply(evolve12_.get(), control.get(), step12_.get(), &sys12_, &s, s_max, &ds, y);
      if (rc != GSL_SUCCESS) return out;  // failure
      contact_event(y, q, dq);
      if (q <= 0 && q_prev > 0) {
        // The event lies inside the last step: Newton on the length of one rk8pd step from the
        // previous node (safeguarded by the bracket [0, full]).
        const double full = s - s_prev;
        double lo = 0, hi = full, d = full * q_prev / (q_prev - q);
        double yy[12];
        for (int it = 0; it < 30; ++it) {
          std::copy(y_prev, y_prev + 12, yy);
          step12_to(s_prev, d, yy);
          double qq, dqq;
          contact_event(yy, qq, dqq);
          if (qq > 0) lo = d; else hi = d;
          double dn = d - qq / dqq;
          if (!(dn > lo && dn < hi)) dn = 0.5 * (lo + hi);
          const bool done = std::abs(dn - d) <= 1e-14 * full || std::abs(qq) < 1e-15;
          d = dn;
          if (done) break;
        }
        std::copy(y_prev, y_prev + 12, yy);
        step12_to(s_prev, d, yy);
        out.s = s_prev + d;
        for (int i = 0; i < 4; ++i) out.y[i] = yy[i];
        finish_shot(psi1, yy, out);
        if (record && nodes) nodes->push_back({out.s, yy[0], yy[1], yy[2]});
        return out;
      }
      if (record && nodes) nodes->push_back({s, y[0], y[1], y[2]});
      // Failures: curls back towards the axis or into sphere 1, or runs away.
      const double d1 = std::sqrt(y[0] * y[0] + (y[1] + 1) * (y[1] + 1)) - 1;
      if (y[2] >= pi + 0.1 || y[0] < 1e-9 * L || (s > 0.05 * L && d1 < -1e-9 * L) ||
          s >= s_max) {
        out.end = detail::shot_end::steep;
        out.residual = 1e3;
        return out;
      }
    }
    return out;
  }

  /// Residual, volume and their sensitivities at the contact event (state yy, 12 components).
  void finish_shot(double psi1, const double* yy, detail::shot& out) const {
    using detail::pi;
    const double L = std::sin(psi1);
    const double r = yy[0], z = yy[1];
    double f[4];
    rhs_(0.0, yy, f);
    // gradients of the distance d, of psi2 and of the event q with respect to (r, z)
    double gd[2], gp[2];
    double dist;
    if (p_.wall) {
      dist = h_ - z;
      gd[0] = 0; gd[1] = -1;
      gp[0] = 0; gp[1] = 0;
    } else {
      const double w = h_ + rho_ - z, D = r * r + w * w, rr = std::sqrt(D);
      dist = rr - rho_;
      gd[0] = r / rr; gd[1] = -w / rr;
      gp[0] = w / D; gp[1] = r / D;
    }
    const double dqds = -gp[0] * f[0] - gp[1] * f[1] + f[2];
    out.psi2 = psi2_of(yy);
    out.residual = -dist / L;  // > 0: the meridian would enter solid 2 (H too large)
    out.volume = yy[3] - caps(psi1, out.psi2);
    const double a2 = 2 * rho_ * std::sin(out.psi2 / 2) * std::sin(out.psi2 / 2);
    const double dcap2 = p_.wall ? 0.0 : pi * a2 * (2 * rho_ - a2) * rho_ * std::sin(out.psi2);
    const double a1 = 2 * std::sin(psi1 / 2) * std::sin(psi1 / 2);
    const double dcap1 = pi * a1 * (2 - a1) * std::sin(psi1);
    double dres[2], dvol[2];
    for (int k = 0; k < 2; ++k) {
      const double* v = yy + 4 + 4 * k;
      const double dsdp = -(-gp[0] * v[0] - gp[1] * v[1] + v[2]) / dqds;
      double Y[4];
      for (int i = 0; i < 4; ++i) Y[i] = v[i] + f[i] * dsdp;
      const double dd = gd[0] * Y[0] + gd[1] * Y[1];
      const double dpsi2 = gp[0] * Y[0] + gp[1] * Y[1];
      dres[k] = -dd / L + (k == 1 ? dist * std::cos(psi1) / (L * L) : 0.0);
      dvol[k] = Y[3] - dcap2 * dpsi2 - (k == 1 ? dcap1 : 0.0);
    }
    out.dres_dH = dres[0];
    out.dres_dpsi = dres[1];
    out.dV_dH = dvol[0];
    out.dV_dpsi = dvol[1];
    out.end = detail::shot_end::contact;
  }

  /// Geometric first guess of psi1 for volume V at the current gap (liquid filling the gap
  /// between the two surfaces out to the contact radius, parabolic surfaces).
  double psi_guess(double V) const noexcept {
    const double k = p_.wall ? 1.0 : 1.0 + 1.0 / rho_;
    const double a2 = 2 * (-h_ + std::sqrt(h_ * h_ + k * V / detail::pi)) / k;
    const double a = std::min(1.1 * std::sqrt(std::max(a2, 1e-300)), 0.95);
    return std::asin(a);
  }
  static constexpr double psi_max = 1.52;  // contact line just above the equator of sphere 1

  // ---- bridges as roots of (q, h, V) in (s, psi1, H) ---------------------------------------
  /// Integrate from contact line 1 (psi1, H) to the arc length s_end and evaluate there the
  /// contact condition q = alpha - psi2(r) - theta2 (psi2 = asin(r / rho), 0 for a plate),
  /// the gap h of the solid 2 through that point and the volume V, with their derivatives
  /// with respect to (s, psi1, H) (variational equations: no event location, so the map is
  /// smooth also where the profile touches alpha = psi2 + theta2 tangentially and the
  /// contact moves from the first to the second crossing).
  detail::arc_shot integrate_arc(double psi1, double H, double s_end, std::vector<profile_point>* nodes) {
    using detail::pi;
    detail::arc_shot out;
    ++integrations_;
    if (nodes) nodes->clear();
    if (integrations_ > opt_.max_integrations) return out;
    if (!(psi1 > 0 && psi1 < pi / 2) || !std::isfinite(H) || !(s_end > 0) || !std::isfinite(s_end)) return out;
    rhs_.H = H;
    const double L = std::sin(psi1);
    const double big = 1e30;
    const double scale[12] = {L, L, 1.0, std::max(p_.volume, 1e-30), big, big, big, big, big, big, big, big};
    gsl::handle<gsl_odeiv2_control> control(gsl_odeiv2_control_scaled_new(
        opt_.ode_eps_abs * loosen_, opt_.ode_eps_rel * loosen_, 1.0, 0.0, scale, 12));
    gsl_odeiv2_step_reset(step12_.get());
    gsl_odeiv2_evolve_reset(evolve12_.get());
    double y[12] = {L, -2 * std::sin(psi1 / 2) * std::sin(psi1 / 2), pi - psi1 - p_.theta1, 0.0,
                    0, 0, 0, 0,
                    std::cos(psi1), -std::sin(psi1), -1.0, 0.0};
    double s = 0, ds = std::min(0.05 * L, s_end);
    if (nodes) nodes->push_back({0.0, y[0], y[1], y[2]});
    for (int n = 0; n < 4000 && s < s_end; ++n) {
      const int rc =
          gsl_odeiv2_evolve_apply(evolve12_.get(), control.get(), step12_.get(), &sys12_, &s, s_end, &ds, y);
      if (rc != GSL_SUCCESS) return out;
      if (nodes) nodes->push_back({s, y[0], y[1], y[2]});
      const double d1 = std::sqrt(y[0] * y[0] + (y[1] + 1) * (y[1] + 1)) - 1;
      if (y[2] >= pi + 0.1 || y[2] <= -0.5 || y[0] < 1e-9 * L || (s > 0.05 * L && d1 < -1e-9 * L) ||
          (!p_.wall && y[0] >= rho_))
        return out;
    }
    if (!(s >= s_end)) return out;
    out.s = s;
    for (int i = 0; i < 4; ++i) out.y[i] = y[i];
    double f[4];
    rhs_(0.0, y, f);
    const double r = y[0];
    double gq = 0, gh = 0;  // d psi2/dr (= dq/dr with a minus sign), dh/dr
    if (p_.wall) {
      out.h = y[1];
      out.psi2 = 0;
    } else {
      const double u = r / rho_;
      const double w = rho_ * std::sqrt(1 - u * u);
      out.psi2 = std::asin(u);
      out.h = y[1] + w - rho_;
      gq = 1 / w;
      gh = -r / w;
    }
    out.q = y[2] - out.psi2 - (p_.wall ? p_.theta2 : p_.theta2);
    out.volume = y[3] - caps(psi1, out.psi2);
    const double a2 = 2 * rho_ * std::sin(out.psi2 / 2) * std::sin(out.psi2 / 2);
    const double dcap2 = p_.wall ? 0.0 : pi * a2 * (2 * rho_ - a2) * rho_ * std::sin(out.psi2);
    const double a1 = 2 * std::sin(psi1 / 2) * std::sin(psi1 / 2);
    const double dcap1 = pi * a1 * (2 - a1) * std::sin(psi1);
    // column 0: d/ds (the right-hand side), 1: d/dpsi1, 2: d/dH (variational equations)
    const double* col[3] = {f, y + 8, y + 4};
    for (int c = 0; c < 3; ++c) {
      const double* v = col[c];
      out.J[0][c] = v[2] - gq * v[0];
      out.J[1][c] = v[1] + gh * v[0];
      out.J[2][c] = v[3] - dcap2 * gq * v[0] - (c == 1 ? dcap1 : 0.0);
    }
    out.ok = std::isfinite(out.q) && std::isfinite(out.h) && std::isfinite(out.volume) && std::isfinite(out.det());
    return out;
  }

  /// Sets loosen_ for a scope and restores it.
  struct loosen_scope {
    young_laplace_solver& self;
    double saved;
    loosen_scope(young_laplace_solver& s, double f) : self(s), saved(s.loosen_) { s.loosen_ = f; }
    ~loosen_scope() { self.loosen_ = saved; }
    loosen_scope(const loosen_scope&) = delete;
    loosen_scope& operator=(const loosen_scope&) = delete;
  };

  /// Natural scale of H for a bridge with contact radius sin psi1 (used to limit steps).
  static double pressure_scale(double psi, double H) noexcept { return std::abs(H) + 1 / std::sin(psi); }

  bool acceptable(const detail::arc_shot& f) const noexcept {
    return f.ok && f.volume > 0 && f.volume < 30 * p_.volume;
  }
  /// Shot at x with its nodes in `trial_` (swapped into nodes_ when the point is accepted).
  detail::arc_shot shoot_arc(const detail::bridge_point& x) { return integrate_arc(x.psi, x.H, x.s, &trial_); }

  /// Damped Newton on (s, psi1, H) for q = 0, h = ht, V = Vt (analytic 3x3 Jacobian, one
  /// integration per iteration). On success x is the root and fs its shot (profile in nodes_).
  /// Does not check the branch.
  bool newton3(double ht, double Vt, detail::bridge_point& x, detail::arc_shot& fs, int max_it = 40,
               double tol = 1e-12, int max_halvings = 10) {
    const double hs = std::cbrt(Vt);
    // Far from the root the profile needs no full accuracy: ODE tolerances x 1000 until the
    // residual is below 1e-3 (or for the whole solve when tol >= 1e-7), then the set ones.
    const bool loose_all = tol >= 1e-7;
    const loosen_scope ls(*this, 1e3);
    fs = shoot_arc(x);
    if (!acceptable(fs)) return false;
    nodes_.swap(trial_);
    const auto norm = [&](const detail::arc_shot& f) {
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
      if (!detail::solve3(fs.J, {-fs.q, ht - fs.h, Vt - fs.volume}, d)) return false;
      double lam = 1;
      const double Hs = pressure_scale(x.psi, x.H);
      if (std::abs(d[1]) > 0.3 * x.psi) lam = 0.3 * x.psi / std::abs(d[1]);
      if (x.psi + lam * d[1] > psi_max) lam = std::max(0.5 * (psi_max - x.psi) / d[1], 0.0);
      if (lam * std::abs(d[2]) > 0.5 * Hs) lam = 0.5 * Hs / std::abs(d[2]);
      if (lam * std::abs(d[0]) > 0.5 * x.s) lam = 0.5 * x.s / std::abs(d[0]);
      if (!(lam > 0)) return false;
      bool moved = false;
      for (int k = 0; k <= max_halvings; ++k, lam *= 0.5) {
        const detail::bridge_point xn{x.s + lam * d[0], x.psi + lam * d[1], x.H + lam * d[2]};
        detail::arc_shot fn = shoot_arc(xn);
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

  /// A point already converged elsewhere (e.g. on the continuation curve): one shot at the
  /// set tolerances, accepted if its residual is below 1e-10 and it is a stable bridge.
  bool accept_point(const detail::bridge_point& x, double ht, double Vt, detail::arc_shot& fs) {
    h_ = ht;
    fs = shoot_arc(x);
    if (!acceptable(fs) || !(fs.det() > 0)) return false;
    const double a = fs.q, b = (fs.h - ht) / std::cbrt(Vt), c = (fs.volume - Vt) / Vt;
    if (!(std::sqrt(a * a + b * b + c * c) <= 1e-10)) return false;
    nodes_.swap(trial_);
    h_ = fs.h;
    return outside_solid2(fs.h);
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

  /// A stable bridge at (ht, Vt) by Newton from x: converged, on the stable side of the fold
  /// (det d(q, h, V)/d(s, psi1, H) > 0) and outside solid 2.
  bool stable_root(double ht, double Vt, detail::bridge_point& x, detail::arc_shot& fs, int max_it = 40,
                   double tol = 1e-12, int max_halvings = 10) {
    h_ = ht;
    const bool conv = newton3(ht, Vt, x, fs, max_it, tol, max_halvings);
#ifdef CAPILLARY_MENISCUS_DEBUG
    std::fprintf(stderr, "stable_root h %g: conv %d det %g outside %d (s %g psi %g H %g)\n", ht, conv, fs.det(),
                 conv ? int(outside_solid2(ht)) : -1, x.s, x.psi, x.H);
#endif
    return conv && fs.det() > 0 && outside_solid2(ht);
  }

  /// Toroidal first guess at the current gap: for contact angle psi1 on sphere 1, the
  /// meridian as a circular arc of radius rm meeting both solids at their contact angles
  /// (the toroidal approximation): the pressure 1/rn - 1/rm and the arc length of the arc.
  detail::bridge_point toroidal_guess(double psi1) const noexcept {
    const double rc = std::sin(psi1), zc = -(1 - std::cos(psi1));
    double psi2 = 0, z2 = h_;
    if (!p_.wall) {
      psi2 = std::asin(std::min(rc / rho_, 1.0));
      z2 = h_ + rho_ * (1 - std::cos(psi2));
    }
    const double c = std::max(std::cos(p_.theta1 + psi1) + std::cos(p_.theta2 + psi2), 0.05);
    const double rm = (z2 - zc) / c;
    const double rn = std::max(rc - rm * (1 - std::sin(p_.theta1 + psi1)), 0.1 * rc);
    const double turn = (detail::pi - psi1 - p_.theta1) - (psi2 + p_.theta2);  // alpha turns by this
    return {std::max(rm * turn, 0.5 * (z2 - zc)), psi1, 1 / rn - 1 / rm};
  }

  /// Direct solve: Newton from the toroidal guess at the geometric filling angle (and at
  /// 1.3 and 0.8 times it when that fails or lands on the unstable branch).
  /// `tol`: residual at which Newton stops (1e-7 for a start point that only seeds follow()).
  bool direct(double ht, double Vt, detail::bridge_point& x, detail::arc_shot& fs, double tol = 1e-12) {
    h_ = ht;
    const double psi_g = psi_guess(Vt);
    for (double m : {1.0, 1.3, 0.8}) {
      x = toroidal_guess(std::min(m * psi_g, psi_max));
      if (stable_root(ht, Vt, x, fs, 40, tol)) return true;
    }
    return false;
  }

  /// A point of the fixed-volume curve {q = 0, V = Vt} in the scaled space
  /// (s / s0, psi1 / psi0, H / Hs0), with its unit tangent and g = dh/dsigma along it.
  struct curve_point {
    detail::bridge_point x;
    double t[3] = {0, 0, 0};
    double g = 0;
    double d = 0;             ///< det d(q, h, V)/d(s, psi1, H), normalised by the row norms
    detail::arc_shot fs;
  };
  struct curve_scale {
    double k[3];  // s0, psi0, Hs0
  };
  /// Corrector: minimum-norm Newton on (q, V - Vt) from the predictor x; tangent oriented
  /// along t_prev.
  bool curve_eval(double Vt, const curve_scale& sc, detail::bridge_point x, const double* t_prev,
                  curve_point& c) {
    for (int it = 0; it < 10; ++it) {
      const detail::arc_shot f = integrate_arc(x.psi, x.H, x.s, nullptr);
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
  /// integration per iteration) from a stable bridge at h = 0.25 V^(1/3) (or at contact). g = dh/dsigma (analytic) is positive on the stable branch; its sign change
  /// brackets the fold, which is then located by Illinois regula falsi on g. The stable
  /// points visited (increasing h) are returned in `path`.
  status rupture(double V, double& h_out, std::string& msg, std::vector<curve_point>* path = nullptr) {
    detail::arc_shot fs;
    detail::bridge_point x;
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
      const detail::bridge_point pred{lo.x.s + ds * lo.t[0] * sc.k[0], lo.x.psi + ds * lo.t[1] * sc.k[1],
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
      const detail::bridge_point pred{lo.x.s + sm * lo.t[0] * sc.k[0], lo.x.psi + sm * lo.t[1] * sc.k[1],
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
    detail::bridge_point x_r;  ///< the rupture point itself (last point with det J > 0)
  };

  /// The stable root at ht in [lo.h, h_r] on the fold segment, where h(sigma) is monotone but
  /// dx/dh blows up (fold): secant/bisection on sigma for h(sigma) = ht, each point brought
  /// back to the curve by the corrector, then polished (and its profile kept) by Newton.
  bool solve_on_fold_segment(double ht, double Vt, detail::bridge_point& x, detail::arc_shot& fs) {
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
      const detail::bridge_point pred{F.lo.x.s + sm * F.lo.t[0] * F.sc.k[0], F.lo.x.psi + sm * F.lo.t[1] * F.sc.k[1],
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

  /// Follow the stable branch at fixed volume Vt from the root x0 (shot f0, gap f0.h) to the
  /// gap ht: predictor from the tangent dx/dh = J^-1 (0, 1, 0) (and the curvature from the
  /// previous point once there is one), Newton corrector, adaptive step in h. A step is
  /// accepted only if the first correction is small against the predicted move and the
  /// corrector converges quickly (so it cannot jump to another branch or over a fold), and the
  /// root is stable (det J > 0, profile outside solid 2). On success x, fs hold the root at
  /// ht; on failure x, fs hold the last stable point reached.
  bool follow(const detail::bridge_point& x0, const detail::arc_shot& f0, double ht, double Vt,
              detail::bridge_point& x, detail::arc_shot& fs) {
    if (f0.h == ht) {  // already there (e.g. the rupture point): the profile at full accuracy
      x = x0;
      return accept_point(x, ht, Vt, fs) || stable_root(ht, Vt, x, fs);
    }
    detail::bridge_point cur = x0, prev{};
    detail::arc_shot fcur = f0;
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
      if (!detail::solve3(fcur.J, {0.0, 1.0, 0.0}, d)) return false;
      const double step = hn - h;
      detail::bridge_point pred{cur.s + d[0] * step, cur.psi + d[1] * step, cur.H + d[2] * step};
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
      detail::arc_shot fn;
      detail::bridge_point xn = pred;
      if (ok) {  // first Newton correction within 20 % of the predicted move
        h_ = hn;
        {
          const loosen_scope ls(*this, hn == ht ? 1.0 : 1e3);  // as the corrector below
          fn = integrate_arc(pred.psi, pred.H, pred.s, nullptr);
        }
        double c[3];
        ok = acceptable(fn) && detail::solve3(fn.J, {-fn.q, hn - fn.h, Vt - fn.volume}, c) &&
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

  /// Outputs from the converged root x (profile nodes in nodes_).
  void finish_arc(const detail::bridge_point& x, const detail::arc_shot& fs, solution& out) {
    rhs_.H = x.H;
    detail::shot sh;
    sh.psi2 = fs.psi2;
    sh.s = fs.s;
    sh.y = fs.y;
    out.profile = nodes_;
    fill(x.psi, x.H, sh, out);
    if (opt_.cross_check) out.volume_quadrature = quadrature_volume(p_, out);
    if (opt_.profile_samples > 1) resample(out);
    if (!opt_.keep_profile) out.profile.clear();
  }

  // ---- output ------------------------------------------------------------------------------
  /// Fill the outputs from the converged profile (nodes in out.profile).
  void fill(double psi, double H, const detail::shot& sh, solution& out) {
    using detail::pi;
    out.gap = h_;
    out.pressure = H;
    out.psi1 = psi;
    out.psi2 = sh.psi2;
    out.contact_radius1 = std::sin(psi);
    out.contact_radius2 = sh.y[0];
    out.volume = sh.y[3] - caps(psi, sh.psi2);
    out.arc_length = sh.s;
    out.force_contact_line =
        2 * pi * std::sin(psi) * std::sin(psi + p_.theta1) - pi * std::sin(psi) * std::sin(psi) * H;
    out.force_contact_line2 = 2 * pi * sh.y[0] * std::sin(sh.y[2]) - pi * sh.y[0] * sh.y[0] * H;
    // Neck: where alpha crosses pi/2 between two nodes; located by a root find on one step.
    const std::vector<profile_point>& nd = out.profile;
    out.has_neck = false;
    for (std::size_t k = 0; k + 1 < nd.size(); ++k) {
      const double g0 = nd[k].alpha - pi / 2, g1 = nd[k + 1].alpha - pi / 2;
      if (g0 == 0 || (g0 < 0) != (g1 < 0)) {
        struct neck_fn {
          young_laplace_solver* self;
          const profile_point* n0;
          double operator()(double d) {
            double y[4] = {n0->r, n0->z, n0->alpha, 0.0};
            self->step_to(n0->s, d, y);
            return y[2] - pi / 2;
          }
        } f{this, &nd[k]};
        double d = 0;
        if (g0 != 0)
          d = gsl::brent_root(root_event_.get(), f, 0.0, nd[k + 1].s - nd[k].s, 1e-15, 1e-14, 0.0, 100).x;
        double y[4] = {nd[k].r, nd[k].z, nd[k].alpha, 0.0};
        step_to(nd[k].s, d, y);
        out.has_neck = true;
        out.neck_radius = y[0];
        out.force = 2 * pi * y[0] * std::sin(y[2]) - pi * y[0] * y[0] * H;
        break;
      }
    }
    if (!out.has_neck) {
      // No stationary radius: use the interior node nearest mid-arc for the second evaluation.
      std::size_t best = nd.size() / 2;
      for (std::size_t k = 1; k + 1 < nd.size(); ++k)
        if (std::abs(nd[k].s - sh.s / 2) < std::abs(nd[best].s - sh.s / 2)) best = k;
      const profile_point& q = nd[best];
      out.force = 2 * pi * q.r * std::sin(q.alpha) - pi * q.r * q.r * H;
      out.neck_radius = std::min(out.contact_radius1, out.contact_radius2);
    }
  }

  /// Replace the nodes by n points uniform in arc length (re-integrated from the nodes).
  void resample(solution& out) {
    const std::vector<profile_point> nd = out.profile;
    const int n = opt_.profile_samples;
    out.profile.clear();
    std::size_t k = 0;
    for (int i = 0; i < n; ++i) {
      const double s = out.arc_length * i / (n - 1);
      while (k + 2 < nd.size() && nd[k + 1].s <= s) ++k;
      double y[4] = {nd[k].r, nd[k].z, nd[k].alpha, 0.0};
      step_to(nd[k].s, s - nd[k].s, y);
      out.profile.push_back({s, y[0], y[1], y[2]});
    }
  }

  options opt_;
  problem p_{};
  double h_ = 0, rho_ = 1;
  std::vector<profile_point> nodes_, trial_;  // profile of the accepted / trial shot
  double loosen_ = 1;                          // factor on the ODE tolerances (newton3)
  fold_segment fold_;                          // of the last rupture() call
  int integrations_ = 0;
  detail::young_laplace_rhs rhs_{};
  detail::young_laplace_sensitivity_rhs sens_{&rhs_};
  gsl_odeiv2_system sys_{}, sys12_{};
  gsl::handle<gsl_odeiv2_step> step_, step12_;
  gsl::handle<gsl_odeiv2_evolve> evolve12_;
  gsl::handle<gsl_root_fsolver> root_event_;
};

}  // namespace capillary::meniscus
