// SPDX-License-Identifier: MIT
/// \file
/// \brief Per-scalar constants (Sophus/manif style); specialise for other element types.
#pragma once

#include <capillary/require_cxx17.hpp>

#include <limits>

namespace capillary {

template <class E>
struct constants {
  static constexpr E pi = E(3.141592653589793238462643383279502884L);
  static constexpr E eps = std::numeric_limits<E>::epsilon();
  /// Degrees to radians.
  static constexpr E deg = pi / E(180);
};

}  // namespace capillary
