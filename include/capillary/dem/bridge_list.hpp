// SPDX-License-Identifier: MIT
/// \file
/// \brief The liquid bridges of a capillary::dem::system as they stand after the last step,
///        with their force (for output: io/vtk_xml.hpp). Read only; a friend of the system.
#pragma once

#include <capillary/geometry.hpp>
#include <capillary/units.hpp>

#include <capillary/dem/pair_state.hpp>
#include <capillary/dem/interactions.hpp>
#include <capillary/dem/vec3.hpp>
#include <capillary/dem/viscous_pair.hpp>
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
  double force = 0;     ///< attractive capillary force of the law at that gap and volume [N]
  /// The force is the receding angle's (contact-angle hysteresis and a growing gap), as the
  /// force pass chooses it; otherwise the advancing angle's.
  bool receding = false;
  /// The viscous force of the bridge (0 without viscosity) [N]: on j for a pair, on the
  /// particle for a wall bridge.
  double viscous[3] = {0, 0, 0};
  double contact[3] = {0, 0, 0};  ///< wall bridges: the wall point nearest the centre [m]
};

namespace detail {
/// The capillary force (with the law the force pass picks, moving_kernel()) and the viscous
/// force of a bridge of volume V with geometry g, normal n from body 1 to body 2 and relative
/// motion m, into b: the pieces of interactions.hpp's add_bridge_force(), kept apart; the
/// viscous force is the one on body 2.
template <class S, class Kernel, class Rupture>
void bridge_forces(const bridge_model<S, Kernel, Rupture>& liq, const pair_geometry<raw<S>>& g, S V, const v3<S>& n,
                   const bridge_motion<S>& m, bridge_info& b) {
  b.receding = receding_now(liq, m.gap_rate);
  b.force = double(moving_kernel(liq, m.gap_rate).force(g, V));
  if (liq.viscous) {
    const viscous_result<S> v = viscous_force(liq.visc, g, liq.fl, V, n, m);
    b.viscous[0] = double(v.f2.x);
    b.viscous[1] = double(v.f2.y);
    b.viscous[2] = double(v.f2.z);
  }
}
}  // namespace detail

/// The liquid bridges of `sys` (pairs first, in list order, then particle-wall couples by
/// wall), with the forces the force pass gives them at the current positions and velocities:
/// the capillary force with the angle it picks (receding while the gap grows, under
/// hysteresis) and the viscous force (docs/dem-model.md section 7; docs/viscous-bridge.md),
/// evaluated after the last step (the pass itself used that step's half-step velocities).
template <class System>
std::vector<bridge_info> bridge_list(const System& sys) {
  std::vector<bridge_info> out;
  using S = typename System::scalar;
  using index = typename System::index;
  using policy = raw<S>;
  const auto liq = sys.liquid_model(true);  // the same angles and viscous model as the pass
  const auto motion_of = [&sys](index i, v3<S>& v, v3<S>& w) {
    v = v3<S>{sys.v_[0][i], sys.v_[1][i], sys.v_[2][i]};
    w = v3<S>{sys.w_[0][i], sys.w_[1][i], sys.w_[2][i]};
  };
  for (index i = 0; i + 1 < sys.list_.start.size(); ++i)
    for (index p = sys.list_.start[i]; p < sys.list_.start[i + 1]; ++p) {
      const pair_state<S>& h = sys.list_.hist[p];
      if (!h.bridged) continue;
      const index j = sys.list_.partner[p];
      const S dx = sys.x_[0][j] - sys.x_[0][i], dy = sys.x_[1][j] - sys.x_[1][i], dz = sys.x_[2][j] - sys.x_[2][i];
      const S dist = std::sqrt(dx * dx + dy * dy + dz * dz);
      const S gap = dist - sys.r_[i] - sys.r_[j];
      bridge_info b;
      b.i = i;
      b.j = j;
      b.volume = double(h.volume);
      b.gap = double(gap);
      const v3<S> n = (S(1) / dist) * v3<S>{dx, dy, dz};
      v3<S> vi, wi, vj, wj;
      motion_of(i, vi, wi);
      motion_of(j, vj, wj);
      detail::bridge_forces(liq, pair_geometry<policy>::spheres(sys.r_[i], sys.r_[j], gap), h.volume, n,
                            pair_motion(vi, wi, sys.r_[i], vj, wj, sys.r_[j], n, gap), b);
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
      v3<S> n;  // from the particle towards the wall, as wall_force()
      if (w.kind == wall_kind::plane) {
        dist = (sys.x_[0][i] - w.px) * w.nx + (sys.x_[1][i] - w.py) * w.ny + (sys.x_[2][i] - w.pz) * w.nz;
        b.contact[0] = double(sys.x_[0][i] - dist * w.nx);
        b.contact[1] = double(sys.x_[1][i] - dist * w.ny);
        b.contact[2] = double(sys.x_[2][i] - dist * w.nz);
        n = v3<S>{-w.nx, -w.ny, -w.nz};
      } else {
        const S ex = sys.x_[0][i] - w.px, ey = sys.x_[1][i] - w.py, rho = std::sqrt(ex * ex + ey * ey);
        dist = w.radius - rho;
        const S cx = rho > S(0) ? ex / rho : S(1), cy = rho > S(0) ? ey / rho : S(0);
        b.contact[0] = double(w.px + w.radius * cx);
        b.contact[1] = double(w.py + w.radius * cy);
        b.contact[2] = double(sys.x_[2][i]);
        n = v3<S>{cx, cy, S(0)};
      }
      const S gap = dist - sys.r_[i];
      b.gap = double(gap);
      v3<S> vi, wi;
      motion_of(i, vi, wi);
      detail::bridge_forces(liq, pair_geometry<policy>::sphere_wall(sys.r_[i], gap), h.volume, n,
                            wall_motion(vi, wi, sys.r_[i], v3<S>{w.vx, w.vy, w.vz}, n, gap), b);
      for (double& c : b.viscous) c = -c;  // detail::bridge_forces() gives the wall's (body 2)
      out.push_back(b);
    }
  }
  return out;
}

}  // namespace capillary::dem
