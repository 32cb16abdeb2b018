// Lambert et al. 2008 (laws/lambert.hpp): an alias of toroidal with lambda = 0.
#include <capillary/laws/lambert.hpp>
#include <capillary/laws/toroidal.hpp>

#include "laws/zoo_support.hpp"

#include <cstring>
#include <type_traits>

namespace lambert_test {  // one namespace per file: tests/CMakeLists.txt builds each target as one unit

using capillary::laws::lambert;
using capillary::laws::toroidal;
using capillary::laws::wall_reading;
using zoo::deg;
using zoo::pi;

static_assert(std::is_base_of_v<toroidal, lambert>, "lambert is the toroidal formula");

TEST_CASE("lambert: is toroidal with lambda = 0 and its own name", "[laws][lambert]") {
  const lambert law{};
  CHECK(law.lambda == 0.0);
  CHECK(law.wall == wall_reading::harmonic);
  CHECK(std::strcmp(lambert::name, "lambert") == 0);
  CHECK(std::strcmp(lambert::citation_key, "Lambert2008") == 0);
  const toroidal t0{0.0, wall_reading::harmonic};
  for (double h : {0.0, 1e-6, 0.05e-3, 0.3e-3})
    for (bool wall : {false, true}) {
      const double a = wall ? zoo::wall_force(law, 1e-3, h, 3e-11, 0.072, 20 * deg)
                            : zoo::force(law, 1e-3, 1.2e-3, h, 3e-11, 0.072, 20 * deg);
      const double b = wall ? zoo::wall_force(t0, 1e-3, h, 3e-11, 0.072, 20 * deg)
                            : zoo::force(t0, 1e-3, 1.2e-3, h, 3e-11, 0.072, 20 * deg);
      CAPTURE(h, wall);
      CHECK(a == b);
    }
}

// Provenance: mpmath (30 digits) evaluating Lambert's Eq. 65 as printed,
//   F = 2 pi R g cos(th) / (1 + H/(2d)),  d = H/2 (-1 + sqrt(1 + 2V/(pi R H^2))),
// at R = 1e-3, H = 0.05e-3, V = 1e-11, g = 0.072, th = 20 deg; the same number is the paper's
// Eq. 3 in its nested form, 2 pi R g cos(th)/(1 + 1/(sqrt(1 + 2V/(pi R H^2)) - 1)).
// Tolerance 1e-13: well-conditioned double evaluations.
TEST_CASE("lambert: Eq. 65 reference value", "[laws][lambert][reference]") {
  CHECK_THAT(zoo::force(lambert{}, 1e-3, 1e-3, 0.05e-3, 1e-11, 0.072, 20 * deg),
             test::within_rel(0.00019937162596773425, 1e-13));
  // Contact (and overlap): F0 = 2 pi R gamma cos(theta) exactly, for every V.
  CHECK_THAT(zoo::force(lambert{}, 1e-3, 1e-3, 0.0, 1e-11, 0.072, 20 * deg),
             test::within_rel(2 * pi * 1e-3 * 0.072 * std::cos(20 * deg), 1e-15));
  CHECK_THAT(zoo::force(lambert{}, 1e-3, 1e-3, -1e-5, 1e-11, 0.072, 20 * deg),
             test::within_rel(2 * pi * 1e-3 * 0.072 * std::cos(20 * deg), 1e-15));
}

// Tolerance for raw<float>: 1e-5 relative (the kernel is toroidal's; no cancellation here).
TEST_CASE("lambert: policies agree (float, si, batch lane by lane)", "[laws][lambert][units]") {
  zoo::check_policies(lambert{}, 1e-5);
}

}  // namespace lambert_test
