// SPDX-License-Identifier: MIT
/// \file
/// \brief A minimal compile-time list of types, and a for-each over it.
#pragma once

#include <capillary/require_cxx17.hpp>

#include <cstddef>
#include <utility>

namespace capillary {

template <class... Ts>
struct type_list {
  static constexpr std::size_t size = sizeof...(Ts);
};

/// Calls `f(T{})` for every T of the list, in order.
template <class... Ts, class F>
constexpr void for_each_type(type_list<Ts...>, F&& f) {
  (f(Ts{}), ...);
}

}  // namespace capillary
