// Bridge state: formation on contact, rupture with hysteresis (docs/theory.md section 4, paper Eq. 7).
#include <capillary/constants.hpp>
#include <capillary/bridge.hpp>
#include <capillary/laws/lian_rupture.hpp>
#include <capillary/laws/toroidal.hpp>
#include <capillary/liquid.hpp>
#include <capillary/units/boost_units.hpp>

#include "support/approx.hpp"

#include <cmath>

namespace bridge_test {  // one namespace per file: tests/CMakeLists.txt builds each target as one unit

using capillary::bridge;
using capillary::bridge_event;
using capillary::fluid;
using capillary::pair_geometry;
using capillary::raw;

namespace {
// Builds SI-valued quantities of policy U from doubles (raw: identity; si: from_value).
template <class U, class Q>
Q q(double v) {
  return U::template from_si<Q>(typename U::element(v));
}
template <class U>
double val(const typename U::force& F) {
  return double(U::si_value(F));
}
}  // namespace

// The full life cycle of one pair, for every scalar policy. Geometry: two 1 mm spheres,
// V = 1e-11 m^3, theta = 20 deg; Lian (Eq. 7) rupture distance
// L_r = (1 + 0.5*0.349066) * 1e-11^(1/3) = 2.529e-4 m (Python: (1+0.5*20*pi/180)*1e-11**(1/3)).
TEMPLATE_TEST_CASE("bridge: hysteresis transitions", "[core][bridge]", raw<double>, raw<float>, capillary::si<double>) {
  using U = TestType;
  using L = typename U::length;
  using V = typename U::volume;
  const double pi = capillary::constants<double>::pi;
  const fluid<U> f{q<U, typename U::surface_tension>(0.072), q<U, typename U::angle>(20 * pi / 180)};
  const V vol = q<U, V>(1e-11);
  const capillary::laws::toroidal law{};
  const capillary::laws::lian_rupture lian{};
  const auto geom = [](double h) { return pair_geometry<U>::spheres(q<U, L>(1e-3), q<U, L>(1e-3), q<U, L>(h)); };
  const double Lr = double(U::si_value(lian.distance(geom(0), f, vol)));
  REQUIRE_THAT(Lr, test::within_rel((1 + 0.5 * 20 * pi / 180) * std::cbrt(1e-11), 1e-6));
  const auto step = [&](bridge<U>& b, double h) {
    return b.update(q<U, L>(h), lian.distance(geom(h), f, b.exists() ? b.volume() : vol), vol);
  };

  bridge<U> b{};
  CHECK_FALSE(b.exists());
  CHECK(val<U>(b.force(law, geom(0.0), f)) == 0.0);

  // 1. Approach without contact: no bridge, even well inside the rupture distance.
  CHECK(step(b, 0.5 * Lr) == bridge_event::none);
  CHECK_FALSE(b.exists());
  CHECK(val<U>(b.force(law, geom(0.5 * Lr), f)) == 0.0);

  // 2. Contact (h = 0) forms the bridge with the formation volume; force = the law's.
  CHECK(step(b, 0.0) == bridge_event::formed);
  CHECK(b.exists());
  CHECK(double(U::si_value(b.volume())) == double(U::si_value(vol)));
  CHECK(val<U>(b.force(law, geom(0.0), f)) == val<U>(law.force(geom(0.0), f, vol)));
  CHECK(val<U>(b.force(law, geom(0.0), f)) > 0.0);
  // Overlap keeps it.
  CHECK(step(b, -1e-6) == bridge_event::held);

  // 3. Stretched below the rupture distance: kept, with the law's (smaller, > 0) force.
  CHECK(step(b, 0.5 * Lr) == bridge_event::held);
  const double F_stretched = val<U>(b.force(law, geom(0.5 * Lr), f));
  CHECK(F_stretched > 0.0);
  CHECK(F_stretched == val<U>(law.force(geom(0.5 * Lr), f, vol)));
  CHECK(F_stretched < val<U>(law.force(geom(0.0), f, vol)));
  // Exactly at L_r: still held (rupture is h > L_r).
  CHECK(b.update(lian.distance(geom(0), f, b.volume()), lian.distance(geom(0), f, b.volume())) == bridge_event::held);

  // 4. Beyond the rupture distance: gone; no force; the released volume is still readable.
  CHECK(step(b, 1.01 * Lr) == bridge_event::ruptured);
  CHECK_FALSE(b.exists());
  CHECK(val<U>(b.force(law, geom(1.01 * Lr), f)) == 0.0);
  CHECK(double(U::si_value(b.volume())) == double(U::si_value(vol)));
  CHECK(step(b, 2 * Lr) == bridge_event::none);

  // 5. Re-approach without contact: stays gone, also inside L_r.
  CHECK(step(b, 0.5 * Lr) == bridge_event::none);
  CHECK(step(b, 1e-9) == bridge_event::none);
  CHECK(val<U>(b.force(law, geom(1e-9), f)) == 0.0);

  // 6. Contact again re-forms it, with the volume given now (e.g. new coordination numbers).
  const V vol2 = q<U, V>(2e-11);
  CHECK(b.update(q<U, L>(-1e-7), lian.distance(geom(0), f, vol2), vol2) == bridge_event::formed);
  CHECK(b.exists());
  CHECK(double(U::si_value(b.volume())) == double(U::si_value(vol2)));
  // While it exists, a later formation volume is ignored.
  CHECK(b.update(q<U, L>(0.0), lian.distance(geom(0), f, vol2), vol) == bridge_event::held);
  CHECK(double(U::si_value(b.volume())) == double(U::si_value(vol2)));
}

TEST_CASE("bridge: two-argument update forms with the stored volume; wall pairs", "[core][bridge]") {
  using U = raw<double>;
  bridge<U> b{1e-11, false};
  CHECK(b.update(0.0, 1e-4) == bridge_event::formed);
  CHECK(b.volume() == 1e-11);
  b.set_volume(3e-11);
  CHECK(b.volume() == 3e-11);
  CHECK(b.update(1e-4, 1e-4) == bridge_event::held);
  CHECK(b.update(1.0000001e-4, 1e-4) == bridge_event::ruptured);

  // Sphere-wall: the same state machine with the wall bridge volume (Eq. 5, wall dry).
  const fluid<U> f{0.072, 0.0};
  const double V = capillary::wall_bridge_volume<U>(capillary::liquid_per_particle<U>(1e-3, 0.01, 2500, 1000), 3);
  const capillary::laws::toroidal law{};
  bridge<U> w{};
  CHECK(w.update(0.0, 1.0, V) == bridge_event::formed);
  const auto g = pair_geometry<U>::sphere_wall(1e-3, 0.0);
  CHECK(w.force(law, g, f) == law.force(g, f, V));
  CHECK(w.update(2.0, 1.0) == bridge_event::ruptured);
  CHECK(w.force(law, g, f) == 0.0);
}

}  // namespace bridge_test
