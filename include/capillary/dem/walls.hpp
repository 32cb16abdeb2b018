// SPDX-License-Identifier: MIT
/// \file
/// \brief Walls: an infinite plane and the inner surface of a finite vertical cylinder,
///        each moving rigidly with a prescribed velocity (docs/dem-model.md §5).
///
/// A wall is a body of infinite mass and radius that does not rotate. Contacts use the same
/// model as particle pairs with L = rbar = Rbar = r_i and m_c = m_i (docs/dem-model.md §2, §5); the
/// relative velocity at the contact includes the wall velocity, so a lifted cylinder drags
/// the particles touching it.
#pragma once

#include <capillary/require_cxx17.hpp>

#include <cmath>

namespace capillary::dem {

enum class wall_kind : int {
  plane = 0,     ///< particles on the side the normal points to
  cylinder = 1,  ///< inner surface of a cylinder with axis parallel to z
};

/// One wall. Plain aggregate; change `velocity`/`active` between steps as needed.
template <class S>
struct wall {
  wall_kind kind = wall_kind::plane;
  // plane: a point on it and the unit normal pointing into the particles' half-space
  S px = 0, py = 0, pz = 0;
  S nx = 0, ny = 0, nz = 1;
  // cylinder: axis through (px, py) parallel to z, inner radius, z range [z_bottom, z_top]
  // (z_bottom, z_top move with vz). A particle interacts only while its centre z is in range.
  S radius = 0;
  S z_bottom = 0, z_top = 0;
  S vx = 0, vy = 0, vz = 0;  ///< velocity [m/s]; the wall moves by v dt every step
  bool active = true;        ///< inactive walls exert nothing (and their history is cleared)

  /// Horizontal plane z = z0, particles above.
  static wall floor(S z0) {
    wall w;
    w.kind = wall_kind::plane;
    w.pz = z0;
    return w;
  }
  /// Plane through point p with unit normal n (normalised here).
  static wall plane(S px_, S py_, S pz_, S nx_, S ny_, S nz_) {
    wall w;
    w.kind = wall_kind::plane;
    w.px = px_; w.py = py_; w.pz = pz_;
    const S l = std::sqrt(nx_ * nx_ + ny_ * ny_ + nz_ * nz_);
    w.nx = nx_ / l; w.ny = ny_ / l; w.nz = nz_ / l;
    return w;
  }
  /// Inner surface of the cylinder around the z axis through (cx, cy), radius R, z in [zb, zt].
  static wall cylinder(S cx, S cy, S R, S zb, S zt) {
    wall w;
    w.kind = wall_kind::cylinder;
    w.px = cx; w.py = cy; w.radius = R; w.z_bottom = zb; w.z_top = zt;
    return w;
  }
};

}  // namespace capillary::dem
