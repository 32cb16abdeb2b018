// SPDX-License-Identifier: MIT
/// \file
/// \brief Lambert et al. (2008): Rabinovich's pressure term alone, i.e. the toroidal law
///        without a minimum gap. Registered as an alias of laws::toroidal with lambda = 0.
///
/// Reference: [Lambert2008] P. Lambert, A. Chau, A. Delchambre, S. Regnier, "Comparison
///            between two capillary forces models", Langmuir 24 (2008) 3157. Eq. 65 (as cited
///            by Yade's ViscoelasticCapillarPM, taken over from [Rabinovich2005] Eq. 20):
///              F = 2 pi R gamma cos(theta) / (1 + H/(2d)),  d = (H/2)(-1 + sqrt(1 + 2V/(pi R H^2)))
///            Since H/(2d) = 1/(sqrt(1 + 2V/(pi R H^2)) - 1), this is algebraically the paper's
///            Eq. 3 (laws::toroidal) with no Eq. 4 minimum gap. It is therefore not a new kernel:
///            `lambert` derives from `toroidal`, sets lambda = 0 and the harmonic wall reading,
///            and only renames/cites. (Changing `lambda` on a lambert object turns it back into
///            the paper's toroidal law; that is deliberate, the two are one formula.)
/// Geometry:  H is the FULL surface-to-surface gap; R = 2 r1 r2 / (r1 + r2); flat wall: the
///            r2 -> inf limit R = 2 r1 (toroidal's `harmonic` reading). Overlap is contact.
/// Validity:  pendular bridges, V/R^3 <= ~0.1, 0 <= theta < 90 deg.
/// Rupture:   not part of the law; laws/lian_rupture.hpp by default.
/// Sign:      returns the attractive force magnitude (>= 0), as if the bridge exists.
#pragma once

#include <capillary/laws/toroidal.hpp>

namespace capillary::laws {

/// Lambert et al. 2008, Eq. 65 == toroidal{lambda = 0, wall_reading::harmonic}.
struct lambert : toroidal {
  static constexpr const char* name = "lambert";
  static constexpr const char* citation_key = "Lambert2008";
  static constexpr const char* citation =
      "P. Lambert, A. Chau, A. Delchambre, S. Regnier, Langmuir 24 (2008) 3157, Eq. 65 "
      "(= Rabinovich et al. 2005 without the contact-line term = paper Eq. 3 with lambda = 0)";
  static constexpr const char* validity = "pendular bridges, V/R^3 <= ~0.1, 0 <= theta < 90 deg";
  using default_rupture = lian_rupture;

  constexpr lambert() noexcept : toroidal{0.0, wall_reading::harmonic} {}
};

}  // namespace capillary::laws
