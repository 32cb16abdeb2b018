// SPDX-License-Identifier: MIT
/// \file
/// \brief The contract of a force law and of a rupture criterion, as compile-time traits
///        (C++17 detection; the C++20 concepts would read the same).
///
/// A force law L (an entry of `capillary::all_laws`) must have
///   - `static constexpr const char* name`          short name, used by the CLI (`--law NAME`),
///                                                   the docs page docs/laws/NAME.md, the tests;
///   - `static constexpr const char* citation_key`  bibliography key(s), "; "-separated, each
///                                                   starting with a key of docs/bibliography.md;
///   - `static constexpr const char* citation`      the reference and equation, one line;
///   - `static constexpr const char* validity`      where the law is meant to be used;
///   - `using default_rupture = C;`                 the rupture criterion that goes with it (a
///                                                   type satisfying is_rupture_criterion_v);
///   - a default constructor and trivial copies      (stored by value per run or per pair);
///   - `template <class U> U::force force(const pair_geometry<U>&, const fluid<U>&,
///                                        const U::volume&) const noexcept`
///     returning exactly `U::force` (not an expression template) for every unit policy U.
/// and may have
///   - `double lambda`                 a minimum-gap coefficient (paper Eq. 4): CLI `--lambda`;
///   - `laws::wall_reading wall`       the two readings of the wall formula: CLI `--wall-reading`;
///   - `fluid_factor(f)` / `force_given(g, factor, V)` with force(g, f, V) ==
///     force_given(g, fluid_factor(f), V): `bound_law` computes the factor once per fluid;
///   - `max_gap(g, f, V)`              the gap up to which the published formula is meant
///                                     (the conformance tests check the law on [0, max_gap]);
///   - `work(g, f, V, h_end)`          the closed-form work integral of force() over the gap,
///                                     from g.separation to h_end, as a `U::energy`
///                                     (bridge_energy.hpp uses it instead of quadrature; the
///                                     energy tests check it against quadrature).
/// A rupture criterion C (an entry of `capillary::all_rupture_criteria`) must have `name`,
/// `citation_key`, `citation` as above, a default constructor and trivial copies, and
///   `template <class U> U::length distance(const pair_geometry<U>&, const fluid<U>&,
///                                          const U::volume&) const noexcept`.
/// docs/adding-a-law.md lists every file a new law touches.
#pragma once

#include <capillary/fluid.hpp>
#include <capillary/geometry.hpp>
#include <capillary/units.hpp>
#include <capillary/laws/wall_reading.hpp>

#include <type_traits>
#include <utility>

