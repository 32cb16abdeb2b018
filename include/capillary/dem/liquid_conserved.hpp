// SPDX-License-Identifier: MIT
/// \file
/// \brief The conserved-liquid model of the DEM (liquid_model::conserved): each particle
///        carries free liquid; a bridge forming at a contact draws its volume from the free
///        liquid of its two particles, and at rupture its liquid returns to them, so liquid
///        migrates through the packing and the total (free + in bridges) is conserved.
///
/// Reference: docs/liquid-migration.md (the rules F, R, W, M and their sources: the
///            liquid-migration model of MercuryDPM, LiquidMigrationWilletInteraction::form()
///            and ::rupture(); Shi & McCarthy 2008, Powder Technol. 184, 64; Mani, Kadau, Or,
///            Herrmann 2012, Phys. Rev. Lett. 109, 248001).
///
/// Determinism (docs/liquid-migration.md "Order"): the formations and their draws of one
/// step depend only on the state at the start of the force pass, never on thread
/// scheduling. Before the pass, one serial sweep (conserved_candidates()) marks the
/// unbridged pairs and particle-wall couples whose surfaces touch, counts them per particle
/// (k_i) and sets each particle's offer F_i / k_i (F_i: its free liquid). The force pass
/// forms a bridge only at a marked pair, with the volume of rule F from the two offers, and
/// marks its ruptures. After the pass, a second serial sweep in list order
/// (conserved_settle()) takes the draws from and gives the returns to the free liquid.
#pragma once

#include <capillary/errors.hpp>
#include <capillary/fluid.hpp>
#include <capillary/geometry.hpp>
#include <capillary/liquid.hpp>
#include <capillary/require_cxx17.hpp>
#include <capillary/rupture_reach.hpp>
#include <capillary/units.hpp>

#include <capillary/dem/params.hpp>

#include <capillary/dem/pair_state.hpp>
#include <capillary/dem/walls.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace capillary::dem {

/// pair_state::event of the conserved model: what happened to the record in this step
/// (0 outside the force pass: conserved_settle() clears it).
namespace liquid_event {
inline constexpr unsigned char none = 0;       ///< nothing
inline constexpr unsigned char candidate = 1;  ///< unbridged and touching at the start of the pass
inline constexpr unsigned char formed = 2;     ///< a bridge formed in this pass (rule F)
inline constexpr unsigned char ruptured = 3;   ///< the bridge ruptured in this pass (rule R / W)
}  // namespace liquid_event

/// A bridge's volume at formation and what it takes from each particle (from_i + from_j is
/// the volume up to one rounding).
template <class S>
struct bridge_draw {
  S volume;
  S from_i;
  S from_j;
};

/// Rule F, particle-particle (MercuryDPM LiquidMigrationWilletInteraction::form(): the bridge
/// takes the free liquid of both particles up to V_max; above V_max each gives in proportion to
/// what it offers). Here a particle offers F_i / k_i, its free liquid split over the k_i bridges
/// forming at it in this step: V = min(o_i + o_j, V_max).
template <class S>
bridge_draw<S> pair_draw(S offer_i, S offer_j, S v_max) noexcept {
  const S sum = offer_i + offer_j;
  if (!(sum > v_max)) return {sum, offer_i, offer_j};
  const S from_i = v_max * (offer_i / sum);
  return {v_max, from_i, v_max - from_i};
}
/// Rule W, particle-wall formation (the wall holds no liquid): V = min(o_i, V_max), all from i.
template <class S>
bridge_draw<S> wall_draw(S offer_i, S v_max) noexcept {
  const S v = offer_i < v_max ? offer_i : v_max;
  return {v, v, S(0)};
}
/// Rule F's bounds: V_max = f_max (V_i + V_j) and V_min = f_min (V_i + V_j), with V_i, V_j the
/// Eq. 6 liquid of the two particles at the water content w (a wall: V_j = 0).
template <class S>
S bridge_volume_bound(double fraction, S eq6_i, S eq6_j) noexcept {
  return S(fraction) * (eq6_i + eq6_j);
}
/// Rule R, rupture of a particle-particle bridge: particle i gets V r_i / (r_i + r_j) (half each
/// for equal radii, as MercuryDPM's rupture(); by radius otherwise, our choice), j the rest.
template <class S>
S rupture_share_i(S volume, S r_i, S r_j) noexcept {
  return volume * (r_i / (r_i + r_j));
}

