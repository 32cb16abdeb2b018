// SPDX-License-Identifier: MIT
/// \file
/// \brief Library version; the single source CMake parses.
#pragma once

#include <capillary/require_cxx17.hpp>

#define CAPILLARY_VERSION_MAJOR 0
#define CAPILLARY_VERSION_MINOR 1
#define CAPILLARY_VERSION_PATCH 0
#define CAPILLARY_VERSION_STRING "0.1.0"
