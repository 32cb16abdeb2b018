// SPDX-License-Identifier: MIT
/// \file
/// \brief The hollow-cylinder (lifted-cylinder) repose-angle test of the paper (docs/test-procedure.md):
///        packing, wetting, lift at 2 cm/s, removal, rest, measurement.
///
/// Procedure (phases, in order; every decision is taken at a check point, every
/// `check_interval` of simulated time counted from the phase start, so a run is a pure function
/// of its card and seed, and a resumed run repeats it bitwise):
///  1. **generate**: radii uniform (number-uniform) in [r_min, r_max] until the next bead would
///     exceed the target mass (default: bulk density (1 - porosity) rho_s times the cylinder
///     volume up to fill_height; paper Table 2 porosity 0.40). Beads are placed by random
///     sequential addition without overlap in a column of the cylinder at solid fraction
///     `generate_fraction` (0.30) above the base plane z = 0, and fall into place
///     (docs/test-procedure.md section 2). A lattice start is not used: its settled packing is ordered enough to stand as a
///     free column when the cylinder is lifted.
///  2. **settle** dry under gravity with the settle's own friction (`settle_fric`,
///     `settle_rr_fric`: the fill packs to Table 2's porosity) and local damping `settle_damping`
///     (docs/dem-model.md section 4: acceptable for the packing only) until at rest or
///     `settle_max_time`. Then the packing is measured (analysis/packing.hpp), offered to the
///     settled callback (a checkpoint there is a packing that start_from_packing() continues with
///     another card) and the card's mu and mu_r are switched on (docs/dem.md, "Packing").
///  3. **wet** (w > 0 only): the liquid is switched on; bridges form at every touching pair at the
///     next force evaluation (docs/dem-model.md section 7: near contacts 0 < h <= L_r get none). Settle for
///     `wet_settle_time`, still damped.
///  4. **lift**: local damping 0, the cylinder moves up at `lift_speed` until it is clear of the
///     deposit: its bottom edge `clearance` x 2 r_max above the top of every bead whose centre is
///     below it, and every bead whose centre is above it moving with the cylinder (|v - v_wall|
///     < rest_vmax), both for `rest_hold` seconds (`remove_when_clear`); at the latest when the
///     bottom edge is `clearance` x 2 r_max above the top of the settled fill (no deposit bead
///     can be higher). Then every bead whose centre is still inside the cylinder's z range is
///     held by the wall (directly or through bridges): it is counted as stuck to the wall,
///     removed from the system and kept for output (tag 1); the cylinder is deactivated.
///  5. **rest**: run until at rest or `rest_max_time` after the removal.
/// At rest (docs/test-procedure.md section 4, kinetic-energy form): KE_tot < rest_ke_factor N m_mean g d_mean and
/// max |v| < rest_vmax, both holding at every check point for `rest_hold` seconds. Beads farther
/// than `base_radius` from the axis are removed and counted as runaway (during lift and rest).
///
/// Checkpoint: save()/load() write the card, the scenario state, the stuck beads and the engine
/// state (system::serialize) as one binary blob ending with an XXH64 checksum of the whole file;
/// the CLI writes it atomically.
#pragma once

#include <capillary/dem/analysis/packing.hpp>
#include <capillary/dem/analysis/repose_angle.hpp>
#include <capillary/dem/io/checksum.hpp>
#include <capillary/dem/io/particles.hpp>
#include <capillary/dem/params.hpp>
#include <capillary/dem/state_blob.hpp>
#include <capillary/dem/system.hpp>
#include <capillary/dem/walls.hpp>
#include <capillary/errors.hpp>
#include <capillary/laws/lian_rupture.hpp>
#include <capillary/laws/toroidal.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <functional>
#include <istream>
#include <iterator>
#include <limits>
#include <ostream>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

namespace capillary::dem::scenario {

/// The test card: geometry, material, procedure, model and seed (SI units throughout).
/// Trivially copyable: written verbatim into the checkpoint.
struct cylinder_test {
  // geometry and beads (paper Section 2 and Table 2; docs/test-procedure.md section 1)
  double diameter = 30e-3;        ///< inner diameter D of the hollow cylinder [m]
  double fill_height = 45e-3;     ///< H: height of the fill that sets the default target mass [m]
  double porosity = 0.40;         ///< Table 2; bulk density = (1 - porosity) rho_s
  double target_mass = 0;         ///< [kg]; 0 = (1 - porosity) rho_s pi D^2/4 H
  double r_min = 1.0e-3, r_max = 1.25e-3;  ///< bead radii, uniform in [r_min, r_max] [m]
  double rho_s = 2500;            ///< bead density [kg/m^3]
  double base_radius = 0.15;      ///< beads beyond this distance from the axis are runaway [m]
  // procedure (docs/test-procedure.md sections 2-4)
  double lift_speed = 0.02;       ///< [m/s] (paper: 2.0 cm/s)
  double clearance = 2.0;         ///< lift until bottom edge > fill top + clearance * 2 r_max
  /// Remove the cylinder as soon as it is clear of the deposit (file comment, step 4) instead
  /// of only at fill top + clearance: the same deposit without lifting through empty space
  /// (about a third of the small preset's simulated time).
  bool remove_when_clear = true;
  double settle_damping = 0.7;    ///< local damping during settle and wet settle only
  /// Sliding and rolling friction while the fill settles (step 2). Lower than the test's mu and
  /// mu_r so that the beads pack to Table 2's porosity instead of freezing where they land;
  /// the card's own mu and mu_r hold from the end of the settle on (docs/dem.md, "Packing").
  double settle_fric = 0.075;
  double settle_rr_fric = 0.24;
  double settle_max_time = 2.5;   ///< cap on the dry settle [s] (the rest criterion ends it first)
  double wet_settle_time = 0.1;   ///< wet settle before the lift [s]
  double rest_max_time = 2.0;     ///< cap after the cylinder is removed [s]
  double rest_ke_factor = 1e-6;   ///< at rest: KE < factor * N m_mean g d_mean
  double rest_vmax = 1e-3;        ///< at rest: max |v| below this [m/s]
  double rest_hold = 0.1;         ///< both must hold this long [s]
  double check_interval = 1e-3;   ///< spacing of check points [s]
  double generate_fraction = 0.30;  ///< solid fraction of the random initial column
  std::uint64_t seed = 1;         ///< radii and lattice jitter
  // the model
  contact_params contact{};       ///< rrlinear (docs/dem-model.md; local_damping is set per phase)
  liquid_params liquid{};         ///< w = 0: dry run
  run_params run{};               ///< dt, gravity, skin

