// SPDX-License-Identifier: MIT
/// \file
/// \brief How a law's particle-wall branch is read: the paper prints the wall prefactor
///        4 pi R gamma cos(theta) but defines R as the harmonic mean of the two radii; see
///        docs/laws/toroidal.md. A law with a member `wall` of this type offers both readings.
#pragma once

#include <capillary/require_cxx17.hpp>

namespace capillary::laws {

/// The two readings of the paper's particle-wall formula (Eq. 3 with a flat wall).
enum class wall_reading {
  harmonic,  ///< R = 2 r1 throughout: the harmonic mean with r2 -> inf (default)
  printed,   ///< prefactor 4 pi r1 gamma cos(theta), but R = r1 inside the root and Eq. 4
};

}  // namespace capillary::laws
