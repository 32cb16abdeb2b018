// SPDX-License-Identifier: MIT
/// \file
/// \brief `capillary-liggghts`: the LIGGGHTS 3.8.0 engine (libliggghts) with one more fix
///        style, `capillary` (fix_capillary.hpp), registered before the input script runs, and
///        the helper `capillary/above` (fix_group_above.hpp: the lifted cylinder's group).
///
/// Command line: that of `liggghts` (`-in FILE`, `-var NAME VALUE`, `-echo screen`,
/// `-log FILE`, ...), parsed by the LAMMPS_NS::LAMMPS constructor. Runs alone or under
/// `mpirun -np N`.
#include "fix_capillary.hpp"
#include "fix_group_above.hpp"
#include "modify_access.hpp"

#include <liggghts/input.h>
#include <liggghts/lammps.h>

#include <mpi.h>

int main(int argc, char** argv) {
  MPI_Init(&argc, &argv);
  {
    LAMMPS_NS::LAMMPS lmp(argc, argv, MPI_COMM_WORLD);
    capillary_liggghts::register_fix_style(lmp, "capillary",
                                           &capillary_liggghts::create_fix<capillary_liggghts::FixCapillary>);
    capillary_liggghts::register_fix_style(lmp, "capillary/above",
                                           &capillary_liggghts::create_fix<capillary_liggghts::FixGroupAbove>);
    lmp.input->file();
  }
  MPI_Finalize();
  return 0;
}
