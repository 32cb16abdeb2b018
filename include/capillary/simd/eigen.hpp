// SPDX-License-Identifier: MIT
/// \file
/// \brief Eigen arrays as SIMD batches: `raw<batch<8>>` evaluates 8 pairs per call.
///
/// The law source is unchanged: `select` becomes `mask.select(a, b)` and the math
/// functions become Eigen's vectorised array functions. CMake component: `capillary::simd`.
#pragma once

#include <capillary/math.hpp>
#include <capillary/units.hpp>

// Eigen's own warnings are silenced here, for Eigen's headers only (diagnostic pragmas act on
// where a warning is located, so everything outside stays checked, including the user's code):
// - GCC 12's AVX-512 intrinsics (-march with AVX-512) leave the result of _mm512_undefined_pd
//   and its kin uninitialized on purpose, and -Wuninitialized / -Wmaybe-uninitialized report it
//   at every Eigen packet function inlined into the caller (GCC bug 105593, fixed in GCC 13).
//   Those warnings are located in the intrinsics headers, which Eigen/Core includes here, inside
//   the region (a translation unit that includes <immintrin.h> before this header gets them).
// - Eigen 3.4's AVX and AVX-512 packet math has unused variables (-Wunused-variable; GCC and
//   clang, with -march=native on AVX2 machines too), and clang's -Wpedantic flags a compound
//   literal in its Half.h (-Wc99-extensions).
// A CMake consumer of capillary::simd sees Eigen as a system include, which hides most of these;
// a build that puts Eigen on -I, or a user's -Werror build, does not.
#if defined(__clang__)
#  pragma clang diagnostic push
#  pragma clang diagnostic ignored "-Wunused-variable"
#  pragma clang diagnostic ignored "-Wc99-extensions"
#elif defined(__GNUC__)
#  pragma GCC diagnostic push
#  pragma GCC diagnostic ignored "-Wunused-variable"
#  pragma GCC diagnostic ignored "-Wuninitialized"
#  pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
#include <Eigen/Core>
#if defined(__clang__)
#  pragma clang diagnostic pop
#elif defined(__GNUC__)
#  pragma GCC diagnostic pop
#endif

#include <cmath>
#include <cstdint>
#include <cstring>
#include <type_traits>

namespace capillary {

/// A fixed-size batch of N lanes (fits registers; no allocation).
template <int N, class E = double>
using batch = Eigen::Array<E, N, 1>;

}  // namespace capillary

