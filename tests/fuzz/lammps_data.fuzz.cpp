// SPDX-License-Identifier: MIT
// libFuzzer harness: the LAMMPS data-file reader of `capillary bench-dem --bed`
// (examples/cli/lammps_data.hpp) on arbitrary text. It must return beads or throw bad_input,
// never crash; every bead it returns has a positive finite diameter and density and finite
// coordinates and velocities.
#include "lammps_data.hpp"

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

namespace cli = capillary_cli;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    for (const cli::lammps_bead& b : cli::parse_lammps_data({reinterpret_cast<const char*>(data), size}, "input")) {
      if (!(b.d > 0 && b.rho > 0 && std::isfinite(b.d) && std::isfinite(b.rho))) std::abort();
      if (!(std::isfinite(b.x) && std::isfinite(b.y) && std::isfinite(b.z))) std::abort();
      for (int k = 0; k < 3; ++k)
        if (!(std::isfinite(b.v[k]) && std::isfinite(b.om[k]))) std::abort();
    }
  } catch (const cli::bad_input&) {
  }
  return 0;
}
