// SPDX-License-Identifier: MIT
// load() refuses a checkpoint whose checksum is right but whose records are not a state the
// scenario can continue (found by the checkpoint fuzz harness, tests/fuzz: it reseals every
// mutated file, so that the parser behind the checksum is reached, as with a file written by a
// faulty build or made on purpose). Each case changes one field of a real checkpoint of a tiny
// card (about ten beads), recomputes the XXH64 trailer, and must get "checkpoint is corrupt"
// without reading out of bounds (the ASan + UBSan build runs this too); the fuzzer's first
// finding, a bead moved 7.9e134 m away, must load and run.
#include "dem_analysis/tiny_card.hpp"

#include <capillary/dem/io/checksum.hpp>
#include <capillary/dem/scenario/hollow_cylinder.hpp>

#include <catch2/catch.hpp>

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <functional>
#include <sstream>
#include <string>

namespace loader_test {  // one namespace per file: tests/CMakeLists.txt builds each target as one unit

namespace sc = capillary::dem::scenario;
using cyl = sc::hollow_cylinder<>;

namespace {

/// A checkpoint taken during the lift, and the offsets of its card, state and stuck arrays.
struct lift_checkpoint {
  std::string bytes;
  std::size_t card = 0, state = 0, stuck = 0;
  lift_checkpoint() {
    cyl h(test::ten_bead_card());
    h.generate();
    REQUIRE_FALSE(h.run([&] { return h.current_phase() == sc::phase::lift && h.steps() % 200 == 0; }));
    std::ostringstream os;
    h.save(os);
    bytes = os.str();
    card = 8 + 4 + (4 + std::string(capillary::laws::toroidal::name).size()) +
           (4 + std::string(capillary::laws::lian_rupture::name).size());
    state = card + sizeof(sc::cylinder_test);
    stuck = state + sizeof(sc::cylinder_state);
  }
};

/// `bytes` with its XXH64 trailer recomputed over everything before it.
std::string resealed(std::string bytes) {
  const std::uint64_t sum = capillary::dem::io::checksum64(std::string_view(bytes.data(), bytes.size() - 8));
  std::memcpy(bytes.data() + bytes.size() - 8, &sum, 8);
  return bytes;
}

std::string load_refusal(const std::string& bytes) {
  std::istringstream is(bytes);
  cyl h;
  try {
    h.load(is);
  } catch (const sc::checkpoint_error& e) {
    return e.what();
  }
  return {};
}

template <class T>
void poke(std::string& bytes, std::size_t offset, const T& value) {
  std::memcpy(bytes.data() + offset, &value, sizeof(T));
}

}  // namespace

TEST_CASE("checkpoint: records that add up but are out of range are refused as corrupt", "[dem][checkpoint][fuzz]") {
  const lift_checkpoint cp;
  REQUIRE(load_refusal(resealed(cp.bytes)).empty());  // control: resealing alone changes nothing
  struct edit_case {
    const char* name;
    std::size_t offset;
    std::function<void(std::string&, std::size_t)> apply;
    const char* message;
  };
  const edit_case cases[] = {
      {"phase 9", cp.state + offsetof(sc::cylinder_state, ph), [](std::string& b, std::size_t o) { poke(b, o, 9); },
       "unknown phase 9"},
      {"cylinder wall index 7", cp.state + offsetof(sc::cylinder_state, cylinder),
       [](std::string& b, std::size_t o) { poke(b, o, std::size_t(7)); }, "wall index"},
      {"card flag byte 2", cp.card + offsetof(sc::cylinder_test, remove_when_clear),
       [](std::string& b, std::size_t o) { b[o] = 2; }, "flag of the card"},
      // the first stuck-bead array (x, empty during the lift) given one value: 8 bytes more
      {"stuck arrays of different lengths", cp.stuck,
       [](std::string& b, std::size_t o) {
         poke(b, o, std::uint64_t(1));
         b.insert(o + 8, std::string(8, '\0'));
       },
       "stuck-bead arrays"},
      // the fuzzer's out-of-memory case: a count of 2^32 doubles (32 GiB) in a 5 KB file
      {"stuck array count beyond the data", cp.stuck,
       [](std::string& b, std::size_t o) { poke(b, o, std::uint64_t(1) << 32); }, "runs past the end"},
  };
  for (const edit_case& c : cases) {
    std::string bad = cp.bytes;
    c.apply(bad, c.offset);
    CAPTURE(c.name);
    CHECK_THAT(load_refusal(resealed(bad)), Catch::Contains("checkpoint is corrupt") && Catch::Contains(c.message));
  }
}

TEST_CASE("checkpoint: a bead very far away loads and runs (the fuzzer's first finding)", "[dem][checkpoint][fuzz]") {
  // The engine blob's x array is the first array after the stuck beads' seven (empty during
  // the lift) and the engine's header, parameters and counters: found by its first value.
  const lift_checkpoint cp;
  cyl ref;
  {
    std::istringstream is(cp.bytes);
    ref.load(is);
  }
  const double x0 = ref.engine().position(0)[0];
  std::string bad = cp.bytes;
  const std::size_t at = bad.find(std::string(reinterpret_cast<const char*>(&x0), 8), cp.stuck);
  REQUIRE(at != std::string::npos);
  poke(bad, at, 7.9e134);
  std::istringstream is(resealed(bad));
  cyl h;
  h.load(is);  // a finite position is a position; the pair list must cope with it
  REQUIRE(h.engine().position(0)[0] == 7.9e134);
  for (int k = 0; k < 3; ++k) h.advance();
  CHECK(h.steps() == ref.steps() + 3);
}

}  // namespace loader_test
