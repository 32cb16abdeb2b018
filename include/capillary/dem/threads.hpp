// SPDX-License-Identifier: MIT
/// \file
/// \brief The DEM's threads: the OpenMP helpers, the partition of the particles into one
///        contiguous chunk per thread (equal, fixed, or sized by each thread's measured
///        speed), the stopwatch of a thread's own work that feeds it, and the per-thread
///        slots through which the threads of a force pass signal each other.
///
/// None of this changes a result: the force pass sums every particle's force in one order
/// whatever the chunks are (docs/dem.md, "Determinism"), so the partition only moves work
/// between threads.
#pragma once

#include <capillary/errors.hpp>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <thread>
#include <utility>
#include <vector>

#if defined(_OPENMP)
#  include <omp.h>
#  define CAPILLARY_DEM_PRAGMA(x) _Pragma(#x)
#else
#  define CAPILLARY_DEM_PRAGMA(x)
#endif

namespace capillary::dem {

/// Number of OpenMP threads the next step will use (1 without OpenMP).
inline int max_threads() noexcept {
#if defined(_OPENMP)
  return omp_get_max_threads();
#else
  return 1;
#endif
}

/// Systems smaller than this run their loops on one thread (a parallel region costs more
/// than it saves; the result does not depend on it).
inline constexpr std::ptrdiff_t parallel_min_particles = 256;

/// Inside a parallel region: this thread's number t and the team size nt (0 and 1 without OpenMP).
struct thread_slot {
  std::ptrdiff_t t, nt;
  static thread_slot current() noexcept {
#if defined(_OPENMP)
    return {omp_get_thread_num(), omp_get_num_threads()};
#else
    return {0, 1};
#endif
  }
};

/// The seconds of one thread's own work in a step, its waits not counted (the balancer's
/// input). Off: reads no clock and reports 0.
class busy_clock {
 public:
  using clock = std::chrono::steady_clock;
  explicit busy_clock(bool on) noexcept : on_(on) { resume(); }
  /// Stops counting (before a barrier or a wait).
  void pause() noexcept {
    if (on_) busy_ += std::chrono::duration<double>(clock::now() - since_).count();
  }
  /// Counts again (after it).
  void resume() noexcept {
    if (on_) since_ = clock::now();
  }
  /// The seconds counted so far (call while paused).
  double seconds() const noexcept { return busy_; }

 private:
  bool on_;
  double busy_ = 0;
  clock::time_point since_{};
};

/// One cache line per thread: the pass number it has published its cross-chunk pairs for,
/// its part of the drift's largest displacement, and its busy seconds in the last step.
template <class S>
struct alignas(64) sync_slot {
  std::atomic<std::uint64_t> pass{0};
  S maxd2 = S(0);
  double busy = 0;  ///< seconds of own work in the last step (thread_partition::balance())
};

/// The threads' slots. Scratch: a copy starts with fresh slots.
template <class S>
class sync_slots {
 public:
  sync_slots() = default;
  sync_slots(const sync_slots&) {}
  sync_slots& operator=(const sync_slots&) { return *this; }
  /// Room for n threads.
  void ensure(std::size_t n) {
    if (n > n_) { p_.reset(new sync_slot<S>[n]); n_ = n; }
  }
  /// Thread t has published its results of pass `pass` (release).
  void signal(std::size_t t, std::uint64_t pass) noexcept { p_[t].pass.store(pass, std::memory_order_release); }
  /// Waits until thread t has published pass `pass` (acquire).
  void wait(std::size_t t, std::uint64_t pass) const noexcept {
    for (unsigned spins = 0; p_[t].pass.load(std::memory_order_acquire) != pass; ++spins)
      if (spins > 1000) std::this_thread::yield();  // the other thread may be preempted
  }
  S& maxd2(std::size_t t) noexcept { return p_[t].maxd2; }
  /// The largest of `own` and the maxd2 of threads 0 .. nt-1 (after a barrier).
  S team_maxd2(S own, std::ptrdiff_t nt) const noexcept {
    for (std::ptrdiff_t k = 0; k < nt; ++k) own = p_[std::size_t(k)].maxd2 > own ? p_[std::size_t(k)].maxd2 : own;
    return own;
  }
  double& busy(std::size_t t) noexcept { return p_[t].busy; }
  double busy(std::size_t t) const noexcept { return p_[t].busy; }

 private:
  std::unique_ptr<sync_slot<S>[]> p_;
  std::size_t n_ = 0;
};

/// Which particles each thread of a step owns: a contiguous chunk [lo, hi) per thread.
/// Equal chunks, a fixed split, or (default) chunks sized to the measured speed of each
/// thread: every balance_window steps without a rebuild, chunk t is set in proportion to
/// (its particles / its busy seconds), the waits not counted. On a host whose cores run at
/// different speeds, equal chunks leave the fast thread idle at the end of every step.
class thread_partition {
 public:
  /// Steps of measurement between two re-sizings of the chunks.
  static constexpr int balance_window = 8;

