// SPDX-License-Identifier: MIT
// The engine's state blob is refused, not trusted, when its records do not describe a state
// the engine can run (blob::check_state; found by the checkpoint fuzz harness, tests/fuzz).
// Blobs are written through state_fields() by an archive that changes one array or record on
// the way out, as a faulty build or a made-up file would: every one must be refused with
// std::runtime_error (load() turns it into "checkpoint is corrupt"), never read out of bounds
// (the ASan + UBSan build runs this too). Also: particles very far apart (any finite
// positions add_particle() accepts) get a pair list without overflowing the cell count.
#include <capillary/dem/system.hpp>

#include "dem/support.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <functional>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

namespace state_blob_test {  // one namespace per file: tests/CMakeLists.txt builds each target as one unit

using capillary::dem::contact_params;
using capillary::dem::liquid_params;
using capillary::dem::run_params;
using capillary::dem::wall;
namespace blob = capillary::dem::blob;
using sys_t = capillary::dem::system<double>;

namespace {

/// A small wet heap with bridges, contacts, two walls and their records.
sys_t wet_heap() {
  liquid_params l;
  l.w = 0.01;
  sys_t s(contact_params{}, l, run_params{});
  s.add_wall(wall<double>::floor(0.0));
  s.add_wall(wall<double>::cylinder(0.0, 0.0, 8e-3, 0.0, 0.1));
  demtest::lattice_in_cylinder(s, 40, 1.0e-3, 1.25e-3, 8e-3, 0.05, 42, 2500.0, 1.96);
  s.run(50);
  return s;
}

/// The bytes blob::put() writes for a record, and blob::put_vec() for an array's elements (the
/// padding of a record cleared as they clear it).
template <class T>
std::string bytes_of(const T& v) {
  std::ostringstream o(std::ios::binary);
  blob::put(o, v);
  return o.str();
}
template <class T>
std::string bytes_of(const std::vector<T>& v) {
  std::ostringstream o(std::ios::binary);
  blob::put_vec(o, v);
  return o.str().substr(sizeof(std::uint64_t));
}

/// Writes what write_state() writes, passing each array (count and element bytes) and each
/// record (bytes) through an edit first. Arrays and records are numbered in the order of
/// state_fields().
class tampering_writer {
 public:
  using edit = std::function<void(int index, std::uint64_t& count, std::string& bytes)>;
  tampering_writer(std::ostream& os, edit arrays, edit records) : os_(os), arrays_(std::move(arrays)), records_(std::move(records)) {}
  template <class T>
  void operator()(const T& v) {
    std::string b = bytes_of(v);
    std::uint64_t one = 1;
    const int k = record_++;
    if (records_) records_(k, one, b);
    os_.write(b.data(), std::streamsize(b.size()));
  }
  template <class T>
  void operator()(const std::vector<T>& v) {
    std::uint64_t n = v.size();
    std::string b = bytes_of(v);
    const int k = array_++;
    if (arrays_) arrays_(k, n, b);
    blob::put(os_, n);
    os_.write(b.data(), std::streamsize(b.size()));
  }
  void operator()(bool b) { blob::put(os_, std::uint8_t(b)); }
  template <class T>
  void each(const std::vector<std::vector<T>>& vv, std::size_t) {
    for (const auto& v : vv) (*this)(v);
  }
  int arrays() const { return array_; }