/// The arrays of the conserved model the two sweeps read and write.
template <class S>
struct conserved_arrays {
  std::size_t n;                        ///< particles
  const S* x[3];                        ///< positions (after the drift)
  const S* r;                           ///< radii
  const S* eq6;                         ///< Eq. 6 liquid per particle (for V_max, V_min)
  S* free;                              ///< free liquid per particle
  S* offer;                             ///< F_i / k_i (written by conserved_candidates())
  std::uint32_t* k;                     ///< bridges forming at each particle (scratch)
  const std::uint32_t* start;           ///< the neighbour list
  const std::uint32_t* partner;
  pair_state<S>* hist;                  ///< pair records
  const wall<S>* walls;
  std::size_t nw;
  std::vector<pair_state<S>>* wall_hist;  ///< per wall: the particles' records
  bool wall_bridges;                    ///< particle-wall bridges on
};

/// The surface gap of particle i to wall w and whether the wall acts on it, as wall_force()
/// computes them.
template <class S>
bool wall_gap(const wall<S>& w, S xi, S yi, S zi, S ri, S& gap) noexcept {
  S dist;
  bool in_range = w.active;
  if (w.kind == wall_kind::plane) {
    dist = (xi - w.px) * w.nx + (yi - w.py) * w.ny + (zi - w.pz) * w.nz;
    in_range = in_range && dist > S(0);
  } else {
    const S dx = xi - w.px, dy = yi - w.py;
    dist = w.radius - std::sqrt(dx * dx + dy * dy);
    in_range = in_range && zi >= w.z_bottom && zi <= w.z_top && dist > S(0);
  }
  gap = dist - ri;
  return in_range;
}

/// Serial sweep before a force pass: marks the candidates (unbridged records whose surfaces
/// touch: the pair test of the force pass's prefilter, |d|^2 <= (r_i + r_j)^2; a wall:
/// gap <= 0 within its range), counts them per particle (k_i) and sets offer_i = F_i / k_i
/// (0 without a candidate). Clears every other record's event.
template <class S>
void conserved_candidates(const conserved_arrays<S>& a) noexcept {
  const S* xs = a.x[0]; const S* ys = a.x[1]; const S* zs = a.x[2];
  for (std::size_t i = 0; i < a.n; ++i) a.k[i] = 0;
  for (std::size_t i = 0; i < a.n; ++i)
    for (std::uint32_t p = a.start[i]; p < a.start[i + 1]; ++p) {
      pair_state<S>& h = a.hist[p];
      h.event = liquid_event::none;
      if (h.bridged) continue;
      const std::uint32_t j = a.partner[p];
      const S dx = xs[j] - xs[i], dy = ys[j] - ys[i], dz = zs[j] - zs[i];
      const S d2 = dx * dx + dy * dy + dz * dz;
      const S rsum = a.r[i] + a.r[j];
      if (!(d2 > rsum * rsum)) {
        h.event = liquid_event::candidate;
        ++a.k[i];
        ++a.k[j];
      }
    }
  for (std::size_t w = 0; w < a.nw; ++w)
    for (std::size_t i = 0; i < a.n; ++i) {
      pair_state<S>& h = a.wall_hist[w][i];
      h.event = liquid_event::none;
      if (!a.wall_bridges || h.bridged) continue;
      S gap;
      if (wall_gap(a.walls[w], xs[i], ys[i], zs[i], a.r[i], gap) && gap <= S(0)) {
        h.event = liquid_event::candidate;
        ++a.k[i];
      }
    }
  // max(F_i, 0): the draws of one step add up to F_i up to a rounding, which may leave F_i a
  // few ulps below 0
  for (std::size_t i = 0; i < a.n; ++i)
    a.offer[i] = a.k[i] > 0 && a.free[i] > S(0) ? a.free[i] / S(a.k[i]) : S(0);
}

/// Formations and ruptures counted by conserved_settle().
struct liquid_events_count {
  std::uint64_t formed = 0;
  std::uint64_t ruptured = 0;
};

