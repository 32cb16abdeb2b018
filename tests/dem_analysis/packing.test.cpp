// SPDX-License-Identifier: MIT
// Packing density of a fill (include/capillary/dem/analysis/packing.hpp) against independent
// closed forms: the volume of spheres lying wholly inside the core, the volume of a sphere cut
// by a horizontal slab (spherical caps), and the solid fraction of a face-centred cubic packing.
#include <capillary/constants.hpp>
#include <capillary/dem/analysis/packing.hpp>

#include "support/approx.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <random>
#include <vector>

namespace packing_test {  // one namespace per file: tests/CMakeLists.txt builds each target as one unit

namespace an = capillary::dem::analysis;

namespace {

constexpr double pi = capillary::constants<double>::pi;

struct spheres {
  std::vector<double> x, y, z, r;
  void add(double a, double b, double c, double rr) {
    x.push_back(a);
    y.push_back(b);
    z.push_back(c);
    r.push_back(rr);
  }
};

/// Volume of the part of a sphere (centre height zc, radius r) between heights a < b: the
/// difference of two spherical caps, V(t) = pi t^2 (3 r - t) / 3 for the cap of height t.
double slab_volume(double zc, double r, double a, double b) {
  const auto below = [&](double zz) {  // volume of the sphere below height zz
    const double t = std::clamp(zz - (zc - r), 0.0, 2 * r);
    return pi * t * t * (3 * r - t) / 3;
  };
  return below(b) - below(a);
}

/// A settled-looking fill for the tests: a bottom layer that defines the surface region is not
/// needed; random non-overlapping spheres (radii 1.0-1.25 mm) inside the core cylinder, so that
/// none is cut by the core's wall, plus a flat top layer that fixes the fill height.
spheres random_core(std::size_t n, double R_core, double z_lo, double z_hi, std::uint64_t seed) {
  spheres s;
  std::mt19937_64 g(seed);
  std::uniform_real_distribution<double> u(0, 1);
  while (s.r.size() < n) {
    const double r = 1.0e-3 + 0.25e-3 * u(g);
    const double x = (2 * u(g) - 1) * (R_core - r), y = (2 * u(g) - 1) * (R_core - r);
    if (x * x + y * y > (R_core - r) * (R_core - r)) continue;
    const double z = z_lo + r + (z_hi - z_lo - 2 * r) * u(g);
    bool ok = true;
    for (std::size_t k = 0; k < s.r.size() && ok; ++k) {
      const double dx = s.x[k] - x, dy = s.y[k] - y, dz = s.z[k] - z, rr = s.r[k] + r;
      ok = dx * dx + dy * dy + dz * dz >= rr * rr;
    }
    if (ok) s.add(x, y, z, r);
  }
  return s;
}

}  // namespace

TEST_CASE("core solid fraction of spheres wholly inside the core equals their volume", "[dem][packing]") {
  // Core: R = 20 mm bore, margin 4.5 mm -> core radius 15.5 mm; spheres only in the core's
  // height range, so the core holds exactly their volume. A top layer of spheres above the
  // core (heights 26-28.5 mm) sets the fill height; it lies outside the core's z range.
  const double R = 20e-3, margin = 4.5e-3;
  an::packing_options o;
  o.bore_radius = R;
  o.margin = margin;
  spheres s = random_core(400, R - margin, margin, 24e-3, 3);
  const std::size_t n_core = s.r.size();
  double v = 0;
  for (std::size_t k = 0; k < n_core; ++k) v += 4.0 / 3.0 * pi * s.r[k] * s.r[k] * s.r[k];
  // Top layer: a square grid of 1.25 mm spheres with centres at 34 mm, tops at 35.25 mm.
  for (double x = -R + 1.5e-3; x < R - 1.5e-3; x += 2.5e-3)
    for (double y = -R + 1.5e-3; y < R - 1.5e-3; y += 2.5e-3)
      if (x * x + y * y < (R - 1.5e-3) * (R - 1.5e-3)) s.add(x, y, 34e-3, 1.25e-3);
  const an::packing_result p = an::measure_packing(s.x, s.y, s.z, s.r, o);
  // The fill height is the mean highest solid point over the inner columns: between the top
  // layer's lowest covered point and its top (the layer has gaps between spheres, where the
  // column's top is a random core sphere or nothing).
  CHECK(p.fill_height <= 35.25e-3 + p.spacing);
  CHECK(p.fill_height > 20e-3);
  REQUIRE(p.core_z_hi > 24e-3);  // the whole random block is inside the core's height range
  const double h3 = p.spacing * p.spacing * p.spacing;
  // Solid volume: for a random offset of the lattice the expected point count of a body is
  // its volume / h^3 exactly; a sphere of radius 5 h spreads by about 1 % around it, so 400
  // spheres give a relative standard deviation of ~0.05 %. Tolerance 0.5 %: ten of those.
  const double solid_points = p.solid_fraction_core * double(p.core_samples);
  CHECK_THAT(solid_points * h3, test::within_rel(v, 5e-3));
  // The core region itself, counted on the same lattice: its boundary moves its volume by at
  // most a layer of points, h / height + 2 h / radius (~1.1 % + 2.9 % here) relative.
  const double v_core = pi * (R - margin) * (R - margin) * (p.core_z_hi - p.core_z_lo);
  const double bound = p.spacing / (p.core_z_hi - p.core_z_lo) + 2 * p.spacing / (R - margin);
  CHECK_THAT(double(p.core_samples) * h3, test::within_rel(v_core, bound));
  CHECK(p.porosity_core == Approx(1 - p.solid_fraction_core));
  CHECK(p.core_samples > 100000);
}

TEST_CASE("height profile equals the closed-form slab volumes of the spheres", "[dem][packing]") {
  const double R = 18e-3, margin = 4.5e-3;
  an::packing_options o;
  o.bore_radius = R;
  o.margin = margin;
  o.bin = 2e-3;
  spheres s = random_core(500, R - margin, 0.0, 30e-3, 5);
  const an::packing_result p = an::measure_packing(s.x, s.y, s.z, s.r, o);
  REQUIRE(p.by_height.at.size() >= 10);
  const double area = pi * (R - margin) * (R - margin);
  std::size_t checked = 0;
  for (std::size_t b = 0; b < p.by_height.at.size(); ++b) {
    const double a = p.by_height.at[b] - 1e-3, t = p.by_height.at[b] + 1e-3;
    if (t > 28e-3) break;  // the top bins are only partly filled by the fill-height columns
    double v = 0;
    for (std::size_t k = 0; k < s.r.size(); ++k) v += slab_volume(s.z[k], s.r[k], a, t);
    CAPTURE(b, p.by_height.at[b]);
    // ~20 spheres cut per 2 mm slab: relative spread ~1 % / sqrt(20) ~ 0.25 %; tolerance 2 %.
    CHECK_THAT(p.by_height.fraction[b], test::within_rel(v / (area * (t - a)), 2e-2));
    ++checked;
  }
  CHECK(checked >= 10);
}

TEST_CASE("a face-centred cubic packing has solid fraction pi / (3 sqrt 2)", "[dem][packing]") {
  // Touching spheres of radius a on an FCC lattice of cube edge 2 sqrt(2) a fill a block larger
  // than the bore; the core (far from every edge of the block) samples the bulk structure.
  const double a = 1e-3, L = 2 * std::sqrt(2.0) * a, R = 16e-3;
  spheres s;
  const double basis[4][3] = {{0, 0, 0}, {0.5, 0.5, 0}, {0.5, 0, 0.5}, {0, 0.5, 0.5}};
  for (int k = 0; k < 12; ++k)
    for (int j = -7; j <= 7; ++j)
      for (int i = -7; i <= 7; ++i)
        for (const auto& e : basis) {
          const double x = (i + e[0]) * L, y = (j + e[1]) * L, z = a + (k + e[2]) * L;
          if (x * x + y * y < (R - a) * (R - a)) s.add(x, y, z, a);
        }
  an::packing_options o;
  o.bore_radius = R;
  o.margin = 4e-3;
  const an::packing_result p = an::measure_packing(s.x, s.y, s.z, s.r, o);
  // The core (radius 12 mm, ~25 mm tall) is ~10 lattice cells across: cutting the periodic
  // structure by its boundary moves the fraction by well under 1 %.
  CHECK_THAT(p.solid_fraction_core, test::within_rel(pi / (3 * std::sqrt(2.0)), 1e-2));
  // The radial profile of a block cut only by the bore: inner shells hold the bulk fraction.
  for (std::size_t b = 0; b < p.by_radius.at.size(); ++b)
    if (p.by_radius.at[b] < 10e-3) CHECK(std::abs(p.by_radius.fraction[b] - 0.7405) < 0.12);
}

TEST_CASE("packing measurement rejects bad input with the parameter named", "[dem][packing]") {
  std::vector<double> x{0}, y{0}, z{1e-3}, r{1e-3};
  an::packing_options o;
  CHECK_THROWS_WITH(an::measure_packing(x, y, z, r, o), Catch::Contains("bore_radius"));
  o.bore_radius = 10e-3;
  CHECK_THROWS_WITH(an::measure_packing(x, y, z, r, o), Catch::Contains("fill_height"));  // no core left
  std::vector<double> bad{-1e-3};
  CHECK_THROWS_WITH(an::measure_packing(x, y, z, bad, o), Catch::Contains("r"));
  std::vector<double> nan{std::nan("")};
  CHECK_THROWS_WITH(an::measure_packing(nan, y, z, r, o), Catch::Contains("position"));
  std::vector<double> e;
  CHECK_THROWS_WITH(an::measure_packing(e, e, e, e, o), Catch::Contains("spheres"));
  o.margin = 20e-3;
  CHECK_THROWS_WITH(an::measure_packing(x, y, z, r, o), Catch::Contains("margin"));
}

}  // namespace packing_test