  /// D = 30 mm, H = 45 mm: about 3,200 beads (docs/test-procedure.md section 6, the scaled case).
  static cylinder_test small() { return cylinder_test{}; }
  /// The paper's test at full size: D = 62 mm bore (docs/test-procedure.md section 1), 400 g of beads (~26,500),
  /// fill about 88 mm.
  static cylinder_test paper() {
    cylinder_test c;
    c.diameter = 62e-3;
    c.fill_height = 88e-3;
    c.target_mass = 0.400;
    return c;
  }
  double bulk_density() const { return (1 - porosity) * rho_s; }
  double mass_target() const {
    return target_mass > 0 ? target_mass
                           : bulk_density() * 3.14159265358979323846 * 0.25 * diameter * diameter * fill_height;
  }
};
static_assert(std::is_trivially_copyable_v<cylinder_test>);

/// Validates a card, its contact, liquid and run parameters included (throws
/// capillary::invalid_argument naming the parameter).
inline void validate(const cylinder_test& c) {
  check::positive("diameter", c.diameter, "m");
  check::positive("fill_height", c.fill_height, "m");
  check::in_range("porosity", c.porosity, 0.0, 1.0, false);
  check::non_negative("target_mass", c.target_mass, "kg");
  check::positive("r_min", c.r_min, "m");
  check::in_range("r_max", c.r_max, c.r_min, 1e300, false, "m");
  if (!(2 * c.r_max < 0.5 * c.diameter)) throw invalid_argument("r_max", c.r_max, "(0, D/4)", "m");
  check::positive("rho_s", c.rho_s, "kg/m^3");
  check::in_range("base_radius", c.base_radius, 0.5 * c.diameter, 1e300, false, "m");
  check::positive("lift_speed", c.lift_speed, "m/s");
  check::non_negative("clearance", c.clearance);
  check::in_range("settle_damping", c.settle_damping, 0.0, 1.0, false);
  check::non_negative("settle_fric", c.settle_fric);
  check::non_negative("settle_rr_fric", c.settle_rr_fric);
  check::positive("settle_max_time", c.settle_max_time, "s");
  check::non_negative("wet_settle_time", c.wet_settle_time, "s");
  check::positive("rest_max_time", c.rest_max_time, "s");
  check::positive("rest_ke_factor", c.rest_ke_factor);
  check::positive("rest_vmax", c.rest_vmax, "m/s");
  check::non_negative("rest_hold", c.rest_hold, "s");
  check::positive("check_interval", c.check_interval, "s");
  check::in_range("generate_fraction", c.generate_fraction, 0.01, 0.35, true);
  check::positive("dt", c.run.dt, "s");
  if (c.check_interval < c.run.dt) throw invalid_argument("check_interval", c.check_interval, "[dt, inf)", "s");
  validate_params(c.contact, c.liquid, c.run);  // the engine's own checks
}

enum class phase : int { generate = 0, settle = 1, wet = 2, lift = 3, rest = 4, done = 5 };

inline const char* to_string(phase p) {
  switch (p) {
    case phase::generate: return "generate";
    case phase::settle: return "settle";
    case phase::wet: return "wet";
    case phase::lift: return "lift";
    case phase::rest: return "rest";
    case phase::done: return "done";
  }
  return "?";
}

/// Scenario state between steps (trivially copyable; part of the checkpoint).
struct cylinder_state {
  phase ph = phase::generate;
  std::uint64_t phase_start_step = 0;  ///< engine step count when the phase began
  std::uint64_t next_check_step = 0;
  std::uint64_t rest_checks = 0;       ///< consecutive check points at rest
  std::uint64_t clear_checks = 0;      ///< consecutive lift check points with the cylinder clear
  std::uint64_t particles_initial = 0;
  std::uint64_t stuck = 0, runaway = 0;
  double packed_mass = 0;              ///< [kg]
  double fill_top = 0;                 ///< max z_top after the dry settle [m]
  double t_settled = 0, t_lift = 0, t_removed = 0, t_end = 0;  ///< simulated times [s]
  std::uint8_t settle_capped = 0, rest_capped = 0;
  /// 1 between the end of the settle and the switch to the test's friction and liquid: a
  /// checkpoint taken then (the packing, save_packing) can start any card with the same packing.
  std::uint8_t post_settle_pending = 0;
  double porosity_core = 0, porosity_bulk = 0, fill_height = 0;  ///< of the settled fill
  std::size_t cylinder = 0, base = 0;  ///< wall indices
  double wall_seconds = 0;             ///< accumulated wall-clock time of earlier invocations
};
static_assert(std::is_trivially_copyable_v<cylinder_state>);

/// What a check point reports (progress on stderr, periodic checkpoints).
struct progress_info {
  phase ph;
  std::uint64_t steps;
  double time, kinetic_energy, max_speed, cylinder_bottom;
  std::size_t particles, contacts, bridges;
};

/// Result of a finished test.
struct cylinder_result {
  analysis::repose_result angle;
  analysis::repose_options angle_options;
  std::size_t particles_initial = 0, deposit = 0, stuck_to_wall = 0, runaway = 0;
  double packed_mass = 0, fill_top = 0;
  double porosity_core = 0, porosity_bulk = 0, fill_height = 0;  ///< settled fill (analysis/packing.hpp)
  std::uint64_t steps = 0;
  double simulated_s = 0, t_settled = 0, t_lift = 0, t_removed = 0;
  bool settle_capped = false, rest_capped = false;
  std::size_t bridges = 0, wall_bridges = 0;
  double liquid_in_bridges = 0, total_liquid = 0;
};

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
/// 2: remove_when_clear, clear_checks; 3: XXH64 checksum trailer over the whole file.
inline constexpr std::uint32_t checkpoint_version = 3;
/// Trailer: the magic again, then the XXH64 of every byte before the checksum itself.
inline constexpr std::size_t checkpoint_trailer_bytes = 2 * sizeof(std::uint64_t);

using blob::put;
/// Reads one record. The checksum has been verified before any record is read, so a short read
/// means a file whose records do not add up (written by a faulty build), not a damaged one.
template <class T>
T get(std::istream& is) {
  T v;
  if (!blob::read(is, v)) throw checkpoint_error("checkpoint is corrupt: a record runs past the end of the data");
  return v;
}
inline void put_string(std::ostream& os, const std::string& s) {
  put(os, std::uint32_t(s.size()));
  os.write(s.data(), std::streamsize(s.size()));
}
inline std::string get_string(std::istream& is) {
  const std::uint32_t n = get<std::uint32_t>(is);
  if (n > 4096) throw checkpoint_error("checkpoint is corrupt: a name of " + std::to_string(n) + " bytes");
  std::string s(n, '\0');
  is.read(s.data(), std::streamsize(n));
  if (!is) throw checkpoint_error("checkpoint is corrupt: a record runs past the end of the data");
  return s;
}
inline void put_doubles(std::ostream& os, const std::vector<double>& v) { blob::put_vec(os, v); }
inline void get_doubles(std::istream& is, std::vector<double>& v) {
  std::uint64_t n = 0;
  switch (blob::read_vec(is, v, std::uint64_t(1) << 32, n)) {
    case blob::vec_read::ok: return;
    case blob::vec_read::too_long:
      throw checkpoint_error("checkpoint is corrupt: an array of " + std::to_string(n) + " values");
    case blob::vec_read::short_read: break;
  }
  throw checkpoint_error("checkpoint is corrupt: a record runs past the end of the data");
}
template <class T>
T peek_at(const std::string& bytes, std::size_t offset) {
  T v;
  std::memcpy(&v, bytes.data() + offset, sizeof(T));
  return v;
}
/// Reads the rest of `is` and returns it without the trailer, after checking the trailer's
/// checksum over the whole file. Refuses, naming the reason: an empty or too short file, a
/// checksum mismatch (any changed, lost or added byte: "checkpoint is corrupt"), a file of an
/// older format (no checksum), or something that is no checkpoint at all.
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
  const std::string_view covered(bytes.data(), n - sizeof(std::uint64_t));
  if (io::checksum64(covered) != peek_at<std::uint64_t>(bytes, n - sizeof(std::uint64_t))) {
    const bool magic_trailer = peek_at<std::uint64_t>(bytes, n - checkpoint_trailer_bytes) == checkpoint_magic;
    // formats 1 and 2 had no checksum and ended with the magic
    if (magic_first && version < 3 && version >= 1 && peek_at<std::uint64_t>(bytes, n - 8) == checkpoint_magic)
      throw checkpoint_error("checkpoint: written by an older capillary (format " + std::to_string(version) +
                             ", this build reads " + std::to_string(checkpoint_version) + "); rerun from the start");
    if (!magic_first && !magic_trailer)
      throw checkpoint_error("checkpoint: not a capillary hollow-cylinder checkpoint");
    throw checkpoint_error("checkpoint is corrupt: checksum mismatch (the file was changed or cut short after it "
                           "was written)");
  }
  if (!magic_first) throw checkpoint_error("checkpoint: not a capillary hollow-cylinder checkpoint");
  if (version != checkpoint_version)
    throw checkpoint_error("checkpoint: written by another version of capillary (format " + std::to_string(version) +
                           ", this build reads " + std::to_string(checkpoint_version) + ")");
  bytes.resize(n - checkpoint_trailer_bytes);
  return bytes;
}
/// u in [0, 1) from the top 53 bits of one draw (bit-exact across standard libraries).
inline double unit(std::mt19937_64& g) { return double(g() >> 11) * 0x1.0p-53; }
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
  h.law = detail::get_string(payload);
  h.rupture = detail::get_string(payload);
  return h;
}

