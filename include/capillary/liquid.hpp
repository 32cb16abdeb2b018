// SPDX-License-Identifier: MIT
/// \file
/// \brief Liquid carried by a particle (paper Eq. 6) and its partition into bridges (Eq. 5).
///
/// Reference: the paper (docs/bibliography.md), Eqs. 5-6; docs/theory.md (section 1,
///            erratum E2) gives the readings.
///
/// Eq. 6 as printed, `V_i = 4 pi r_i^3 rho_s w / (3 N_i rho_w)`, already divides by the
/// liquid-bridge coordination number N_i, and Eq. 5 divides by N_i again. Eq. 11 of the
/// paper (the Bond-number volume) is consistent only with V_i free of N_i, so the default
/// `liquid_convention::corrected` is `V_i = (4/3) pi r_i^3 (rho_s / rho_w) w` and
/// `liquid_convention::printed` reproduces the paper's Eq. 6 (then Eq. 5 gives V_i / N_i^2).
///
/// Kernels here are `noexcept` and do not check; call the `validate_*` functions once at
/// setup (they throw capillary::invalid_argument naming parameter, value and range).
#pragma once

#include <capillary/config.hpp>
#include <capillary/constants.hpp>
#include <capillary/errors.hpp>
#include <capillary/math.hpp>
#include <capillary/units.hpp>

#include <limits>

namespace capillary {

/// Which form of the paper's Eq. 6 to use (docs/theory.md, erratum E2).
enum class liquid_convention {
  corrected,  ///< V_i = (4/3) pi r^3 (rho_s/rho_w) w; consistent with Eqs. 5 and 11 (default)
  printed,    ///< V_i = 4 pi r^3 rho_s w / (3 N_i rho_w), Eq. 6 exactly as printed
};

/// Largest water content w = m_w/m_s for which the paper claims the toroidal approximation
/// (Section 2: "limited in the range of 0 (dry) to 5 %"). Above it results are extrapolation.
inline constexpr double toroidal_water_content_max = 0.05;

/// True when w lies above the 0-5 % range in which the paper uses the toroidal approximation
/// (a warning for front ends; the formulas still evaluate).
constexpr bool exceeds_toroidal_range(double w) noexcept { return w > toroidal_water_content_max; }

/// Liquid volume carried by a particle of radius r at water content w (paper Eq. 6).
///
/// `n_bridges` (N_i) is used only by `liquid_convention::printed`. For batch policies pass
/// it explicitly (the default `1` is for scalar policies).
template <class U>
CAPILLARY_FN typename U::volume liquid_per_particle(const typename U::length& r, const typename U::number& w,
                                                    const typename U::mass_density& rho_s,
                                                    const typename U::mass_density& rho_w,
                                                    liquid_convention c = liquid_convention::corrected,
                                                    const typename U::number& n_bridges = 1) noexcept {
  using E = typename U::element;
  using N = typename U::number;
  using V = typename U::volume;
  constexpr E pi = constants<E>::pi;
  const N density_ratio = rho_s / rho_w;
  // Eq. 6 (corrected): V_i = (4/3) pi r_i^3 (rho_s / rho_w) w
  const V Vi = E(4) / E(3) * pi * r * r * r * density_ratio * w;
  // Eq. 6 as printed: the same divided by N_i.
  if (c == liquid_convention::printed) return V(Vi / n_bridges);
  return Vi;
}

/// Particle-particle bridge volume, paper Eq. 5: V = V_i/N_i + V_j/N_j.
/// N_i = number of liquid bridges particle i has now (>= 1 when it has this one).
template <class U>
CAPILLARY_FN typename U::volume bridge_volume(const typename U::volume& Vi, const typename U::number& Ni,
                                              const typename U::volume& Vj, const typename U::number& Nj) noexcept {
  using V = typename U::volume;
  // Eq. 5
  return V(Vi / Ni + Vj / Nj);
}

/// Particle-wall bridge volume (docs/theory.md section 1, Eq. 5): the wall carries no liquid, V = V_i/N_i.
template <class U>
CAPILLARY_FN typename U::volume wall_bridge_volume(const typename U::volume& Vi, const typename U::number& Ni) noexcept {
  using V = typename U::volume;
  // Eq. 5 with V_j = 0
  return V(Vi / Ni);
}

/// Checks the inputs of liquid_per_particle(): r > 0, 0 <= w <= 1, densities > 0, N_i >= 1.
/// Scalar policies only; throws capillary::invalid_argument.
template <class U>
void validate_liquid(const typename U::length& r, const typename U::number& w,
                     const typename U::mass_density& rho_s, const typename U::mass_density& rho_w,
                     const typename U::number& n_bridges = 1) {
  check::positive("radius", double(U::si_value(r)), "m");
  check::in_range("water content w", double(w), 0.0, 1.0, true);
  check::positive("rho_s", double(U::si_value(rho_s)), "kg/m^3");
  check::positive("rho_w", double(U::si_value(rho_w)), "kg/m^3");
  check::in_range("N_i (liquid-bridge coordination number)", double(n_bridges), 1.0,
                  std::numeric_limits<double>::infinity(), false);
}

/// Checks the inputs of bridge_volume(): volumes finite and >= 0, N >= 1.
template <class U>
void validate_partition(const typename U::volume& Vi, const typename U::number& Ni) {
  check::non_negative("V_i (liquid per particle)", double(U::si_value(Vi)), "m^3");
  check::in_range("N_i (liquid-bridge coordination number)", double(Ni), 1.0,
                  std::numeric_limits<double>::infinity(), false);
}

/// Checks the inputs of bridge_volume(): volumes finite and >= 0, N >= 1.
template <class U>
void validate_partition(const typename U::volume& Vi, const typename U::number& Ni, const typename U::volume& Vj,
                        const typename U::number& Nj) {
  validate_partition<U>(Vi, Ni);
  check::non_negative("V_j (liquid per particle)", double(U::si_value(Vj)), "m^3");
  check::in_range("N_j (liquid-bridge coordination number)", double(Nj), 1.0,
                  std::numeric_limits<double>::infinity(), false);
}

}  // namespace capillary
