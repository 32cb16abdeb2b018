// SPDX-License-Identifier: MIT
/// \file
/// \brief Lanes for the DEM's per-pair kernels: a scalar (one lane) or, for double on x86-64,
///        two doubles in an SSE2 register or four in an AVX register, with the operations the
///        contact kernel needs.
///
/// Every operation is the IEEE operation of one lane (add, subtract, multiply, divide, square
/// root: correctly rounded; negation: the sign bit), so a kernel written once over a lane type
/// gives, lane by lane, the bits of its scalar instantiation. There is no fused multiply-add
/// here; a build that lets the compiler contract (-march with FMA) may contract the scalar and
/// the packed code differently, which is why the force pass evaluates every pair through the
/// same packed kernel (pair_batch.hpp). Branches of the scalar code become select(): both sides
/// are computed and one is kept per lane; a discarded lane may hold an infinity or a NaN, which
/// raises no trap (the project never enables floating-point exceptions).
#pragma once

#include <capillary/require_cxx17.hpp>

#include <capillary/dem/vec3.hpp>
#include <capillary/math.hpp>

#include <cmath>
#include <cstddef>
#include <type_traits>

#if defined(__SSE2__) || defined(_M_X64)
#  include <emmintrin.h>
#  define CAPILLARY_DEM_LANES_SSE2 1
#else
#  define CAPILLARY_DEM_LANES_SSE2 0
#endif