/// The test, run step by step. `Law`, `Rupture`: the bridge force law and rupture criterion.
template <class Law = laws::toroidal, class Rupture = laws::lian_rupture>
class hollow_cylinder {
 public:
  using system_type = dem::system<double, Law, Rupture>;
  using vec = typename system_type::vec;

  explicit hollow_cylinder(const cylinder_test& card = {}, const Law& law = {}, const Rupture& rupture = {})
      : card_(validated(card)), sys_(dry_contact(card), liquid_params{}, card.run, law, rupture), law_(law),
        rupture_(rupture) {}

  const cylinder_test& card() const noexcept { return card_; }
  const cylinder_state& state() const noexcept { return st_; }
  cylinder_state& state() noexcept { return st_; }
  const system_type& engine() const noexcept { return sys_; }
  system_type& engine() noexcept { return sys_; }
  phase current_phase() const noexcept { return st_.ph; }
  bool done() const noexcept { return st_.ph == phase::done; }
  std::uint64_t steps() const noexcept { return sys_.steps(); }
  double time() const noexcept { return sys_.time(); }

  /// Builds the packing and the walls (phase generate -> settle).
  void generate() {
    if (st_.ph != phase::generate) throw std::logic_error("hollow_cylinder::generate: already generated");
    std::mt19937_64 g(card_.seed);
    const double Rc = 0.5 * card_.diameter, r1 = card_.r_max;
    const double target = card_.mass_target();
    const double pi = constants<double>::pi;
    // Radii first: number-uniform in [r_min, r_max] until the next bead would exceed the mass.
    std::vector<double> radii;
    double mass = 0, vol = 0;
    for (;;) {
      const double r = card_.r_min + (card_.r_max - card_.r_min) * detail::unit(g);
      const double v = 4.0 / 3.0 * pi * r * r * r;
      if (mass + v * card_.rho_s > target) break;
      radii.push_back(r);
      mass += v * card_.rho_s;
      vol += v;
    }
    if (radii.empty()) throw invalid_argument("target_mass", target, "at least one bead's mass", "kg");
    // Random sequential addition without overlap in a column of the cylinder at solid fraction
    // `generate_fraction` (a random, not a lattice, packing: a lattice stands as a free column).
    const double R_in = Rc - 1.01 * r1;
    double Z = vol / (card_.generate_fraction * pi * R_in * R_in) + 2 * r1;
    const double cell = 2 * r1;
    const int nc_xy = int(std::ceil(2 * Rc / cell)) + 1;
    std::vector<std::vector<std::size_t>> grid;
    std::vector<double> px, py, pz;
    int nc_z = 0;
    const auto key = [&](double x, double y, double z, int& cx, int& cy, int& cz) {
      cx = std::clamp(int((x + Rc) / cell), 0, nc_xy - 1);
      cy = std::clamp(int((y + Rc) / cell), 0, nc_xy - 1);
      cz = std::max(int(z / cell), 0);
    };
    const auto ensure = [&](int cz) {
      if (cz >= nc_z) {
        nc_z = cz + 1;
        grid.resize(std::size_t(nc_xy) * nc_xy * std::size_t(nc_z));
      }
    };
    ensure(int(Z / cell) + 1);
    for (std::size_t k = 0; k < radii.size(); ++k) {
      const double r = radii[k];
      for (int attempt = 0;; ++attempt) {
        if (attempt > 0 && attempt % 2000 == 0) Z += 2 * r1;  // crowded: make the column taller
        const double x = (2 * detail::unit(g) - 1) * R_in;
        const double y = (2 * detail::unit(g) - 1) * R_in;
        const double z = 1.01 * r1 + (Z - 2.02 * r1) * detail::unit(g);
        if (x * x + y * y > (Rc - 1.01 * r) * (Rc - 1.01 * r)) continue;
        int cx, cy, cz;
        key(x, y, z, cx, cy, cz);
        ensure(cz + 1);
        bool ok = true;
        for (int dz = -1; dz <= 1 && ok; ++dz)
          for (int dy = -1; dy <= 1 && ok; ++dy)
            for (int dx = -1; dx <= 1 && ok; ++dx) {
              const int qx = cx + dx, qy = cy + dy, qz = cz + dz;
              if (qx < 0 || qy < 0 || qz < 0 || qx >= nc_xy || qy >= nc_xy || qz >= nc_z) continue;
              for (const std::size_t j : grid[(std::size_t(qz) * nc_xy + qy) * nc_xy + qx]) {
                const double ex = px[j] - x, ey = py[j] - y, ez = pz[j] - z, rr = radii[j] + r;
                if (ex * ex + ey * ey + ez * ez < rr * rr * 1.0001) {
                  ok = false;
                  break;
                }
              }
            }
        if (!ok) continue;
        px.push_back(x);
        py.push_back(y);
        pz.push_back(z);
        grid[(std::size_t(cz) * nc_xy + cy) * nc_xy + cx].push_back(k);
        break;
      }
    }
    // Add bottom to top (memory order follows height).
    std::vector<std::size_t> order(radii.size());
    for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
    std::stable_sort(order.begin(), order.end(), [&](std::size_t i, std::size_t j) { return pz[i] < pz[j]; });
    for (const std::size_t k : order) sys_.add_particle(vec(px[k], py[k], pz[k]), radii[k], card_.rho_s);
    if (sys_.size() == 0) throw invalid_argument("target_mass", target, "at least one bead's mass", "kg");
    double top = 0;
    for (std::size_t i = 0; i < sys_.size(); ++i) top = std::max(top, double(sys_.position(2)[i]) + r1);
    st_.base = sys_.add_wall(wall<double>::floor(0.0));
    st_.cylinder = sys_.add_wall(wall<double>::cylinder(0.0, 0.0, Rc, 0.0, top + 4 * r1));
    st_.particles_initial = sys_.size();
    st_.packed_mass = mass;
    begin_phase(phase::settle);
  }

