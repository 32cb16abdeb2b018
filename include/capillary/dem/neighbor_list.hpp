// SPDX-License-Identifier: MIT
/// \file
/// \brief The DEM's half neighbour list: linked cells, the list of pairs (i, j), i < j,
///        sorted by i then j, with one pair_state record per pair carried over between
///        builds; the incoming pairs of each particle; compaction after a removal.
///
/// The list is stored as compressed rows: the pairs of particle i are start[i] ..
/// start[i+1]-1, partner[p] is the j of pair p and hist[p] its record. The order is
/// canonical (it does not depend on the threads), which the force pass relies on.
#pragma once

#include <capillary/dem/pair_state.hpp>
#include <capillary/dem/threads.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

namespace capillary::dem {

template <class S>
struct neighbor_list {
  using index = std::uint32_t;
  static constexpr index none = std::numeric_limits<index>::max();

  std::vector<index> start{0};      ///< pairs of particle i: start[i] .. start[i+1]-1
  std::vector<index> partner;       ///< j of each pair (j > i)
  std::vector<pair_state<S>> hist;  ///< record of each pair
  // incoming pairs (derived: build_incoming())
  std::vector<index> in_start{0};   ///< pairs (i, j) of particle j: in_start[j] .. in_start[j+1]-1
  std::vector<index> in_pair;       ///< their pair numbers, increasing
  std::vector<index> in_i;          ///< their i
  index most_pairs = 0;             ///< most pairs of one particle, as i or as j

  std::size_t pairs() const noexcept { return partner.size(); }

  /// A particle appended to n: no pairs until the next build.
  void add_particle() {
    start.push_back(start.back());
    in_start.push_back(in_start.back());
  }

  /// Linked cells (counting sort by cell), then for each i its partners j > i within
  /// r_i + r_j + margin, sorted by j; history carried over by merging old and new lists.
  /// With margin > skin (a wet list), drop_unbridged_beyond_skin() follows.
  void build(const std::vector<S> (&x)[3], const std::vector<S>& r, S margin, S skin) {
    const std::size_t n = r.size();
    std::vector<index> new_start(n + 1, 0);
    if (n > 0) {
      const S r_max = *std::max_element(r.begin(), r.end());
      S cell = S(2) * r_max + margin;
      S lo[3], hi[3];
      for (int d = 0; d < 3; ++d) {
        lo[d] = *std::min_element(x[d].begin(), x[d].end());
        hi[d] = *std::max_element(x[d].begin(), x[d].end());
      }
      // Cells along d, clamped in floating point before the conversion to long: a particle
      // very far away (or a non-finite position after a blow-up) must not overflow it, which
      // is undefined behaviour. NaN: one cell; the loop below coarsens a huge grid.
      const auto cells_along = [&](int d) -> long {
        const double span = double((hi[d] - lo[d]) / cell);
        if (!(span >= 0)) return 1;
        return span < 1e12 ? long(std::floor(span)) + 1 : long(1e12);
      };
      long nc[3];
      for (;;) {
        double total = 1;
        for (int d = 0; d < 3; ++d) {
          nc[d] = cells_along(d);
          total *= double(nc[d]);
        }
        if (total <= 4.0 * double(n) + 64.0) break;
        cell *= S(1.26);  // a few particles far away: coarser cells instead of a huge grid
      }
      const S inv_cell = S(1) / cell;
      const std::size_t ncell = std::size_t(nc[0] * nc[1] * nc[2]);
      cell_of_.resize(n);
      for (std::size_t i = 0; i < n; ++i) {
        long c[3];
        for (int d = 0; d < 3; ++d) {  // clamped to [0, nc - 1] before the conversion (NaN: 0)
          const double q = double((x[d][i] - lo[d]) * inv_cell);
          c[d] = q >= 0 ? (q < double(nc[d] - 1) ? long(q) : nc[d] - 1) : 0;
        }
        cell_of_[i] = index((c[2] * nc[1] + c[1]) * nc[0] + c[0]);
      }
      cell_start_.assign(ncell + 1, 0);
      for (std::size_t i = 0; i < n; ++i) ++cell_start_[cell_of_[i] + 1];
      for (std::size_t c = 0; c < ncell; ++c) cell_start_[c + 1] += cell_start_[c];
      cell_items_.resize(n);
      {
        std::vector<index> fill(cell_start_.begin(), cell_start_.end() - 1);
        for (std::size_t i = 0; i < n; ++i) cell_items_[fill[cell_of_[i]]++] = index(i);
      }
      const long nx = nc[0], ny = nc[1], nz = nc[2];
      auto scan = [&](std::size_t i, auto&& emit) {
        const long c = long(cell_of_[i]);
        const long cx = c % nx, cy = (c / nx) % ny, cz = c / (nx * ny);
        const S xi = x[0][i], yi = x[1][i], zi = x[2][i], ri = r[i] + margin;
        for (long kz = std::max(0L, cz - 1); kz <= std::min(nz - 1, cz + 1); ++kz)
          for (long ky = std::max(0L, cy - 1); ky <= std::min(ny - 1, cy + 1); ++ky)
            for (long kx = std::max(0L, cx - 1); kx <= std::min(nx - 1, cx + 1); ++kx) {
              const std::size_t cc = std::size_t((kz * ny + ky) * nx + kx);
              for (index q = cell_start_[cc]; q < cell_start_[cc + 1]; ++q) {
                const index j = cell_items_[q];
                if (j <= i) continue;
                const S dx = x[0][j] - xi, dy = x[1][j] - yi, dz = x[2][j] - zi;
                const S cut = ri + r[j];
                if (dx * dx + dy * dy + dz * dz < cut * cut) emit(j);
              }
            }
      };
      const std::ptrdiff_t sn = std::ptrdiff_t(n);
      CAPILLARY_DEM_PRAGMA(omp parallel for schedule(static) if (sn >= parallel_min_particles))
      for (std::ptrdiff_t i = 0; i < sn; ++i) {
        index cnt = 0;
        scan(std::size_t(i), [&](index) { ++cnt; });
        new_start[std::size_t(i) + 1] = cnt;
      }
      for (std::size_t i = 0; i < n; ++i) new_start[i + 1] += new_start[i];
      new_j_.resize(new_start[n]);
      CAPILLARY_DEM_PRAGMA(omp parallel for schedule(static) if (sn >= parallel_min_particles))
      for (std::ptrdiff_t i = 0; i < sn; ++i) {
        index k = new_start[std::size_t(i)];
        scan(std::size_t(i), [&](index j) { new_j_[k++] = j; });
        std::sort(new_j_.begin() + new_start[std::size_t(i)], new_j_.begin() + new_start[std::size_t(i) + 1]);
      }
      // carry the history: merge the old (sorted) list of i with the new one
      new_hist_.assign(new_j_.size(), pair_state<S>{});
      const bool have_old = start.size() == n + 1;
      if (have_old) {
        CAPILLARY_DEM_PRAGMA(omp parallel for schedule(static) if (sn >= parallel_min_particles))
        for (std::ptrdiff_t i = 0; i < sn; ++i) {
          index a = start[std::size_t(i)];
          const index ae = start[std::size_t(i) + 1];
          for (index p = new_start[std::size_t(i)]; p < new_start[std::size_t(i) + 1]; ++p) {
            const index j = new_j_[p];
            while (a < ae && partner[a] < j) ++a;
            if (a < ae && partner[a] == j) new_hist_[p] = hist[a];
          }
        }
      }
      if (margin > skin) drop_unbridged_beyond_skin(x, r, skin, new_start);
    } else {
      new_j_.clear();
      new_hist_.clear();
    }
    start.swap(new_start);
    partner.swap(new_j_);
    hist.swap(new_hist_);
    build_incoming();
  }