  /// Sizes the chunks by measured speed (on) or keeps them equal (off).
  void set_balancing(bool on) {
    balance_on_ = on;
    split_.clear();
  }
  bool balancing() const noexcept { return balance_on_; }

  /// Fixes the chunks: bounds = {0, b_1, ..., n} (nondecreasing, one entry per thread + 1)
  /// and switches balancing off; an empty vector returns to equal chunks.
  void fix(const std::vector<std::size_t>& bounds) {
    for (std::size_t k = 1; k < bounds.size(); ++k)
      if (bounds[k] < bounds[k - 1]) throw invalid_argument("thread split bound", double(bounds[k]), "nondecreasing");
    if (!bounds.empty() && bounds.front() != 0) throw invalid_argument("first thread split bound", double(bounds.front()), "0");
    split_.assign(bounds.begin(), bounds.end());
    balance_on_ = false;
  }
  /// The chunk bounds of the last balanced or fixed split (empty: equal chunks).
  const std::vector<std::size_t>& split() const noexcept { return split_; }

  /// The particles [lo, hi) of thread t of nt among n: the split when it fits this team and
  /// size, else equal chunks.
  std::pair<std::ptrdiff_t, std::ptrdiff_t> chunk(std::ptrdiff_t t, std::ptrdiff_t nt, std::ptrdiff_t n) const noexcept {
    if (split_.size() == std::size_t(nt) + 1 && split_.back() == std::size_t(n))
      return {std::ptrdiff_t(split_[std::size_t(t)]), std::ptrdiff_t(split_[std::size_t(t) + 1])};
    return {n * t / nt, n * (t + 1) / nt};
  }

  /// After a step of nt threads without a rebuild: adds their busy times (busy(t) seconds)
  /// and, every balance_window steps, sizes chunk t in proportion to its particles per busy
  /// second.
  template <class Busy>
  void balance(int nt, std::size_t n, Busy&& busy) {
    if (!balance_on_) return;
    const std::size_t m = std::size_t(nt);
    if (busy_sum_.size() != m) { busy_sum_.assign(m, 0.0); busy_steps_ = 0; }
    for (std::size_t t = 0; t < m; ++t) busy_sum_[t] += busy(t);
    if (++busy_steps_ < balance_window) return;
    std::vector<double> speed(m);
    double total = 0;
    for (std::size_t t = 0; t < m; ++t) {
      const auto [lo, hi] = chunk(std::ptrdiff_t(t), nt, std::ptrdiff_t(n));
      speed[t] = busy_sum_[t] > 0 ? double(hi - lo) / busy_sum_[t] : 0.0;
      total += speed[t];
    }
    busy_sum_.assign(m, 0.0);
    busy_steps_ = 0;
    if (!(total > 0) || !std::isfinite(total)) return;
    std::vector<double> share(m);
    for (std::size_t t = 0; t < m; ++t) share[t] = speed[t] / total;
    floor_shares(share, 0.25 / double(m));
    split_.assign(m + 1, 0);
    double acc = 0;
    for (std::size_t t = 0; t + 1 < m; ++t) {
      acc += share[t];
      split_[t + 1] = std::min(n, std::max(split_[t], std::size_t(acc * double(n) + 0.5)));
    }
    split_[m] = n;
  }

  /// No chunk below `floor` of the particles: a thread that was preempted for a whole window is
  /// not starved for the next one. Shares (summing to 1) below the floor are raised to it and
  /// the others scaled down in proportion, until none is left below (at most one pass per
  /// share). Needs floor * shares <= 1.
  static void floor_shares(std::vector<double>& share, double floor) {
    std::vector<bool> raised(share.size(), false);
    for (std::size_t pass = 0; pass < share.size(); ++pass) {
      bool changed = false;
      double fixed = 0, rest = 0;
      for (std::size_t t = 0; t < share.size(); ++t) {
        if (!raised[t] && share[t] < floor) raised[t] = changed = true;
        if (raised[t]) fixed += floor; else rest += share[t];
      }
      if (!changed) return;
      const double scale = rest > 0 ? (1 - fixed) / rest : 0;
      for (std::size_t t = 0; t < share.size(); ++t) share[t] = raised[t] ? floor : share[t] * scale;
    }
  }

 private:
  std::vector<std::size_t> split_;  ///< chunk bounds (empty: equal chunks)
  std::vector<double> busy_sum_;    ///< per thread: busy seconds in the current window
  int busy_steps_ = 0;
  bool balance_on_ = true;
};

}  // namespace capillary::dem
