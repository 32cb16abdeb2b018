// SPDX-License-Identifier: MIT
/// \file
/// \brief The laws of `all_laws` in parts for repose_run: declarations. Law number i is
///        compiled in repose_run_part<i % repose_run_parts>.cpp (definitions in
///        repose_run_impl.hpp), so that the build spreads the instantiations over the cores.
#pragma once

#include "repose_run.hpp"

#include <cstddef>
#include <iosfwd>
#include <memory>
#include <string>

namespace capillary_cli {

inline constexpr std::size_t repose_run_parts = 3;

/// A new run of `law` if it is in part `Part`, else nullptr.
template <std::size_t Part>
std::unique_ptr<repose_run> make_repose_run_in_part(const std::string& law, const law_options& options,
                                                    const scenario::cylinder_test& card);

/// The run saved in `checkpoint` if its law `law` is in part `Part`, else nullptr.
template <std::size_t Part>
std::unique_ptr<repose_run> load_repose_run_in_part(const std::string& law, std::istream& checkpoint);

}  // namespace capillary_cli
