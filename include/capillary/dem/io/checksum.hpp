// SPDX-License-Identifier: MIT
/// \file
/// \brief A 64-bit checksum of a byte string (XXH64, seed 0), for binary files that must refuse
///        corruption (the hollow-cylinder checkpoint).
///
/// XXH64 from Debian's libxxhash-dev, compiled inline (XXH_INLINE_ALL: header-only, nothing to
/// link; every symbol gets a private prefix, so it cannot clash with a host's own xxHash).
/// Why a hash and not CRC-32: any change of the covered bytes (a flip, an overwrite, a
/// truncation) goes undetected with probability about 2^-64 instead of 2^-32, at a few GB/s;
/// XXH64's output is frozen by its specification, so a file written by one build is checked by
/// any other (and by Python's `xxhash.xxh64(data).intdigest()`).
#pragma once

#include <capillary/require_cxx17.hpp>

#include <cstddef>
#include <cstdint>
#include <string_view>

#ifndef XXH_INLINE_ALL
#define XXH_INLINE_ALL
#define CAPILLARY_DEFINED_XXH_INLINE_ALL
#endif
#include <xxhash.h>
#ifdef CAPILLARY_DEFINED_XXH_INLINE_ALL
#undef XXH_INLINE_ALL
#undef CAPILLARY_DEFINED_XXH_INLINE_ALL
#endif

namespace capillary::dem::io {

/// XXH64 of `bytes` with seed 0.
inline std::uint64_t checksum64(std::string_view bytes) noexcept {
  return static_cast<std::uint64_t>(XXH64(bytes.data(), bytes.size(), 0));
}

}  // namespace capillary::dem::io
