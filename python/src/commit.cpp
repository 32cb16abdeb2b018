// SPDX-License-Identifier: MIT
/// \file
/// \brief The commit the module was built from (the header cmake/write_commit.cmake rewrites
///        when the commit changes), in a file of its own so that a new commit recompiles only
///        this one (it includes no pybind11 header: a fraction of a second).
#include "capillary_commit.hpp"

namespace capillary_py {
const char* build_commit();  // declared in arguments.hpp
const char* build_commit() { return CAPILLARY_COMMIT; }
}  // namespace capillary_py