namespace capillary::math {

template <class S, int R, int C, int O, int MR, int MC>
struct math_traits<Eigen::Array<S, R, C, O, MR, MC>> {
  using T = Eigen::Array<S, R, C, O, MR, MC>;
  using element = S;
  using mask = Eigen::Array<bool, R, C, O, MR, MC>;
  // Eigen 3.4's packet sqrt under EIGEN_FAST_MATH (its default) is an approximation where it
  // is fast: rsqrt and one Newton step for float on SSE, AVX and AVX-512, rsqrt14 and two steps
  // for double on AVX-512 (not correctly rounded, NaN for +inf, 0 for denormals; docs/
  // performance.md, "An AMD EPYC with AVX-512"). Its double sqrt on SSE2 and AVX is the
  // IEEE instruction. So those lanes go through the IEEE instruction here (exact_sqrt()):
  // std::sqrt's bits, lane by lane, at the instruction's speed.
  static T sqrt(const T& x) {
#if EIGEN_FAST_MATH
#  if defined(EIGEN_VECTORIZE_AVX512)
    constexpr bool approximate = true;
#  else
    constexpr bool approximate = std::is_same_v<S, float>;
#  endif
    if constexpr (approximate && (std::is_same_v<S, float> || std::is_same_v<S, double>)) return exact_sqrt(x);
#endif
    return x.sqrt();
  }
  /// sqrt() of every lane with the widest IEEE square-root instruction there is, the rest (and
  /// a CPU without one) with std::sqrt.
  static T exact_sqrt(const T& x) {
    T out(x.rows(), x.cols());
    const Eigen::Index n = x.size();
    const S* in = x.data();
    S* o = out.data();
    Eigen::Index i = 0;
    if constexpr (std::is_same_v<S, double>) {
#if defined(EIGEN_VECTORIZE_AVX512)
      for (; i + 8 <= n; i += 8) _mm512_storeu_pd(o + i, _mm512_sqrt_pd(_mm512_loadu_pd(in + i)));
#endif
    } else if constexpr (std::is_same_v<S, float>) {
#if defined(EIGEN_VECTORIZE_AVX512)
      for (; i + 16 <= n; i += 16) _mm512_storeu_ps(o + i, _mm512_sqrt_ps(_mm512_loadu_ps(in + i)));
#endif
#if defined(EIGEN_VECTORIZE_AVX)
      for (; i + 8 <= n; i += 8) _mm256_storeu_ps(o + i, _mm256_sqrt_ps(_mm256_loadu_ps(in + i)));
#endif
#if defined(EIGEN_VECTORIZE_SSE)
      for (; i + 4 <= n; i += 4) _mm_storeu_ps(o + i, _mm_sqrt_ps(_mm_loadu_ps(in + i)));
#endif
    }
    for (; i < n; ++i) o[i] = std::sqrt(in[i]);
    return out;
  }
  static T cbrt(const T& x) { return x.unaryExpr([](S v) { return std::cbrt(v); }); }
  // Eigen 3.4 has no packet cos for double: x.cos() is one std::cos call per lane. When
  // every lane holds the same angle (one fluid for all pairs, the usual DEM case) call
  // std::cos once: bit-identical to the lane-wise path (cos is even, so -0 == +0 is safe;
  // a NaN lane is unequal and takes the lane-wise path). No memo across calls: the kernels
  // keep no state (a caller that evaluates one fluid many times binds it once, bound_law.hpp,
  // and pays no cosine at all). bench/ measures both.
  static T cos(const T& x) {
    if constexpr (Eigen::internal::packet_traits<S>::HasCos) {
      return x.cos();  // float: Eigen's packet cos
    } else {
      if (all_lanes_equal(x)) return T::Constant(std::cos(x.coeff(0)));
      return cos_lanes(x);
    }
  }
  // Out of line: N inlined std::cos calls only add to the inlined size of every law.
  EIGEN_DONT_INLINE static T cos_lanes(const T& x) { return x.cos(); }
  static T sin(const T& x) { return x.sin(); }
  /// Every lane == lane 0 (false when lane 0 is NaN); no early exit, so no branches.
  /// With packets: one compare per packet against lane 0 broadcast, the masks and-ed, and the
  /// lanes of the result tested as integers (a mask lane is all ones or all zeros; as a double,
  /// all ones is a NaN, so a floating-point test would break under -ffinite-math-only).
  static bool all_lanes_equal(const T& x) {
    namespace ei = Eigen::internal;
    using P = typename ei::find_best_packet<S, T::SizeAtCompileTime>::type;
    constexpr int ps = ei::unpacket_traits<P>::size;
    using Bits = std::conditional_t<sizeof(S) == 8, std::uint64_t, std::uint32_t>;
    if constexpr (ps > 1 && sizeof(S) == sizeof(Bits) && T::SizeAtCompileTime != Eigen::Dynamic &&
                  T::SizeAtCompileTime % ps == 0) {
      const P x0 = ei::pset1<P>(x.coeff(0));
      P eq = ei::pcmp_eq(ei::ploadu<P>(x.data()), x0);
      for (int i = ps; i < T::SizeAtCompileTime; i += ps)
        eq = ei::pand(eq, ei::pcmp_eq(ei::ploadu<P>(x.data() + i), x0));
      S mask[ps];
      ei::pstoreu(mask, eq);
      Bits all = ~Bits(0);
      for (int j = 0; j < ps; ++j) {
        Bits b;
        std::memcpy(&b, &mask[j], sizeof b);
        all &= b;
      }
      return all == ~Bits(0);
    } else {
      bool same = true;
      for (Eigen::Index i = 1; i < x.size(); ++i) same &= x.coeff(i) == x.coeff(0);
      return same;
    }
  }
  static T tan(const T& x) { return x.tan(); }
  static T acos(const T& x) { return x.acos(); }
  static T asin(const T& x) { return x.asin(); }
  static T atan(const T& x) { return x.atan(); }
  static T log(const T& x) { return x.log(); }
  static T exp(const T& x) { return x.exp(); }
  static T abs(const T& x) { return x.abs(); }
  // A scalar exponent: std::pow per lane, bit-identical to the scalar policies. (With
  // SSE4.1/AVX Eigen 3.4 vectorises x.pow(p) through generic_pow, which bench/ measured
  // slower than N calls of glibc's pow: soulie and mikami batch ran 1.2-1.4x slower than
  // scalar double in the -mavx2 build.) An array exponent keeps Eigen's pow.
  template <class P>
  static T pow(const T& x, const P& p) {
    if constexpr (std::is_arithmetic_v<P>)
      return x.unaryExpr([p](S v) { return S(std::pow(v, S(p))); });
    else
      return x.pow(p);
  }
  template <class M>
  static T select(const M& m, const T& a, const T& b) { return m.select(a, b); }
  /// A mask that is one comparison of two arrays (`x < y`, `x > y`, `x <= y`, `x >= y`,
  /// `x == y`; also what math::max/min pass): one packet compare and blend per packet.
  /// Eigen 3.4's `mask.select(a, b)` is evaluated lane by lane; results are identical.
  template <Eigen::internal::ComparisonName Cmp, class L, class Rt>
  static T select(const Eigen::CwiseBinaryOp<Eigen::internal::scalar_cmp_op<S, S, Cmp>, L, Rt>& m,
                  const T& a, const T& b) {
    namespace ei = Eigen::internal;
    using P = typename ei::find_best_packet<S, T::SizeAtCompileTime>::type;
    constexpr int ps = ei::unpacket_traits<P>::size;
    constexpr bool packet_cmp = Cmp == ei::cmp_LT || Cmp == ei::cmp_LE || Cmp == ei::cmp_GT ||
                                Cmp == ei::cmp_GE || Cmp == ei::cmp_EQ;
    constexpr bool packet_args =
        (int(ei::evaluator<std::remove_const_t<L>>::Flags) & Eigen::PacketAccessBit) &&
        (int(ei::evaluator<std::remove_const_t<Rt>>::Flags) & Eigen::PacketAccessBit);
    if constexpr (packet_cmp && packet_args && ps > 1 && T::SizeAtCompileTime != Eigen::Dynamic &&
                  T::SizeAtCompileTime % ps == 0) {
      const ei::evaluator<std::remove_const_t<L>> ex(m.lhs());
      const ei::evaluator<std::remove_const_t<Rt>> ey(m.rhs());
      T out;
      for (int i = 0; i < T::SizeAtCompileTime; i += ps) {
        const P px = ex.template packet<Eigen::Unaligned, P>(i);
        const P py = ey.template packet<Eigen::Unaligned, P>(i);
        P mask;
        if constexpr (Cmp == ei::cmp_LT) mask = ei::pcmp_lt(px, py);
        else if constexpr (Cmp == ei::cmp_LE) mask = ei::pcmp_le(px, py);
        else if constexpr (Cmp == ei::cmp_GT) mask = ei::pcmp_lt(py, px);
        else if constexpr (Cmp == ei::cmp_GE) mask = ei::pcmp_le(py, px);
        else mask = ei::pcmp_eq(px, py);
        ei::pstoreu(out.data() + i,
                    ei::pselect(mask, ei::ploadu<P>(a.data() + i), ei::ploadu<P>(b.data() + i)));
      }
      return out;
    } else {
      return m.select(a, b);
    }
  }
  static T broadcast(const S& v) { return T::Constant(v); }
};

}  // namespace capillary::math
