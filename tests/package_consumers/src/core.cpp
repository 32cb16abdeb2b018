// A user of the core alone (standard library only): the toroidal force with raw doubles.
#include <capillary/capillary.hpp>

#include <cmath>
#include <cstdio>

int main() {
  using namespace capillary;
  const double F = laws::toroidal{}.force(pair_geometry<raw<double>>::spheres(1e-3, 1e-3, 0.2e-3),
                                          fluid<raw<double>>{0.072, 0.0}, 1e-10);
  // Eq. 3 for these inputs, computed independently in tests/laws/toroidal.test.cpp.
  const double expected = 0.0001713723271266157;
  std::printf("core %s: F = %.12g N\n", CAPILLARY_VERSION_STRING, F);
  return std::abs(F - expected) <= 1e-12 * expected ? 0 : 1;
}
