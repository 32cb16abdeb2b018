// SPDX-License-Identifier: MIT
// Determinism of capillary::dem::system: bitwise identical results for 1, 2 and 3 OpenMP
// threads and for any split of the particles between them, and for an interrupted run resumed from serialize()/deserialize() (a
// blob of the pre-0.1.0 format 1 is refused by name); the float
// instantiation compiles and runs; particle removal keeps the history of the others.
#include <capillary/dem/system.hpp>

#include "dem/support.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>
#include <sstream>

#if defined(_OPENMP)
#  include <omp.h>
#endif

// Explicit instantiation: every member compiles for both scalar types.
template class capillary::dem::system<double>;
template class capillary::dem::system<float>;

namespace determinism_test {  // one namespace per file: tests/CMakeLists.txt builds each target as one unit

using capillary::dem::contact_params;
using capillary::dem::liquid_params;
using capillary::dem::run_params;
using capillary::dem::wall;

namespace {
template <class S>
capillary::dem::system<S> heap(double w, int n = 400) {
  liquid_params l;
  l.w = w;
  capillary::dem::system<S> s(contact_params{}, l, run_params{});
  s.add_wall(wall<S>::floor(S(0)));
  s.add_wall(wall<S>::cylinder(S(0), S(0), S(8e-3), S(0), S(0.1)));
  s.walls()[1].vz = S(0.02);  // lifted, as in the repose test
  // touching lattice (spacing 1.96 r_max): contacts from the first step
  demtest::lattice_in_cylinder(s, n, 1.0e-3, 1.25e-3, 8e-3, 0.05, 42, 2500.0, 1.96);
  return s;
}

template <class S>
bool same_state(const capillary::dem::system<S>& a, const capillary::dem::system<S>& b) {
  if (a.size() != b.size()) return false;
  auto eq = [](const std::vector<S>& x, const std::vector<S>& y) {
    return x.size() == y.size() && std::memcmp(x.data(), y.data(), x.size() * sizeof(S)) == 0;
  };
  for (int d = 0; d < 3; ++d)
    if (!eq(a.position(d), b.position(d)) || !eq(a.velocity(d), b.velocity(d)) ||
        !eq(a.angular_velocity(d), b.angular_velocity(d)) || !eq(a.force(d), b.force(d)))
      return false;
  const double ea = a.rupture_energy(), eb = b.rupture_energy();
  return a.liquid_in_bridges() == b.liquid_in_bridges() && a.contacts() == b.contacts() &&
         a.bridges() == b.bridges() && a.steps() == b.steps() && a.ruptures() == b.ruptures() &&
         std::memcmp(&ea, &eb, sizeof ea) == 0;
}
}  // namespace

TEST_CASE("results are bitwise identical for 1, 2 and 3 threads", "[dem][determinism]") {
#if defined(_OPENMP)
  const int saved = omp_get_max_threads();
  for (const double w : {0.0, 0.01}) {
    CAPTURE(w);
    omp_set_num_threads(1);
    auto a = heap<double>(w);
    a.run(1500);
    CHECK(a.contacts() > 15);
    CHECK(a.rebuilds() > 1);
    if (w > 0) CHECK(a.bridges() > 100);
    // 3 threads (wet only, to keep the test short on a 2-core machine): a middle chunk both
    // waits for a later one and serves an earlier one
    for (const int threads : {2, 3}) {
      if (threads == 3 && w == 0) continue;
      CAPTURE(threads);
      omp_set_num_threads(threads);
      auto b = heap<double>(w);
      b.run(1500);
      CHECK(same_state(a, b));
    }
  }
  omp_set_num_threads(saved);
#else
  WARN("built without OpenMP: thread-count determinism not exercised");
#endif
}

// The threads' chunks are sized by measured speed (balance_threads, default on), so the
// chunk bounds differ from run to run; the result must not depend on them. Fixed, lopsided
// bounds (one particle, an empty chunk) against the serial run; then the balancer's own
// bounds are well formed.
TEST_CASE("results do not depend on where the thread chunks end", "[dem][determinism][balance]") {
#if defined(_OPENMP)
  const int saved = omp_get_max_threads();
  const double w = 0.01;
  omp_set_num_threads(1);
  auto a = heap<double>(w);
  a.run(600);
  REQUIRE(a.rebuilds() > 0);
  const std::size_t n = a.size();
  const std::vector<std::vector<std::size_t>> splits = {
      {0, 1, n}, {0, n - 1, n}, {0, 0, n}, {0, n / 3, n / 3, n}, {0, 1, 2, n}};
  for (const auto& split : splits) {
    CAPTURE(split);
    omp_set_num_threads(int(split.size()) - 1);
    auto b = heap<double>(w);
    b.set_thread_split(split);
    b.run(600);
    CHECK(b.thread_split() == split);
    CHECK(same_state(a, b));
  }
  // balanced (the default): bounds from 0 to n, nondecreasing, no chunk below a quarter of
  // the equal share (the balancer's floor, less rounding)
  omp_set_num_threads(2);
  auto c = heap<double>(w);
  c.run(600);
  CHECK(same_state(a, c));
  const std::vector<std::size_t> got = c.thread_split();
  REQUIRE(got.size() == 3);
  CHECK(got.front() == 0);
  CHECK(got.back() == n);
  CHECK(got[1] >= n / 8 - 1);
  CHECK(n - got[1] >= n / 8 - 1);
  omp_set_num_threads(saved);
#else
  WARN("built without OpenMP: thread chunks not exercised");
#endif
}

// Pairs that neither touch nor carry a bridge contribute nothing and leave no trace in the
// sums, so a longer list (a larger skin: more such pairs, other rebuild steps) gives the same
// bits. This is what lets the wet list drop them (build_list).
TEST_CASE("pairs that neither touch nor carry a bridge change no bit", "[dem][determinism][list]") {
  for (const double w : {0.0, 0.01}) {
    CAPTURE(w);
    auto a = heap<double>(w);
    run_params wide;
    wide.skin = 4 * run_params{}.skin;
    auto b = heap<double>(w);
    b.set_run(wide);
    a.run(800);
    b.run(800);
    CHECK(b.pairs() > a.pairs() + a.size());  // the wide list is much longer
    CHECK(b.rebuilds() < a.rebuilds());
    CHECK(same_state(a, b));
  }
}

// A particle with far more incoming pairs than any particle has outgoing ones: a large sphere,
// after the 150 small ones touching its surface (a Fibonacci lattice). With the large one
// first in the second chunk, all its pairs come from the first chunk and are
// evaluated together, so the pass's scratch must hold a particle's incoming pairs too
// (neighbor_list::most_pairs counts both); the result must be the serial one.
TEST_CASE("a particle whose many pairs all come from an earlier chunk", "[dem][determinism][threads]") {
#if defined(_OPENMP)
  const auto make = [] {
    run_params rp;
    rp.dt = 3e-6;  // within the stable step of the small spheres on the large one
    capillary::dem::system<double> s(contact_params{}, liquid_params{}, rp);
    const double R = 10e-3, r = 1e-3, c = R + 0.99 * r;  // centres at 1 % overlap
    for (int k = 0; k < 150; ++k) {
      const double z = 1 - (2 * k + 1) / 150.0, rho = std::sqrt(1 - z * z), phi = 2.399963229728653 * k;
      s.add_particle({c * rho * std::cos(phi), c * rho * std::sin(phi), 0.05 + c * z}, r, 2500.0);
    }
    s.add_particle({0, 0, 0.05}, R, 2500.0);
    // spheres apart from the rest, after it in index order, so that the pass runs in parallel
    // (parallel_min_particles)
    for (int k = 0; k < 200; ++k) s.add_particle({3e-3 * (k % 15), 3e-3 * (k / 15), 0.1}, r, 2500.0);
    return s;
  };
  const int saved = omp_get_max_threads();
  omp_set_num_threads(1);
  auto a = make();
  a.run(100);
  CHECK(a.contacts() > 100);
  omp_set_num_threads(2);
  auto b = make();
  b.set_thread_split({0, 150, b.size()});
  b.run(100);
  CHECK(same_state(a, b));
  omp_set_num_threads(saved);
#else
  WARN("built without OpenMP: thread chunks not exercised");
#endif
}

TEST_CASE("set_thread_split refuses bounds that are not a split", "[dem][balance]") {
  auto s = heap<double>(0.0, 300);
  CHECK_THROWS_WITH(s.set_thread_split({0, 200, 100, 300}), Catch::Contains("nondecreasing"));
  CHECK_THROWS_WITH(s.set_thread_split({5, 100, 300}), Catch::Contains("first thread split bound"));
  // bounds for another size or team are ignored (equal chunks), not an error
  s.set_thread_split({0, 10, 20});
  s.run(20);
  CHECK(s.steps() == 20);
}

TEST_CASE("a resumed run equals the uninterrupted one, bitwise", "[dem][determinism][checkpoint]") {
  auto a = heap<double>(0.01);
  a.run(1200);
  auto b = heap<double>(0.01);
  b.run(500);
  std::stringstream blob;
  b.serialize(blob);
  capillary::dem::system<double> c;  // default parameters: all replaced by the blob
  c.deserialize(blob);
  c.run(700);
  CHECK(same_state(a, c));
  CHECK(c.walls()[1].z_bottom == a.walls()[1].z_bottom);
  // a truncated blob is refused
  std::string s = blob.str();
  std::stringstream cut(s.substr(0, s.size() / 2));
  capillary::dem::system<double> d;
  CHECK_THROWS(d.deserialize(cut));
}

TEST_CASE("a blob of format 1 or of another kind is refused by name", "[dem][checkpoint]") {
  // Format 1 ("1CAPDEM1", a 72-byte pair record) was written only before 0.1.0, format 2
  // ("2CAPDEM1") before the conserved liquid model, format 3 ("3CAPDEM1") before the viscous
  // force and hysteresis (a shorter liquid record), format 4 ("4CAPDEM1") before the rupture
  // energy log, format 5 ("5CAPDEM1") before the dropped bridges' energy, and every checkpoint
  // this version reads (format 9) holds a format-6 engine blob: all five are refused by name.
  auto a = heap<double>(0.01, 40);
  a.run(10);
  std::stringstream blob;
  a.serialize(blob);
  std::string bytes = blob.str();
  // the tag is a little-endian u64 whose bytes read "6CAPDEM1"; the older ones "1CAPDEM1" to "5CAPDEM1"
  REQUIRE(bytes.compare(0, 8, "6CAPDEM1") == 0);
  capillary::dem::system<double> c;
  for (const char format : {'1', '2', '3', '4', '5'}) {
    bytes[0] = format;
    std::stringstream old(bytes);
    CHECK_THROWS_WITH(c.deserialize(old), Catch::Contains(std::string("format ") + format));
  }
  std::stringstream foreign(std::string(64, 'x'));
  CHECK_THROWS_WITH(c.deserialize(foreign), Catch::Contains("not a DEM state blob"));
  // the untouched blob still reads
  std::stringstream same(blob.str());
  c.deserialize(same);
  CHECK(same_state(a, c));
}

TEST_CASE("the float instantiation runs", "[dem][float]") {
  auto s = heap<float>(0.01, 100);
  s.run(500);
  CHECK(s.contacts() > 0);
  CHECK(std::isfinite(s.kinetic_energy()));
}

TEST_CASE("removing particles keeps the others' history", "[dem][remove]") {
  auto a = heap<double>(0.01, 200);
  a.run(800);
  // remove the particles above z = 8 mm (none touch the ones we track)
  std::vector<char> rm(a.size(), 0);
  for (std::size_t i = 0; i < a.size(); ++i) rm[i] = a.position(2)[i] > 8e-3;
  const std::size_t removed = std::size_t(std::count(rm.begin(), rm.end(), 1));
  REQUIRE(removed > 0);
  const std::size_t bridges_before = a.bridges();
  a.remove_particles(rm);
  CHECK(a.size() == 200 - removed);
  CHECK(a.bridges() <= bridges_before);
  CHECK(a.bridges() > 0);
  a.run(200);
  CHECK(std::isfinite(a.kinetic_energy()));
}

}  // namespace determinism_test
