// SPDX-License-Identifier: MIT
/// \file
/// \brief Granular Bond number of the paper, Eqs. 8-12, in two conventions.
///
/// Reference: the paper (docs/bibliography.md), Eqs. 8-12; docs/theory.md section 1 and erratum E3.
///
///     Bo    = F_max / W                                           (Eq. 8)
///     F_max = 2 pi R_min gamma cos(theta) / (1 + 1/(sqrt(1 + X) - 1))  (Eq. 9, X = 2V/(pi lambda^2 R_min^3))
///     W     = (4/3) pi R_min^3 rho_s g                            (weight of the smallest particle)
///     V     = 8 pi R_min^3 rho_s w / (3 N_avg rho_w)              (Eq. 11)
///     Bo    = 3 gamma cos(theta) / (2 R_min^2 rho_s g) * 1/(1 + 1/(sqrt(1 + X) - 1))   (Eqs. 10, 12)
///     X     = 16 rho_s w / (3 lambda^2 rho_w N_avg)               (consistent: Eq. 11 into Eq. 10)
///     X     = 16 rho_s w / (3 pi lambda^2 rho_w N_avg)            (Eq. 12 as printed: an extra pi)
///
/// `bond_convention::printed` reproduces Eq. 12 exactly; the paper's Eq. 13 fit was made with
/// that Bo. `bond_convention::consistent` is what Eqs. 9-11 actually give. For the same inputs
/// X_printed = X_consistent / pi exactly, i.e. the printed Bo is the Bo of a bridge pi times
/// smaller than Eq. 11.
///
/// `bond_result::bridge_volume` is the V that the convention's X implies through Eq. 9,
/// V = X pi lambda^2 R_min^3 / 2: Eq. 11 for `consistent`, Eq. 11 / pi for `printed`.
/// `f_max` is Eq. 9 evaluated with that V and `weight` is W, so `bond == f_max / weight` in
/// both conventions. The factor 1/(1 + 1/(sqrt(1+X) - 1)) is evaluated as X/(s (s + 1)),
/// s = sqrt(1 + X), which is equal and has no cancellation or 0/0 as w -> 0.
#pragma once

#include <capillary/config.hpp>
#include <capillary/constants.hpp>
#include <capillary/errors.hpp>
#include <capillary/math.hpp>
#include <capillary/units.hpp>

#include <cmath>
#include <limits>

