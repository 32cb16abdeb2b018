// SPDX-License-Identifier: MIT
/// \file
/// \brief The DEM's records of particle-wall couples: one pair_state per wall and particle,
///        and per record a one-byte "live" flag (touching | bridged), so that the force pass
///        reads a 64-byte record only for the particles near its wall.
#pragma once

#include <capillary/dem/pair_state.hpp>

#include <algorithm>
#include <cstddef>
#include <vector>

namespace capillary::dem {

template <class S>
class wall_records {
 public:
  /// Per wall: one record per particle (the state blob writes these).
  std::vector<std::vector<pair_state<S>>> hist;

  void add_wall(std::size_t particles) { hist.emplace_back(particles); valid_ = false; }
  void add_particle() { for (auto& h : hist) h.emplace_back(); valid_ = false; }
  void resize(std::size_t particles) { for (auto& h : hist) h.resize(particles); valid_ = false; }
  /// Applies f to each wall's record array (e.g. a compaction after a removal).
  template <class F>
  void for_each(F&& f) { for (auto& h : hist) f(h); valid_ = false; }
  /// The records were replaced (deserialize()): the live flags are rebuilt before the next pass.
  void invalidate() noexcept { valid_ = false; }

  /// Before a force pass: the per-wall pointer tables the threads use, and the live flags,
  /// rebuilt from the records after anything but a force pass changed them.
  void prepare_pass() {
    const std::size_t nw = hist.size();
    records_.resize(nw);
    for (std::size_t k = 0; k < nw; ++k) records_[k] = hist[k].data();
    if (!valid_) {
      live_.assign(nw, {});
      for (std::size_t k = 0; k < nw; ++k) {
        live_[k].resize(hist[k].size());
        for (std::size_t i = 0; i < hist[k].size(); ++i)
          live_[k][i] = (unsigned char)(hist[k][i].touching | hist[k][i].bridged);
      }
      valid_ = true;
    }
    live_ptr_.resize(nw);
    for (std::size_t k = 0; k < nw; ++k) live_ptr_[k] = live_[k].data();
  }
  /// Per wall: its records and their live flags (valid after prepare_pass()).
  pair_state<S>* const* records() const noexcept { return records_.data(); }
  unsigned char* const* live() const noexcept { return live_ptr_.data(); }

  /// Records for which pred(record) holds, all walls.
  template <class P>
  std::size_t count(P pred) const {
    std::size_t c = 0;
    for (const auto& h : hist) c += std::size_t(std::count_if(h.begin(), h.end(), pred));
    return c;
  }

 private:
  std::vector<std::vector<unsigned char>> live_;  ///< derived: touching | bridged per record
  std::vector<pair_state<S>*> records_;
  std::vector<unsigned char*> live_ptr_;
  bool valid_ = false;
};

}  // namespace capillary::dem
