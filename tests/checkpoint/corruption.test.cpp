// SPDX-License-Identifier: MIT
// A hollow-cylinder checkpoint refuses every damaged copy of itself. The file is a real one
// (a tiny wet run stopped during the lift, saved to disk with a caller's record); every region
// of it (header, card, scenario state, stuck-bead arrays, engine blob, caller's record,
// trailer) gets bytes flipped at sampled
// offsets, and every damaged copy must be refused by both readers, load() and
// read_checkpoint_header(), with "checkpoint is corrupt". The intact file loads (control).
// Why this must hold: the trailer is an XXH64 of all bytes before it, so a change is missed
// with probability about 2^-64 per damaged copy; a test of a few thousand copies cannot hit it.
#include <capillary/dem/scenario/hollow_cylinder.hpp>

#include <catch2/catch.hpp>

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

namespace corruption_test {  // one namespace per file: tests/CMakeLists.txt builds each target as one unit

namespace sc = capillary::dem::scenario;
namespace fs = std::filesystem;
using cyl = sc::hollow_cylinder<>;

namespace {

// A tiny card (D = 14 mm, about 180 beads) with a shortened procedure: the point is a
// checkpoint with every kind of state in it (wet: bridges in the engine blob).
sc::cylinder_test tiny() {
  sc::cylinder_test c;
  c.diameter = 14e-3;
  c.fill_height = 12e-3;
  c.lift_speed = 0.10;
  c.settle_max_time = 0.05;
  c.wet_settle_time = 0.01;
  c.rest_max_time = 0.05;
  c.check_interval = 2e-3;
  c.run.dt = 2e-5;
  c.liquid.w = 0.01;
  c.seed = 5;
  return c;
}

std::string read_file(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>()};
}

void write_file(const fs::path& p, const std::string& bytes) {
  std::ofstream f(p, std::ios::binary | std::ios::trunc);
  f.write(bytes.data(), std::streamsize(bytes.size()));
}

/// The error text both readers give for `bytes` ("" if they accept it).
std::pair<std::string, std::string> refusals(const std::string& bytes) {
  std::pair<std::string, std::string> r;
  try {
    std::istringstream is(bytes);
    (void)sc::read_checkpoint_header(is);
  } catch (const sc::checkpoint_error& e) {
    r.first = e.what();
  }
  try {
    std::istringstream is(bytes);
    cyl h;
    h.load(is);
  } catch (const sc::checkpoint_error& e) {
    r.second = e.what();
  }
  return r;
}

struct region {
  const char* name;
  std::size_t begin, end;
};

/// The caller's record of the fixture (opaque to the scenario; returned by load() as written).
const std::string caller_record = "wall_s 12.5";

/// A real checkpoint on disk, and where its regions are (from the documented layout).
struct fixture {
  fs::path file;
  std::string bytes;
  std::vector<region> regions;
  fixture() {
    cyl a(tiny());
    a.generate();
    // stop inside the lift: scenario state, bridges and wall histories all non-trivial
    REQUIRE_FALSE(a.run([&] { return a.current_phase() == sc::phase::lift && a.steps() % 500 == 0; }));
    file = fs::temp_directory_path() / ("capillary_checkpoint_corruption_" + std::to_string(::getpid()) + ".bin");
    {
      std::ofstream os(file, std::ios::binary | std::ios::trunc);
      a.save(os, caller_record);
    }
    bytes = read_file(file);
    const std::size_t header = 8 + 4 + (4 + std::string(capillary::laws::toroidal::name).size()) +
                               (4 + std::string(capillary::laws::lian_rupture::name).size());
    const std::size_t card = header + sizeof(sc::cylinder_test);
    const std::size_t state = card + sizeof(sc::cylinder_state);
    std::size_t stuck = state;
    for (int k = 0; k < 7; ++k) {  // 7 arrays: u64 count + that many doubles
      std::uint64_t n;
      std::memcpy(&n, bytes.data() + stuck, 8);
      stuck += 8 + 8 * std::size_t(n);
    }
    const std::size_t trailer = bytes.size() - 16;
    const std::size_t record = trailer - (4 + caller_record.size());  // u32 length + bytes
    REQUIRE(stuck < record);
    regions = {{"header", 0, header},           {"card", header, card},
               {"state", card, state},          {"stuck beads", state, stuck},
               {"engine blob", stuck, record},  {"caller's record", record, trailer},
               {"trailer", trailer, bytes.size()}};
  }
  ~fixture() {
    std::error_code ec;
    fs::remove(file, ec);
  }
};

}  // namespace

