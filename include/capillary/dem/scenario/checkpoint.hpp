// SPDX-License-Identifier: MIT
/// \file
/// \brief The hollow-cylinder checkpoint file: its layout, the checksum that guards it, and
///        the refusal, by name, of damaged, foreign and older files.
///
/// Layout (format 4, native byte order; records through state_blob.hpp's helpers):
/// magic u64, format version u32, law and rupture names (u32 length + bytes), the card and the
/// scenario state (verbatim), the stuck beads (7 arrays: u64 count + doubles), the engine blob
/// (system::serialize), the caller's record (u32 length + bytes), then the trailer: the magic
/// and the XXH64 (seed 0) of every byte before it. Every reader checks the checksum before it
/// reads any record.
///
/// The caller's record is opaque to the scenario: a program keeps there what it needs to
/// continue its own bookkeeping on resume (the CLI: the wall-clock time of its earlier
/// invocations). It is written and returned as it is.
#pragma once

#include <capillary/require_cxx17.hpp>

#include <capillary/dem/io/checksum.hpp>
#include <capillary/dem/io/particles.hpp>
#include <capillary/dem/scenario/cylinder_state.hpp>
#include <capillary/dem/scenario/cylinder_test.hpp>
#include <capillary/dem/state_blob.hpp>
#include <capillary/errors.hpp>

#include <array>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <istream>
#include <iterator>
#include <ostream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace capillary::dem::scenario {

/// Thrown for a checkpoint that cannot be read.
class checkpoint_error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Header of a checkpoint file: enough to choose the law type before loading it.
struct checkpoint_header {
  std::string law;
  std::string rupture;
};

