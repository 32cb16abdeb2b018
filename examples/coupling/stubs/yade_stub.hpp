// SPDX-License-Identifier: MIT
/// \file
/// \brief Stand-ins for the Yade types the Law2 sketch uses (Yade's class and member names:
///        LawFunctor::go, ScGeom, IPhys, Interaction, Scene::forces). Only for compiling the
///        sketch here; not Yade's headers.
#pragma once

#include <memory>
#include <vector>

namespace yade {
using Real = double;
struct Vector3r {
  Real x = 0, y = 0, z = 0;
  Vector3r operator*(Real s) const { return {x * s, y * s, z * s}; }
};
template <class T>
using shared_ptr = std::shared_ptr<T>;
struct IGeom {
  virtual ~IGeom() = default;
};
struct IPhys {
  virtual ~IPhys() = default;
};
/// Sphere-sphere geometry: penetrationDepth > 0 is overlap (gap = -penetrationDepth).
struct ScGeom : IGeom {
  Real penetrationDepth = 0, radius1 = 0, radius2 = 0;
  Vector3r normal;  ///< from body 1 to body 2
};
struct Interaction {
  int id1 = 0, id2 = 0;
  int getId1() const { return id1; }
  int getId2() const { return id2; }
};
struct ForceContainer {
  std::vector<Vector3r> f;
  void addForce(int id, const Vector3r& v) {
    f[std::size_t(id)].x += v.x;
    f[std::size_t(id)].y += v.y;
    f[std::size_t(id)].z += v.z;
  }
};
struct Scene {
  ForceContainer forces;
};
struct LawFunctor {
  virtual ~LawFunctor() = default;
  /// false: the interaction is erased (Yade's convention).
  virtual bool go(shared_ptr<IGeom>& ig, shared_ptr<IPhys>& ip, Interaction* I) = 0;
  Scene* scene = nullptr;
};
}  // namespace yade
