// SPDX-License-Identifier: MIT
/// \file
/// \brief LIGGGHTS fix style `capillary/above`: keeps a group equal to the particles whose
///        centre is at or above a horizontal plane moving at constant speed.
///
///     fix ID GROUP capillary/above TARGET z0 VZ
///
/// At every step, before the forces (pre_force, and at the set-up of each run), every particle
/// of GROUP with z >= z_edge joins group TARGET and every other particle leaves it, where
/// z_edge = z0 + VZ (step - step of definition) dt. Global scalar f_ID: z_edge [m].
///
/// Why: LIGGGHTS's exact cylinder (`fix wall/gran ... primitive zcylinder`) is infinite, and its
/// groups only grow (`group` has no `clear` in 3.8.0). capillary::dem's lifted cylinder acts on
/// the particles whose centre is within its z range; a primitive cylinder acting on TARGET, with
/// z_edge its bottom edge, does the same (docs/coupling.md, "Against capillary::dem").
#pragma once

#include <liggghts/fix.h>

namespace capillary_liggghts {

class FixGroupAbove : public LAMMPS_NS::Fix {
 public:
  FixGroupAbove(LAMMPS_NS::LAMMPS* lmp, int narg, char** arg);

  int setmask() override;
  void init() override;
  void setup_pre_force(int vflag) override;
  void pre_force(int vflag) override;
  double compute_scalar() override;

 private:
  double edge() const;  ///< z_edge now
  void update_group();

  int target_bit_ = 0;
  double z0_ = 0, vz_ = 0;
  long long step0_ = 0;
};

}  // namespace capillary_liggghts