  /// Advances by one step, taking any phase decision due first. No-op when done.
  void advance() {
    if (st_.ph == phase::generate) generate();
    if (sys_.steps() >= st_.next_check_step) check_point();
    if (st_.ph == phase::done) return;
    sys_.step();
  }

  /// Runs until done or `stop()` returns true (checked between steps). `on_check` is called at
  /// every check point. Returns true when done.
  bool run(const std::function<bool()>& stop = {},
           const std::function<void(const progress_info&)>& on_check = {}) {
    on_check_ = on_check;
    while (!done()) {
      if (stop && stop()) break;
      advance();
    }
    on_check_ = {};
    return done();
  }

  /// Called at every phase transition with the phase just entered (frames for output).
  void set_phase_callback(std::function<void(phase)> f) { on_phase_ = std::move(f); }
  /// Called once when the fill has settled, before the card's friction and liquid are switched
  /// on: save() there writes a packing that start_from_packing() can continue with another card.
  void set_settled_callback(std::function<void()> f) { on_settled_ = std::move(f); }

  /// Continues a packing written by save() in the settled callback with `card`, which may differ
  /// from the packing's card only in what acts after the settle (friction mu and mu_r, liquid,
  /// lift, removal, rest cap, lift damping): the run is then bitwise the one `card` gives from
  /// scratch. Throws checkpoint_error when the file is not such a packing or a field of the
  /// packing part differs (the message names it).
  void start_from_packing(std::istream& is, const cylinder_test& card) {
    validate(card);
    load(is);
    if (st_.post_settle_pending != 1 || st_.ph != phase::settle)
      throw checkpoint_error("checkpoint: not a settled packing (write one with the settled callback)");
    const char* field = packing_mismatch(card_, card);
    if (field)
      throw checkpoint_error(std::string("packing: the card's ") + field +
                             " differs from the packing's; only what acts after the settle may differ (mu, mu_r, "
                             "liquid, lift, removal, rest cap, lift damping, law parameters)");
    card_ = card;
    // this object's law and criterion, not the packing's (the same type, maybe other parameters)
    const auto differ = [](const auto& x, const auto& y) { return std::memcmp(&x, &y, sizeof x) != 0; };
    if (differ(sys_.law(), law_)) sys_.set_law(law_);
    if (differ(sys_.rupture(), rupture_)) sys_.set_rupture(rupture_);
    apply_post_settle();
  }

