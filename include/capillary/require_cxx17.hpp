// SPDX-License-Identifier: MIT
/// \file
/// \brief Stops a compilation before C++17 with one clear message instead of a cascade.
///
/// Included first by every header of capillary that includes no other capillary header, so
/// that whatever header a user includes, this check runs before any C++17 code is parsed.
/// `#error` alone does not stop GCC or Clang; the include of a file that does not exist right
/// after it is fatal, so the compiler ends there (its "No such file" line is the only other
/// diagnostic).
#pragma once

#if defined(_MSVC_LANG)
#  define CAPILLARY_CPLUSPLUS _MSVC_LANG
#else
#  define CAPILLARY_CPLUSPLUS __cplusplus
#endif

#if CAPILLARY_CPLUSPLUS < 201703L
#  error "capillary needs C++17 or later: compile with -std=c++17 (with CMake, linking capillary::capillary adds it)"
#  include <capillary/stop_here_because_cxx17_is_required>
#endif
