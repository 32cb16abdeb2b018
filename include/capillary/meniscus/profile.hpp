// SPDX-License-Identifier: MIT
/// \file
/// \brief From a converged meridian to the reported solution: the forces (at the neck and at
///        both contact lines), the neck, resampling in arc length, and the volume by
///        Gauss-Legendre quadrature (an independent check of the integrated volume).
///
/// The axial force is a first integral of the Young-Laplace equation (docs/meniscus.md):
///
///     F/(gamma r1) = 2 pi r sin(alpha) - pi r^2 H    (the same at every section)
///
/// evaluated at the neck (alpha = pi/2) and at the contact line on sphere 1
/// (2 pi sin psi1 sin(psi1 + theta1) - pi sin^2 psi1 H): two evaluations whose agreement
/// measures the integration error.
#pragma once

#include <capillary/meniscus/arc.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <vector>

namespace capillary::meniscus::detail {

/// Fill the outputs of the root x (shot fs at gap `gap`; the meridian's nodes already in
/// out.profile). Sets the integrator's pressure to x.H.
inline void fill_solution(arc_integrator& arc, gsl_root_fsolver* root, double gap, const bridge_point& x,
                          const arc_shot& fs, solution& out) {
  const double psi = x.psi, H = x.H, theta1 = arc.current().theta1;
  arc.set_pressure(H);
  out.gap = gap;
  out.pressure = H;
  out.psi1 = psi;
  out.psi2 = fs.psi2;
  out.contact_radius1 = std::sin(psi);
  out.contact_radius2 = fs.y[0];
  out.volume = fs.y[3] - arc.caps(psi, fs.psi2);
  out.arc_length = fs.s;
  out.force_contact_line = 2 * pi * std::sin(psi) * std::sin(psi + theta1) - pi * std::sin(psi) * std::sin(psi) * H;
  out.force_contact_line2 = 2 * pi * fs.y[0] * std::sin(fs.y[2]) - pi * fs.y[0] * fs.y[0] * H;
  // Neck: where alpha crosses pi/2 between two nodes; located by a root find on one step.
  const std::vector<profile_point>& nd = out.profile;
  out.has_neck = false;
  for (std::size_t k = 0; k + 1 < nd.size(); ++k) {
    const double g0 = nd[k].alpha - pi / 2, g1 = nd[k + 1].alpha - pi / 2;
    if (g0 == 0 || (g0 < 0) != (g1 < 0)) {
      struct neck_fn {
        arc_integrator* arc;
        const profile_point* n0;
        double operator()(double d) {
          double y[4] = {n0->r, n0->z, n0->alpha, 0.0};
          arc->step_to(n0->s, d, y);
          return y[2] - pi / 2;
        }
      } f{&arc, &nd[k]};
      double d = 0;
      if (g0 != 0) d = gsl::brent_root(root, f, 0.0, nd[k + 1].s - nd[k].s, 1e-15, 1e-14, 0.0, 100).x;
      double y[4] = {nd[k].r, nd[k].z, nd[k].alpha, 0.0};
      arc.step_to(nd[k].s, d, y);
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
      if (std::abs(nd[k].s - fs.s / 2) < std::abs(nd[best].s - fs.s / 2)) best = k;
    const profile_point& q = nd[best];
    out.force = 2 * pi * q.r * std::sin(q.alpha) - pi * q.r * q.r * H;
    out.neck_radius = std::min(out.contact_radius1, out.contact_radius2);
  }
}

/// Replace the nodes of out.profile by n points uniform in arc length (re-integrated from the
/// nodes at the integrator's pressure).
inline void resample_profile(arc_integrator& arc, int n, solution& out) {
  const std::vector<profile_point> nd = out.profile;
  out.profile.clear();
  std::size_t k = 0;
  for (int i = 0; i < n; ++i) {
    const double s = out.arc_length * i / (n - 1);
    while (k + 2 < nd.size() && nd[k + 1].s <= s) ++k;
    double y[4] = {nd[k].r, nd[k].z, nd[k].alpha, 0.0};
    arc.step_to(nd[k].s, s - nd[k].s, y);
    out.profile.push_back({s, y[0], y[1], y[2]});
  }
}

/// Volume of the meridian in sol.profile (the integrator's nodes) by Gauss-Legendre
/// quadrature (gsl_integration_glfixed, 10 points per integrator step) of pi r^2 dz, minus the
/// two spherical caps, for the integrator's current problem. NaN without two nodes.
inline double quadrature_volume(arc_integrator& arc, const solution& sol) {
  if (sol.profile.size() < 2) return NAN;
  arc.set_pressure(sol.pressure);
  gsl_integration_glfixed_table* table = gsl_integration_glfixed_table_alloc(10);
  if (!table) return NAN;
  struct integrand {
    arc_integrator* arc;
    const profile_point* node;
    double operator()(double s) const {
      std::array<double, 4> y{node->r, node->z, node->alpha, 0.0};
      arc->step_to(node->s, s - node->s, y.data());
      return pi * y[0] * y[0] * std::sin(y[2]);
    }
  } f{&arc, nullptr};
  gsl_function g = gsl::make_function(f);
  double v = 0;
  for (std::size_t k = 0; k + 1 < sol.profile.size(); ++k) {
    f.node = &sol.profile[k];
    v += gsl_integration_glfixed(&g, sol.profile[k].s, sol.profile[k + 1].s, table);
  }
  gsl_integration_glfixed_table_free(table);
  return v - arc.caps(sol.psi1, sol.psi2);
}

}  // namespace capillary::meniscus::detail
