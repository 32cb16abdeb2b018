// A user of capillary::meniscus: the exact bridge between two equal spheres at contact.
#include <capillary/constants.hpp>
#include <capillary/meniscus/solver.hpp>

#include <cmath>
#include <cstdio>

int main() {
  namespace m = capillary::meniscus;
  m::bridge_input in;
  in.r1 = in.r2 = 1e-3;
  in.gap = 0;
  in.volume = 1e-11;  // V / r^3 = 0.01
  in.theta1 = in.theta2 = 0;
  in.surface_tension = 0.072;
  const m::bridge b = m::solve(in);
  const double F0 = 2 * capillary::constants<double>::pi * 1e-3 * 0.072;  // 2 pi R gamma, R = r for equal spheres
  std::printf("meniscus: F = %.9g N = %.6f x 2 pi R gamma\n", b.force, b.force / F0);
  // a small bridge at contact pulls with a little less than 2 pi R gamma (its small-volume limit)
  return b.state == m::status::success && b.force > 0.8 * F0 && b.force < F0 ? 0 : 1;
}
