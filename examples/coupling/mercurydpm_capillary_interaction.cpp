// SPDX-License-Identifier: MIT
/// \file
/// \brief Sketch: a MercuryDPM adhesive interaction with capillary bridges (docs/coupling.md).
///
/// Compiled here against stubs/mercurydpm_stub.hpp (MercuryDPM's names, not its headers). In
/// MercuryDPM the class is the adhesive part of an Interaction<Normal, Friction, Adhesive>
/// combination, with a matching species whose getInteractionDistance() returns L_r,max.
/// Per pair: the capillary::bridge value is a member of the interaction object (MercuryDPM keeps
/// it while the pair is within the interaction distance).
/// Per particle: liquid volume and the previous step's bridge count (as LiquidFilmParticle
/// keeps its liquid).
/// Cutoff: the species' interaction distance = L_r,max (MercuryDPM adds it to r_i + r_j).
#include "stubs/mercurydpm_stub.hpp"

#include <capillary/bridge.hpp>
#include <capillary/laws/lian_rupture.hpp>
#include <capillary/laws/rabinovich.hpp>

#include <algorithm>

namespace sketch {

using policy = capillary::raw<double>;

class CapillaryBridgeInteraction : public virtual mercury::BaseInteraction {
 public:
  /// The adhesive force, called once per step while the pair is within the interaction distance.
  void computeAdhesionForce() {
    const mercury::BaseParticle& p = *getP();
    const mercury::BaseParticle& i = *getI();
    const double gap = -getOverlap();
    const auto g = capillary::pair_geometry<policy>::spheres(p.getRadius(), i.getRadius(), gap);
    // Eq. 5 with the previous step's counts
    bridge_.set_volume(p.liquidVolume / std::max(p.bridgesLastStep, 1.0) +
                       i.liquidVolume / std::max(i.bridgesLastStep, 1.0));
    bridge_.update(gap, gap > 0 ? rupture_.distance<policy>(g, fluid_, bridge_.volume()) : 0.0);
    if (bridge_.exists()) addForce(getNormal() * -bridge_.force(law_, g, fluid_));  // attractive
  }
  bool bridged() const { return bridge_.exists(); }

 private:
  capillary::bridge<policy> bridge_;  ///< the per-pair state
  capillary::fluid<policy> fluid_{0.072, 0.35};
  capillary::laws::rabinovich law_{};
  capillary::laws::lian_rupture rupture_{};
};

}  // namespace sketch

/// Entry point of the compile check (tests/coupling).
void mercurydpm_sketch_compiles() {
  sketch::CapillaryBridgeInteraction interaction;
  (void)interaction.bridged();
}