  /// The first card field that the generation and settle read and that differs between a and b
  /// (nullptr: the same packing).
  static const char* packing_mismatch(const cylinder_test& a, const cylinder_test& b) {
    const auto ne = [](double x, double y) { return std::memcmp(&x, &y, sizeof x) != 0; };
    if (ne(a.diameter, b.diameter)) return "diameter";
    if (ne(a.mass_target(), b.mass_target())) return "target mass";
    if (ne(a.r_min, b.r_min)) return "r_min";
    if (ne(a.r_max, b.r_max)) return "r_max";
    if (ne(a.rho_s, b.rho_s)) return "rho_s";
    if (a.seed != b.seed) return "seed";
    if (ne(a.settle_damping, b.settle_damping)) return "settle_damping";
    if (ne(a.settle_max_time, b.settle_max_time)) return "settle_max_time";
    if (ne(a.settle_fric, b.settle_fric)) return "settle_fric";
    if (ne(a.settle_rr_fric, b.settle_rr_fric)) return "settle_rr_fric";
    if (ne(a.rest_ke_factor, b.rest_ke_factor)) return "rest_ke_factor";
    if (ne(a.rest_vmax, b.rest_vmax)) return "rest_vmax";
    if (ne(a.rest_hold, b.rest_hold)) return "rest_hold";
    if (ne(a.check_interval, b.check_interval)) return "check_interval";
    if (ne(a.generate_fraction, b.generate_fraction)) return "generate_fraction";
    const contact_params &p = a.contact, &q = b.contact;
    if (ne(p.emod, q.emod)) return "emod";
    if (ne(p.kratio, q.kratio)) return "kratio";
    if (ne(p.dp_nratio, q.dp_nratio)) return "beta_n";
    if (ne(p.dp_sratio, q.dp_sratio)) return "beta_s";
    if (p.dp_mode != q.dp_mode) return "dp_mode";
    if (ne(p.rr_kr_factor, q.rr_kr_factor)) return "rr_kr_factor";
    if (ne(a.run.dt, b.run.dt)) return "dt";
    if (ne(a.run.gx, b.run.gx) || ne(a.run.gy, b.run.gy) || ne(a.run.gz, b.run.gz)) return "gravity";
    if (ne(a.run.skin, b.run.skin)) return "skin";
    return nullptr;
  }

