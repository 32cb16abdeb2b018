// SPDX-License-Identifier: MIT
/// \file
/// \brief Binary serialisation: the put/read helpers for trivially copyable records, arrays
///        and strings (shared by the engine and the scenario's checkpoint), and the layout of the
///        engine's state blob (system::serialize() / system::deserialize()).
///
/// Native byte order and scalar type: a blob is read by the build that wrote it. Records are
/// written verbatim; an array is a u64 count followed by its elements.
#pragma once

#include <capillary/require_cxx17.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <istream>
#include <ostream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

namespace capillary::dem::blob {

// ---- helpers -----------------------------------------------------------------------

/// Whether put() and put_vec() write the padding bytes of a record as zeros (GCC's
/// __builtin_clear_padding; Clang 14 has none, and then they write whatever the padding held,
/// which readers ignore): the same state then gives the same file, byte for byte.
#if defined(__has_builtin)
#  if __has_builtin(__builtin_clear_padding)
#    define CAPILLARY_BLOB_CLEARS_PADDING 1
#  endif
#endif
#if !defined(CAPILLARY_BLOB_CLEARS_PADDING)
#  define CAPILLARY_BLOB_CLEARS_PADDING 0
#endif

/// Writes one record verbatim (its padding as zeros where CAPILLARY_BLOB_CLEARS_PADDING).
template <class T>
void put(std::ostream& os, const T& v) {
  static_assert(std::is_trivially_copyable_v<T>);
#if CAPILLARY_BLOB_CLEARS_PADDING
  T copy = v;
  __builtin_clear_padding(&copy);
  os.write(reinterpret_cast<const char*>(&copy), sizeof(T));
#else
  os.write(reinterpret_cast<const char*>(&v), sizeof(T));
#endif
}
/// Writes an array: u64 count, then the elements verbatim (as put() writes each).
template <class T>
void put_vec(std::ostream& os, const std::vector<T>& v) {
  static_assert(std::is_trivially_copyable_v<T>);
  put(os, std::uint64_t(v.size()));
#if CAPILLARY_BLOB_CLEARS_PADDING
  if constexpr (!std::is_arithmetic_v<T> && !std::has_unique_object_representations_v<T>) {
    T buf[64];  // a record that may have padding: through a buffer
    for (std::size_t k = 0; k < v.size(); k += 64) {
      const std::size_t n = std::min<std::size_t>(64, v.size() - k);
      for (std::size_t q = 0; q < n; ++q) {
        buf[q] = v[k + q];
        __builtin_clear_padding(&buf[q]);
      }
      os.write(reinterpret_cast<const char*>(buf), std::streamsize(n * sizeof(T)));
    }
    return;
  }
#endif
  os.write(reinterpret_cast<const char*>(v.data()), std::streamsize(v.size() * sizeof(T)));
}
/// Reads one record written by put(); false on a short read (the caller throws its own error).
template <class T>
[[nodiscard]] bool read(std::istream& is, T& v) {
  static_assert(std::is_trivially_copyable_v<T>);
  is.read(reinterpret_cast<char*>(&v), sizeof(T));
  return bool(is);
}
/// Writes a string: u32 length, then its bytes.
inline void put_string(std::ostream& os, std::string_view s) {
  put(os, std::uint32_t(s.size()));
  os.write(s.data(), std::streamsize(s.size()));
}
/// Outcome of read_vec() and read_string().
enum class vec_read { ok, too_long, short_read };
/// Reads an array written by put_vec() into v; `count` receives the stored count. Refuses a
/// count above max_count before allocating (too_long). Reads in blocks of about 1 MiB, so that
/// a count larger than what the stream holds (a damaged or made-up file: a few bytes claiming
/// gigabytes) ends as short_read after allocating about what the stream did hold.
template <class T>
[[nodiscard]] vec_read read_vec(std::istream& is, std::vector<T>& v, std::uint64_t max_count, std::uint64_t& count) {
  static_assert(std::is_trivially_copyable_v<T>);
  if (!read(is, count)) return vec_read::short_read;
  if (count > max_count) return vec_read::too_long;
  constexpr std::uint64_t block = (std::uint64_t(1) << 20) / sizeof(T) + 1;
  v.clear();
  for (std::uint64_t done = 0; done < count;) {
    const std::uint64_t k = std::min(block, count - done);
    v.resize(std::size_t(done + k));
    is.read(reinterpret_cast<char*>(v.data() + done), std::streamsize(k * sizeof(T)));
    if (!is) return vec_read::short_read;
    done += k;
  }
  return vec_read::ok;
}

/// Reads a string written by put_string() into s; `length` receives the stored length.
/// Refuses a length above max_length before allocating (too_long).
[[nodiscard]] inline vec_read read_string(std::istream& is, std::string& s, std::uint32_t max_length,
                                          std::uint32_t& length) {
  if (!read(is, length)) return vec_read::short_read;
  if (length > max_length) return vec_read::too_long;
  s.assign(length, '\0');
  is.read(s.data(), std::streamsize(length));
  return is ? vec_read::ok : vec_read::short_read;
}

// ---- the engine's state blob ---------------------------------------------------------

/// Format tag of the engine's state blob, "6CAPDEM1" (format 6: the energy of wall bridges
/// dropped before their rupture distance and their count; format 5 had the energy dissipated
/// by ruptures and their count without those; format 4 had the liquid's viscosity, minimum gap and receding
/// contact angle in liquid_params without them, format 3 the liquid model and the conserved
/// liquid without those, format 2 the 64-byte pair record without those).
inline constexpr std::uint64_t engine_magic = 0x314d454450414336ull;
/// The older formats, refused by name: their tags differ from engine_magic only in the first
/// byte, the format's digit ("1CAPDEM1" ... "5CAPDEM1"); entry k - 1 says what format k was
/// written before.
inline constexpr int engine_format = 6;
inline constexpr const char* engine_older_formats[engine_format - 1] = {
    "0.1.0", "the conserved liquid model", "the viscous bridge force and contact-angle hysteresis",
    "the rupture energy log", "the dropped bridges' energy"};

/// Writes the fields that state_fields() lists (a bool as one byte).
class writer {
 public:
  explicit writer(std::ostream& os) noexcept : os_(os) {}
  template <class T>
  void operator()(const T& v) { put(os_, v); }
  template <class T>
  void operator()(const std::vector<T>& v) { put_vec(os_, v); }
  void operator()(bool b) { put(os_, std::uint8_t(b)); }
  /// n arrays (n is known to the reader from an earlier field).
  template <class T>
  void each(const std::vector<std::vector<T>>& vv, std::size_t) {
    for (const auto& v : vv) put_vec(os_, v);
  }

