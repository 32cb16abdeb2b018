// SPDX-License-Identifier: MIT
/// \file
/// \brief The DEM's force pass: every particle's force and torque summed in one canonical
///        order by the threads of a team (pairs, walls, gravity, local damping), and at
///        the end of each particle's sum the second half kick of velocity Verlet.
///
/// Canonical order of every particle's sum: reactions of its pairs (i', j) in increasing
/// pair order, then its own pairs (j, k) in increasing order, then the walls in order,
/// then gravity. The particles are split into one contiguous chunk per thread. Each thread
/// first evaluates the pairs (i, j) whose j is in its chunk and whose i lies in an earlier
/// chunk (they are the first terms of j's sum), stores them for i's owner and signals
/// (release). It then walks its chunk in order: a particle's sum receives the reactions
/// of its chunk's earlier particles as they are evaluated (scatter), then its own pairs;
/// after that it is complete, so walls, gravity and the kick follow at once. Before the
/// first particle with a pair reaching into a later chunk, a thread waits (acquire) for
/// the later threads' signals: only those particles' velocities are read by other threads,
/// and they are kicked after the wait. No barrier is needed; the order above holds for any
/// chunking, hence any thread count gives the same bits, and one thread is a plain serial
/// scatter loop.
#pragma once

#include <capillary/dem/contact.hpp>
#include <capillary/dem/interactions.hpp>
#include <capillary/dem/packed_bridge.hpp>
#include <capillary/dem/pair_batch.hpp>
#include <capillary/dem/pair_state.hpp>
#include <capillary/dem/threads.hpp>
#include <capillary/dem/vec3.hpp>
#include <capillary/dem/walls.hpp>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace capillary::dem {

/// A bridge rupture seen by a force pass (the rupture criterion's, at gap > L_r), kept by the
/// thread that evaluated it; system::end_force_pass() sums their energies serially in the
/// order of `key` (pair index; walls after all pairs, by wall then particle), which does not
/// depend on the threads. Only the geometry and the volume at rupture are kept here; the
/// energy is computed serially after the pass (ruptures are rare, and the quadrature may throw).
template <class S>
struct rupture_event {
  std::uint64_t key;  ///< pair p; wall k, particle i: pairs + k n + i
  S r1, r2;           ///< radii (r2: the second sphere; 0 for a wall)
  S volume;           ///< the bridge volume at rupture [m^3]
  bool wall;          ///< a sphere-wall bridge
  bool dropped = false;  ///< dropped before L_r (wall_dropped), at surface gap `gap`
  S gap = S(0);
};

/// Result of a pair whose particles lie in different thread chunks, for i's owner (j's
/// owner evaluates it and uses f2, t2 at once).
template <class S>
struct pair_out {
  v3<S> f2{S(0), S(0), S(0)};  ///< force on j
  v3<S> t1{S(0), S(0), S(0)};  ///< torque on i
  std::uint32_t bridged = 0;
};

/// The force pass evaluates the pairs of a block of consecutive particles together (their
/// contacts in packs, pair_batch.hpp): a block ends after the particle whose pairs reach
/// block_pairs kept candidates, or after block_particles particles.
inline constexpr std::size_t block_pairs = 64;
inline constexpr std::size_t block_particles = 64;

/// What the threads of the force passes share between passes: the sync slots, the
/// per-thread scratch of the prefilter and of the packed evaluation, and the pass number
/// they signal with.
template <class S>
struct force_pass_workspace {
  sync_slots<S> sync;
  std::vector<std::vector<std::uint32_t>> cand;  ///< per thread: the pairs kept by the prefilter
  std::vector<std::vector<std::uint32_t>> cand_i;  ///< per thread: their first particles
  std::vector<std::vector<separation<S>>> cand_d;  ///< per thread: their centre separations
  std::vector<std::vector<std::uint32_t>> ev;  ///< per thread: the candidates evaluated here
  std::vector<std::vector<std::uint32_t>> cbeg;  ///< per thread: each block particle's first candidate
  std::vector<pair_batch_scratch<S>> batch;  ///< per thread: their normals, gaps and contacts
  std::vector<std::vector<rupture_event<S>>> ruptures;  ///< per thread: this pass's ruptures
  std::uint64_t pass = 0;  ///< force passes so far (the threads' signal value)