  /// The particles now: deposit beads tag 0, then (once removed) the stuck beads tag 1.
  io::particle_frame frame() const {
    io::particle_frame f;
    const std::size_t n = sys_.size(), ns = stuck_.r.size();
    f.step = sys_.steps();
    f.time = sys_.time();
    f.resize(n + ns);
    for (std::size_t i = 0; i < n; ++i) {
      f.x[i] = sys_.position(0)[i];
      f.y[i] = sys_.position(1)[i];
      f.z[i] = sys_.position(2)[i];
      f.r[i] = sys_.radius()[i];
      f.vx[i] = sys_.velocity(0)[i];
      f.vy[i] = sys_.velocity(1)[i];
      f.vz[i] = sys_.velocity(2)[i];
    }
    for (std::size_t k = 0; k < ns; ++k) {
      const std::size_t i = n + k;
      f.x[i] = stuck_.x[k];
      f.y[i] = stuck_.y[k];
      f.z[i] = stuck_.z[k];
      f.r[i] = stuck_.r[k];
      f.vx[i] = stuck_.vx[k];
      f.vy[i] = stuck_.vy[k];
      f.vz[i] = stuck_.vz[k];
      f.tag[i] = 1;
    }
    return f;
  }

  /// The repose-angle measurement of the deposit (any phase; meaningful when done()).
  cylinder_result result(const analysis::repose_options& base = {}) const {
    cylinder_result r;
    r.angle_options = base;
    r.angle_options.axis_x = 0;
    r.angle_options.axis_y = 0;
    r.angle_options.base_z = 0;
    r.angle = analysis::measure_repose_angle(sys_.position(0), sys_.position(1), sys_.position(2), sys_.radius(),
                                             r.angle_options);
    r.particles_initial = std::size_t(st_.particles_initial);
    r.deposit = sys_.size();
    r.stuck_to_wall = std::size_t(st_.stuck);
    r.runaway = std::size_t(st_.runaway);
    r.packed_mass = st_.packed_mass;
    r.fill_top = st_.fill_top;
    r.porosity_core = st_.porosity_core;
    r.porosity_bulk = st_.porosity_bulk;
    r.fill_height = st_.fill_height;
    r.steps = sys_.steps();
    r.simulated_s = sys_.time();
    r.t_settled = st_.t_settled;
    r.t_lift = st_.t_lift;
    r.t_removed = st_.t_removed;
    r.settle_capped = st_.settle_capped != 0;
    r.rest_capped = st_.rest_capped != 0;
    r.bridges = sys_.bridges();
    r.wall_bridges = sys_.wall_bridges();
    r.liquid_in_bridges = sys_.liquid_in_bridges();
    r.total_liquid = sys_.total_liquid();
    return r;
  }

  /// Writes the complete state (see the file comment). `law_name`/`rupture_name` go into the
  /// header so that a reader can pick the types before loading. Layout (native byte order):
  /// magic u64, format version u32, law and rupture names (u32 length + bytes), the card and
  /// the scenario state (verbatim), the stuck beads (7 arrays: u64 count + doubles), the
  /// engine blob (system::serialize), then the trailer: the magic and the XXH64 (seed 0) of
  /// every byte before it. load() and read_checkpoint_header() check the checksum first.
  void save(std::ostream& os, const std::string& law_name = Law::name,
            const std::string& rupture_name = Rupture::name) const {
    using namespace detail;
    std::ostringstream body(std::ios::binary);
    put(body, checkpoint_magic);
    put(body, checkpoint_version);
    put_string(body, law_name);
    put_string(body, rupture_name);
    put(body, card_);
    put(body, st_);
    for (const auto* v : {&stuck_.x, &stuck_.y, &stuck_.z, &stuck_.r, &stuck_.vx, &stuck_.vy, &stuck_.vz})
      put_doubles(body, *v);
    sys_.serialize(body);
    put(body, checkpoint_magic);
    if (!body) throw checkpoint_error("checkpoint: write failed");
    const std::string bytes = std::move(body).str();
    os.write(bytes.data(), std::streamsize(bytes.size()));
    put(os, io::checksum64(bytes));
    if (!os) throw checkpoint_error("checkpoint: write failed");
  }

