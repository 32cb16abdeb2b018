// SPDX-License-Identifier: MIT
/// \file
/// \brief The arc integrator of the exact bridge solver: the meridian of a bridge integrated
///        from the contact line on sphere 1 to a given arc length, with its sensitivities.
///
/// Frame (dimensionless, lengths / r1): the axis of symmetry is z; sphere 1 (radius 1) has
/// its top at z = 0 (centre at z = -1); sphere 2 (radius rho = r2/r1) has its bottom at
/// z = h (centre at h + rho); a plate is the plane z = h. The meridian (r(s), z(s)), s the
/// arc length from the contact line on sphere 1, alpha the angle of the tangent with the r
/// axis, obeys the Young-Laplace equation in its mean-curvature form (gravity neglected):
///
///     dr/ds = cos(alpha),  dz/ds = sin(alpha),  dalpha/ds = H - sin(alpha)/r,
///     dV/ds = pi r^2 sin(alpha)
///
/// with H = dp r1/gamma (the Laplace pressure, negative = suction). Start on sphere 1 at the
/// half-filling angle psi1: r = sin psi1, z = -(1 - cos psi1), alpha = pi - psi1 - theta1.
/// At the end s of the arc the integrator evaluates the three conditions of a bridge (the
/// contact angle q on solid 2, the gap h of the solid 2 through that point, the volume V)
/// and their Jacobian with respect to (s, psi1, H) (docs/meniscus.md, "Method").
#pragma once

#include <capillary/constants.hpp>
#include <capillary/meniscus/gsl.hpp>
#include <capillary/meniscus/problem.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

namespace capillary::meniscus::detail {

constexpr double pi = constants<double>::pi;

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

/// Unknowns of a bridge: contact arc length s on solid 2, half-filling angle psi1, pressure H.
struct bridge_point {
  double s = 0, psi = 0, H = 0;
};

/// A profile integrated from contact line 1 (psi1, H) to a given arc length s, evaluated as a
/// candidate bridge: the contact condition q = alpha - psi2(r) - theta2 at s, the gap h of
/// the solid 2 through that point and the volume V; J = d(q, h, V)/d(s, psi1, H).
struct arc_shot {
  bool ok = false;
  double q = NAN, h = NAN, volume = NAN, psi2 = 0, s = 0;
  std::array<double, 4> y{};  ///< (r, z, alpha, integrated pi r^2 dz) at s
  double J[3][3] = {{NAN, NAN, NAN}, {NAN, NAN, NAN}, {NAN, NAN, NAN}};
  /// det J: > 0 on the stable branch, 0 at the fold (rupture).
  double det() const noexcept {
    return J[0][0] * (J[1][1] * J[2][2] - J[1][2] * J[2][1]) - J[0][1] * (J[1][0] * J[2][2] - J[1][2] * J[2][0]) +
           J[0][2] * (J[1][0] * J[2][1] - J[1][1] * J[2][0]);
  }
};

/// Integrates meridians for one problem (set by begin()). Holds the GSL workspaces and counts
/// the integrations against the budget options.max_integrations.
class arc_integrator {
 public:
  explicit arc_integrator(options o)
      : opt_(o),
        step_(gsl_odeiv2_step_alloc(gsl_odeiv2_step_rk8pd, 4)),
        step12_(gsl_odeiv2_step_alloc(gsl_odeiv2_step_rk8pd, 12)),
        evolve12_(gsl_odeiv2_evolve_alloc(12)) {
    sys_ = gsl::make_system(rhs_, 4);
    sys12_ = gsl::make_system(sens_, 12);
  }

  /// Start a problem: geometry and angles, integration count reset.
  void begin(const problem& p) {
    p_ = p;
    integrations_ = 0;
    rho_ = p.wall ? INFINITY : p.radius_ratio;
  }
  const problem& current() const noexcept { return p_; }

  /// Pressure used by step_to().
  void set_pressure(double H) noexcept { rhs_.H = H; }

  /// One explicit rk8pd step of size ds from (s, y) (in place) of the 4-component system at
  /// the pressure of set_pressure(): re-evaluates the profile between the integrator's nodes.
  void step_to(double s, double ds, double* y) {
    std::array<double, 4> err{};
    if (ds == 0) return;
    gsl_odeiv2_step_apply(step_.get(), s, ds, y, err.data(), nullptr, nullptr, &sys_);
  }

  /// Volume of the two spherical caps cut off by the contact lines at psi1 (sphere 1) and
  /// psi2 (sphere 2; none for a plate): pi a^2 (3R - a) / 3, a = R (1 - cos psi) = 2 R sin^2(psi/2).
  double caps(double psi1, double psi2) const noexcept {
    const double a1 = 2 * std::sin(psi1 / 2) * std::sin(psi1 / 2);
    double v = pi * a1 * a1 * (3 - a1) / 3;
    if (!p_.wall) {
      const double a2 = 2 * rho_ * std::sin(psi2 / 2) * std::sin(psi2 / 2);
      v += pi * a2 * a2 * (3 * rho_ - a2) / 3;
    }
    return v;
  }

  /// Integrate from contact line 1 (psi1, H) to the arc length s_end and evaluate there the
  /// contact condition q = alpha - psi2(r) - theta2 (psi2 = asin(r / rho), 0 for a plate),
  /// the gap h of the solid 2 through that point and the volume V, with their derivatives
  /// with respect to (s, psi1, H) (variational equations: no event location, so the map is
  /// smooth also where the profile touches alpha = psi2 + theta2 tangentially and the
  /// contact moves from the first to the second crossing). `nodes`, if given, receives the
  /// integrator's nodes.
  arc_shot integrate_arc(double psi1, double H, double s_end, std::vector<profile_point>* nodes) {
    arc_shot out;
    ++integrations_;
    if (nodes) nodes->clear();
    if (integrations_ > opt_.max_integrations) return out;
    if (!(psi1 > 0 && psi1 < pi / 2) || !std::isfinite(H) || !(s_end > 0) || !std::isfinite(s_end)) return out;
    rhs_.H = H;
    const double L = std::sin(psi1);  // size of the bridge
    const double big = 1e30;          // sensitivities do not limit the step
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
      // Failures: curls back towards the axis or into sphere 1, or beyond sphere 2's radius.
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
    out.q = y[2] - out.psi2 - p_.theta2;
    out.volume = y[3] - caps(psi1, out.psi2);
    // derivatives of the caps with respect to psi2 (through r) and psi1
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

  /// Sets the factor on the ODE tolerances for a scope and restores it.
  struct loosen_scope {
    arc_integrator& self;
    double saved;
    loosen_scope(arc_integrator& s, double f) : self(s), saved(s.loosen_) { s.loosen_ = f; }
    ~loosen_scope() { self.loosen_ = saved; }
    loosen_scope(const loosen_scope&) = delete;
    loosen_scope& operator=(const loosen_scope&) = delete;
  };

 protected:
  options opt_;
  problem p_{};
  double rho_ = 1;        // r2 / r1 (infinite for a plate)
  double loosen_ = 1;     // factor on the ODE tolerances (Newton far from the root)
  int integrations_ = 0;  // since begin()

 private:
  young_laplace_rhs rhs_{};
  young_laplace_sensitivity_rhs sens_{&rhs_};
  gsl_odeiv2_system sys_{}, sys12_{};
  gsl::handle<gsl_odeiv2_step> step_, step12_;
  gsl::handle<gsl_odeiv2_evolve> evolve12_;
};

}  // namespace capillary::meniscus::detail
