// SPDX-License-Identifier: MIT
/// \file
/// \brief Every force law and rupture criterion, and the lists that tests, benchmarks and
///        the CLI iterate over (the analogue of LAMMPS's sub-model table).
///
/// Adding a law: its header in laws/, one `#include` and one entry in `all_laws` here,
/// a test file in tests/laws/, a page in docs/laws/. The conformance tests then run on it.
#pragma once

#include <capillary/type_list.hpp>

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

}  // namespace capillary