/// Serial sweep after a force pass, in list order, then the walls in order: each bridge formed
/// in the pass takes its draw (rule F / W, recomputed from the same offers) from the free
/// liquid, each ruptured bridge gives its volume back (rule R; a wall bridge: all of it to its
/// particle) and is emptied. Clears the events; adds the counts to `c`.
template <class S>
void conserved_settle(const conserved_arrays<S>& a, double f_max, liquid_events_count& c) noexcept {
  for (std::size_t i = 0; i < a.n; ++i)
    for (std::uint32_t p = a.start[i]; p < a.start[i + 1]; ++p) {
      pair_state<S>& h = a.hist[p];
      if (h.event == liquid_event::none) continue;
      const std::uint32_t j = a.partner[p];
      if (h.event == liquid_event::formed) {
        const bridge_draw<S> d =
            pair_draw(a.offer[i], a.offer[j], bridge_volume_bound(f_max, a.eq6[i], a.eq6[j]));
        a.free[i] -= d.from_i;
        a.free[j] -= d.from_j;
        ++c.formed;
      } else if (h.event == liquid_event::ruptured) {
        const S to_i = rupture_share_i(h.volume, a.r[i], a.r[j]);
        a.free[i] += to_i;
        a.free[j] += h.volume - to_i;
        h.volume = S(0);
        ++c.ruptured;
      }
      h.event = liquid_event::none;
    }
  for (std::size_t w = 0; w < a.nw; ++w)
    for (std::size_t i = 0; i < a.n; ++i) {
      pair_state<S>& h = a.wall_hist[w][i];
      if (h.event == liquid_event::formed) {
        a.free[i] -= wall_draw(a.offer[i], bridge_volume_bound(f_max, a.eq6[i], S(0))).from_i;
        ++c.formed;
      } else if (h.event == liquid_event::ruptured) {
        a.free[i] += h.volume;
        h.volume = S(0);
        ++c.ruptured;
      }
      h.event = liquid_event::none;
    }
}


// ---- the system's side ---------------------------------------------------------------------

/// The liquid totals of a capillary::dem::system `System` (its base, CRTP; a friend of it), with
/// the conserved model's state, its accessors and the system's side of its rules.
template <class System, class S>
class liquid_accounts {
 public:
  /// Total liquid held in bridges (particle-particle and particle-wall) [m^3]. Not conserved
  /// under Eq. 5 (docs/dem-model.md section 7): compare with total_liquid().
  double liquid_in_bridges() const {
    double v = 0;
    for (const auto& h : self().list_.hist)
      if (h.bridged) v += double(h.volume);
    for (const auto& wh : self().wall_rec_.hist)
      for (const auto& h : wh)
        if (h.bridged) v += double(h.volume);
    return v;
  }
  /// Total liquid [m^3]. Eq. 5: carried by the particles, sum V_i (Eq. 6). Conserved model
  /// (once loaded): free_liquid() + liquid_in_bridges(), which stays initial_liquid() -
  /// liquid_removed() up to round-off. (A system switched back to Eq. 5 by set_liquid()
  /// reports Eq. 5's total again; its free liquid is then unused.)
  double total_liquid() const {
    if (conserved_sweeps()) return free_liquid() + liquid_in_bridges();
    double v = 0;
    for (const S x : self().liq_) v += double(x);
    return v;
  }
  /// The free liquid of each particle, F_i [m^3] (not in its bridges; all 0 before loading).
  const std::vector<S>& free_liquid_volume() const noexcept { return free_; }
  /// Free liquid, sum F_i [m^3] (0 under Eq. 5).
  double free_liquid() const noexcept {
    double v = 0;
    for (const S x : free_) v += double(x);
    return v;
  }
  /// The liquid loaded [m^3]: the Eq. 6 liquid of every particle when the model started (the
  /// first prepare() with liquid_model::conserved and w > 0), plus that of particles added
  /// later and the changes of set_free_liquid(); 0 before.
  double initial_liquid() const noexcept { return initial_liquid_; }
  /// The liquid that left with removed particles [m^3] (rule M).
  double liquid_removed() const noexcept { return removed_liquid_; }
  /// Bridges formed / ruptured so far, walls included (0 under Eq. 5).
  std::uint64_t bridge_formations() const noexcept { return events_.formed; }
  std::uint64_t bridge_ruptures() const noexcept { return events_.ruptured; }
  /// Whether the conserved liquid is loaded.
  bool conserved_liquid_loaded() const noexcept { return liquid_loaded_; }
  /// Sets particle i's free liquid (finite, >= 0) once the liquid is loaded (e.g. a wet and a
  /// dry region); initial_liquid() changes by the same amount.
  void set_free_liquid(std::size_t i, S v) {
    check::non_negative("free liquid", double(v), "m^3");
    if (!liquid_loaded_)
      throw invalid_argument("free liquid before the conserved liquid is loaded", double(v), "set after prepare()");
    if (i >= free_.size()) throw invalid_argument("particle index", double(i), "[0, particle count)");
    initial_liquid_ += double(v) - double(free_[i]);
    free_[i] = v;
  }
  /// The largest rupture distance any bridge can have (both particles' Eq. 6 liquid, N = 1 each;
  /// the conserved model's V_max is at most that).
  S max_rupture_distance() const {
    const System& s = self();
    using policy = raw<S>;
    if (!(s.liquid_.w > 0) || s.size() == 0) return S(0);
    const auto [r_min, r_max] = std::minmax_element(s.r_.begin(), s.r_.end());
    const S rho_max = s.liquid_.rho_s > 0 ? S(s.liquid_.rho_s) : *std::max_element(s.rho_.begin(), s.rho_.end());
    const S v_max = S(2) * liquid_per_particle<policy>(*r_max, S(s.liquid_.w), rho_max, S(s.liquid_.rho_w));
    // the rupture distance is that of a stretched bridge: the receding angle (hysteresis.hpp)
    const fluid<policy> fl{S(s.liquid_.surface_tension), S(receding_angle(s.liquid_))};
    return longest_rupture_distance<policy>(
        [&](const pair_geometry<policy>& g) { return s.rupture_.template distance<policy>(g, fl, v_max); }, *r_min, *r_max);
  }

