// SPDX-License-Identifier: MIT
/// \file
/// \brief Part 2 of the laws for repose_run: law number i of all_laws is compiled in part
///        i % repose_run_parts (repose_run_parts.hpp).
#include "repose_run_impl.hpp"

namespace capillary_cli {

template std::unique_ptr<repose_run> make_repose_run_in_part<2>(const std::string&, const law_options&,
                                                                  const scenario::cylinder_test&);
template std::unique_ptr<repose_run> load_repose_run_in_part<2>(const std::string&, std::istream&);

}  // namespace capillary_cli
