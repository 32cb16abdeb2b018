// SPDX-License-Identifier: MIT
/// \file
/// \brief Sketch: a LAMMPS pair style adding capillary bridges (docs/coupling.md).
///
/// Compiled here against stubs/lammps_stub.hpp (LAMMPS's names, not its headers). In LAMMPS the
/// class would be registered with PairStyle(capillary, PairCapillary) and request fix
/// NEIGH_HISTORY with size_history = 2, as pair gran/hooke/history does.
/// Per pair: the capillary::bridge value (volume, present) in 2 history doubles.
/// Per particle: V_i (from radius, mass, w) and N_i of the previous step (a per-atom array
/// with forward communication for ghosts; here `count_prev`).
/// Cutoff: init_one returns 2 r_max + L_r,max (largest rupture distance, N = 1 on both sides).
#include "stubs/lammps_stub.hpp"

#include <capillary/bridge.hpp>
#include <capillary/constants.hpp>
#include <capillary/laws/lian_rupture.hpp>
#include <capillary/laws/toroidal.hpp>
#include <capillary/liquid.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

namespace sketch {

using policy = capillary::raw<double>;

class PairCapillary : public LAMMPS_NS::Pair {
 public:
  using Pair::Pair;

  void compute(int /*eflag*/, int /*vflag*/) override {
    double** x = atom->x;
    double** f = atom->f;
    const double* r = atom->radius;
    count_now.assign(count_prev.size(), 0.0);
    for (int ii = 0; ii < list->inum; ++ii) {
      const int i = list->ilist[ii];
      int* touch = fix_history->firstflag[i];
      double* hist = fix_history->firstvalue[i];
      for (int jj = 0; jj < list->numneigh[i]; ++jj) {
        const int j = list->firstneigh[i][jj] & LAMMPS_NS::NEIGHMASK;
        const double d[3] = {x[j][0] - x[i][0], x[j][1] - x[i][1], x[j][2] - x[i][2]};
        const double dist = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
        const double gap = dist - r[i] - r[j];
        const auto g = capillary::pair_geometry<policy>::spheres(r[i], r[j], gap);
        // the pair's history: 2 doubles = the bridge value
        capillary::bridge<policy> b(hist[2 * jj], hist[2 * jj + 1] != 0.0);
        b.set_volume(share(i) + share(j));  // Eq. 5 with last step's N
        b.update(gap, gap > 0 ? rupture.distance<policy>(g, fluid, b.volume()) : 0.0);
        hist[2 * jj] = b.volume();
        hist[2 * jj + 1] = b.exists() ? 1.0 : 0.0;
        touch[jj] = b.exists();
        if (!b.exists()) continue;
        const double F = b.force(law, g, fluid) / dist;  // attractive, along d
        for (int k = 0; k < 3; ++k) {
          f[i][k] += F * d[k];
          f[j][k] -= F * d[k];  // newton on: half list, j may be a ghost (reverse comm)
        }
        count_now[std::size_t(i)] += 1;
        count_now[std::size_t(j)] += 1;
      }
    }
    count_prev.swap(count_now);  // in LAMMPS: reverse comm of ghost counts, then forward comm
  }

  double init_one(int, int) override { return 2.0 * r_max + L_r_max(); }

  double w = 0.01, rho_w = 1000.0, r_max = 1e-3, rho_s_max = 2500.0;
  capillary::fluid<policy> fluid{0.072, 20.0 * capillary::constants<double>::deg};
  capillary::laws::toroidal law{};
  capillary::laws::lian_rupture rupture{};
  std::vector<double> count_prev, count_now;  // per local + ghost particle

 private:
  double liquid(int i) const {
    const double r = atom->radius[i];
    const double rho_s = atom->rmass[i] / (4.0 / 3.0 * capillary::constants<double>::pi * r * r * r);
    return capillary::liquid_per_particle<policy>(r, w, rho_s, rho_w);  // Eq. 6
  }
  double share(int i) const { return liquid(i) / std::max(count_prev[std::size_t(i)], 1.0); }
  double L_r_max() const {
    const double V = 2.0 * capillary::liquid_per_particle<policy>(r_max, w, rho_s_max, rho_w);
    return rupture.distance<policy>(capillary::pair_geometry<policy>::spheres(r_max, r_max, 0.0), fluid, V);
  }
};

}  // namespace sketch

/// Entry point of the compile check (tests/coupling): builds the style once.
void lammps_sketch_compiles(LAMMPS_NS::LAMMPS* l) {
  sketch::PairCapillary pair(l);
  (void)pair.init_one(1, 1);
}
