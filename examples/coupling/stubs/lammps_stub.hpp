// SPDX-License-Identifier: MIT
/// \file
/// \brief Stand-ins for the few LAMMPS types the pair-style sketch uses, with LAMMPS's member
///        names (Pair, Atom, NeighList, FixNeighHistory as in recent LAMMPS). Only for
///        compiling the sketch here; not LAMMPS's headers and not a LAMMPS build.
#pragma once

namespace LAMMPS_NS {
class LAMMPS;
struct Atom {
  int nlocal = 0;
  int* tag = nullptr;
  double** x = nullptr;
  double** f = nullptr;
  double* radius = nullptr;
  double* rmass = nullptr;
};
struct NeighList {
  int inum = 0;
  int* ilist = nullptr;
  int* numneigh = nullptr;
  int** firstneigh = nullptr;
};
/// Per-pair history carried across neighbour-list rebuilds (LAMMPS's fix NEIGH_HISTORY).
struct FixNeighHistory {
  int** firstflag = nullptr;       ///< per pair: history present
  double** firstvalue = nullptr;   ///< per pair: dnum doubles
};
class Pair {
 public:
  explicit Pair(LAMMPS* lmp) : lmp_(lmp) {}
  virtual ~Pair() = default;
  virtual void compute(int eflag, int vflag) = 0;
  virtual double init_one(int itype, int jtype) = 0;

 protected:
  LAMMPS* lmp_;
  Atom* atom = nullptr;
  NeighList* list = nullptr;
  FixNeighHistory* fix_history = nullptr;
  int size_history = 0;  ///< doubles of history per pair (dnum)
};
constexpr int NEIGHMASK = 0x1FFFFFFF;
}  // namespace LAMMPS_NS