 protected:
  const System& self() const noexcept { return static_cast<const System&>(*this); }
  System& self() noexcept { return static_cast<System&>(*this); }

  bool conserved() const noexcept { return self().liquid_.model == liquid_model::conserved; }
  /// The conserved model's sweeps run around each force pass.
  bool conserved_sweeps() const noexcept { return conserved() && liquid_loaded_; }
  /// Eq. 6 (corrected): the liquid the water content gives particle i [m^3].
  S eq6_liquid(std::size_t i) const noexcept {
    const System& s = self();
    const S rho = s.liquid_.rho_s > 0 ? S(s.liquid_.rho_s) : s.rho_[i];
    return liquid_per_particle<raw<S>>(s.r_[i], S(s.liquid_.w), rho, S(s.liquid_.rho_w));
  }

  /// The arrays the sweeps work on.
  conserved_arrays<S> conserved_view() noexcept {
    System& s = self();
    return {s.size(), {s.x_[0].data(), s.x_[1].data(), s.x_[2].data()}, s.r_.data(), s.liq_.data(), free_.data(),
            s.share_.data(), k_.data(), s.list_.start.data(), s.list_.partner.data(), s.list_.hist.data(),
            s.walls_.data(), s.walls_.size(), s.wall_rec_.hist.data(), s.liquid_.wall_bridges};
  }

  /// Loads the conserved liquid (prepare(), once): every particle's free liquid is its Eq. 6
  /// liquid (system::liq_, just computed), and bridges that exist (formed under Eq. 5) are
  /// dissolved, so that the loaded total is the liquid the water content puts in, w m_s / rho_w.
  void load_conserved_liquid() {
    System& s = self();
    free_ = s.liq_;
    initial_liquid_ = 0;
    for (const S v : free_) initial_liquid_ += double(v);
    for (auto& h : s.list_.hist) { h.bridged = 0; h.volume = S(0); h.event = liquid_event::none; }
    for (auto& wh : s.wall_rec_.hist)
      for (auto& h : wh) { h.bridged = 0; h.volume = S(0); h.event = liquid_event::none; }
    s.wall_rec_.invalidate();
    liquid_loaded_ = true;
  }

  /// Rule M (docs/liquid-migration.md), before the particles with remove[i] != 0 are removed:
  /// a bridge between a removed and a kept particle ruptures by rule R (the kept particle gets
  /// its share); a removed particle's free liquid, its wall bridges and its share of its
  /// bridges leave with it (added to liquid_removed()).
  void conserved_remove(const std::vector<char>& remove) {
    System& s = self();
    const auto& l = s.list_;
    double gone = 0;
    for (std::size_t i = 0; i < s.size(); ++i)
      for (std::uint32_t p = l.start[i]; p < l.start[i + 1]; ++p) {
        auto& h = s.list_.hist[p];
        const std::uint32_t j = l.partner[p];
        if (!h.bridged || !(remove[i] || remove[j])) continue;
        const S to_i = rupture_share_i(h.volume, s.r_[i], s.r_[j]), to_j = h.volume - to_i;
        if (remove[i]) gone += double(to_i); else free_[i] += to_i;
        if (remove[j]) gone += double(to_j); else free_[j] += to_j;
        h.bridged = 0;
        h.volume = S(0);
      }
    for (std::size_t i = 0; i < s.size(); ++i) {
      if (!remove[i]) continue;
      gone += double(free_[i]);
      for (const auto& wh : s.wall_rec_.hist)
        if (wh[i].bridged) gone += double(wh[i].volume);
    }
    removed_liquid_ += gone;
  }

  std::vector<S> free_;            ///< F_i (serialised)
  std::vector<std::uint32_t> k_;   ///< bridges forming at each particle in this pass (scratch)
  bool liquid_loaded_ = false;     ///< free_ holds the conserved liquid (serialised)
  double initial_liquid_ = 0;      ///< serialised
  double removed_liquid_ = 0;      ///< serialised
  liquid_events_count events_{};   ///< serialised
};

}  // namespace capillary::dem