namespace capillary::dem {

/// A lane type's traits: the scalar of one lane, the number of lanes, the mask type.
/// A scalar is its own lane type (one lane, mask bool).
template <class P>
struct lane_traits {
  using scalar = P;
  using mask = bool;
  static constexpr std::size_t size = 1;
  static P load(const P* p) noexcept { return *p; }
  static void store(P* p, P x) noexcept { *p = x; }
  static bool lane(bool m, std::size_t) noexcept { return m; }
  /// The lanes f(0), f(1), ... (a gather).
  template <class F>
  static P make(F f) noexcept {
    return f(std::size_t(0));
  }
  /// The lanes base[off[0]], base[off[1]], ...
  static P gather(const P* base, const std::size_t* off) noexcept { return base[off[0]]; }
};

template <class P> using lane_mask_t = typename lane_traits<P>::mask;

/// One lane: select(m, a, b) is a where m, else b; the square root.
template <class S, class = std::enable_if_t<std::is_floating_point_v<S>>>
inline S select(bool m, S a, S b) noexcept {
  return m ? a : b;
}
template <class S, class = std::enable_if_t<std::is_floating_point_v<S>>>
inline S lane_sqrt(S x) noexcept {
  return std::sqrt(x);
}
/// Lane-wise select of a vector.
template <class P, class M>
inline v3<P> select(const M& m, const v3<P>& a, const v3<P>& b) noexcept {
  return {select(m, a.x, b.x), select(m, a.y, b.y), select(m, a.z, b.z)};
}

#if CAPILLARY_DEM_LANES_SSE2
/// Mask of two double lanes (all ones or all zeros per lane, as SSE2's comparisons give).
struct f64x2_mask {
  __m128d m;
};
inline f64x2_mask operator&(f64x2_mask a, f64x2_mask b) noexcept { return {_mm_and_pd(a.m, b.m)}; }
inline f64x2_mask operator|(f64x2_mask a, f64x2_mask b) noexcept { return {_mm_or_pd(a.m, b.m)}; }

/// Two double lanes in one SSE2 register.
struct f64x2 {
  __m128d v;
  f64x2() noexcept : v(_mm_setzero_pd()) {}
  f64x2(__m128d x) noexcept : v(x) {}
  /// Both lanes x (implicit, so that a coefficient of the model multiplies a lane as in the scalar code).
  f64x2(double x) noexcept : v(_mm_set1_pd(x)) {}
  /// Lanes a (0) and b (1).
  f64x2(double a, double b) noexcept : v(_mm_set_pd(b, a)) {}
};
inline f64x2 operator+(f64x2 a, f64x2 b) noexcept { return {_mm_add_pd(a.v, b.v)}; }
inline f64x2 operator-(f64x2 a, f64x2 b) noexcept { return {_mm_sub_pd(a.v, b.v)}; }
inline f64x2 operator*(f64x2 a, f64x2 b) noexcept { return {_mm_mul_pd(a.v, b.v)}; }
inline f64x2 operator/(f64x2 a, f64x2 b) noexcept { return {_mm_div_pd(a.v, b.v)}; }
inline f64x2 operator-(f64x2 a) noexcept { return {_mm_xor_pd(a.v, _mm_set1_pd(-0.0))}; }
inline f64x2& operator+=(f64x2& a, f64x2 b) noexcept { return a = a + b; }
inline f64x2& operator-=(f64x2& a, f64x2 b) noexcept { return a = a - b; }
// ordered comparisons: false for a NaN lane, as the scalar operators
inline f64x2_mask operator<(f64x2 a, f64x2 b) noexcept { return {_mm_cmplt_pd(a.v, b.v)}; }
inline f64x2_mask operator>(f64x2 a, f64x2 b) noexcept { return {_mm_cmpgt_pd(a.v, b.v)}; }
inline f64x2_mask operator==(f64x2 a, f64x2 b) noexcept { return {_mm_cmpeq_pd(a.v, b.v)}; }
inline f64x2 select(f64x2_mask m, f64x2 a, f64x2 b) noexcept {
  return {_mm_or_pd(_mm_and_pd(m.m, a.v), _mm_andnot_pd(m.m, b.v))};
}
inline f64x2 lane_sqrt(f64x2 x) noexcept { return {_mm_sqrt_pd(x.v)}; }

template <>
struct lane_traits<f64x2> {
  using scalar = double;
  using mask = f64x2_mask;
  static constexpr std::size_t size = 2;
  static f64x2 load(const double* p) noexcept { return {_mm_loadu_pd(p)}; }
  static void store(double* p, f64x2 x) noexcept { _mm_storeu_pd(p, x.v); }
  /// Lane k of a mask (sign bit of the lane: set where all bits are).
  static bool lane(f64x2_mask m, std::size_t k) noexcept { return ((_mm_movemask_pd(m.m) >> k) & 1) != 0; }
  template <class F>
  static f64x2 make(F f) noexcept {
    return f64x2(f(std::size_t(0)), f(std::size_t(1)));
  }
  static f64x2 gather(const double* base, const std::size_t* off) noexcept { return f64x2(base[off[0]], base[off[1]]); }
};
#endif

#if CAPILLARY_DEM_LANES_SSE2 && defined(__GNUC__)
#  include <immintrin.h>
/// Four double lanes in one AVX register, for code compiled for AVX in a portable build: every
/// function here, and every function that calls them, has the target attribute (or is
/// inlined into one that has: pair_batch.hpp's packed_contacts_avx(), which is `flatten`), and
/// is called only after a check that the CPU has AVX. AVX adds no fused multiply-add.
#  define CAPILLARY_DEM_LANES_AVX 1
#  define CAPILLARY_DEM_AVX_FN __attribute__((target("avx"))) inline
/// A packed kernel's entry point, compiled for AVX with everything it calls inlined (flatten).
/// GCC: noclone too, or its IPA-SRA may clone a template instance that leaves a parameter unused,
/// and the clone is not flattened: it then calls the AVX lane operations out of line.
#  if defined(__clang__)
#    define CAPILLARY_DEM_AVX_KERNEL __attribute__((target("avx"), noinline, flatten)) inline
#  else
#    define CAPILLARY_DEM_AVX_KERNEL __attribute__((target("avx"), noinline, noclone, flatten)) inline
#  endif
struct f64x4_mask {
  __m256d m;
};
CAPILLARY_DEM_AVX_FN f64x4_mask operator&(f64x4_mask a, f64x4_mask b) noexcept { return {_mm256_and_pd(a.m, b.m)}; }
CAPILLARY_DEM_AVX_FN f64x4_mask operator|(f64x4_mask a, f64x4_mask b) noexcept { return {_mm256_or_pd(a.m, b.m)}; }
struct f64x4 {
  __m256d v;
  CAPILLARY_DEM_AVX_FN f64x4() noexcept : v(_mm256_setzero_pd()) {}
  CAPILLARY_DEM_AVX_FN f64x4(__m256d x) noexcept : v(x) {}
  CAPILLARY_DEM_AVX_FN f64x4(double x) noexcept : v(_mm256_set1_pd(x)) {}
};
CAPILLARY_DEM_AVX_FN f64x4 operator+(f64x4 a, f64x4 b) noexcept { return {_mm256_add_pd(a.v, b.v)}; }
CAPILLARY_DEM_AVX_FN f64x4 operator-(f64x4 a, f64x4 b) noexcept { return {_mm256_sub_pd(a.v, b.v)}; }
CAPILLARY_DEM_AVX_FN f64x4 operator*(f64x4 a, f64x4 b) noexcept { return {_mm256_mul_pd(a.v, b.v)}; }
CAPILLARY_DEM_AVX_FN f64x4 operator/(f64x4 a, f64x4 b) noexcept { return {_mm256_div_pd(a.v, b.v)}; }
CAPILLARY_DEM_AVX_FN f64x4 operator-(f64x4 a) noexcept { return {_mm256_xor_pd(a.v, _mm256_set1_pd(-0.0))}; }
CAPILLARY_DEM_AVX_FN f64x4& operator+=(f64x4& a, f64x4 b) noexcept { return a = a + b; }
CAPILLARY_DEM_AVX_FN f64x4& operator-=(f64x4& a, f64x4 b) noexcept { return a = a - b; }
// ordered, quiet comparisons: false for a NaN lane, as the scalar operators
CAPILLARY_DEM_AVX_FN f64x4_mask operator<(f64x4 a, f64x4 b) noexcept { return {_mm256_cmp_pd(a.v, b.v, _CMP_LT_OQ)}; }
CAPILLARY_DEM_AVX_FN f64x4_mask operator>(f64x4 a, f64x4 b) noexcept { return {_mm256_cmp_pd(a.v, b.v, _CMP_GT_OQ)}; }
CAPILLARY_DEM_AVX_FN f64x4_mask operator==(f64x4 a, f64x4 b) noexcept { return {_mm256_cmp_pd(a.v, b.v, _CMP_EQ_OQ)}; }
// bitwise (not blendv: GCC rewrites blendv on a comparison as an integer sign test, which AVX
// without AVX2 has only in 128-bit halves)
CAPILLARY_DEM_AVX_FN f64x4 select(f64x4_mask m, f64x4 a, f64x4 b) noexcept {
  return {_mm256_or_pd(_mm256_and_pd(m.m, a.v), _mm256_andnot_pd(m.m, b.v))};
}
CAPILLARY_DEM_AVX_FN f64x4 lane_sqrt(f64x4 x) noexcept { return {_mm256_sqrt_pd(x.v)}; }

template <>
struct lane_traits<f64x4> {
  using scalar = double;
  using mask = f64x4_mask;
  static constexpr std::size_t size = 4;
  CAPILLARY_DEM_AVX_FN static f64x4 load(const double* p) noexcept { return {_mm256_loadu_pd(p)}; }
  CAPILLARY_DEM_AVX_FN static void store(double* p, f64x4 x) noexcept { _mm256_storeu_pd(p, x.v); }
  CAPILLARY_DEM_AVX_FN static bool lane(f64x4_mask m, std::size_t k) noexcept {
    return ((_mm256_movemask_pd(m.m) >> k) & 1) != 0;
  }
  template <class F>
  CAPILLARY_DEM_AVX_FN static f64x4 make(F f) noexcept {
    return {_mm256_set_pd(f(std::size_t(3)), f(std::size_t(2)), f(std::size_t(1)), f(std::size_t(0)))};
  }
  CAPILLARY_DEM_AVX_FN static f64x4 gather(const double* base, const std::size_t* off) noexcept {
    return {_mm256_set_pd(base[off[3]], base[off[2]], base[off[1]], base[off[0]])};
  }
};

/// Whether this CPU runs AVX code (checked once per process).
inline bool cpu_has_avx() noexcept {
  static const bool yes = __builtin_cpu_supports("avx") != 0;
  return yes;
}
#else
#  define CAPILLARY_DEM_LANES_AVX 0
#endif

/// The lane type the force pass evaluates pairs of scalar S in: two SSE2 lanes for double on
/// x86-64, else S itself.
template <class S>
struct pass_lanes {
  using type = S;
};
#if CAPILLARY_DEM_LANES_SSE2
template <>
struct pass_lanes<double> {
  using type = f64x2;
};
#endif
template <class S> using pass_lanes_t = typename pass_lanes<S>::type;

}  // namespace capillary::dem