namespace detail {
inline constexpr std::uint64_t checkpoint_magic = 0x314c594348504143ull;  // "CAPHCYL1"
/// 2: remove_when_clear, clear_checks; 3: XXH64 checksum trailer over the whole file;
/// 4: no wall-clock time in the scenario state, the caller's record after the engine blob;
/// 5: the liquid model in the card, engine blob format 3 (the conserved liquid);
/// 6: the liquid's viscosity, minimum gap and receding angle in the card, engine blob format 4;
/// 7: engine blob format 5 (the rupture energy log); 8: the post-settle time step in the card;
/// 9: engine blob format 6 (the dropped wall bridges' energy).
inline constexpr std::uint32_t checkpoint_version = 9;
/// Trailer: the magic again, then the XXH64 of every byte before the checksum itself.
inline constexpr std::size_t checkpoint_trailer_bytes = 2 * sizeof(std::uint64_t);
/// Longest law or rupture name, longest caller's record [bytes].
inline constexpr std::uint32_t checkpoint_max_name = 4096, checkpoint_max_record = 1u << 20;

[[noreturn]] inline void records_past_end() {
  // The checksum has been verified before any record is read, so a short read means a file
  // whose records do not add up (written by a faulty build), not a damaged one.
  throw checkpoint_error("checkpoint is corrupt: a record runs past the end of the data");
}
/// Reads one record written by blob::put().
template <class T>
T get(std::istream& is) {
  T v;
  if (!blob::read(is, v)) records_past_end();
  return v;
}
/// Reads a string written by blob::put_string(); `what` names it in the error.
inline std::string get_string(std::istream& is, std::uint32_t max_length, const char* what) {
  std::string s;
  std::uint32_t n = 0;
  switch (blob::read_string(is, s, max_length, n)) {
    case blob::vec_read::ok: return s;
    case blob::vec_read::too_long:
      throw checkpoint_error(std::string("checkpoint is corrupt: ") + what + " of " + std::to_string(n) + " bytes");
    case blob::vec_read::short_read: break;
  }
  records_past_end();
}
/// Reads an array of doubles written by blob::put_vec().
inline void get_doubles(std::istream& is, std::vector<double>& v) {
  std::uint64_t n = 0;
  switch (blob::read_vec(is, v, std::uint64_t(1) << 32, n)) {
    case blob::vec_read::ok: return;
    case blob::vec_read::too_long:
      throw checkpoint_error("checkpoint is corrupt: an array of " + std::to_string(n) + " values");
    case blob::vec_read::short_read: break;
  }
  records_past_end();
}
template <class T>
T peek_at(const std::string& bytes, std::size_t offset) {
  T v;
  std::memcpy(&v, bytes.data() + offset, sizeof(T));
  return v;
}
/// The stuck beads' arrays in file order.
template <class Frame>
auto stuck_arrays(Frame& f) {
  return std::array<decltype(&f.x), 7>{&f.x, &f.y, &f.z, &f.r, &f.vx, &f.vy, &f.vz};
}

/// Reads the rest of `is` and returns it without the trailer, after checking the trailer's
/// checksum over the whole file. Refuses, naming the reason: an empty or too short file, a
/// checksum mismatch (any changed, lost or added byte: "checkpoint is corrupt"), a file of an
/// older format, or something that is no checkpoint at all.
inline std::string verified_checkpoint_payload(std::istream& is) {
  std::string bytes{std::istreambuf_iterator<char>(is), std::istreambuf_iterator<char>()};
  const std::size_t head = sizeof(std::uint64_t) + sizeof(std::uint32_t);
  if (bytes.empty()) throw checkpoint_error("checkpoint is corrupt: the file is empty");
  if (bytes.size() < head + checkpoint_trailer_bytes) {
    if (bytes.size() >= sizeof(std::uint64_t) && peek_at<std::uint64_t>(bytes, 0) != checkpoint_magic)
      throw checkpoint_error("checkpoint: not a capillary hollow-cylinder checkpoint");
    throw checkpoint_error("checkpoint is corrupt: only " + std::to_string(bytes.size()) + " bytes (truncated)");
  }
  const std::size_t n = bytes.size();
  const bool magic_first = peek_at<std::uint64_t>(bytes, 0) == checkpoint_magic;
  const std::uint32_t version = peek_at<std::uint32_t>(bytes, sizeof(std::uint64_t));
  const auto older = [&] {
    return checkpoint_error("checkpoint: written by an older capillary (format " + std::to_string(version) +
                            ", this build reads " + std::to_string(checkpoint_version) + "); rerun from the start");
  };
  const std::string_view covered(bytes.data(), n - sizeof(std::uint64_t));
  if (io::checksum64(covered) != peek_at<std::uint64_t>(bytes, n - sizeof(std::uint64_t))) {
    const bool magic_trailer = peek_at<std::uint64_t>(bytes, n - checkpoint_trailer_bytes) == checkpoint_magic;
    // formats 1 and 2 had no checksum and ended with the magic
    if (magic_first && version < 3 && version >= 1 && peek_at<std::uint64_t>(bytes, n - 8) == checkpoint_magic)
      throw older();
    if (!magic_first && !magic_trailer)
      throw checkpoint_error("checkpoint: not a capillary hollow-cylinder checkpoint");
    throw checkpoint_error("checkpoint is corrupt: checksum mismatch (the file was changed or cut short after it "
                           "was written)");
  }
  if (!magic_first) throw checkpoint_error("checkpoint: not a capillary hollow-cylinder checkpoint");
  if (version >= 1 && version < checkpoint_version) throw older();
  if (version != checkpoint_version)
    throw checkpoint_error("checkpoint: written by another version of capillary (format " + std::to_string(version) +
                           ", this build reads " + std::to_string(checkpoint_version) + ")");
  bytes.resize(n - checkpoint_trailer_bytes);
  return bytes;
}
}  // namespace detail

/// Reads the law names from a checkpoint (after checking its checksum) and leaves the stream
/// at its start.
inline checkpoint_header read_checkpoint_header(std::istream& is) {
  const auto pos = is.tellg();
  std::istringstream payload(detail::verified_checkpoint_payload(is));
  is.clear();
  is.seekg(pos);
  payload.seekg(std::streamoff(sizeof(std::uint64_t) + sizeof(std::uint32_t)));
  checkpoint_header h;
  h.law = detail::get_string(payload, detail::checkpoint_max_name, "a name");
  h.rupture = detail::get_string(payload, detail::checkpoint_max_name, "a name");
  return h;
}

