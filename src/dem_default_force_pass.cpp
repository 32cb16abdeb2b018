// SPDX-License-Identifier: MIT
/// \file
/// \brief The default engine's force pass (system<double>: toroidal law, Lian rupture) compiled
///        once for the project's executables that step it (the CLI, the repose library, the DEM
///        tests), which see it declared `extern template` (CAPILLARY_DEM_DEFAULT_FORCE_PASS_COMPILED,
///        set by the capillary_dem_default target). The library stays header-only for its users:
///        without the macro every translation unit instantiates the pass itself.
#include <capillary/dem/system.hpp>

namespace capillary::dem {

template void force_pass(const default_force_pass_data&, std::ptrdiff_t, std::ptrdiff_t, std::ptrdiff_t,
                         std::ptrdiff_t, busy_clock&) noexcept;

}  // namespace capillary::dem
