// SPDX-License-Identifier: MIT
/// \file
/// \brief The liquid bridges of a capillary::dem::system as they stand after the last step,
///        with their force (for output: io/vtk_xml.hpp). Read only; a friend of the system.
#pragma once

#include <capillary/geometry.hpp>
#include <capillary/units.hpp>

#include <capillary/dem/pair_state.hpp>
#include <capillary/dem/walls.hpp>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace capillary::dem {

/// One liquid bridge.
struct bridge_info {
  std::uint32_t i = 0;  ///< particle
  std::uint32_t j = 0;  ///< the other particle (j > i), or the wall's index when `wall`
  bool wall = false;    ///< a particle-wall bridge
  double volume = 0;    ///< bridge volume [m^3]
  double gap = 0;       ///< surface separation at the current positions [m] (<= 0: touching)
  double force = 0;     ///< attractive force of the law at that gap and volume [N]
  double contact[3] = {0, 0, 0};  ///< wall bridges: the wall point nearest the centre [m]
};

/// The liquid bridges of `sys` (pairs first, in list order, then particle-wall couples by
/// wall), with the force the law gives at the current positions: the bridge force of the last
/// force pass (docs/dem-model.md section 7) evaluated after that step's drift.
template <class System>
std::vector<bridge_info> bridge_list(const System& sys) {
  std::vector<bridge_info> out;
  using S = typename System::scalar;
  using index = typename System::index;
  using policy = raw<S>;
  for (index i = 0; i + 1 < sys.list_.start.size(); ++i)
    for (index p = sys.list_.start[i]; p < sys.list_.start[i + 1]; ++p) {
      const pair_state<S>& h = sys.list_.hist[p];
      if (!h.bridged) continue;
      const index j = sys.list_.partner[p];
      const S dx = sys.x_[0][j] - sys.x_[0][i], dy = sys.x_[1][j] - sys.x_[1][i], dz = sys.x_[2][j] - sys.x_[2][i];
      const S gap = std::sqrt(dx * dx + dy * dy + dz * dz) - sys.r_[i] - sys.r_[j];
      bridge_info b;
      b.i = i;
      b.j = j;
      b.volume = double(h.volume);
      b.gap = double(gap);
      b.force = double(sys.kernel_.force(pair_geometry<policy>::spheres(sys.r_[i], sys.r_[j], gap), h.volume));
      out.push_back(b);
    }
  for (std::size_t k = 0; k < sys.walls_.size(); ++k) {
    const wall<S>& w = sys.walls_[k];
    for (index i = 0; i < sys.size(); ++i) {
      const pair_state<S>& h = sys.wall_rec_.hist[k][i];
      if (!h.bridged) continue;
      bridge_info b;
      b.i = i;
      b.j = index(k);
      b.wall = true;
      b.volume = double(h.volume);
      S dist;  // centre to wall surface, as wall_force() measures it
      if (w.kind == wall_kind::plane) {
        dist = (sys.x_[0][i] - w.px) * w.nx + (sys.x_[1][i] - w.py) * w.ny + (sys.x_[2][i] - w.pz) * w.nz;
        b.contact[0] = double(sys.x_[0][i] - dist * w.nx);
        b.contact[1] = double(sys.x_[1][i] - dist * w.ny);
        b.contact[2] = double(sys.x_[2][i] - dist * w.nz);
      } else {
        const S ex = sys.x_[0][i] - w.px, ey = sys.x_[1][i] - w.py, rho = std::sqrt(ex * ex + ey * ey);
        dist = w.radius - rho;
        const S cx = rho > S(0) ? ex / rho : S(1), cy = rho > S(0) ? ey / rho : S(0);
        b.contact[0] = double(w.px + w.radius * cx);
        b.contact[1] = double(w.py + w.radius * cy);
        b.contact[2] = double(sys.x_[2][i]);
      }
      const S gap = dist - sys.r_[i];
      b.gap = double(gap);
      b.force = double(sys.kernel_.force(pair_geometry<policy>::sphere_wall(sys.r_[i], gap), h.volume));
      out.push_back(b);
    }
  }
  return out;
}

}  // namespace capillary::dem