/// The lanes as the laws' scalar type (capillary::math): a law whose force_given() uses only
/// + - * /, sqrt and selects (laws::toroidal; the DEM checks the law's `lane_exact`) runs on
/// them with, lane by lane, its scalar bits. The other functions are left out on purpose: a
/// law that needs them does not compile on lanes, rather than rounding differently.
namespace capillary::math {
#if CAPILLARY_DEM_LANES_SSE2
template <>
struct math_traits<dem::f64x2> {
  using element = double;
  using mask = dem::f64x2_mask;
  static dem::f64x2 sqrt(dem::f64x2 x) noexcept { return dem::lane_sqrt(x); }
  static dem::f64x2 select(mask m, dem::f64x2 a, dem::f64x2 b) noexcept { return dem::select(m, a, b); }
  static dem::f64x2 broadcast(double v) noexcept { return dem::f64x2(v); }
};
#endif
#if CAPILLARY_DEM_LANES_AVX
template <>
struct math_traits<dem::f64x4> {
  using element = double;
  using mask = dem::f64x4_mask;
  CAPILLARY_DEM_AVX_FN static dem::f64x4 sqrt(dem::f64x4 x) noexcept { return dem::lane_sqrt(x); }
  CAPILLARY_DEM_AVX_FN static dem::f64x4 select(mask m, dem::f64x4 a, dem::f64x4 b) noexcept {
    return dem::select(m, a, b);
  }
  CAPILLARY_DEM_AVX_FN static dem::f64x4 broadcast(double v) noexcept { return dem::f64x4(v); }
};
#endif
}  // namespace capillary::math
