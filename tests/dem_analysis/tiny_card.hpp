// SPDX-License-Identifier: MIT
// The tiny hollow-cylinder card of the scenario tests: D = 14 mm, H = 12 mm (about 180 beads),
// the procedure shortened for the test suite (a settle capped at 0.15 s, which leaves a loose
// fill, inside packing_branch.test.cpp's sanity bounds on its porosity; a lift at 20 cm/s;
// dt = 2e-5 s = 0.39 of the critical step; short holds). The physics of the real test is not the point here, the plumbing is.
#pragma once

#include <capillary/dem/scenario/hollow_cylinder.hpp>

#include <cstdint>

namespace test {

inline capillary::dem::scenario::cylinder_test tiny_card(double w, std::uint64_t seed = 7) {
  capillary::dem::scenario::cylinder_test c;
  c.diameter = 14e-3;
  c.fill_height = 12e-3;
  c.lift_speed = 0.20;
  c.settle_max_time = 0.15;
  c.wet_settle_time = 0.02;
  c.rest_max_time = 0.25;
  c.rest_hold = 0.02;
  c.rest_ke_factor = 1e-5;
  c.rest_vmax = 5e-3;
  c.check_interval = 2e-3;
  c.run.dt = 2e-5;
  c.liquid.w = w;
  c.seed = seed;
  return c;
}

/// About ten beads in an 11 mm cylinder, wet (w = 1 %), seed 3: a run through every phase in
/// a fraction of a second, for checkpoint files (tests/checkpoint, the fuzz seeds).
inline capillary::dem::scenario::cylinder_test ten_bead_card() {
  capillary::dem::scenario::cylinder_test c;
  c.diameter = 11e-3;
  c.fill_height = 4e-3;
  c.target_mass = 1.5e-4;
  c.lift_speed = 0.10;
  c.settle_max_time = 0.03;
  c.wet_settle_time = 0.005;
  c.rest_max_time = 0.02;
  c.check_interval = 2e-3;
  c.run.dt = 2e-5;
  c.liquid.w = 0.01;
  c.seed = 3;
  return c;
}

}  // namespace test