TEST_CASE("checkpoint: flipped bytes in every region are refused as corrupt", "[dem][checkpoint][corruption]") {
  const fixture fx;
  // control: the intact file is read by both readers and restores the run
  {
    const auto [h, l] = refusals(fx.bytes);
    REQUIRE(h.empty());
    REQUIRE(l.empty());
  }
  std::mt19937_64 g(20261217);
  std::size_t damaged = 0;
  for (const region& r : fx.regions) {
    CAPTURE(r.name, r.begin, r.end);
    REQUIRE(r.end > r.begin);
    // offsets: every byte of a small region; else its first and last 8 bytes and 64 drawn
    std::vector<std::size_t> offsets;
    if (r.end - r.begin <= 64) {
      for (std::size_t o = r.begin; o < r.end; ++o) offsets.push_back(o);
    } else {
      for (std::size_t k = 0; k < 8; ++k) offsets.insert(offsets.end(), {r.begin + k, r.end - 1 - k});
      std::uniform_int_distribution<std::size_t> pick(r.begin, r.end - 1);
      for (int k = 0; k < 64; ++k) offsets.push_back(pick(g));
    }
    for (const std::size_t o : offsets) {
      // one bit, a whole byte, and four bytes overwritten (the reported case: offset 200 of a
      // checkpoint.bin changed the card's effective modulus without complaint)
      for (int mode = 0; mode < 3; ++mode) {
        std::string bad = fx.bytes;
        if (mode == 0) bad[o] = char(bad[o] ^ 0x01);
        if (mode == 1) bad[o] = char(bad[o] ^ 0xff);
        if (mode == 2)
          for (std::size_t k = o; k < std::min(o + 4, bad.size()); ++k) bad[k] = char(bad[k] ^ 0x5a);
        const auto [h, l] = refusals(bad);
        CAPTURE(o, mode, h, l);
        CHECK_THAT(h, Catch::Matchers::Contains("checkpoint is corrupt"));
        CHECK_THAT(l, Catch::Matchers::Contains("checkpoint is corrupt"));
        ++damaged;
      }
    }
  }
  // the reported case itself, through the file on disk: offset 200 overwritten with 4 bytes
  {
    std::string bad = fx.bytes;
    REQUIRE(bad.size() > 204);
    bad.replace(200, 4, "\x01\x02\x03\x04", 4);
    write_file(fx.file, bad);
    std::ifstream is(fx.file, std::ios::binary);
    cyl h;
    CHECK_THROWS_WITH(h.load(is), Catch::Matchers::Contains("checkpoint is corrupt"));
  }
  CHECK(damaged > 7 * 3 * 16);
}

TEST_CASE("checkpoint: truncated, extended and empty files are refused", "[dem][checkpoint][corruption]") {
  const fixture fx;
  const std::size_t n = fx.bytes.size();
  for (const std::size_t len : {std::size_t(0), std::size_t(1), std::size_t(11), std::size_t(12), std::size_t(27),
                                std::size_t(28), n / 3, n / 2, n - 17, n - 16, n - 9, n - 8, n - 1}) {
    CAPTURE(len);
    const auto [h, l] = refusals(fx.bytes.substr(0, len));
    CHECK_THAT(h, Catch::Matchers::Contains("checkpoint is corrupt"));
    CHECK_THAT(l, Catch::Matchers::Contains("checkpoint is corrupt"));
  }
  for (const std::string& tail : {std::string(1, '\0'), std::string("x"), fx.bytes.substr(0, 16)}) {
    const auto [h, l] = refusals(fx.bytes + tail);
    CHECK_THAT(h, Catch::Matchers::Contains("checkpoint is corrupt"));
    CHECK_THAT(l, Catch::Matchers::Contains("checkpoint is corrupt"));
  }
}

TEST_CASE("checkpoint: foreign files and the older format are named as such", "[dem][checkpoint][corruption]") {
  const fixture fx;
  const auto junk = refusals(std::string(4096, 'j'));
  CHECK_THAT(junk.first, Catch::Matchers::Contains("not a capillary hollow-cylinder checkpoint"));
  CHECK_THAT(junk.second, Catch::Matchers::Contains("not a capillary hollow-cylinder checkpoint"));
  // Format 2 (no checksum; ended with the magic): the same records with version 2 and the
  // checksum dropped, as that format wrote them.
  std::string v2 = fx.bytes.substr(0, fx.bytes.size() - 8);
  const std::uint32_t two = 2;
  std::memcpy(v2.data() + 8, &two, 4);
  const auto old = refusals(v2);
  CHECK_THAT(old.first, Catch::Matchers::Contains("older capillary (format 2"));
  CHECK_THAT(old.second, Catch::Matchers::Contains("older capillary (format 2"));
  // Format 3 (checksummed, the wall-clock time inside the scenario state): an intact file of
  // an older layout, so the version field with a valid checksum, refused by its number.
  std::string v3 = fx.bytes.substr(0, fx.bytes.size() - 8);
  const std::uint32_t three = 3;
  std::memcpy(v3.data() + 8, &three, 4);
  const std::uint64_t sum = capillary::dem::io::checksum64(v3);
  v3.append(reinterpret_cast<const char*>(&sum), 8);
  const auto old3 = refusals(v3);
  CHECK_THAT(old3.first, Catch::Matchers::Contains("older capillary (format 3"));
  CHECK_THAT(old3.second, Catch::Matchers::Contains("older capillary (format 3"));
}

TEST_CASE("checkpoint: the caller's record comes back as it was written", "[dem][checkpoint]") {
  const fixture fx;
  {
    std::istringstream is(fx.bytes);
    cyl h;
    CHECK(h.load(is) == caller_record);
  }
  // without one: empty; the largest allowed record, and one byte more refused when written
  cyl a(tiny());
  a.generate();
  a.advance();
  for (const std::string& rec : {std::string(), std::string(1u << 20, 'r')}) {
    std::stringstream blob;
    a.save(blob, rec);
    cyl b;
    CHECK(b.load(blob) == rec);
  }
  std::stringstream too_long;
  CHECK_THROWS_AS(a.save(too_long, std::string((1u << 20) + 1, 'r')), capillary::invalid_argument);
}

}  // namespace corruption_test