  /// Restores a state written by save() (card, scenario state and engine state). Reads `is` to
  /// its end; refuses a file whose checksum does not match (checkpoint_error "checkpoint is
  /// corrupt: ...") before it reads any record.
  void load(std::istream& is) {
    using namespace detail;
    std::istringstream in(verified_checkpoint_payload(is));
    in.seekg(std::streamoff(sizeof(std::uint64_t) + sizeof(std::uint32_t)));
    const std::string law = get_string(in), rup = get_string(in);
    if (law != Law::name || rup != Rupture::name)
      throw checkpoint_error("checkpoint: written for law '" + law + "' with rupture '" + rup + "', not '" +
                             Law::name + "' / '" + Rupture::name + "'");
    card_ = get<cylinder_test>(in);
    st_ = get<cylinder_state>(in);
    for (auto* v : {&stuck_.x, &stuck_.y, &stuck_.z, &stuck_.r, &stuck_.vx, &stuck_.vy, &stuck_.vz})
      get_doubles(in, *v);
    stuck_.tag.assign(stuck_.r.size(), 1);
    try {
      sys_.deserialize(in);
    } catch (const std::runtime_error& e) {
      throw checkpoint_error(std::string("checkpoint is corrupt: engine state: ") + e.what());
    }
    if (in.peek() != std::char_traits<char>::eof())
      throw checkpoint_error("checkpoint is corrupt: data after the engine state");
    check_loaded();
    validate(card_);
    // Recomputes the per-particle liquid (not part of the engine blob) so that result() of a
    // finished run reads the right total; forces are restored, so the continuation is unchanged.
    if (sys_.size() > 0) sys_.prepare();
  }

 private:
  /// What load() needs beyond the checksum and the engine's own checks (blob::check_state):
  /// records that a faulty build or a made-up file could get wrong although they add up.
  void check_loaded() const {
    const auto corrupt = [](const std::string& what) { throw checkpoint_error("checkpoint is corrupt: " + what); };
    if (!blob::valid_bool_byte(card_.remove_when_clear) || !blob::valid_bool_byte(card_.liquid.wall_bridges))
      corrupt("a flag of the card is not 0 or 1");
    int ph = 0;
    std::memcpy(&ph, &st_.ph, sizeof ph);
    if (ph < int(phase::generate) || ph > int(phase::done)) corrupt("unknown phase " + std::to_string(ph));
    for (const auto* v : {&stuck_.x, &stuck_.y, &stuck_.z, &stuck_.vx, &stuck_.vy, &stuck_.vz})
      if (v->size() != stuck_.r.size()) corrupt("stuck-bead arrays of different lengths");
    if (st_.ph != phase::generate && (st_.cylinder >= sys_.walls().size() || st_.base >= sys_.walls().size()))
      corrupt("the cylinder or base wall index is out of range");
  }
  static const cylinder_test& validated(const cylinder_test& c) {
    validate(c);
    return c;
  }
  static contact_params dry_contact(const cylinder_test& c) {
    contact_params p = c.contact;
    p.local_damping = c.settle_damping;
    p.fric = c.settle_fric;
    p.rr_fric = c.settle_rr_fric;
    return p;
  }
  std::uint64_t steps_for(double t) const {
    return std::uint64_t(std::llround(std::max(t, 0.0) / card_.run.dt));
  }
  void begin_phase(phase p) {
    st_.ph = p;
    st_.phase_start_step = sys_.steps();
    st_.next_check_step = sys_.steps();  // first check at the phase start (stepped over in advance)
    st_.next_check_step += steps_for(card_.check_interval);
    st_.rest_checks = 0;
    st_.clear_checks = 0;
    if (on_phase_) on_phase_(p);
  }
  double phase_time() const { return double(sys_.steps() - st_.phase_start_step) * card_.run.dt; }

  bool at_rest_now() const {
    const std::size_t n = sys_.size();
    if (n == 0) return true;
    double msum = 0, rsum = 0;
    for (std::size_t i = 0; i < n; ++i) {
      msum += sys_.mass()[i];
      rsum += sys_.radius()[i];
    }
    const double g = std::sqrt(card_.run.gx * card_.run.gx + card_.run.gy * card_.run.gy + card_.run.gz * card_.run.gz);
    const double ke_limit = card_.rest_ke_factor * double(n) * (msum / double(n)) * g * (2 * rsum / double(n));
    return sys_.kinetic_energy() < ke_limit && sys_.max_speed() < card_.rest_vmax;
  }
  /// A condition true at `checks` consecutive check points (at least one) has held for rest_hold.
  bool held(std::uint64_t checks) const {
    return checks > 0 && double(checks) * card_.check_interval >= card_.rest_hold - 1e-12;
  }
  bool rest_held() {
    st_.rest_checks = at_rest_now() ? st_.rest_checks + 1 : 0;
    return held(st_.rest_checks);
  }

  void remove_runaway() {
    const std::size_t n = sys_.size();
    std::vector<char> rm(n, 0);
    std::size_t k = 0;
    const double R2 = card_.base_radius * card_.base_radius;
    for (std::size_t i = 0; i < n; ++i) {
      const double x = sys_.position(0)[i], y = sys_.position(1)[i];
      if (x * x + y * y > R2) {
        rm[i] = 1;
        ++k;
      }
    }
    if (k) {
      sys_.remove_particles(rm);
      st_.runaway += k;
    }
  }

  /// The lifted cylinder is clear of the deposit: its bottom edge is clearance x 2 r_max above
  /// the top of every bead whose centre is below it, and every bead whose centre is above it
  /// moves with it (|v - v_wall| < rest_vmax: held by the wall, so counted as stuck whenever
  /// the cylinder is removed).
  bool clear_of_deposit(const wall<double>& cyl) const {
    const double zb = cyl.z_bottom, gap = card_.clearance * 2 * card_.r_max;
    const double v2max = card_.rest_vmax * card_.rest_vmax;
    for (std::size_t i = 0; i < sys_.size(); ++i) {
      const double z = sys_.position(2)[i];
      if (z >= zb) {
        const double dx = sys_.velocity(0)[i] - cyl.vx, dy = sys_.velocity(1)[i] - cyl.vy,
                     dz = sys_.velocity(2)[i] - cyl.vz;
        if (!(dx * dx + dy * dy + dz * dz < v2max)) return false;
      } else if (!(z + double(sys_.radius()[i]) + gap <= zb)) {
        return false;
      }
    }
    return true;
  }

