// SPDX-License-Identifier: MIT
/// \file
/// \brief Sketch: a Yade Law2 functor with capillary bridges (docs/coupling.md).
///
/// Compiled here against stubs/yade_stub.hpp (Yade's names, not its headers).
/// Per pair: the capillary::bridge value lives in the interaction's IPhys (CapillaryBridgePhys).
/// Per particle: V_i and N_i of the previous step, indexed by body id (a vector here; in Yade a
/// State subclass or an engine-held array, refreshed by a PeriodicEngine after each step).
/// Cutoff: the interaction must exist up to 2 r + L_r: Ig2_Sphere_Sphere_ScGeom's
/// interactionDetectionFactor and Bo1_Sphere_Aabb's aabbEnlargeFactor set to
/// 1 + L_r,max / (2 r_min); go() returns false after the rupture to erase the interaction.
#include "stubs/yade_stub.hpp"

#include <capillary/bridge.hpp>
#include <capillary/laws/lian_rupture.hpp>
#include <capillary/laws/willett_analytic.hpp>

#include <algorithm>
#include <memory>
#include <vector>

namespace sketch {

using policy = capillary::raw<double>;

struct CapillaryBridgePhys : yade::IPhys {
  capillary::bridge<policy> bridge;  ///< the per-pair state: 16 bytes
};

struct Law2_ScGeom_CapillaryBridgePhys : yade::LawFunctor {
  capillary::fluid<policy> fluid{0.072, 0.35};
  capillary::laws::willett_analytic law{};
  capillary::laws::lian_rupture rupture{};
  std::vector<double> liquid, count_prev, count_now;  ///< per body: V_i, N_i (last step), N_i (this step)

  bool go(yade::shared_ptr<yade::IGeom>& ig, yade::shared_ptr<yade::IPhys>& ip, yade::Interaction* I) override {
    auto* geom = static_cast<yade::ScGeom*>(ig.get());
    auto* phys = static_cast<CapillaryBridgePhys*>(ip.get());
    const int a = I->getId1(), b = I->getId2();
    const double gap = -geom->penetrationDepth;
    const auto g = capillary::pair_geometry<policy>::spheres(geom->radius1, geom->radius2, gap);
    capillary::bridge<policy>& br = phys->bridge;
    // Eq. 5 with the previous step's counts
    br.set_volume(liquid[std::size_t(a)] / std::max(count_prev[std::size_t(a)], 1.0) +
                  liquid[std::size_t(b)] / std::max(count_prev[std::size_t(b)], 1.0));
    const auto e = br.update(gap, gap > 0 ? rupture.distance<policy>(g, fluid, br.volume()) : 0.0);
    if (e == capillary::bridge_event::ruptured) return false;  // erase the interaction
    if (!br.exists()) return true;                             // approaching, not touched yet
    const double F = br.force(law, g, fluid);
    scene->forces.addForce(a, geom->normal * F);    // attractive: 1 towards 2
    scene->forces.addForce(b, geom->normal * -F);
    count_now[std::size_t(a)] += 1;
    count_now[std::size_t(b)] += 1;
    return true;
  }
};

}  // namespace sketch

/// Entry point of the compile check (tests/coupling).
void yade_sketch_compiles() {
  sketch::Law2_ScGeom_CapillaryBridgePhys law;
  (void)law;
}
