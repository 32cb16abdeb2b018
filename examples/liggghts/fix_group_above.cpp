// SPDX-License-Identifier: MIT
#include "fix_group_above.hpp"

#include <liggghts/atom.h>
#include <liggghts/error.h>
#include <liggghts/force.h>
#include <liggghts/group.h>
#include <liggghts/update.h>

#include <cstdlib>
#include <string>

using namespace LAMMPS_NS::FixConst;

namespace capillary_liggghts {

namespace {
double parse_number(LAMMPS_NS::Error* error, const char* keyword, const char* text) {
  char* end = nullptr;
  const double v = std::strtod(text, &end);
  if (end == text || *end != '\0')
    error->all(FLERR, (std::string("fix capillary/above: ") + keyword + " = '" + text + "' is not a number").c_str());
  return v;
}
}  // namespace

FixGroupAbove::FixGroupAbove(LAMMPS_NS::LAMMPS* lmp, int narg, char** arg) : Fix(lmp, narg, arg) {
  if (narg != 6) error->all(FLERR, "fix capillary/above: expected 'fix ID GROUP capillary/above TARGET z0 VZ'");
  const int target = group->find(arg[3]);
  if (target < 0)
    error->all(FLERR, (std::string("fix capillary/above: TARGET = '") + arg[3] + "': no such group").c_str());
  if (target == 0) error->all(FLERR, "fix capillary/above: TARGET = 'all': group all cannot change");
  target_bit_ = group->bitmask[target];
  z0_ = parse_number(error, "z0", arg[4]);
  vz_ = parse_number(error, "VZ", arg[5]);
  step0_ = static_cast<long long>(update->ntimestep);
  scalar_flag = 1;
  global_freq = 1;
  extscalar = 0;
}

int FixGroupAbove::setmask() { return PRE_FORCE; }

double FixGroupAbove::edge() const {
  return z0_ + vz_ * double(static_cast<long long>(update->ntimestep) - step0_) * update->dt;
}

void FixGroupAbove::update_group() {
  const double ze = edge();
  int* mask = atom->mask;
  double** x = atom->x;
  const int n = atom->nlocal + atom->nghost;
  for (int i = 0; i < n; ++i) {
    if ((mask[i] & groupbit) && x[i][2] >= ze)
      mask[i] |= target_bit_;
    else
      mask[i] &= ~target_bit_;
  }
}

void FixGroupAbove::init() { update_group(); }
void FixGroupAbove::setup_pre_force(int /*vflag*/) { update_group(); }
void FixGroupAbove::pre_force(int /*vflag*/) { update_group(); }
double FixGroupAbove::compute_scalar() { return edge(); }

}  // namespace capillary_liggghts
