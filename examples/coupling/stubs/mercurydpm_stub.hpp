// SPDX-License-Identifier: MIT
/// \file
/// \brief Stand-ins for the MercuryDPM types the interaction sketch uses (class and member names
///        of MercuryDPM's adhesive interactions: BaseInteraction::getOverlap, getNormal,
///        addForce, getP, getI; a species' getInteractionDistance). Only for compiling the sketch
///        here; not MercuryDPM's headers.
#pragma once

namespace mercury {
using Mdouble = double;
struct Vec3D {
  Mdouble X = 0, Y = 0, Z = 0;
  Vec3D operator*(Mdouble s) const { return {X * s, Y * s, Z * s}; }
};
struct BaseParticle {
  Mdouble radius = 0;
  Mdouble liquidVolume = 0;  ///< as MercuryDPM's LiquidFilmParticle
  Mdouble bridgesLastStep = 0;
  Mdouble getRadius() const { return radius; }
};
class BaseInteraction {
 public:
  virtual ~BaseInteraction() = default;
  Mdouble getOverlap() const { return overlap_; }
  const Vec3D& getNormal() const { return normal_; }  ///< from I to P (MercuryDPM's convention)
  void addForce(const Vec3D& f) { force_ = {force_.X + f.X, force_.Y + f.Y, force_.Z + f.Z}; }
  BaseParticle* getP() const { return p_; }
  BaseParticle* getI() const { return i_; }

 protected:
  Mdouble overlap_ = 0;
  Vec3D normal_, force_;
  BaseParticle *p_ = nullptr, *i_ = nullptr;
};
}  // namespace mercury
