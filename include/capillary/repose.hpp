// SPDX-License-Identifier: MIT
/// \file
/// \brief Empirical angle of repose of the paper, Eqs. 13-14.
///
/// Reference: the paper (docs/bibliography.md), Eqs. 13-14; docs/theory.md sections 1-3.
///
///     alpha = 13.5 + 14.6 Bo^0.32   [deg]                         (Eq. 13, fit to the paper's DEM runs)
///
/// Eq. 14 is Eq. 12 substituted into Eq. 13; as printed it drops g, so its "Bo" has the
/// dimension of an acceleration. Here Eq. 14 is `repose_angle_deg(bond_inputs, convention)`,
/// which goes through bond_number() and therefore includes g. The Eq. 13 entry point accepts
/// only a dimensionless Bo: plain floating-point values, Eigen batches of them, or a
/// dimensionless Boost.Units quantity. A dimensional quantity (the printed Eq. 14 base
/// `3 gamma cos(theta) / (2 R^2 rho_s) * ...`, in m/s^2) is not a candidate and does not
/// compile (tests/fail/eq14_without_g.cpp).
///
/// The default convention of Eq. 14 is `bond_convention::printed`: the fit of Eq. 13 was
/// made with the paper's own (printed) Bo. docs/theory.md tabulates both conventions.
#pragma once

#include <capillary/bond.hpp>
#include <capillary/config.hpp>
#include <capillary/math.hpp>
#include <capillary/units.hpp>

#include <type_traits>

namespace capillary {

namespace detail {
/// True for a dimensionless number: float/double, a batch of them (lane-wise mask), or a
/// quantity that converts implicitly to its element type (Boost.Units allows that only for
/// dimensionless quantities).
template <class E>
inline constexpr bool is_dimensionless_number_v =
    std::is_floating_point_v<math::element_t<E>> &&
    (std::is_convertible_v<E, math::element_t<E>> ||
     !std::is_same_v<typename math::math_traits<E>::mask, bool>);
}  // namespace detail

/// Eq. 13: alpha = 13.5 + 14.6 Bo^0.32, in degrees. Bo must be dimensionless (see above).
template <class E, std::enable_if_t<detail::is_dimensionless_number_v<E>, int> = 0>
CAPILLARY_FN E repose_angle_deg(E bond) noexcept {
  using S = math::element_t<E>;
  if constexpr (std::is_convertible_v<E, S>) {
    // Scalars, and dimensionless quantities (converted to their value first).
    const S bo = bond;
    // Eq. 13
    return E(S(13.5) + S(14.6) * math::pow(bo, S(0.32)));
  } else {
    // Batches: lane-wise.
    const E p = math::pow(bond, S(0.32));
    // Eq. 13
    return E(S(13.5) + S(14.6) * p);
  }
}

/// Eq. 14 (with g): Eq. 13 applied to bond_number(in, c).bond, in degrees.
template <class U>
CAPILLARY_FN typename U::number repose_angle_deg(const bond_inputs<U>& in,
                                                 bond_convention c = bond_convention::printed) noexcept {
  const typename U::number bo = bond_number<U>(in, c).bond;
  return repose_angle_deg(bo);
}

}  // namespace capillary
