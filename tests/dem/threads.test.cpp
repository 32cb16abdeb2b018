// SPDX-License-Identifier: MIT
// The thread partition's balancer (include/capillary/dem/threads.hpp) on made-up busy times:
// chunks follow the measured speeds, and no chunk falls below a quarter of the equal share
// however long one thread was preempted. Expected values are worked out by hand from the
// rule "chunk t in proportion to particles per busy second", not taken from the code.
#include <capillary/dem/threads.hpp>

#include <catch2/catch.hpp>

#include <cstddef>
#include <vector>

namespace threads_test {  // one namespace per file: tests/CMakeLists.txt builds each target as one unit

using capillary::dem::thread_partition;

namespace {
/// One balance window of nt threads on n particles, thread t busy busy[t] seconds per step.
std::vector<std::size_t> balanced_split(std::size_t n, const std::vector<double>& busy) {
  thread_partition p;
  const int nt = int(busy.size());
  for (int step = 0; step < thread_partition::balance_window; ++step)
    p.balance(nt, n, [&](std::size_t t) { return busy[t]; });
  return p.split();
}
}  // namespace

TEST_CASE("balanced chunks follow the threads' speeds", "[dem][threads]") {
  // equal chunks of 1000 (the first window starts from equal chunks); thread 1 three times as
  // fast: speeds 1000/3 and 1000/1, shares 1/4 and 3/4 -> bounds {0, 500, 2000}
  CHECK(balanced_split(2000, {3.0, 1.0}) == std::vector<std::size_t>{0, 500, 2000});
  // equal busy times keep equal chunks
  CHECK(balanced_split(3000, {1.0, 1.0, 1.0}) == std::vector<std::size_t>{0, 1000, 2000, 3000});
}

TEST_CASE("no balanced chunk falls below a quarter of the equal share", "[dem][threads]") {
  const std::size_t n = 8000;
  // two threads, the first preempted for the whole window (1000 times slower): its proportional
  // share 1/1001 is raised to the floor 1/8, the other gets 7/8 -> bounds {0, 1000, 8000}
  CHECK(balanced_split(n, {1000.0, 1.0}) == std::vector<std::size_t>{0, 1000, n});
  CHECK(balanced_split(n, {1.0, 1000.0}) == std::vector<std::size_t>{0, 7000, n});
  // four threads, floor 1/16 = 500 particles; two starved: they get 500 each, the other two
  // share the remaining 7000 equally
  CHECK(balanced_split(n, {1000.0, 1.0, 1.0, 1000.0}) == std::vector<std::size_t>{0, 500, 4000, 7500, n});
  // a share just above the floor that the first raise pushes below it is raised in a second
  // pass: three threads, floor 1/12, proportional shares 0.001, 0.085, 0.914; after raising the
  // first, the second is scaled to 0.085 (11/12) / 0.999 = 0.078 < 1/12 and raised too, the third
  // keeps 10/12 -> bounds {0, 1000, 2000, 12000}
  CHECK(balanced_split(12000, {1 / 0.001, 1 / 0.085, 1 / 0.914}) == std::vector<std::size_t>{0, 1000, 2000, 12000});
}

}  // namespace threads_test
