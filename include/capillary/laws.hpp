// SPDX-License-Identifier: MIT
/// \file
/// \brief Every force law and rupture criterion, and the lists that tests, benchmarks and
///        the CLI iterate over (the analogue of LAMMPS's sub-model table).
///
/// The contract every entry satisfies is laws/law_concept.hpp (checked below); adding a law
/// touches the files listed in docs/adding-a-law.md. The conformance tests then run on it.
#pragma once

#include <capillary/type_list.hpp>
#include <capillary/laws/law_concept.hpp>

#include <capillary/laws/exact_table.hpp>
#include <capillary/laws/lambert.hpp>
#include <capillary/laws/lian_rupture.hpp>
#include <capillary/laws/mikami.hpp>
#include <capillary/laws/mikami_rupture.hpp>
#include <capillary/laws/rabinovich.hpp>
#include <capillary/laws/soulie.hpp>
#include <capillary/laws/toroidal.hpp>
#include <capillary/laws/weigert.hpp>
#include <capillary/laws/willett_analytic.hpp>
#include <capillary/laws/willett_numeric.hpp>
#include <capillary/laws/willett_rupture.hpp>

namespace capillary {

/// Every capillary force law.
using all_laws = type_list<laws::toroidal, laws::willett_numeric, laws::willett_analytic,
                           laws::rabinovich, laws::lambert, laws::weigert, laws::soulie, laws::mikami,
                           laws::exact_table>;

/// Every rupture criterion.
using all_rupture_criteria =
    type_list<laws::lian_rupture, laws::willett_rupture, laws::mikami_rupture, laws::exact_rupture>;

namespace law_contract_detail {
template <class... Ls>
constexpr bool all_are_laws(type_list<Ls...>) { return (is_capillary_law_v<Ls> && ...); }
template <class... Cs>
constexpr bool all_are_criteria(type_list<Cs...>) { return (is_rupture_criterion_v<Cs> && ...); }
template <class C, class... Cs>
constexpr bool listed(type_list<Cs...>) { return (std::is_same_v<C, Cs> || ...); }
template <class... Ls>
constexpr bool defaults_listed(type_list<Ls...>) {
  return (listed<typename Ls::default_rupture>(all_rupture_criteria{}) && ...);
}
}  // namespace law_contract_detail

static_assert(law_contract_detail::all_are_laws(all_laws{}), "an entry of all_laws breaks laws/law_concept.hpp");
static_assert(law_contract_detail::all_are_criteria(all_rupture_criteria{}),
              "an entry of all_rupture_criteria breaks laws/law_concept.hpp");
static_assert(law_contract_detail::defaults_listed(all_laws{}),
              "every law's default_rupture must be an entry of all_rupture_criteria");

}  // namespace capillary
