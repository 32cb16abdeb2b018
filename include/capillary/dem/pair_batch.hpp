// SPDX-License-Identifier: MIT
/// \file
/// \brief The packed part of the force pass's pair evaluation: centre distance, unit normal,
///        surface gap and the rrlinear contact of a list of pairs, for double four pairs per
///        AVX register on a CPU with AVX, else two per SSE2 register (lanes.hpp), written to a
///        per-thread scratch; finish_pair() (interactions.hpp) then does the rest of each pair
///        (its record, its liquid bridge) in the pass's canonical order.
///
/// Every lane computes the contact, also for a pair that turns out not to touch (gap >= 0: a
/// bridged pair apart, whose contact finish_pair() ignores), so the packs need no branch. Each
/// lane does pair_force()'s operations in its order, so the results are its bits; the tests
/// (tests/dem/pair_batch.test.cpp) compare the two on random pairs.
#pragma once

#include <capillary/geometry.hpp>
#include <capillary/units.hpp>
#include <capillary/dem/contact.hpp>
#include <capillary/dem/interactions.hpp>
#include <capillary/dem/lanes.hpp>
#include <capillary/dem/pair_state.hpp>
#include <capillary/dem/vec3.hpp>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <type_traits>
#include <vector>

#if !defined(CAPILLARY_DEM_NOINLINE)
#  if defined(__GNUC__)
#    define CAPILLARY_DEM_NOINLINE __attribute__((noinline))
#  else
#    define CAPILLARY_DEM_NOINLINE
#  endif
#endif

namespace capillary::dem {

/// Per thread: the packed evaluation's results, one entry per evaluated pair, as arrays
/// (structure of arrays, so that a pack is one store per quantity).
template <class S>
struct pair_batch_scratch {
  /// fb: the bridge force magnitude (packed_bridge.hpp), where the pass evaluates it in packs
  enum field : int { nx, ny, nz, gap, f2x, f2y, f2z, t1x, t1y, t1z, t2x, t2y, t2z, fsx, fsy, fsz, mrx, mry, mrz, fb, count };
  std::vector<S> buf;
  std::vector<unsigned char> slip;  ///< pair_state::slip of a touching pair
  std::size_t cap = 0;

  /// Room for n pairs (and a last pack's padding, up to 4 lanes).
  void ensure(std::size_t n) {
    n += 4;
    if (cap >= n) return;
    cap = n;
    buf.assign(std::size_t(count) * cap, S(0));
    slip.assign(cap, 0);
  }
  S* operator[](field f) noexcept { return buf.data() + std::size_t(f) * cap; }
  const S* operator[](field f) const noexcept { return buf.data() + std::size_t(f) * cap; }
};

/// The scratch's results as plain pointers, taken once per pass: a byte store (a pair record's
/// flags) may alias a vector's members, so reading through the vectors would reload them.
template <class S>
struct pair_batch_results {
  using field = typename pair_batch_scratch<S>::field;
  const S* f[field::count];
  const unsigned char* slip;
  bool bridge_force;  ///< field fb holds the pairs' bridge forces (packed_pairs(), packed_bridge.hpp)

