// The bridge energy W(h) = integral_h^{h_r} F(s) ds of every law (bridge_energy.hpp), run on
// every entry of capillary::all_laws:
//   - against an independent brute-force integration written here (composite Simpson, 10^5
//     intervals, on the law's own force()), for every law;
//   - the closed form (the law's work() member) against the adaptive quadrature, for every
//     law that has one;
//   - W = 0 at and beyond rupture, W decreasing in h, bad input refused, the si<double>
//     policy giving the same joules.
#include <capillary/bridge_energy.hpp>
#include <capillary/constants.hpp>
#include <capillary/laws.hpp>
#include <capillary/units/boost_units.hpp>

#include "support/approx.hpp"

#include <cmath>
#include <type_traits>
#include <vector>

namespace energy_test {  // one namespace per file: tests/CMakeLists.txt builds each target as one unit

using capillary::fluid;
using capillary::pair_geometry;
using capillary::raw;

namespace {
constexpr double pi = capillary::constants<double>::pi;
constexpr double deg = pi / 180;
using G = pair_geometry<raw<double>>;
using Fl = fluid<raw<double>>;

struct energy_case {
  double r1, r2, V, theta;
  bool wall;
};

// Inside the common validity domain of the laws (the conformance tests' domain): V/R^3 in
// [1e-3, 0.05], theta in [0, 40] deg, equal and unequal spheres, a flat wall.
std::vector<energy_case> cases(bool many) {
  std::vector<energy_case> out;
  const std::vector<double> vstars = many ? std::vector<double>{1e-3, 1e-2, 0.05} : std::vector<double>{1e-3, 0.05};
  const std::vector<double> thetas = many ? std::vector<double>{0.0, 20.0, 40.0} : std::vector<double>{0.0, 40.0};
  for (double vs : vstars)
    for (double th : thetas) {
      out.push_back({1e-3, 1e-3, vs * 1e-9, th * deg, false});
      out.push_back({1e-3, 1.2e-3, vs * 1e-9, th * deg, false});
      out.push_back({1e-3, 1e-3, vs * 1e-9, th * deg, true});
    }
  return out;
}

G geometry(const energy_case& c, double h) {
  return c.wall ? G::sphere_wall(c.r1, h) : G::spheres(c.r1, c.r2, h);
}

/// Composite Simpson rule of the law's force on [a, b] with n (even) intervals: the
/// brute-force reference, independent of quadrature.hpp and of the closed forms.
template <class Law>
double simpson(const Law& law, G g, const Fl& f, double V, double a, double b, int n) {
  const double dx = (b - a) / n;
  auto F = [&](double s) {
    g.separation = s;
    return law.force(g, f, V);
  };
  double sum = F(a) + F(b);
  for (int i = 1; i < n; ++i) sum += (i % 2 == 1 ? 4.0 : 2.0) * F(a + i * dx);
  return sum * dx / 3;
}
}  // namespace

using capillary_law_list = capillary::all_laws;

// Simpson's error is (b - a) dx^4 max|F''''| / 180 for a smooth force: 1e-20 relative at
// dx = 1e-5 (b - a). Where the force has a kink inside [h, h_r] (contact at 0 when h < 0, the
// Eq. 4 clamp of toroidal) the panel containing it errs by O(dx^2 |jump of F'|) ~ 1e-10
// relative, and near a fold (exact_table: F ~ sqrt(h_r - h)) by O(dx^1.5) ~ 3e-8 relative.
// Tolerance 2e-7 relative covers these with a margin; the two integrations share nothing but
// the force.
TEMPLATE_LIST_TEST_CASE("every law: bridge energy against a brute-force Simpson integration", "[laws][energy]",
                        capillary_law_list) {
  const TestType law{};
  const typename TestType::default_rupture rupture{};
  for (const auto& c : cases(false)) {
    const Fl f{0.072, c.theta};
    const double h_r = rupture.distance(geometry(c, 0.0), f, c.V);
    for (double frac : {-0.02, 0.4}) {
      const double h = frac * h_r;
      const double W = capillary::bridge_energy(law, geometry(c, h), f, c.V);
      const double ref = simpson(law, geometry(c, h), f, c.V, h, h_r, 100000);
      CAPTURE(TestType::name, c.r1, c.r2, c.V, c.theta, c.wall, h, h_r);
      CHECK(ref > 0);
      CHECK_THAT(W, test::within_rel(ref, 2e-7));
    }
  }
}

// The closed forms are exact antiderivatives evaluated in double, the quadrature converges to
// 1e-10 relative: the two must agree to 1e-9 relative, from inside the Eq. 4 clamp and
// overlap up to close to rupture.
TEMPLATE_LIST_TEST_CASE("every law with a closed form: closed form against quadrature", "[laws][energy]",
                        capillary_law_list) {
  if constexpr (capillary::has_work_v<TestType>) {
    const TestType law{};
    const typename TestType::default_rupture rupture{};
    for (const auto& c : cases(true)) {
      const Fl f{0.072, c.theta};
      const double h_r = rupture.distance(geometry(c, 0.0), f, c.V);
      for (double frac : {-0.1, 0.0, 0.02, 0.1, 0.5, 0.95}) {
        const G g = geometry(c, frac * h_r);
        const double closed = law.work(g, f, c.V, h_r);
        const double quad = capillary::bridge_work_quadrature(law, g, f, c.V, h_r);
        CAPTURE(TestType::name, c.r1, c.r2, c.V, c.theta, c.wall, frac);
        CHECK_THAT(closed, test::within_rel(quad, 1e-9));
        // bridge_energy takes the closed form.
        CHECK(capillary::bridge_energy(law, g, f, c.V) == closed);
      }
    }
  } else {
    SUCCEED(std::string(TestType::name) + " has no closed form: quadrature only (checked by the Simpson test)");
  }
}

TEMPLATE_LIST_TEST_CASE("every law: W = 0 from rupture on, decreasing before", "[laws][energy]",
                        capillary_law_list) {
  const TestType law{};
  const typename TestType::default_rupture rupture{};
  for (const auto& c : cases(false)) {
    const Fl f{0.072, c.theta};
    const double h_r = rupture.distance(geometry(c, 0.0), f, c.V);
    CHECK(capillary::bridge_energy(law, geometry(c, h_r), f, c.V) == 0.0);
    CHECK(capillary::bridge_energy(law, geometry(c, 1.5 * h_r), f, c.V) == 0.0);
    double previous = capillary::bridge_energy(law, geometry(c, -0.05 * h_r), f, c.V);
    for (double frac : {0.0, 0.1, 0.3, 0.6, 0.9, 0.999}) {
      const double W = capillary::bridge_energy(law, geometry(c, frac * h_r), f, c.V);
      CAPTURE(TestType::name, c.V, c.theta, c.wall, frac);
      CHECK(W > 0);
      CHECK(W < previous);
      previous = W;
    }
    // No liquid: no force, no energy.
    CHECK(capillary::bridge_energy(law, geometry(c, 0.0), f, 0.0) == 0.0);
  }
}

TEST_CASE("bridge energy: toroidal below the Eq. 4 clamp is linear in the gap", "[laws][energy]") {
  // Below h_c = lambda R the force is the constant F(h_c), so W(h) = W(h_c) + F(h_c) (h_c - h)
  // for every h < h_c (contact and overlap included).
  const capillary::laws::toroidal law{};
  const Fl f{0.072, 20 * deg};
  const double r = 1e-3, V = 1e-11, h_c = 0.1 * r;
  const double W_c = capillary::bridge_energy(law, G::spheres(r, r, h_c), f, V);
  const double F_c = law.force(G::spheres(r, r, h_c), f, V);
  for (double h : {0.0, 0.05e-3, -0.02e-3})
    CHECK_THAT(capillary::bridge_energy(law, G::spheres(r, r, h), f, V),
               test::within_rel(W_c + F_c * (h_c - h), 1e-13));
}

TEST_CASE("bridge energy: invalid input is refused with the parameter named", "[laws][energy]") {
  const capillary::laws::willett_numeric law{};
  const Fl f{0.072, 0.2};
  CHECK_THROWS_WITH(capillary::bridge_energy(law, G::spheres(1e-3, 1e-3, 0.0), f, -1e-12),
                    Catch::Contains("invalid volume"));
  CHECK_THROWS_WITH(capillary::bridge_energy(law, G::spheres(-1e-3, 1e-3, 0.0), f, 1e-12),
                    Catch::Contains("invalid r1"));
  CHECK_THROWS_WITH(capillary::bridge_energy(law, G::spheres(1e-3, 1e-3, std::nan("")), f, 1e-12),
                    Catch::Contains("invalid gap"));
  CHECK_THROWS_WITH(capillary::bridge_work(law, G::spheres(1e-3, 1e-3, 0.0), f, 1e-12, HUGE_VAL),
                    Catch::Contains("invalid h_end"));
  CHECK_THROWS_WITH(capillary::bridge_energy(capillary::laws::toroidal{}, G::spheres(1e-3, 1e-3, 0.0), Fl{0.072, 2.0}, 1e-12),
                    Catch::Contains("invalid theta"));
}

TEST_CASE("bridge energy: the si<double> policy gives the same joules", "[laws][energy][units]") {
  using S = capillary::si<double>;
  using namespace capillary::units;
  const pair_geometry<S> gs = pair_geometry<S>::spheres(millimeters(1.0), millimeters(1.2), micrometers(10.0));
  const fluid<S> fs{millinewtons_per_meter(72.0), degrees(20.0)};
  const S::volume V = nanoliters(10.0);
  const S::energy Wq = capillary::bridge_energy(capillary::laws::willett_numeric{}, gs, fs, V);
  const S::energy Wc = capillary::bridge_energy(capillary::laws::toroidal{}, gs, fs, V);
  static_assert(std::is_same_v<decltype(Wc), const S::energy>);
  const G g = G::spheres(1e-3, 1.2e-3, 10e-6);
  const Fl f{0.072, 20 * deg};
  CHECK_THAT(Wq.value(), test::within_rel(capillary::bridge_energy(capillary::laws::willett_numeric{}, g, f, 1e-11), 1e-14));
  CHECK_THAT(Wc.value(), test::within_rel(capillary::bridge_energy(capillary::laws::toroidal{}, g, f, 1e-11), 1e-13));
}

}  // namespace energy_test
