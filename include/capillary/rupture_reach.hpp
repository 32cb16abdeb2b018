// SPDX-License-Identifier: MIT
/// \file
/// \brief The longest rupture distance in a packing: what a neighbour list (or a host engine's
///        cutoff) must reach beyond r_i + r_j so that no bridge leaves it before it ruptures.
///
/// A rupture criterion grows with the bridge volume, so the longest bridge holds the most
/// liquid. Over the pair radius it may rise or fall: Lian et al.'s (1 + theta/2) V^(1/3) does
/// not depend on it, Willett et al.'s Eq. 15, S_c = (1 + theta/2)(V^(1/3) + 0.1 V^(2/3) / R),
/// falls with R. For a criterion monotone in the pair radius the longest is at one end of the
/// range, so it is taken at the smallest pair, the largest pair and the mixed one.
#pragma once

#include <capillary/config.hpp>
#include <capillary/geometry.hpp>

#include <algorithm>
#include <initializer_list>

namespace capillary {

/// The largest of `distance(g)` over touching sphere pairs g with radii in [r_min, r_max];
/// `distance` is the criterion evaluated with the most liquid a bridge can hold (a scalar
/// policy U: the result is compared).
template <class U, class Distance>
typename U::length longest_rupture_distance(const Distance& distance, const typename U::length& r_min,
                                            const typename U::length& r_max) {
  const typename U::length zero = r_min - r_min;
  typename U::length reach = zero;
  for (const pair_geometry<U>& g : {pair_geometry<U>::spheres(r_min, r_min, zero), pair_geometry<U>::spheres(r_min, r_max, zero),
                                    pair_geometry<U>::spheres(r_max, r_max, zero)})
    reach = std::max(reach, typename U::length(distance(g)));
  return reach;
}

}  // namespace capillary