  /// Room for `threads` threads and `most_pairs` pairs of one particle (as i or as j); counts
  /// the pass. The rupture lists are emptied (their capacity is kept, so a pass rarely allocates).
  void begin(std::size_t threads, std::size_t most_pairs) {
    sync.ensure(threads);
    if (ruptures.size() < threads) ruptures.resize(threads);
    for (auto& r : ruptures) {
      r.clear();
      if (r.capacity() < 64) r.reserve(64);
    }
    const std::size_t room = most_pairs + block_pairs;  // a block's candidates
    const auto ensure = [&](auto& per_thread) {
      per_thread.resize(threads);
      for (auto& c : per_thread)
        if (c.size() < room) c.resize(room);
    };
    ensure(cand);
    ensure(cand_i);
    ensure(cand_d);
    ensure(ev);
    cbeg.resize(threads);
    for (auto& c : cbeg) c.resize(block_particles + 1);
    batch.resize(threads);
    for (auto& b : batch) b.ensure(room);
    ++pass;
  }
};

/// Everything one force pass reads and writes, set up serially before the threads start
/// (system::begin_force_pass()).
template <class S, class Kernel, class Rupture>
struct force_pass_data {
  using index = std::uint32_t;
  particle_view<S> pv;                     ///< positions, velocities, radii, masses, shares
  S* f[3];                                 ///< forces (written)
  S* t[3];                                 ///< torques (written)
  S* v[3];                                 ///< velocities (kicked)
  S* w[3];                                 ///< angular velocities (kicked)
  const S* inv_I;                          ///< 1 / moment of inertia
  std::uint32_t* nb;                       ///< bridge counts N_i of this pass (written)
  const index* start;                      ///< the neighbour list (neighbor_list<S>)
  const index* partner;
  const index* in_start;
  const index* in_pair;
  const index* in_i;
  pair_state<S>* hist;                     ///< pair records
  const contact_pair_base<S>* pc;          ///< per-pair contact constants
  pair_out<S>* out;                        ///< cross-chunk results
  contact_coeffs<S> cc;
  bridge_model<S, Kernel, Rupture> pair_liquid;  ///< bridges between particles
  bridge_model<S, Kernel, Rupture> wall_liquid;  ///< bridges to walls
  S g[3];                                  ///< gravity
  S alpha;                                 ///< PFC local damping
  S hdt;                                   ///< dt / 2
  bool kick;                               ///< the second half kick at the end of each sum
  const wall<S>* walls;
  std::size_t nw;
  pair_state<S>* const* wall_hist;         ///< per wall: the particles' records
  unsigned char* const* wall_live;         ///< per wall: touching | bridged of each record
  std::vector<index>* cand;                ///< per thread: scratch for the prefilter's pairs
  std::vector<index>* cand_i;              ///< per thread: their first particles
  std::vector<separation<S>>* cand_d;      ///< per thread: their centre separations
  std::vector<index>* ev;                  ///< per thread: the candidates evaluated by the thread
  std::vector<index>* cbeg;                ///< per thread: each block particle's first candidate
  pair_batch_scratch<S>* batch;            ///< per thread: the packed evaluation's results
  std::vector<rupture_event<S>>* ruptures;  ///< per thread: the ruptures of this pass (appended)
  std::uint64_t pairs;                     ///< pairs in the list (the first wall rupture key)
  std::uint64_t n;                         ///< particles (wall rupture keys)
  sync_slots<S>* sync;
  std::uint64_t pass;                      ///< this pass's signal value
};