namespace capillary {

namespace law_contract_detail {

template <class T, class = void>
struct has_reference_text : std::false_type {};
template <class T>
struct has_reference_text<T, std::void_t<decltype(static_cast<const char*>(T::name)),
                                         decltype(static_cast<const char*>(T::citation_key)),
                                         decltype(static_cast<const char*>(T::citation))>> : std::true_type {};

template <class T, class = void>
struct has_validity : std::false_type {};
template <class T>
struct has_validity<T, std::void_t<decltype(static_cast<const char*>(T::validity))>> : std::true_type {};

template <class T>
constexpr bool storable_v = std::is_default_constructible_v<T> && std::is_trivially_copyable_v<T>;

template <class Law, class U>
using force_t = decltype(std::declval<const Law&>().force(std::declval<const pair_geometry<U>&>(),
                                                          std::declval<const fluid<U>&>(),
                                                          std::declval<const typename U::volume&>()));
template <class Crit, class U>
using distance_t = decltype(std::declval<const Crit&>().distance(std::declval<const pair_geometry<U>&>(),
                                                                 std::declval<const fluid<U>&>(),
                                                                 std::declval<const typename U::volume&>()));

template <class Law, class U, class = void>
struct has_force : std::false_type {};
template <class Law, class U>
struct has_force<Law, U, std::void_t<force_t<Law, U>>>
    : std::bool_constant<std::is_same_v<force_t<Law, U>, typename U::force> &&
                         noexcept(std::declval<const Law&>().force(std::declval<const pair_geometry<U>&>(),
                                                                   std::declval<const fluid<U>&>(),
                                                                   std::declval<const typename U::volume&>()))> {};

template <class Crit, class U, class = void>
struct has_distance : std::false_type {};
template <class Crit, class U>
struct has_distance<Crit, U, std::void_t<distance_t<Crit, U>>>
    : std::bool_constant<std::is_same_v<distance_t<Crit, U>, typename U::length> &&
                         noexcept(std::declval<const Crit&>().distance(std::declval<const pair_geometry<U>&>(),
                                                                       std::declval<const fluid<U>&>(),
                                                                       std::declval<const typename U::volume&>()))> {};

template <class C, class U>
constexpr bool rupture_criterion_for() {
  if constexpr (has_reference_text<C>::value) return storable_v<C> && has_distance<C, U>::value;
  else return false;
}

template <class L, class = void>
struct default_rupture_ok : std::false_type {};
template <class L>
struct default_rupture_ok<L, std::void_t<typename L::default_rupture>>
    : std::bool_constant<rupture_criterion_for<typename L::default_rupture, raw<double>>()> {};

template <class L, class U>
constexpr bool capillary_law_for() {
  if constexpr (has_reference_text<L>::value && has_validity<L>::value)
    return storable_v<L> && default_rupture_ok<L>::value && has_force<L, U>::value;
  else return false;
}

template <class L, class = void>
struct has_lambda : std::false_type {};
template <class L>
struct has_lambda<L, std::void_t<decltype(std::declval<L&>().lambda = 0.1)>> : std::true_type {};

template <class L, class = void>
struct has_wall_reading : std::false_type {};
template <class L>
struct has_wall_reading<L, std::enable_if_t<std::is_same_v<decltype(L::wall), laws::wall_reading>>>
    : std::true_type {};

template <class Law, class U, class = void>
struct has_fluid_factor : std::false_type {};
template <class Law, class U>
struct has_fluid_factor<Law, U, std::void_t<decltype(std::declval<const Law&>().force_given(
                                    std::declval<const pair_geometry<U>&>(),
                                    std::declval<const Law&>().fluid_factor(std::declval<const fluid<U>&>()),
                                    std::declval<const typename U::volume&>()))>> : std::true_type {};

template <class Law, class U, class = void>
struct has_max_gap : std::false_type {};
template <class Law, class U>
struct has_max_gap<Law, U, std::void_t<decltype(std::declval<const Law&>().max_gap(
                               std::declval<const pair_geometry<U>&>(), std::declval<const fluid<U>&>(),
                               std::declval<const typename U::volume&>()))>> : std::true_type {};

template <class Law, class U, class = void>
struct has_work : std::false_type {};
template <class Law, class U>
struct has_work<Law, U, std::void_t<decltype(std::declval<const Law&>().work(
                            std::declval<const pair_geometry<U>&>(), std::declval<const fluid<U>&>(),
                            std::declval<const typename U::volume&>(), std::declval<const typename U::length&>()))>>
    : std::is_same<decltype(std::declval<const Law&>().work(
                       std::declval<const pair_geometry<U>&>(), std::declval<const fluid<U>&>(),
                       std::declval<const typename U::volume&>(), std::declval<const typename U::length&>())),
                   typename U::energy> {};

}  // namespace law_contract_detail

// ---- required ------------------------------------------------------------------------

/// Whether C is a rupture criterion whose distance() works in unit policy U.
template <class C, class U>
inline constexpr bool is_rupture_criterion_for_v = law_contract_detail::rupture_criterion_for<C, U>();
/// Whether C is a rupture criterion (checked in raw<double>; the tests check every policy).
template <class C>
inline constexpr bool is_rupture_criterion_v = is_rupture_criterion_for_v<C, raw<double>>;

/// Whether L is a force law whose force() works in unit policy U.
template <class L, class U>
inline constexpr bool is_capillary_law_for_v = law_contract_detail::capillary_law_for<L, U>();
/// Whether L is a force law (checked in raw<double>; the tests check every policy).
template <class L>
inline constexpr bool is_capillary_law_v = is_capillary_law_for_v<L, raw<double>>;

// ---- optional ------------------------------------------------------------------------

/// Whether L has the minimum-gap coefficient `lambda` (CLI --lambda).
template <class L>
inline constexpr bool has_lambda_v = law_contract_detail::has_lambda<L>::value;
/// Whether L has a `wall` member of type laws::wall_reading (CLI --wall-reading).
template <class L>
inline constexpr bool has_wall_reading_v = law_contract_detail::has_wall_reading<L>::value;
/// Whether L declares fluid_factor() / force_given() for policy U (used by bound_law).
template <class L, class U>
inline constexpr bool has_fluid_factor_v = law_contract_detail::has_fluid_factor<L, U>::value;
/// Whether L declares max_gap(g, f, V) for policy U (default raw<double>).
template <class L, class U = raw<double>>
inline constexpr bool has_max_gap_v = law_contract_detail::has_max_gap<L, U>::value;
/// Whether L declares the closed-form work integral work(g, f, V, h_end) for policy U
/// (default raw<double>), returning exactly U::energy.
template <class L, class U = raw<double>>
inline constexpr bool has_work_v = law_contract_detail::has_work<L, U>::value;

}  // namespace capillary