 private:
  std::ostream& os_;
};

/// Reads the fields that state_fields() lists; throws std::runtime_error on a short read or
/// an impossible array length.
class reader {
 public:
  explicit reader(std::istream& is) noexcept : is_(is) {}
  template <class T>
  void operator()(T& v) {
    if (!read(is_, v)) truncated();
  }
  template <class T>
  void operator()(std::vector<T>& v) {
    std::uint64_t n = 0;
    switch (read_vec(is_, v, std::uint64_t(1) << 40, n)) {
      case vec_read::ok: return;
      case vec_read::too_long: throw std::runtime_error("capillary::dem: corrupt DEM state blob");
      case vec_read::short_read: truncated();
    }
  }
  void operator()(bool& b) {
    std::uint8_t u = 0;
    (*this)(u);
    b = u != 0;
  }
  /// n arrays.
  template <class T>
  void each(std::vector<std::vector<T>>& vv, std::size_t n) {
    vv.assign(n, {});
    for (auto& v : vv) (*this)(v);
  }
  [[noreturn]] static void truncated() { throw std::runtime_error("capillary::dem: truncated DEM state blob"); }

 private:
  std::istream& is_;
};

/// The layout of the engine's state blob after the tag and sizeof(S): parameters, law and
/// criterion, counters, the particles' arrays, walls and wall records, the pair list with
/// its records, the conserved liquid (free liquid per particle, totals, event counts). `a` is a writer or a reader; `s` a (const) capillary::dem::system, whose
/// friend this is. Derived state (per-pair constants, incoming pairs, shares, thread
/// chunks) is not written: system::deserialize() rebuilds it.
template <class Archive, class System>
void state_fields(Archive& a, System& s) {
  a(s.contact_); a(s.liquid_); a(s.run_); a(s.law_); a(s.rupture_);
  a(s.steps_); a(s.time_); a(s.rebuilds_);
  a(s.list_dirty_); a(s.forces_valid_);
  for (int d = 0; d < 3; ++d) { a(s.x_[d]); a(s.v_[d]); a(s.w_[d]); a(s.f_[d]); a(s.t_[d]); a(s.x0_[d]); }
  a(s.r_); a(s.rho_); a(s.m_); a(s.inv_m_); a(s.inv_I_);
  a(s.nb_prev_);
  a(s.walls_);
  a.each(s.wall_rec_.hist, s.walls_.size());
  a(s.list_.start); a(s.list_.partner); a(s.list_.hist);
  // format 3: the conserved liquid (liquid_conserved.hpp)
  a(s.free_); a(s.liquid_loaded_); a(s.initial_liquid_); a(s.removed_liquid_); a(s.events_);
  // format 5: the rupture log (system::rupture_energy(), ruptures())
  a(s.rupture_energy_); a(s.ruptures_);
  // format 6: wall bridges dropped before L_r (system::dropped_energy(), drops())
  a(s.dropped_energy_); a(s.drops_);
}

/// True if the byte of a bool read verbatim (inside a record) is 0 or 1: any other byte is no
/// bool, and reading it as one is undefined behaviour. Looks at the byte, not at the bool.
inline bool valid_bool_byte(const bool& b) noexcept {
  unsigned char u = 0;
  std::memcpy(&u, &b, 1);
  return u <= 1;
}

/// Checks that the fields read by state_fields() describe a state the engine can run: every
/// per-particle array of one length, the preconditions of system::add_particle() (finite
/// position, positive radius and density) and finite positive masses and inverse inertias,
/// a pair list whose offsets and partners are in range and sorted, one wall record per wall
/// and particle, and wall kinds and flags (of walls and of pair records) of a valid value. A blob written by write_state()
/// passes; one that does not (written by a faulty build, or made up) would make the engine
/// read out of bounds. Throws std::runtime_error naming the first inconsistency.
template <class System>
void check_state(const System& s) {
  const auto corrupt = [](const std::string& what) {
    throw std::runtime_error("capillary::dem: corrupt DEM state blob: " + what);
  };
  const std::size_t n = s.r_.size();
  for (int d = 0; d < 3; ++d)
    for (const auto* v : {&s.x_[d], &s.v_[d], &s.w_[d], &s.f_[d], &s.t_[d], &s.x0_[d]})
      if (v->size() != n) corrupt("particle arrays of different lengths");
  for (const auto* v : {&s.rho_, &s.m_, &s.inv_m_, &s.inv_I_})
    if (v->size() != n) corrupt("particle arrays of different lengths");
  if (s.nb_prev_.size() != n || s.free_.size() != n) corrupt("particle arrays of different lengths");
  for (std::size_t i = 0; i < n; ++i)
    if (!(std::isfinite(double(s.free_[i])))) corrupt("particle " + std::to_string(i) + " has a non-finite free liquid");
  if (!std::isfinite(s.rupture_energy_)) corrupt("the rupture energy is not finite");
  if (!std::isfinite(s.dropped_energy_)) corrupt("the dropped bridges' energy is not finite");
  const auto positive = [](double v) { return std::isfinite(v) && v > 0; };
  for (std::size_t i = 0; i < n; ++i) {
    if (!(std::isfinite(double(s.x_[0][i])) && std::isfinite(double(s.x_[1][i])) && std::isfinite(double(s.x_[2][i]))))
      corrupt("particle " + std::to_string(i) + " has a non-finite position");
    if (!(positive(double(s.r_[i])) && positive(double(s.rho_[i])) && positive(double(s.m_[i])) &&
          positive(double(s.inv_m_[i])) && positive(double(s.inv_I_[i]))))
      corrupt("particle " + std::to_string(i) + " has a radius, density or mass that is not positive and finite");
  }
  const auto& l = s.list_;
  if (l.start.size() != n + 1 || l.start[0] != 0) corrupt("pair list offsets do not match the particles");
  if (l.hist.size() != l.partner.size() || l.start[n] != l.partner.size()) corrupt("pair list of inconsistent length");
  for (std::size_t i = 0; i < n; ++i)  // all offsets first: the partner loop below reads up to them
    if (l.start[i + 1] < l.start[i] || l.start[i + 1] > l.partner.size()) corrupt("pair list offsets out of order or beyond the pairs");
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t p = l.start[i]; p < l.start[i + 1]; ++p)
      if (l.partner[p] <= i || l.partner[p] >= n || (p > l.start[i] && l.partner[p] <= l.partner[p - 1]))
        corrupt("pair list partner out of range or out of order");
  }
  // pair_state flags: bridged and touching are 0 or 1, slip two bits (the force pass adds
  // them up as integers: any other value makes it step past its buffers)
  const auto flags_ok = [](const auto& h) {
    return h.bridged <= 1 && h.touching <= 1 && h.slip <= 3 && h.event == 0;  // no event between steps
  };
  for (const auto& h : l.hist)
    if (!flags_ok(h)) corrupt("a pair record's flags are out of range");
  if (s.wall_rec_.hist.size() != s.walls_.size()) corrupt("wall records do not match the walls");
  for (const auto& hs : s.wall_rec_.hist) {
    if (hs.size() != n) corrupt("wall records do not match the particles");
    for (const auto& h : hs)
      if (!flags_ok(h)) corrupt("a wall record's flags are out of range");
  }
  for (const auto& w : s.walls_) {
    if (!valid_bool_byte(w.active)) corrupt("a wall's active flag is not 0 or 1");
    int kind = 0;
    std::memcpy(&kind, &w.kind, sizeof kind);
    if (kind != 0 && kind != 1) corrupt("a wall of unknown kind " + std::to_string(kind));
  }
  if (!valid_bool_byte(s.liquid_.wall_bridges)) corrupt("the liquid's wall_bridges flag is not 0 or 1");
  int model = 0;
  std::memcpy(&model, &s.liquid_.model, sizeof model);
  if (model != 0 && model != 1) corrupt("a liquid model of unknown kind " + std::to_string(model));
}

