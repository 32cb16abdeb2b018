// A user of capillary::units: the same force with Boost.Units quantities.
#include <capillary/capillary.hpp>
#include <capillary/units/boost_units.hpp>

#include <cmath>
#include <cstdio>

int main() {
  using namespace capillary;
  using S = si<double>;
  const S::force F = laws::toroidal{}.force(
      pair_geometry<S>::spheres(units::millimeters(1.0), units::millimeters(1.0), units::millimeters(0.2)),
      fluid<S>{units::newtons_per_meter(0.072), units::degrees(0.0)}, units::microliters(0.1));
  const double expected = 0.0001713723271266157;  // as in core.cpp (0.1 uL = 1e-10 m^3)
  std::printf("units: F = %.12g N\n", F.value());
  return std::abs(F.value() - expected) <= 1e-12 * expected ? 0 : 1;
}