 private:
  std::ostream& os_;
  edit arrays_, records_;
  int array_ = 0, record_ = 0;
};

std::string tampered(const sys_t& s, tampering_writer::edit arrays, tampering_writer::edit records = {},
                     int* n_arrays = nullptr) {
  std::ostringstream os;
  blob::put(os, blob::engine_magic);
  blob::put(os, std::uint32_t(sizeof(double)));
  tampering_writer w(os, std::move(arrays), std::move(records));
  blob::state_fields(w, s);
  blob::put(os, blob::engine_magic);
  if (n_arrays) *n_arrays = w.arrays();
  return os.str();
}

/// The refusal message of deserialize() for `bytes`, "" if accepted.
std::string refusal(const std::string& bytes) {
  std::istringstream is(bytes);
  sys_t c;
  try {
    c.deserialize(is);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return {};
}

template <class T>
void poke(std::string& bytes, std::size_t element, const T& value) {
  std::memcpy(bytes.data() + element * sizeof(T), &value, sizeof(T));
}

// Array numbers in state_fields(): x, v, w, f, t, x0 per axis (0..17), r 18, rho 19, m 20,
// inv_m 21, inv_I 22, nb_prev 23, walls 24, one wall record array per wall (25, 26), then the
// pair list: start 27, partner 28, records 29, then (format 3) the free liquid 30. Records:
// contact 0, liquid 1 (format 4: with the viscosity, minimum gap and receding angle), run 2, ...
constexpr int a_x = 0, a_r = 18, a_inv_m = 21, a_walls = 24, a_wall_records = 25, a_start = 27, a_partner = 28,
              a_pair_records = 29, a_free = 30, n_blob_arrays = 31;
constexpr int r_liquid = 1;

}  // namespace

TEST_CASE("state blob: an unchanged blob written by the tampering writer is read (control)", "[dem][checkpoint][blob]") {
  const sys_t s = wet_heap();
  REQUIRE(s.bridges() > 0);
  int n_arrays = 0;
  const std::string same = tampered(s, {}, {}, &n_arrays);
  CHECK(n_arrays == n_blob_arrays);
  std::ostringstream ref;
  s.serialize(ref);
  CHECK(same == ref.str());  // the writer reproduces write_state() byte for byte
  CHECK(refusal(same).empty());
}

TEST_CASE("state blob: an array one element short is refused, whichever it is", "[dem][checkpoint][blob]") {
  const sys_t s = wet_heap();
  for (int k = 0; k < n_blob_arrays; ++k) {
    const std::string bytes = tampered(s, [k](int i, std::uint64_t& n, std::string& b) {
      if (i != k || n == 0) return;
      b.resize(b.size() - b.size() / n);
      --n;
    });
    CAPTURE(k);
    CHECK_FALSE(refusal(bytes).empty());
  }
}

TEST_CASE("state blob: out-of-range values are refused by name", "[dem][checkpoint][blob]") {
  const sys_t s = wet_heap();
  const std::uint32_t n = std::uint32_t(s.size());
  const double nan = std::numeric_limits<double>::quiet_NaN();
  struct edit_case {
    const char* name;
    int array;
    std::function<void(std::string&)> apply;
    const char* message;
  };
  const edit_case cases[] = {
      {"NaN position", a_x, [&](std::string& b) { poke(b, 3, nan); }, "non-finite position"},
      {"zero radius", a_r, [](std::string& b) { poke(b, 2, 0.0); }, "not positive and finite"},
      {"negative radius", a_r, [](std::string& b) { poke(b, 2, -1e-3); }, "not positive and finite"},
      {"infinite inverse mass", a_inv_m, [](std::string& b) { poke(b, 0, HUGE_VAL); }, "not positive and finite"},
      {"first offset not 0", a_start, [](std::string& b) { poke(b, 0, std::uint32_t(1)); }, "offsets"},
      {"decreasing offsets", a_start, [&](std::string& b) { poke(b, 1, std::uint32_t(s.pairs() + 1)); }, "pair list"},
      {"partner = particle count", a_partner, [&](std::string& b) { poke(b, 0, n); }, "partner out of range"},
      {"partner below its particle", a_partner, [](std::string& b) { poke(b, 0, std::uint32_t(0)); },
       "partner out of range"},
      {"wall flag byte 2", a_walls,
       [](std::string& b) { b[offsetof(wall<double>, active)] = 2; }, "active flag"},
      {"wall kind 7", a_walls, [](std::string& b) { poke(b, 0, 7); }, "unknown kind"},
      // the force pass adds the flags up as integers: bridged = 2 stepped past its buffers
      // (the fuzz harness's heap-buffer-overflow in force_pass.hpp)
      {"pair record bridged = 2", a_pair_records,
       [](std::string& b) { b[offsetof(capillary::dem::pair_state<double>, bridged)] = 2; }, "pair record's flags"},
      {"pair record touching = 255", a_pair_records,
       [](std::string& b) { b[offsetof(capillary::dem::pair_state<double>, touching)] = char(255); },
       "pair record's flags"},
      {"wall record slip = 4", a_wall_records,
       [](std::string& b) { b[offsetof(capillary::dem::pair_state<double>, slip)] = 4; }, "wall record's flags"},
      // the conserved liquid: an event is cleared at the end of every step
      {"pair record event = 1", a_pair_records,
       [](std::string& b) { b[offsetof(capillary::dem::pair_state<double>, event)] = 1; }, "pair record's flags"},
      {"NaN free liquid", a_free, [&](std::string& b) { poke(b, 1, nan); }, "non-finite free liquid"},
  };
  REQUIRE(s.pairs() > 0);
  for (const edit_case& c : cases) {
    const std::string bytes = tampered(s, [&](int i, std::uint64_t&, std::string& b) {
      if (i == c.array) c.apply(b);
    });
    CAPTURE(c.name);
    CHECK_THAT(refusal(bytes), Catch::Contains(c.message));
  }
  // a bool of a parameter record with a byte that is no bool
  const std::string flag = tampered(s, {}, [](int i, std::uint64_t&, std::string& b) {
    if (i == r_liquid) b[offsetof(liquid_params, wall_bridges)] = 2;
  });
  CHECK_THAT(refusal(flag), Catch::Contains("wall_bridges"));
  const std::string model = tampered(s, {}, [](int i, std::uint64_t&, std::string& b) {
    if (i == r_liquid) poke(b, offsetof(liquid_params, model) / sizeof(int), 5);
  });
  CHECK_THAT(refusal(model), Catch::Contains("liquid model"));
  // format 4: the viscous force's and the hysteresis' parameters of a blob are checked as
  // set_liquid() checks them (capillary::invalid_argument naming the field)
  struct param_case {
    std::size_t offset;
    double value;
    const char* name;
  };
  for (const param_case& c : {param_case{offsetof(liquid_params, viscosity), -1e-3, "invalid viscosity"},
                              param_case{offsetof(liquid_params, viscous_min_gap_ratio), 0.0, "viscous_min_gap_ratio"},
                              param_case{offsetof(liquid_params, receding_contact_angle), 2.0, "receding_contact_angle"}}) {
    const std::string bytes = tampered(s, {}, [&](int i, std::uint64_t&, std::string& b) {
      if (i == r_liquid) poke(b, c.offset / sizeof(double), c.value);
    });
    std::istringstream is(bytes);
    sys_t d;
    CAPTURE(c.name);
    CHECK_THROWS_WITH(d.deserialize(is), Catch::Contains(c.name));
  }
}

TEST_CASE("state blob: an array count beyond the data is refused without allocating it", "[dem][checkpoint][blob]") {
  // The fuzz harness's out-of-memory case: a few KB claiming 2^39 doubles (4 TiB). Read in
  // blocks, it ends as a truncated blob; allocated at once, it would throw std::bad_alloc
  // (not a refusal) or exhaust the memory.
  const sys_t s = wet_heap();
  const std::string bytes = tampered(s, [](int i, std::uint64_t& n, std::string&) {
    if (i == a_x) n = std::uint64_t(1) << 39;
  });
  CHECK_THAT(refusal(bytes), Catch::Contains("truncated"));
}

TEST_CASE("pair list: particles very far apart get their pairs without overflow", "[dem][list]") {
  // The checkpoint fuzz harness's first finding: a bead 7.9e134 m away made the cell count
  // (hi - lo) / cell overflow its conversion to long (undefined behaviour; the ASan + UBSan
  // build reports it). Any finite position is accepted by add_particle().
  for (const double far : {7.9e134, 1e300, -1e300}) {
    sys_t s(contact_params{}, liquid_params{}, run_params{});
    s.add_particle(sys_t::vec(0, 0, 0), 1e-3, 2500);
    s.add_particle(sys_t::vec(1.9e-3, 0, 0), 1e-3, 2500);  // overlapping the first
    s.add_particle(sys_t::vec(far, 0, 0), 1e-3, 2500);
    s.prepare();
    CAPTURE(far);
    CHECK(s.pairs() == 1);
    CHECK(s.contacts() == 1);
  }
}

// A record's padding is written as zeros where the compiler can clear it (GCC's
// __builtin_clear_padding; CAPILLARY_BLOB_CLEARS_PADDING), so that the same state gives the same
// checkpoint byte for byte; before, two runs of one card wrote different bytes there (stack
// garbage in the parameter records' padding). The record's values are written unchanged.
struct padded_record {
  double a;
  std::int32_t b;  // 4 bytes of padding follow (alignment of c)
  double c;
};
static_assert(sizeof(padded_record) == 24, "the test needs the padding after b");

TEST_CASE("state blob: a record's padding is written as zeros, its values as they are", "[dem][checkpoint][blob]") {
  padded_record r;
  std::memset(static_cast<void*>(&r), 0xAB, sizeof r);  // garbage in the padding, as the stack leaves it
  r.a = 1.5;
  r.b = 7;
  r.c = -2.25;
  std::vector<padded_record> v(3, r);
  std::ostringstream one(std::ios::binary), many(std::ios::binary);
  blob::put(one, r);
  blob::put_vec(many, v);
  const std::string s = one.str(), m = many.str();
  REQUIRE(s.size() == sizeof r);
  REQUIRE(m.size() == 8 + 3 * sizeof r);
  padded_record back;
  std::memcpy(static_cast<void*>(&back), s.data(), sizeof back);
  CHECK(back.a == 1.5);
  CHECK(back.b == 7);
  CHECK(back.c == -2.25);
  if (CAPILLARY_BLOB_CLEARS_PADDING) {
    for (std::size_t k = 12; k < 16; ++k) CHECK(s[k] == '\0');
    for (std::size_t e = 0; e < 3; ++e)
      for (std::size_t k = 12; k < 16; ++k) CHECK(m[8 + e * sizeof r + k] == '\0');
    CHECK(m.substr(8, sizeof r) == s);
  } else {
    WARN("this compiler has no __builtin_clear_padding: padding is written as it is (readers ignore it)");
  }
}

}  // namespace state_blob_test