  /// Removes the particles with map[i] == none and renumbers the others to map[i] (order
  /// preserved; the pairs of removed particles are dropped, the others keep their records).
  void compact(const std::vector<index>& map) {
    const std::size_t n = map.size();
    std::vector<index> nb(1, 0), nj;
    std::vector<pair_state<S>> nh;
    for (std::size_t i = 0; i < n; ++i) {
      if (map[i] == none) continue;
      for (index p = start[i]; p < start[i + 1]; ++p) {
        const index j = partner[p];
        if (map[j] == none) continue;
        nj.push_back(map[j]);
        nh.push_back(hist[p]);
      }
      nb.push_back(index(nj.size()));
    }
    start.swap(nb); partner.swap(nj); hist.swap(nh);
    build_incoming();
  }

  /// For each j, the pairs (i, j) in increasing pair order and their i (a counting sort;
  /// deterministic).
  void build_incoming() {
    const std::size_t n = start.size() - 1;
    in_start.assign(n + 1, 0);
    for (const index j : partner) ++in_start[j + 1];
    for (std::size_t i = 0; i < n; ++i) in_start[i + 1] += in_start[i];
    in_pair.resize(partner.size());
    in_i.resize(partner.size());
    most_pairs = 0;
    for (std::size_t i = 0; i < n; ++i)
      most_pairs = std::max({most_pairs, index(start[i + 1] - start[i]), index(in_start[i + 1] - in_start[i])});
    std::vector<index> fill(in_start.begin(), in_start.end() - 1);
    for (std::size_t i = 0; i < n; ++i)
      for (index p = start[i]; p < start[i + 1]; ++p) {
        const index q = fill[partner[p]]++;
        in_pair[q] = p;
        in_i[q] = index(i);
      }
  }

 private:
  /// Wet lists: the cell search reaches r_i + r_j + largest rupture distance + skin so that
  /// every bridged pair is found; of the pairs found, those farther apart than r_i + r_j +
  /// skin that carry no bridge are dropped. They cannot touch before the next rebuild (each
  /// particle moves less than skin/2 until then), and a bridge forms only at contact, so they
  /// would contribute nothing: the forces are the same bits, with the list of a dry run plus
  /// the stretched bridges.
  void drop_unbridged_beyond_skin(const std::vector<S> (&x)[3], const std::vector<S>& r, S skin,
                                  std::vector<index>& begin) {
    const std::size_t n = r.size();
    index k = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const S xi = x[0][i], yi = x[1][i], zi = x[2][i], ri = r[i] + skin;
      const index b = begin[i], e = begin[i + 1];
      begin[i] = k;
      for (index p = b; p < e; ++p) {
        const index j = new_j_[p];
        const S dx = x[0][j] - xi, dy = x[1][j] - yi, dz = x[2][j] - zi;
        const S cut = ri + r[j];
        if (new_hist_[p].bridged || dx * dx + dy * dy + dz * dz < cut * cut) {
          new_j_[k] = j;
          new_hist_[k] = new_hist_[p];
          ++k;
        }
      }
    }
    begin[n] = k;
    new_j_.resize(k);
    new_hist_.resize(k);
  }

  // scratch of build()
  std::vector<index> cell_of_, cell_start_, cell_items_, new_j_;
  std::vector<pair_state<S>> new_hist_;
};

}  // namespace capillary::dem
