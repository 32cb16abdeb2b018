// SPDX-License-Identifier: MIT
/// \file
/// \brief Function-attribute and assertion macros (overridable, no global state).
#pragma once

#include <capillary/require_cxx17.hpp>

#include <cassert>

/// Attribute for every kernel: inline, host/device under CUDA/HIP.
#if !defined(CAPILLARY_FN)
#  if defined(__CUDACC__) || defined(__HIPCC__)
#    define CAPILLARY_FN __host__ __device__ inline
#  else
#    define CAPILLARY_FN inline
#  endif
#endif

/// Precondition check inside kernels; compiles out under NDEBUG, user may override.
#if !defined(CAPILLARY_ASSERT)
#  define CAPILLARY_ASSERT(cond) assert(cond)
#endif