/// Writes the complete state of `s` (tag, sizeof(S), state_fields(), tag).
template <class System>
void write_state(std::ostream& os, const System& s) {
  put(os, engine_magic);
  put(os, std::uint32_t(sizeof(typename System::scalar)));
  writer w(os);
  state_fields(w, s);
  put(os, engine_magic);
  if (!os) throw std::runtime_error("capillary::dem::system::serialize: write failed");
}

/// Reads a state written by write_state() into `s` (its serialised fields only).
template <class System>
void read_state(std::istream& is, System& s) {
  reader r(is);
  std::uint64_t tag = 0;
  r(tag);
  const int digit = int(tag & 0xffu) - '0';
  if ((tag & ~std::uint64_t(0xff)) == (engine_magic & ~std::uint64_t(0xff)) && digit >= 1 && digit < engine_format)
    throw std::runtime_error("capillary::dem: a DEM state blob of format " + std::to_string(digit) +
                             " (written before " + engine_older_formats[digit - 1] + "); this build reads format " +
                             std::to_string(engine_format));
  if (tag != engine_magic) throw std::runtime_error("capillary::dem: not a DEM state blob");
  std::uint32_t scalar_size = 0;
  r(scalar_size);
  if (scalar_size != sizeof(typename System::scalar))
    throw std::runtime_error("capillary::dem: state blob has another scalar type");
  state_fields(r, s);
  std::uint64_t end = 0;
  r(end);
  if (end != engine_magic || !is) reader::truncated();
  check_state(s);
}

}  // namespace capillary::dem::blob