namespace capillary {

/// Which X enters Eq. 12 (docs/theory.md, erratum E3).
enum class bond_convention {
  printed,     ///< Eq. 12 exactly as printed: X = 16 rho_s w / (3 pi lambda^2 rho_w N_avg)
  consistent,  ///< Eq. 11 substituted into Eq. 10: X = 16 rho_s w / (3 lambda^2 rho_w N_avg)
};

/// Inputs of Eqs. 8-14. Named members: gamma, theta, r_min, ... cannot be swapped silently.
template <class U>
struct bond_inputs {
  typename U::surface_tension gamma;  ///< surface tension
  typename U::angle theta;            ///< contact angle, [0, 90 deg)
  typename U::length r_min;           ///< radius of the smallest particle R_min
  typename U::mass_density rho_s;     ///< solid density
  typename U::mass_density rho_w;     ///< liquid density
  typename U::acceleration g;         ///< gravitational acceleration
  typename U::number w;               ///< water content m_w/m_s, [0, 1]
  double lambda = 0.1;                ///< Eq. 4 minimum-gap coefficient, h = lambda R_min in Eq. 9
  double n_avg = 6;                   ///< average liquid-bridge coordination number N_avg (Eq. 11)
};

/// Result of bond_number(): Bo and the pieces of Eq. 8.
template <class U>
struct bond_result {
  typename U::number bond;           ///< Bo (Eq. 12 in the chosen convention)
  typename U::volume bridge_volume;  ///< V implied by the convention's X (Eq. 11, or Eq. 11 / pi as printed)
  typename U::force f_max;           ///< Eq. 9 with that V, R = R_min, h = lambda R_min
  typename U::force weight;          ///< W = (4/3) pi R_min^3 rho_s g
  typename U::number x;              ///< the X of Eq. 12: 2V/(pi lambda^2 R_min^3)
};

/// The X of Eq. 12 in convention c (dimensionless).
template <class U>
CAPILLARY_FN typename U::number bond_x(const bond_inputs<U>& in, bond_convention c) noexcept {
  using E = typename U::element;
  using N = typename U::number;
  constexpr E pi = constants<E>::pi;
  const E lambda = E(in.lambda);
  const N density_ratio = in.rho_s / in.rho_w;
  // Eq. 12 (consistent): X = 16 rho_s w / (3 lambda^2 rho_w N_avg)
  const N x_consistent = E(16) * density_ratio * in.w / (E(3) * lambda * lambda * E(in.n_avg));
  // Eq. 12 as printed: one more pi in the denominator.
  if (c == bond_convention::printed) return N(x_consistent / pi);
  return x_consistent;
}

/// Granular Bond number Bo = F_max / W (paper Eqs. 8-12) in convention c.
template <class U>
CAPILLARY_FN bond_result<U> bond_number(const bond_inputs<U>& in, bond_convention c) noexcept {
  using E = typename U::element;
  using N = typename U::number;
  using L = typename U::length;
  using V = typename U::volume;
  using F = typename U::force;
  constexpr E pi = constants<E>::pi;
  const L R = in.r_min;
  const E lambda = E(in.lambda);
  const N X = bond_x<U>(in, c);
  // Toroidal factor 1/(1 + 1/(sqrt(1+X) - 1)) = X / (s (s + 1)), s = sqrt(1 + X).
  const N s = math::sqrt(N(E(1) + X));
  const N factor = X / (s * (s + E(1)));
  // Eq. 10/12 prefactor: 3 gamma cos(theta) / (2 R_min^2 rho_s g), dimensionless.
  const N prefactor = E(3) * in.gamma * math::cos(in.theta) / (E(2) * R * R * in.rho_s * in.g);
  // V implied by X through Eq. 9: X = 2 V / (pi lambda^2 R^3).
  const V Vb = X * pi * lambda * lambda * R * R * R / E(2);
  // Eq. 9: F_max = 2 pi R_min gamma cos(theta) * factor.
  const F f_max = E(2) * pi * R * in.gamma * math::cos(in.theta) * factor;
  // W = (4/3) pi R_min^3 rho_s g.
  const F weight = E(4) / E(3) * pi * R * R * R * in.rho_s * in.g;
  return bond_result<U>{N(prefactor * factor), Vb, f_max, weight, X};
}

/// Checks a bond_inputs: gamma >= 0, 0 <= theta < 90 deg, R_min > 0, densities > 0, g > 0,
/// 0 <= w <= 1, lambda > 0, N_avg >= 1. Scalar policies; throws capillary::invalid_argument.
template <class U>
void validate(const bond_inputs<U>& in) {
  check::non_negative("gamma", double(U::si_value(in.gamma)), "N/m");
  const double theta = double(U::si_value(in.theta));
  if (!(std::isfinite(theta) && theta >= 0 && theta < constants<double>::pi / 2))
    throw invalid_argument("theta", theta / constants<double>::deg, "[0, 90)", "deg");
  check::positive("r_min", double(U::si_value(in.r_min)), "m");
  check::positive("rho_s", double(U::si_value(in.rho_s)), "kg/m^3");
  check::positive("rho_w", double(U::si_value(in.rho_w)), "kg/m^3");
  check::positive("g", double(U::si_value(in.g)), "m/s^2");
  check::in_range("water content w", double(in.w), 0.0, 1.0, true);
  check::positive("lambda", in.lambda);
  check::in_range("N_avg", in.n_avg, 1.0, std::numeric_limits<double>::infinity(), false);
}

}  // namespace capillary
