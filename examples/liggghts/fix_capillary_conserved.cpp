// SPDX-License-Identifier: MIT
/// \file
/// \brief fix capillary's `liquid conserved` (fix_capillary.hpp): the conserved liquid of
///        capillary::dem (include/capillary/dem/liquid_conserved.hpp, docs/liquid-migration.md)
///        on LIGGGHTS's ranks.
///
/// The rules F (formation from the two particles' offers), R (rupture: the liquid back by
/// radius), W (walls: from and to the particle) and the bounds are the library's functions
/// (pair_draw, wall_draw, bridge_volume_bound, rupture_share_i), called here, not re-derived.
/// The order of one step, as capillary::dem's two sweeps around its force pass: first every
/// offer F_i / k_i is fixed from the free liquid at the step's start (conserved_offers(), then
/// the offers go to the ghosts); the force pass then forms bridges from those offers only, so its
/// draws do not depend on the order of the list, and takes the draws and gives the returns as it
/// goes (a serial pass over the list on each rank: the settling sweep in list order).
///
/// On ranks (newton off, half list; docs/coupling.md "The conserved liquid on ranks"): a pair
/// with a ghost is in the lists of both ranks, each evaluating it from the same inputs ordered by
/// tag (offers, Eq. 6 liquid, radii, gap: the same bits), so both decide the same formation,
/// volume and rupture; each takes the draw from, and gives the return to, its own particle only
/// (index < nlocal). The bridge's liquid is counted once, by the rank of the lower tag.
#include "fix_capillary.hpp"

#include <capillary/dem/liquid_conserved.hpp>

#include <liggghts/atom.h>
#include <liggghts/comm.h>
#include <liggghts/neigh_list.h>

#include <cmath>

using namespace LAMMPS_NS;

namespace capillary_liggghts {

namespace {
constexpr int neighbour_mask = 0x3FFFFFFF;  // as in fix_capillary.cpp
}  // namespace

void FixCapillary::load_free_liquid() {
  const int* mask = atom->mask;
  for (int i = 0; i < atom->nlocal; ++i)
    if ((mask[i] & groupbit) && std::isnan(free_[std::size_t(i)])) free_[std::size_t(i)] = liquid_of(i);
}

void FixCapillary::conserved_offers(bool in_list_order) {
  double** x = atom->x;
  const double* radius = atom->radius;
  const int* tag = atom->tag;
  const int* mask = atom->mask;
  const int nlocal = atom->nlocal;
  k_.assign(std::size_t(nlocal), 0);
  // candidates: touching (|d|^2 <= (r_i + r_j)^2, as capillary::dem's conserved_candidates())
  // and without a bridge last step; a pair with a ghost is counted by each rank for its own one
  for (int ii = 0; ii < list_->inum; ++ii) {
    const int i = list_->ilist[ii];
    if (!(mask[i] & groupbit)) continue;
    previous_bridges prev = previous_of(ii, i, in_list_order);
    const int* jlist = list_->firstneigh[i];
    for (int jj = 0; jj < list_->numneigh[i]; ++jj) {
      const int j = jlist[jj] & neighbour_mask;
      if (!(mask[j] & groupbit)) continue;
      const double dx = x[j][0] - x[i][0], dy = x[j][1] - x[i][1], dz = x[j][2] - x[i][2];
      const double radsum = radius[i] + radius[j];
      if (dx * dx + dy * dy + dz * dz > radsum * radsum) continue;
      double volume = 0.0;
      if (prev.pair(jj, tag[j], volume)) continue;
      ++k_[std::size_t(i)];
      if (j < nlocal) ++k_[std::size_t(j)];
    }
    for (int w = 0; w < int(walls_.size()); ++w) {
      double gap = 0, n[3], volume = 0.0;
      if (wall_gap(i, w, gap, n) && gap <= 0.0 && !prev.wall(-(w + 1), volume)) ++k_[std::size_t(i)];
    }
  }
  // max(F_i, 0): the draws of a step add up to F_i up to a rounding, which may leave it a few
  // ulps below 0 (as conserved_candidates())
  for (int i = 0; i < nlocal; ++i) {
    const double F = free_[std::size_t(i)];
    offer_[std::size_t(i)] = k_[std::size_t(i)] > 0 && F > 0.0 ? F / double(k_[std::size_t(i)]) : 0.0;
  }
  comm->forward_comm_fix(this);  // the ghosts' offers
}

bool FixCapillary::conserved_pair(int lo, int hi, bool had, double had_volume, const geometry& g, double gap,
                                  double& V) {
  namespace dem = capillary::dem;
  const int nlocal = atom->nlocal;
  if (!had) {
    // a candidate (touching, no bridge last step): rule F from the offers, lo as particle i
    const double eq6_lo = liquid_of(lo), eq6_hi = liquid_of(hi);
    const dem::bridge_draw<double> d =
        dem::pair_draw(offer_[std::size_t(lo)], offer_[std::size_t(hi)], dem::bridge_volume_bound(f_max_, eq6_lo, eq6_hi));
    // too little liquid: the pair touches without a bridge and no liquid moves
    if (!(d.volume > 0.0 && d.volume >= dem::bridge_volume_bound(f_min_, eq6_lo, eq6_hi))) return false;
    if (lo < nlocal) free_[std::size_t(lo)] -= d.from_i;
    if (hi < nlocal) free_[std::size_t(hi)] -= d.from_j;
    V = d.volume;
    return true;
  }
  V = had_volume;
  // the rupture criterion (with theta_r) for separated surfaces only, as under eq5
  if (gap > 0.0 && gap > rupture_(g, fluid_receding_, V)) {
    // rule R: lo gets V r_lo / (r_lo + r_hi), hi the rest
    const double to_lo = dem::rupture_share_i(V, atom->radius[lo], atom->radius[hi]);
    if (lo < nlocal) free_[std::size_t(lo)] += to_lo;
    if (hi < nlocal) free_[std::size_t(hi)] += V - to_lo;
    return false;
  }
  return true;
}

bool FixCapillary::conserved_wall(int i, bool had, double had_volume, const geometry& g, double gap, double& V) {
  namespace dem = capillary::dem;
  if (!had) {
    // rule W: the particle's offer up to f_max V_i, formed only at >= f_min V_i
    const double eq6 = liquid_of(i);
    const dem::bridge_draw<double> d =
        dem::wall_draw(offer_[std::size_t(i)], dem::bridge_volume_bound(f_max_, eq6, 0.0));
    if (!(d.volume > 0.0 && d.volume >= dem::bridge_volume_bound(f_min_, eq6, 0.0))) return false;
    free_[std::size_t(i)] -= d.from_i;
    V = d.volume;
    return true;
  }
  V = had_volume;
  if (gap > 0.0 && gap > rupture_(g, fluid_receding_, V)) {
    free_[std::size_t(i)] += V;  // rule W: all of it back to the particle
    return false;
  }
  return true;
}

}  // namespace capillary_liggghts
