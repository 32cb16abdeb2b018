// SPDX-License-Identifier: MIT
// Shared helpers of the law-zoo tests (rabinovich, lambert, weigert, soulie, mikami):
// evaluate a law in raw<double> from plain numbers, and check that raw<float>, si<double> and
// raw<batch<8>> (lane by lane) give the raw<double> value.
#pragma once

#include <capillary/constants.hpp>
#include <capillary/fluid.hpp>
#include <capillary/geometry.hpp>
#include <capillary/simd/eigen.hpp>
#include <capillary/units/boost_units.hpp>

#include "support/approx.hpp"

#include <cmath>

namespace zoo {

constexpr double pi = capillary::constants<double>::pi;
constexpr double deg = pi / 180;

template <class Law>
double force(const Law& law, double r1, double r2, double h, double V, double gamma, double theta) {
  using capillary::raw;
  return law.force(capillary::pair_geometry<raw<double>>::spheres(r1, r2, h),
                   capillary::fluid<raw<double>>{gamma, theta}, V);
}

template <class Law>
double wall_force(const Law& law, double r1, double h, double V, double gamma, double theta) {
  using capillary::raw;
  return law.force(capillary::pair_geometry<raw<double>>::sphere_wall(r1, h),
                   capillary::fluid<raw<double>>{gamma, theta}, V);
}

/// One input point; the eight points below cover pairs (equal, unequal), walls, contact,
/// overlap, gaps up to about one Lian rupture distance, V/R^3 from 1e-4 to 0.1, theta 0-50 deg.
struct point {
  double r1, r2, h, V, gamma, theta;
  bool wall;
};
inline const point points[8] = {
    {1e-3, 1e-3, 0.0, 1e-11, 0.072, 0.0, false},
    {1e-3, 1.25e-3, 0.05e-3, 5e-11, 0.072, 20 * deg, false},
    {1.25e-3, 1e-3, 0.2e-3, 1e-10, 0.05, 40 * deg, false},
    {0.5e-3, 0.9e-3, -0.01e-3, 2e-12, 0.02, 10 * deg, false},
    {2e-3, 2e-3, 0.4e-3, 8e-10, 0.072, 50 * deg, false},
    {1e-3, 1e-3, 0.02e-3, 1e-13, 0.072, 5 * deg, true},
    {1e-3, 1e-3, 0.1e-3, 5e-11, 0.03, 30 * deg, true},
    {0.8e-3, 1e-3, 0.0, 2e-11, 0.06, 0.0, true},
};

/// `points` as one raw<batch<8>> input: lane k holds points[k].
struct batch_points {
  using B = capillary::raw<capillary::batch<8>>;
  B::length r1, r2, h;
  B::volume V;
  B::surface_tension gamma;
  B::angle theta;
  batch_points() {
    for (int k = 0; k < 8; ++k) {
      const point& p = points[k];
      r1[k] = p.r1; r2[k] = p.r2; h[k] = p.h; V[k] = p.V; gamma[k] = p.gamma; theta[k] = p.theta;
    }
  }
};

/// raw<float>, si<double> and raw<batch<8>> against raw<double> on `points`.
/// float_tol: relative tolerance of the float evaluation, stated by the caller (a few hundred
/// float epsilons: the laws chain log/pow/exp or differences of curvatures).
template <class Law>
void check_policies(const Law& law, double float_tol) {
  using capillary::fluid;
  using capillary::pair_geometry;
  using capillary::raw;
  using S = capillary::si<double>;
  using B = batch_points::B;
  const batch_points in;
  for (bool wall : {false, true}) {
    const B::force Fb = law.force(pair_geometry<B>{in.r1, in.r2, in.h, wall}, fluid<B>{in.gamma, in.theta}, in.V);
    for (int k = 0; k < 8; ++k) {
      const point& p = points[k];
      const double Fd = law.force(pair_geometry<raw<double>>{p.r1, p.r2, p.h, wall},
                                  fluid<raw<double>>{p.gamma, p.theta}, p.V);
      const float Ff = law.force(pair_geometry<raw<float>>{float(p.r1), float(p.r2), float(p.h), wall},
                                 fluid<raw<float>>{float(p.gamma), float(p.theta)}, float(p.V));
      const pair_geometry<S> gs{S::length::from_value(p.r1), S::length::from_value(p.r2),
                                S::length::from_value(p.h), wall};
      const S::force Fs = law.force(gs, fluid<S>{S::surface_tension::from_value(p.gamma),
                                                 S::angle::from_value(p.theta)},
                                    S::volume::from_value(p.V));
      CAPTURE(Law::name, k, wall, p.r1, p.r2, p.h, p.V, p.theta);
      REQUIRE(std::isfinite(Fd));
      // si<double> runs the same double arithmetic: a few ulps.
      CHECK_THAT(Fs.value(), test::within_rel(Fd, test::eps_tol<double>()));
      // Eigen's vectorised log/exp/sin may differ from libm by a few ulps (see tests/static).
      CHECK_THAT(Fb[k], test::within_rel(Fd, 1e-12));
      CHECK_THAT(double(Ff), test::within_rel(Fd, float_tol));
    }
  }
}

}  // namespace zoo