/// pc[p] = pair_base() of every pair p of the list (start: each particle's first pair, one
/// entry per particle + 1; partner: the pairs' second particles), after a rebuild or a change
/// of the contact coefficients.
template <class S>
void fill_pair_coeffs(const std::vector<std::uint32_t>& start, const std::vector<std::uint32_t>& partner,
                      const particle_view<S>& pv, const contact_coeffs<S>& cc, std::vector<contact_pair_base<S>>& pc) {
  const std::ptrdiff_t n = std::ptrdiff_t(start.size()) - 1;
  pc.resize(partner.size());
  CAPILLARY_DEM_PRAGMA(omp parallel for schedule(static) if (n >= parallel_min_particles))
  for (std::ptrdiff_t i = 0; i < n; ++i)
    for (std::uint32_t p = start[std::size_t(i)]; p < start[std::size_t(i) + 1]; ++p)
      pc[p] = pair_base(pv, cc, std::uint32_t(i), partner[p]);
}

/// Appends a pair's rupture to the thread's list (rare: outside the hot path's common case).
/// push_back() in a noexcept pass: the list's capacity is kept from pass to pass, so it grows
/// only when one thread sees more ruptures in a pass than ever before.
template <class S>
void note_rupture(std::vector<rupture_event<S>>& out, std::uint64_t p, S r1, S r2, S volume) noexcept {
  out.push_back(rupture_event<S>{p, r1, r2, volume, false, false, S(0)});
}
/// The same for a sphere-wall bridge.
template <class S>
void note_wall_rupture(std::vector<rupture_event<S>>& out, std::uint64_t key, S r1, S volume) noexcept {
  out.push_back(rupture_event<S>{key, r1, S(0), volume, true, false, S(0)});
}
/// A sphere-wall bridge dropped before its rupture distance (wall_dropped) at gap `gap`.
template <class S>
void note_wall_drop(std::vector<rupture_event<S>>& out, std::uint64_t key, S r1, const wall_drop<S>& d) noexcept {
  out.push_back(rupture_event<S>{key, r1, S(0), d.volume, true, true, d.gap});
}

/// -1, 0 or 1.
template <class S>
S sgn(S v) noexcept {
  return v > S(0) ? S(1) : (v < S(0) ? S(-1) : S(0));
}

