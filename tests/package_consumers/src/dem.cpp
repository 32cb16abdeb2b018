// A user of capillary::dem: one sphere dropped on the floor comes to rest on it.
#include <capillary/dem/system.hpp>

#include <cmath>
#include <cstdio>

int main() {
  using sys_t = capillary::dem::system<double>;
  sys_t s(capillary::dem::contact_params{}, capillary::dem::liquid_params{}, capillary::dem::run_params{});
  s.add_wall(capillary::dem::wall<double>::floor(0.0));
  const double r = 1e-3;
  s.add_particle(sys_t::vec(0, 0, 1.5 * r), r, 2500.0);
  s.prepare();
  s.run(50000);  // 0.5 s at the default dt = 1e-5 s
  const double z = s.position(2)[0];
  std::printf("dem: z = %.6g m after 0.5 s, KE = %.3g J\n", z, s.kinetic_energy());
  // at rest on the floor: centre within 1 % of r above it (static overlap m g / kn ~ 3e-8 m)
  return std::abs(z - r) < 0.01 * r && s.kinetic_energy() < 1e-12 ? 0 : 1;
}