  void remove_cylinder() {
    wall<double>& cyl = sys_.walls()[st_.cylinder];
    const std::size_t n = sys_.size();
    std::vector<char> rm(n, 0);
    for (std::size_t i = 0; i < n; ++i) {
      if (double(sys_.position(2)[i]) >= cyl.z_bottom) {
        rm[i] = 1;
        stuck_.x.push_back(sys_.position(0)[i]);
        stuck_.y.push_back(sys_.position(1)[i]);
        stuck_.z.push_back(sys_.position(2)[i]);
        stuck_.r.push_back(sys_.radius()[i]);
        stuck_.vx.push_back(sys_.velocity(0)[i]);
        stuck_.vy.push_back(sys_.velocity(1)[i]);
        stuck_.vz.push_back(sys_.velocity(2)[i]);
        stuck_.tag.push_back(1);
        ++st_.stuck;
      }
    }
    sys_.remove_particles(rm);
    cyl.vz = 0;
    cyl.active = false;
  }

  void check_point() {
    st_.next_check_step = sys_.steps() + steps_for(card_.check_interval);
    const double t_phase = phase_time();
    switch (st_.ph) {
      case phase::settle: {
        const bool rest = rest_held();
        if (rest || t_phase >= card_.settle_max_time - 1e-12) {
          st_.settle_capped = rest ? 0 : 1;
          finish_settle();
        }
        break;
      }
      case phase::wet:
        if (t_phase >= card_.wet_settle_time - 1e-12) start_lift();
        break;
      case phase::lift: {
        remove_runaway();
        const wall<double>& cyl = sys_.walls()[st_.cylinder];
        st_.clear_checks = card_.remove_when_clear && clear_of_deposit(cyl) ? st_.clear_checks + 1 : 0;
        if (held(st_.clear_checks) || cyl.z_bottom >= st_.fill_top + card_.clearance * 2 * card_.r_max) {
          st_.t_removed = sys_.time();
          remove_cylinder();
          begin_phase(phase::rest);
        }
        break;
      }
      case phase::rest: {
        remove_runaway();
        const bool rest = rest_held();
        if (rest || t_phase >= card_.rest_max_time - 1e-12) {
          st_.rest_capped = rest ? 0 : 1;
          st_.t_end = sys_.time();
          begin_phase(phase::done);
        }
        break;
      }
      case phase::generate:
      case phase::done: break;
    }
    if (on_check_) {
      progress_info p{st_.ph, sys_.steps(), sys_.time(), sys_.kinetic_energy(), sys_.max_speed(),
                      sys_.walls().size() > st_.cylinder ? double(sys_.walls()[st_.cylinder].z_bottom) : 0.0,
                      sys_.size(), sys_.contacts(), sys_.bridges()};
      on_check_(p);
    }
  }

  /// The fill has settled: measure it, offer the packing (on_settled_), then switch to the
  /// card's friction and liquid.
  void finish_settle() {
    st_.t_settled = sys_.time();
    double top = 0;
    for (std::size_t i = 0; i < sys_.size(); ++i)
      top = std::max(top, double(sys_.position(2)[i]) + double(sys_.radius()[i]));
    st_.fill_top = top;
    analysis::packing_options po;
    po.bore_radius = 0.5 * card_.diameter;
    try {
      const analysis::packing_result pk = analysis::measure_packing(sys_.position(0), sys_.position(1),
                                                                    sys_.position(2), sys_.radius(), po);
      st_.porosity_core = pk.porosity_core;
      st_.porosity_bulk = pk.porosity_bulk;
      st_.fill_height = pk.fill_height;
    } catch (const invalid_argument&) {  // a fill too shallow for a core: no porosity figures
      st_.porosity_core = st_.porosity_bulk = st_.fill_height = 0;
    }
    st_.post_settle_pending = 1;
    if (on_settled_) on_settled_();
    apply_post_settle();
  }
  /// From the settle's friction to the card's (still damped until the lift), liquid on.
  void apply_post_settle() {
    st_.post_settle_pending = 0;
    contact_params c = card_.contact;
    c.local_damping = card_.settle_damping;
    sys_.set_contact(c);
    if (card_.liquid.w > 0) {
      sys_.set_liquid(card_.liquid);
      begin_phase(phase::wet);
    } else {
      start_lift();
    }
  }

  void start_lift() {
    contact_params c = card_.contact;  // local damping 0 (or the card's value) from here on
    sys_.set_contact(c);
    sys_.walls()[st_.cylinder].vz = card_.lift_speed;
    st_.t_lift = sys_.time();
    begin_phase(phase::lift);
  }

  cylinder_test card_;
  system_type sys_;
  Law law_;
  Rupture rupture_;
  cylinder_state st_{};
  io::particle_frame stuck_;
  std::function<void(const progress_info&)> on_check_;
  std::function<void(phase)> on_phase_;
  std::function<void()> on_settled_;
};

}  // namespace capillary::dem::scenario