/// The force pass of thread t of nt over its chunk [lo_, hi_) (all threads of the team call
/// it; nt = 1: serial; see the file comment for the order). `busy` is paused while the
/// thread waits for the others.
template <class S, class Kernel, class Rupture>
void force_pass(const force_pass_data<S, Kernel, Rupture>& fp, std::ptrdiff_t t, std::ptrdiff_t nt,
                std::ptrdiff_t lo_, std::ptrdiff_t hi_, busy_clock& busy) noexcept {
  using index = std::uint32_t;
  const particle_view<S> pv = fp.pv;
  const contact_coeffs<S> cc = fp.cc;
  const bridge_model<S, Kernel, Rupture> liq = fp.pair_liquid, wall_liq = fp.wall_liquid;
  const index* begin = fp.start; const index* js = fp.partner;
  const index* ib = fp.in_start; const index* ip = fp.in_pair; const index* ii = fp.in_i;
  pair_state<S>* hs = fp.hist;
  const contact_pair_base<S>* pcs = fp.pc;
  pair_out<S>* out = fp.out;
  S* fx = fp.f[0]; S* fy = fp.f[1]; S* fz = fp.f[2];
  S* tx = fp.t[0]; S* ty = fp.t[1]; S* tz = fp.t[2];
  S* vx = fp.v[0]; S* vy = fp.v[1]; S* vz = fp.v[2];
  S* wx = fp.w[0]; S* wy = fp.w[1]; S* wz = fp.w[2];
  const S* ms = pv.m; const S* iI = fp.inv_I; const S* im = pv.inv_m;
  std::uint32_t* nbn = fp.nb;
  const S g[3] = {fp.g[0], fp.g[1], fp.g[2]};
  const S alpha = fp.alpha;
  const S hdt = fp.hdt;
  const bool kick = fp.kick;
  const std::size_t nw = fp.nw;
  const wall<S>* ws = fp.walls;
  pair_state<S>* const* whs = fp.wall_hist;
  unsigned char* const* wls = fp.wall_live;
  const S* xs = pv.x[0]; const S* ys = pv.x[1]; const S* zs = pv.x[2];
  const S* rs = pv.r;
  std::vector<rupture_event<S>>& ruptures = fp.ruptures[std::size_t(t)];
  const std::uint64_t pv_n = fp.n;
  index* cand = fp.cand[std::size_t(t)].data();
  index* cand_i = fp.cand_i[std::size_t(t)].data();
  separation<S>* cand_d = fp.cand_d[std::size_t(t)].data();
  index* ev = fp.ev[std::size_t(t)].data();
  index* cbeg = fp.cbeg[std::size_t(t)].data();
  pair_batch_scratch<S>& batch = fp.batch[std::size_t(t)];
  const bool pack_bridges = packs_bridges(liq);  // the pairs' bridge forces in packs too
  const pair_batch_results<S> packed(batch, pack_bridges);  // (the scratch is not resized during the pass)
  const pair_candidates<S> cands{cand, cand_i, cand_d};
  const index lo = index(lo_), hi = index(hi_);
  const index p_lo = begin[lo];
  // the pairs from earlier chunks (evaluated here, kept for their first particle's owner),
  // which start each sum of this chunk
  for (index j = lo; j < hi; ++j) {
    v3<S> F{S(0), S(0), S(0)}, T{S(0), S(0), S(0)};
    std::uint32_t nb = 0;
    index m = 0;
    for (index q = ib[j]; q < ib[j + 1] && ip[q] < p_lo; ++q, ++m) {
      const index i = ii[q];
      const v3<S> d{xs[j] - xs[i], ys[j] - ys[i], zs[j] - zs[i]};
      cand[m] = ip[q];
      cand_i[m] = i;
      cand_d[m] = separation<S>{d, norm2(d)};
      ev[m] = m;
    }
    if (m > 0) packed_pairs(pv, cc, liq, pack_bridges, hs, pcs, js, cands, ev, m, batch);
    for (index k = 0; k < m; ++k) {
      const index p = cand[k], i = cand_i[k];
      const pair_result<S> r = finish_pair(pv, liq, i, j, hs[p], cand_d[k].d2, packed.at(k));
      out[p] = pair_out<S>{r.f2, r.t1, r.bridged};
      if (r.ruptured) note_rupture(ruptures, p, rs[i], rs[j], hs[p].volume);
      if (!(r.bridged | hs[p].touching)) continue;
      F += r.f2;
      T += r.t2;
      nb += r.bridged;
    }
    fx[j] = F.x; fy[j] = F.y; fz[j] = F.z;
    tx[j] = T.x; ty[j] = T.y; tz[j] = T.z;
    nbn[j] = nb;
  }
  if (nt > 1) fp.sync->signal(std::size_t(t), fp.pass);
  bool waited = nt == 1 || t == nt - 1;
  // the chunk in blocks of particles: the pairs of a block are filtered, their contacts
  // evaluated in packs, then each particle's sum is taken in order
  for (index blk = lo; blk < hi;) {
    index nc = 0, ne = 0, bend = blk;
    while (bend < hi && nc < block_pairs && bend - blk < block_particles) {
      const index i = bend;
      if (!waited && begin[i + 1] > begin[i] && js[begin[i + 1] - 1] >= hi) {
        busy.pause();
        for (std::ptrdiff_t k = t + 1; k < nt; ++k) fp.sync->wait(std::size_t(k), fp.pass);
        busy.resume();
        waited = true;
      }
      // prefilter without a data-dependent branch: the pairs that are apart and unbridged
      // (about half of them) contribute nothing and are dropped here, so the evaluation loop
      // below does not mispredict on them; a pair that has just separated is cleared here,
      // as pair_force() would. Pairs reaching into a later chunk are kept (their result is in
      // out[]); the others are also listed in ev[] for the packed evaluation.
      cbeg[i - blk] = nc;
      const S xi = xs[i], yi = ys[i], zi = zs[i], ri = rs[i];
      for (index p = begin[i]; p < begin[i + 1]; ++p) {
        const index j = js[p];
        const S dx = xs[j] - xi, dy = ys[j] - yi, dz = zs[j] - zi;
        const S d2 = dx * dx + dy * dy + dz * dz;
        const S rsum = ri + rs[j];
        // keep = not apart (also for NaN, as pair_force()), bridged, or in a later chunk;
        // integer arithmetic, so that the compiler emits no branch
        const unsigned later = unsigned(j >= hi);
        const unsigned keep = unsigned(!(d2 > rsum * rsum)) | unsigned(hs[p].bridged) | later;
        cand[nc] = p;
        cand_i[nc] = i;
        cand_d[nc] = separation<S>{{dx, dy, dz}, d2};
        ev[ne] = nc;
        ne += keep & (later ^ 1u);
        nc += keep;
        if (hs[p].touching & (keep ^ 1u)) { hs[p].c = contact_history<S>{}; hs[p].touching = 0; hs[p].slip = 0; }
      }
      ++bend;
    }
    cbeg[bend - blk] = nc;
    if (ne > 0) packed_pairs(pv, cc, liq, pack_bridges, hs, pcs, js, cands, ev, ne, batch);
    index e = 0;  // the next packed result
    for (index i = blk; i < bend; ++i) {
      v3<S> F{fx[i], fy[i], fz[i]}, T{tx[i], ty[i], tz[i]};
      std::uint32_t nb = nbn[i];
      for (index c = cbeg[i - blk]; c < cbeg[i - blk + 1]; ++c) {
        const index p = cand[c];
        const index j = js[p];
        if (j < hi) {
          const pair_result<S> r = finish_pair(pv, liq, i, j, hs[p], cand_d[c].d2, packed.at(e++));
          if (r.ruptured) note_rupture(ruptures, p, rs[i], rs[j], hs[p].volume);
          if (r.bridged | hs[p].touching) {
            F -= r.f2;
            T += r.t1;
            fx[j] += r.f2.x; fy[j] += r.f2.y; fz[j] += r.f2.z;
            tx[j] += r.t2.x; ty[j] += r.t2.y; tz[j] += r.t2.z;
            nb += r.bridged;
            nbn[j] += r.bridged;
          }
        } else {
          const pair_out<S>& o = out[p];
          if (o.bridged | hs[p].touching) {
            F -= o.f2;
            T += o.t1;
            nb += o.bridged;
          }
        }
      }
      for (std::size_t k = 0; k < nw; ++k) {
        wall_drop<S> drop;
        const std::uint32_t wr = wall_force(pv, cc, wall_liq, ws[k], whs[k][i], wls[k][i], i, F, T, drop);
        nb += wr & 1u;
        if (wr & (wall_ruptured | wall_dropped)) {
          const std::uint64_t key = fp.pairs + std::uint64_t(k) * std::uint64_t(pv_n) + i;
          if (wr & wall_ruptured) note_wall_rupture(ruptures, key, rs[i], whs[k][i].volume);
          else note_wall_drop(ruptures, key, rs[i], drop);
        }
      }
      const S mi = ms[i];
      F.x += mi * g[0]; F.y += mi * g[1]; F.z += mi * g[2];
      if (alpha > S(0)) {  // PFC local damping: F -= alpha |F| sign(v), per component
        F.x -= alpha * std::abs(F.x) * sgn(vx[i]); F.y -= alpha * std::abs(F.y) * sgn(vy[i]);
        F.z -= alpha * std::abs(F.z) * sgn(vz[i]);
        T.x -= alpha * std::abs(T.x) * sgn(wx[i]); T.y -= alpha * std::abs(T.y) * sgn(wy[i]);
        T.z -= alpha * std::abs(T.z) * sgn(wz[i]);
      }
      fx[i] = F.x; fy[i] = F.y; fz[i] = F.z;
      tx[i] = T.x; ty[i] = T.y; tz[i] = T.z;
      nbn[i] = nb;
      if (kick) {  // second half kick of velocity Verlet: v += dt/2 F/m, w += dt/2 T/I
        const S a = hdt * im[i], b = hdt * iI[i];
        vx[i] += a * F.x; vy[i] += a * F.y; vz[i] += a * F.z;
        wx[i] += b * T.x; wy[i] += b * T.y; wz[i] += b * T.z;
      }
    }
    blk = bend;
  }
}

}  // namespace capillary::dem
