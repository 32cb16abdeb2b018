// SPDX-License-Identifier: MIT
/// \file
/// \brief A force law bound to one fluid, for callers that evaluate many bridges of the
///        same liquid (a DEM step): whatever the law can compute from the fluid alone is
///        computed once, at binding.
///
/// A law opts in (capillary::has_fluid_factor_v, laws/law_concept.hpp) by declaring
///     template <class U> U::surface_tension fluid_factor(const fluid<U>&) const;
///     template <class U> U::force force_given(const pair_geometry<U>&, const U::surface_tension&,
///                                             const U::volume&) const;
/// with force(g, f, V) == force_given(g, fluid_factor(f), V) (laws/toroidal.hpp: gamma cos theta,
/// which saves a cosine per bridge). Any other law is called as law.force(g, f, V).
///
///     const auto k = capillary::bind(capillary::laws::toroidal{}, fluid);
///     const auto F = k.force(g, V);   // == toroidal{}.force(g, fluid, V)
#pragma once

#include <capillary/config.hpp>
#include <capillary/fluid.hpp>
#include <capillary/geometry.hpp>
#include <capillary/units.hpp>
#include <capillary/laws/law_concept.hpp>  // has_fluid_factor_v

#include <type_traits>

namespace capillary {

/// Law bound to a fluid in policy U (trivially copyable if Law is).
template <class Law, class U>
class bound_law {
 public:
  bound_law() = default;
  CAPILLARY_FN bound_law(const Law& law, const fluid<U>& f) noexcept : law_(law), fluid_(f) {
    if constexpr (has_fluid_factor_v<Law, U>) factor_ = law_.fluid_factor(f);
  }
  /// law().force(g, fluid(), V), with the fluid's part evaluated at binding.
  CAPILLARY_FN typename U::force force(const pair_geometry<U>& g, const typename U::volume& V) const noexcept {
    if constexpr (has_fluid_factor_v<Law, U>) {
      return law_.force_given(g, factor_, V);
    } else {
      return law_.force(g, fluid_, V);
    }
  }
  CAPILLARY_FN const Law& law() const noexcept { return law_; }
  CAPILLARY_FN const fluid<U>& fluid_properties() const noexcept { return fluid_; }
  /// The law's fluid_factor() of the bound fluid, as evaluated at binding (for a caller that
  /// evaluates force_given() itself, on another scalar type: the DEM's packs of lanes).
  template <class L = Law, class = std::enable_if_t<has_fluid_factor_v<L, U>>>
  CAPILLARY_FN const typename U::surface_tension& fluid_factor() const noexcept {
    return factor_;
  }

 private:
  Law law_{};
  fluid<U> fluid_{};
  typename U::surface_tension factor_{};  ///< fluid_factor(fluid_), if the law has one
};

/// Binds law to fluid f.
template <class Law, class U>
CAPILLARY_FN bound_law<Law, U> bind(const Law& law, const fluid<U>& f) noexcept {
  return bound_law<Law, U>(law, f);
}

}  // namespace capillary