/// Writes a checkpoint (the layout of the file comment). `System`: a capillary::dem::system.
template <class System>
void write_checkpoint(std::ostream& os, const checkpoint_header& names, const cylinder_test& card,
                      const cylinder_state& state, const io::particle_frame& stuck, const System& engine,
                      std::string_view caller_record) {
  using namespace detail;
  if (caller_record.size() > checkpoint_max_record)
    throw invalid_argument("caller_record size", double(caller_record.size()), "[0, 2^20] bytes");
  std::ostringstream body(std::ios::binary);
  blob::put(body, checkpoint_magic);
  blob::put(body, checkpoint_version);
  blob::put_string(body, names.law);
  blob::put_string(body, names.rupture);
  blob::put(body, card);
  blob::put(body, state);
  for (const auto* v : stuck_arrays(stuck)) blob::put_vec(body, *v);
  engine.serialize(body);
  blob::put_string(body, caller_record);
  blob::put(body, checkpoint_magic);
  if (!body) throw checkpoint_error("checkpoint: write failed");
  const std::string bytes = std::move(body).str();
  os.write(bytes.data(), std::streamsize(bytes.size()));
  blob::put(os, io::checksum64(bytes));
  if (!os) throw checkpoint_error("checkpoint: write failed");
}

/// What reading needs beyond the checksum and the engine's own checks (blob::check_state):
/// records that a faulty build or a made-up file could get wrong although they add up.
inline void check_loaded(const cylinder_test& card, const cylinder_state& state, const io::particle_frame& stuck,
                         std::size_t walls) {
  const auto corrupt = [](const std::string& what) { throw checkpoint_error("checkpoint is corrupt: " + what); };
  if (!blob::valid_bool_byte(card.remove_when_clear) || !blob::valid_bool_byte(card.liquid.wall_bridges))
    corrupt("a flag of the card is not 0 or 1");
  int ph = 0;
  std::memcpy(&ph, &state.ph, sizeof ph);
  if (ph < int(phase::generate) || ph > int(phase::done)) corrupt("unknown phase " + std::to_string(ph));
  for (const auto* v : {&stuck.x, &stuck.y, &stuck.z, &stuck.vx, &stuck.vy, &stuck.vz})
    if (v->size() != stuck.r.size()) corrupt("stuck-bead arrays of different lengths");
  if (state.ph != phase::generate && (state.cylinder >= walls || state.base >= walls))
    corrupt("the cylinder or base wall index is out of range");
}

/// Reads a checkpoint written by write_checkpoint() for the law and rupture criterion named
/// `names` into card, state, stuck (tags 1) and engine; returns the caller's record. Reads `is`
/// to its end; refuses a file whose checksum does not match ("checkpoint is corrupt: ...")
/// before it reads any record, and a file written for other laws.
template <class System>
std::string read_checkpoint(std::istream& is, const checkpoint_header& names, cylinder_test& card,
                            cylinder_state& state, io::particle_frame& stuck, System& engine) {
  using namespace detail;
  std::istringstream in(verified_checkpoint_payload(is));
  in.seekg(std::streamoff(sizeof(std::uint64_t) + sizeof(std::uint32_t)));
  const std::string law = get_string(in, checkpoint_max_name, "a name");
  const std::string rup = get_string(in, checkpoint_max_name, "a name");
  if (law != names.law || rup != names.rupture)
    throw checkpoint_error("checkpoint: written for law '" + law + "' with rupture '" + rup + "', not '" + names.law +
                           "' / '" + names.rupture + "'");
  card = get<cylinder_test>(in);
  state = get<cylinder_state>(in);
  for (auto* v : stuck_arrays(stuck)) get_doubles(in, *v);
  stuck.tag.assign(stuck.r.size(), 1);
  try {
    engine.deserialize(in);
  } catch (const std::runtime_error& e) {
    throw checkpoint_error(std::string("checkpoint is corrupt: engine state: ") + e.what());
  }
  std::string record = get_string(in, checkpoint_max_record, "the caller's record");
  if (in.peek() != std::char_traits<char>::eof())
    throw checkpoint_error("checkpoint is corrupt: data after the caller's record");
  check_loaded(card, state, stuck, engine.walls().size());
  return record;
}

}  // namespace capillary::dem::scenario
