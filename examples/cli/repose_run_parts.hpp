// SPDX-License-Identifier: MIT
/// \file
/// \brief The laws of `all_laws` in parts for repose_run: declarations. Law number i is
///        compiled in repose_run_part<i % repose_run_parts>.cpp (definitions in
///        repose_run_impl.hpp), so that the build spreads the instantiations over the cores.
#pragma once

#include "repose_run.hpp"

#include <algorithm>
#include <cstddef>
#include <iosfwd>
#include <memory>
#include <string>
#include <string_view>

namespace capillary_cli {

/// How many files the laws are spread over (CMake compiles repose_run_part0.cpp to
/// part<N-1>.cpp): 3, or 1 in a build restricted by CAPILLARY_REPOSE_LAWS (the listed laws
/// in part 0; the other parts, empty, would still parse the DEM's headers).
#if defined(CAPILLARY_REPOSE_RUN_PARTS)
inline constexpr std::size_t repose_run_parts = CAPILLARY_REPOSE_RUN_PARTS;
#else
inline constexpr std::size_t repose_run_parts = 3;
#endif

/// The laws whose hollow-cylinder run this build compiles, comma-separated (CMake's
/// CAPILLARY_REPOSE_LAWS; empty: every law of all_laws). A build that runs no `repose` with
/// most laws (the sanitizer build of scripts/test.sh) leaves their instantiations out.
#if defined(CAPILLARY_REPOSE_LAWS)
inline constexpr std::string_view repose_laws = CAPILLARY_REPOSE_LAWS;
#else
inline constexpr std::string_view repose_laws = "";
#endif

/// Whether the run of the law called `name` is compiled into this build.
constexpr bool repose_law_compiled(std::string_view name) {
  if (repose_laws.empty()) return true;
  for (std::size_t from = 0; from <= repose_laws.size();) {
    const std::size_t comma = std::min(repose_laws.find(',', from), repose_laws.size());
    if (repose_laws.substr(from, comma - from) == name) return true;
    from = comma + 1;
  }
  return false;
}

/// A new run of `law` if it is in part `Part`, else nullptr.
template <std::size_t Part>
std::unique_ptr<repose_run> make_repose_run_in_part(const std::string& law, const law_options& options,
                                                    const scenario::cylinder_test& card);

/// The run saved in `checkpoint` if its law `law` is in part `Part`, else nullptr.
template <std::size_t Part>
std::unique_ptr<repose_run> load_repose_run_in_part(const std::string& law, std::istream& checkpoint);

}  // namespace capillary_cli