  explicit pair_batch_results(const pair_batch_scratch<S>& b, bool bridge_forces = false) noexcept
      : slip(b.slip.data()), bridge_force(bridge_forces) {
    for (int k = 0; k < field::count; ++k) f[k] = b[field(k)];
  }
  /// Pair k's normal, gap and contact, as finish_pair() reads them.
  pair_geometry_contact<S> at(std::size_t k) const noexcept {
    pair_geometry_contact<S> g;
    g.nrm = {f[field::nx][k], f[field::ny][k], f[field::nz][k]};
    g.gap = f[field::gap][k];
    g.f2 = {f[field::f2x][k], f[field::f2y][k], f[field::f2z][k]};
    g.t1 = {f[field::t1x][k], f[field::t1y][k], f[field::t1z][k]};
    g.t2 = {f[field::t2x][k], f[field::t2y][k], f[field::t2z][k]};
    g.c.fs = {f[field::fsx][k], f[field::fsy][k], f[field::fsz][k]};
    g.c.mr = {f[field::mrx][k], f[field::mry][k], f[field::mrz][k]};
    g.slip = slip[k];
    g.bridge_force = bridge_force;
    g.fb = bridge_force ? f[field::fb][k] : S(0);
    return g;
  }
};

/// The pairs a force pass evaluates, as lists: entry c is pair cand[c] of particles cand_i[c]
/// and partner[cand[c]], centre separation cand_d[c].
template <class S>
struct pair_candidates {
  const std::uint32_t* cand;
  const std::uint32_t* cand_i;
  const separation<S>* cand_d;
};

/// No bridge force in the packs (packed_contacts()' default).
struct no_packed_bridge {};
/// The bridge force law a pack also evaluates (packed_bridge.hpp decides when): a lane_exact
/// law and its fluid factor (bound_law::fluid_factor()).
template <class Law, class S>
struct packed_bridge_law {
  const Law& law;
  S factor;
};

/// Normal, gap and contact (pair_force()'s, for gap < 0; the record itself is not written) of
/// the n pairs ev[0..n-1] of the candidate lists c, into out[0..n-1], in packs of lane type P;
/// with a packed_bridge_law b, also the force magnitude of each pair's Eq. 5 bridge (volume
/// V_i/N_i + V_j/N_j at the pair's gap, as pair_liquid()) into field fb. The last pack is
/// filled up with copies of the last pair.
template <class P, class S, class B = no_packed_bridge>
CAPILLARY_DEM_INLINE void packed_contacts_in(const particle_view<S>& pv, const contact_coeffs<S>& cc,
                                             const pair_state<S>* hs, const contact_pair_base<S>* pcs,
                                             const std::uint32_t* partner, const pair_candidates<S>& c,
                                             const std::uint32_t* ev, std::size_t n,
                                             pair_batch_scratch<S>& out, const B& bridge = B{}) noexcept {
  using T = lane_traits<P>;
  using F = typename pair_batch_scratch<S>::field;
  constexpr std::size_t L = T::size;
  constexpr std::size_t hs_stride = sizeof(pair_state<S>) / sizeof(S), pc_stride = sizeof(contact_pair_base<S>) / sizeof(S),
                        d_stride = sizeof(separation<S>) / sizeof(S);
  static_assert(sizeof(pair_state<S>) % sizeof(S) == 0 && sizeof(contact_pair_base<S>) % sizeof(S) == 0 &&
                    sizeof(separation<S>) % sizeof(S) == 0 && sizeof(contact_history<S>) == 6 * sizeof(S) &&
                    sizeof(contact_pair_base<S>) == 3 * sizeof(S) && sizeof(separation<S>) == 4 * sizeof(S),
                "records read as arrays of S: pair_state starts with its contact_history (fs, mr)");
  // the outputs' arrays, once (a packed store may alias anything, so the compiler would reload them)
  S* o[F::count];
  for (int f = 0; f < F::count; ++f) o[f] = out[F(f)];
  unsigned char* slip = out.slip.data();
  const S* hist = reinterpret_cast<const S*>(hs);
  const S* base = reinterpret_cast<const S*>(pcs);
  const S* sep = reinterpret_cast<const S*>(c.cand_d);
  for (std::size_t k0 = 0; k0 < n; k0 += L) {
    // lane l: pair p of particles i and j, its record at oh (in S), its constants at ob, its separation at od
    std::size_t i[L], j[L], oh[L], ob[L], od[L];
    for (std::size_t l = 0; l < L; ++l) {
      const std::uint32_t e = ev[k0 + l < n ? k0 + l : n - 1], p = c.cand[e];
      i[l] = c.cand_i[e];
      j[l] = partner[p];
      oh[l] = std::size_t(p) * hs_stride;
      ob[l] = std::size_t(p) * pc_stride;
      od[l] = std::size_t(e) * d_stride;
    }
    const v3<P> d{T::gather(sep + 0, od), T::gather(sep + 1, od), T::gather(sep + 2, od)};
    const P d2 = T::gather(sep + 3, od);
    const P ri = T::gather(pv.r, i), rj = T::gather(pv.r, j);
    // pair_force(): unit normal and surface gap
    const P rsum = ri + rj;
    const P dist = lane_sqrt(d2);
    const v3<P> nrm = (P(S(1)) / dist) * d;
    const P gap = dist - rsum;
    const v3<P> vi{T::gather(pv.v[0], i), T::gather(pv.v[1], i), T::gather(pv.v[2], i)};
    const v3<P> wi{T::gather(pv.w[0], i), T::gather(pv.w[1], i), T::gather(pv.w[2], i)};
    const v3<P> vj{T::gather(pv.v[0], j), T::gather(pv.v[1], j), T::gather(pv.v[2], j)};
    const v3<P> wj{T::gather(pv.w[0], j), T::gather(pv.w[1], j), T::gather(pv.w[2], j)};
    // pair_state: c.fs (x, y, z), c.mr (x, y, z) first; contact_pair_base: kn, sq, rbar
    contact_history<P> hc;
    hc.fs = {T::gather(hist + 0, oh), T::gather(hist + 1, oh), T::gather(hist + 2, oh)};
    hc.mr = {T::gather(hist + 3, oh), T::gather(hist + 4, oh), T::gather(hist + 5, oh)};
    const contact_pair_base<P> pc{T::gather(base + 0, ob), T::gather(base + 1, ob), T::gather(base + 2, ob)};
    const pair_contact<P> r = touching_pair(cc, pc, nrm, gap, ri, rj, vi, wi, vj, wj, hc);
    T::store(o[F::nx] + k0, nrm.x); T::store(o[F::ny] + k0, nrm.y); T::store(o[F::nz] + k0, nrm.z);
    T::store(o[F::gap] + k0, gap);
    T::store(o[F::f2x] + k0, r.f2.x); T::store(o[F::f2y] + k0, r.f2.y); T::store(o[F::f2z] + k0, r.f2.z);
    T::store(o[F::t1x] + k0, r.t1.x); T::store(o[F::t1y] + k0, r.t1.y); T::store(o[F::t1z] + k0, r.t1.z);
    T::store(o[F::t2x] + k0, r.t2.x); T::store(o[F::t2y] + k0, r.t2.y); T::store(o[F::t2z] + k0, r.t2.z);
    T::store(o[F::fsx] + k0, hc.fs.x); T::store(o[F::fsy] + k0, hc.fs.y); T::store(o[F::fsz] + k0, hc.fs.z);
    T::store(o[F::mrx] + k0, hc.mr.x); T::store(o[F::mry] + k0, hc.mr.y); T::store(o[F::mrz] + k0, hc.mr.z);
    for (std::size_t l = 0; l < L; ++l)
      slip[k0 + l] = (unsigned char)((T::lane(r.slip, l) ? 1 : 0) | (T::lane(r.rr_slip, l) ? 2 : 0));
    if constexpr (!std::is_same_v<B, no_packed_bridge>) {
      const P volume = T::gather(pv.share, i) + T::gather(pv.share, j);  // Eq. 5
      const pair_geometry<raw<P>> g = pair_geometry<raw<P>>::spheres(ri, rj, gap);
      T::store(o[F::fb] + k0, bridge.law.template force_given<raw<P>>(g, P(bridge.factor), volume));
    }
  }
}

/// packed_contacts() in the portable lanes (pass_lanes_t: SSE2 for double on x86-64).
template <class S, class B = no_packed_bridge>
CAPILLARY_DEM_NOINLINE void packed_contacts_portable(const particle_view<S>& pv, const contact_coeffs<S>& cc,
                                                     const pair_state<S>* hs, const contact_pair_base<S>* pcs,
                                                     const std::uint32_t* partner, const pair_candidates<S>& c,
                                                     const std::uint32_t* ev, std::size_t n,
                                                     pair_batch_scratch<S>& out, const B& bridge = B{}) noexcept {
  packed_contacts_in<pass_lanes_t<S>>(pv, cc, hs, pcs, partner, c, ev, n, out, bridge);
}

#if CAPILLARY_DEM_LANES_AVX
/// packed_contacts() in four AVX lanes, compiled for AVX (flatten: the generic kernels and the
/// law are inlined into it, so that they are compiled for AVX too). Only on a CPU with AVX.
template <class B = no_packed_bridge>
CAPILLARY_DEM_AVX_KERNEL void packed_contacts_avx(
    const particle_view<double>& pv, const contact_coeffs<double>& cc, const pair_state<double>* hs,
    const contact_pair_base<double>* pcs, const std::uint32_t* partner, const pair_candidates<double>& c,
    const std::uint32_t* ev, std::size_t n, pair_batch_scratch<double>& out, const B& bridge = B{}) noexcept {
  packed_contacts_in<f64x4>(pv, cc, hs, pcs, partner, c, ev, n, out, bridge);
}
#endif

/// Whether the force pass uses the AVX lanes: on a CPU with AVX, unless the environment
/// variable CAPILLARY_DEM_PORTABLE_LANES is set (to compare the two paths; they give the same bits).
inline bool use_avx_lanes() noexcept {
#if CAPILLARY_DEM_LANES_AVX
  static const bool yes = cpu_has_avx() && std::getenv("CAPILLARY_DEM_PORTABLE_LANES") == nullptr;
  return yes;
#else
  return false;
#endif
}

/// Normal, gap and contact (pair_force()'s, for gap < 0; the record itself is not written) of
/// the n pairs ev[0..n-1] of the candidate lists c, into out[0..n-1], and with a
/// packed_bridge_law their bridge forces: four AVX lanes for double on a CPU with AVX, else
/// the portable lanes. The lanes are fixed for the process, and the functions are not inlined,
/// so that every pair of every pass runs the same machine code (whichever thread, hence loop,
/// evaluates it).
template <class S, class B = no_packed_bridge>
void packed_contacts(const particle_view<S>& pv, const contact_coeffs<S>& cc, const pair_state<S>* hs,
                     const contact_pair_base<S>* pcs, const std::uint32_t* partner, const pair_candidates<S>& c,
                     const std::uint32_t* ev, std::size_t n, pair_batch_scratch<S>& out, const B& bridge = B{}) noexcept {
#if CAPILLARY_DEM_LANES_AVX
  if constexpr (std::is_same_v<S, double>) {
    if (use_avx_lanes()) {
      packed_contacts_avx(pv, cc, hs, pcs, partner, c, ev, n, out, bridge);
      return;
    }
  }
#endif
  packed_contacts_portable(pv, cc, hs, pcs, partner, c, ev, n, out, bridge);
}

}  // namespace capillary::dem
