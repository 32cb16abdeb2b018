// SPDX-License-Identifier: MIT
// Repose-angle metrics A, B, C and the mean profile (docs/test-procedure.md §5) on synthetic deposits whose
// surface is known in closed form. Expected angles come from the construction (atan of the cone
// slope) or from an independent continuous least-squares integral; every tolerance is derived
// below from the bin width d and the surface-grid pitch s (see synthetic_heaps.hpp).
#include <capillary/dem/analysis/repose_angle.hpp>

#include "synthetic_heaps.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <string>

namespace repose_angle_test {  // one namespace per file: tests/CMakeLists.txt builds each target as one unit

namespace an = capillary::dem::analysis;
using synth::pi;

namespace {

constexpr double rad = 1.125e-3;  // bead radius [m] -> mean diameter d = 2.25 mm (docs/test-procedure.md §5, d-bar)
constexpr double d = 2 * rad;
constexpr double s = 0.23e-3;     // surface-grid pitch; 23/450 keeps rings off the bin edges
constexpr double R = 40e-3;       // cone base radius [m]

an::repose_result measure(const synth::beads& b, const an::repose_options& o = {}) {
  return an::measure_repose_angle(b.x, b.y, b.z, b.r, o);
}

// Metric A on a cone z_top = a - t rho. In each sector the highest top in bin j belongs to the
// first ring past the inner edge j d, i.e. z = a - t (j d + u_j), 0 < u_j <= s. Regressed on the
// bin centre, the residuals are t (s/2 - u_j) + const, |.| <= t s / 2. The window [0.15, 0.85] H
// spans 0.7 H / t in rho, so at least n_min = floor((0.7 H / t - s) / d) contiguous bins are kept.
// Metric B: the slab |s_proj - m d| < d/2 holds a bead within 2 s of its inner edge (the ring
// past e + s has a bead within half an arc step of the plane, whose projection loses
// < s^2 / (8 rho)), so the same bound with 2 s applies.
double cone_tol_deg(double t, double H, double u_span) {
  const int n_min = int(std::floor((0.7 * H / t - s) / d));
  REQUIRE(n_min >= 3);
  return synth::angle_bound_deg(t, synth::slope_bound(t * u_span / 2, d, n_min)) + 1e-9;
}

}  // namespace

TEST_CASE("metric A and B recover the angle of synthetic cones", "[dem][analysis][repose]") {
  const double alpha_deg = GENERATE(25.0, 35.0, 45.0);
  const double t = std::tan(alpha_deg * pi / 180);
  const double a = R * t;
  const synth::surface cone = [=](double rho, double) { return a - t * rho; };
  synth::beads b = synth::shell(cone, R, s, rad);
  b.append(synth::fill(cone, R, rad));
  const an::repose_result res = measure(b);
  const double H = a - t * 0.5 * s;  // highest bead: innermost ring
  CAPTURE(alpha_deg, b.size(), res.alpha_deg, res.alpha_pooled_deg, res.alpha_silhouette_deg);

  CHECK(res.window.H_heap == Approx(H).epsilon(1e-12));
  CHECK(res.window.bin_width == Approx(d).epsilon(1e-12));
  CHECK(res.window.z_lo == Approx(0.15 * H).epsilon(1e-12));
  CHECK(res.window.z_hi == Approx(0.85 * H).epsilon(1e-12));
  CHECK(res.sectors_used == 12);
  const double tolA = cone_tol_deg(t, H, s);
  const double tolB = cone_tol_deg(t, H, 2 * s);
  CAPTURE(tolA, tolB);
  for (const an::sector_fit& sf : res.sectors) {
    CHECK(sf.valid);
    CHECK(std::abs(sf.alpha_deg - alpha_deg) <= tolA);
  }
  CHECK(std::abs(res.alpha_deg - alpha_deg) <= tolA);
  CHECK(std::abs(res.alpha_pooled_deg - alpha_deg) <= tolA);
  CHECK(res.alpha_std_deg <= tolA);
  CHECK(res.flanks_used == 12);
  CHECK(res.silhouette_valid);
  CHECK(res.height_valid);
  CHECK(res.warnings.empty());
  CHECK(std::abs(res.alpha_silhouette_deg - alpha_deg) <= tolB);
  // The fitted radii lie inside the cone's window [0.15, 0.85] R (+- one bin).
  CHECK(res.window.rho_min >= 0.15 * R - d);
  CHECK(res.window.rho_max <= 0.85 * R + d);
}

TEST_CASE("the interior of the deposit does not change metrics A and B", "[dem][analysis][repose]") {
  const double t = std::tan(30 * pi / 180), a = R * t;
  const synth::surface cone = [=](double rho, double) { return a - t * rho; };
  const synth::beads shell = synth::shell(cone, R, s, rad);
  synth::beads full = shell;
  full.append(synth::fill(cone, R, rad));
  REQUIRE(full.size() > shell.size());
  const an::repose_result r1 = measure(shell), r2 = measure(full);
  CHECK(r1.alpha_deg == Approx(r2.alpha_deg).epsilon(1e-12));
  CHECK(r1.alpha_silhouette_deg == Approx(r2.alpha_silhouette_deg).epsilon(1e-12));
}

TEST_CASE("metric C on a cone shell matches its closed form", "[dem][analysis][repose]") {
  // Shell only (no fill) so the bead count within rho is the ring count: R_base is the ring radius
  // at which the cumulative count reaches 98 % (computed here by counting rings, +- one ring s).
  // R_top: the mean profile is the cone shifted outward by d/2 - u (0 < u <= s), so the 0.85 H
  // crossing lies within [rho*, rho* + d] of the exact rho* = (a - 0.85 H) / t.
  const double t = std::tan(35 * pi / 180), a = R * t;
  const synth::surface cone = [=](double rho, double) { return a - t * rho; };
  const synth::beads b = synth::shell(cone, R, s, rad);
  const an::repose_result res = measure(b);
  const double H = a - t * 0.5 * s;

  std::size_t total = 0;
  for (int m = 0; (m + 0.5) * s < R; ++m) total += std::size_t(std::ceil(2 * pi * (m + 0.5) * s / s));
  REQUIRE(total == b.size());
  std::size_t cum = 0;
  double R98 = 0;
  for (int m = 0; (m + 0.5) * s < R; ++m) {
    cum += std::size_t(std::ceil(2 * pi * (m + 0.5) * s / s));
    if (double(cum) >= 0.98 * double(total)) {
      R98 = (m + 0.5) * s;
      break;
    }
  }
  CHECK(std::abs(res.R_base - R98) <= s * 1.0001);
  const double rho_star = (a - 0.85 * H) / t;
  CHECK(res.R_top >= rho_star - 1e-12);
  CHECK(res.R_top <= rho_star + d);
  const double lo = std::atan(H / (R98 + s - rho_star)) * 180 / pi;
  const double hi = std::atan(H / (R98 - s - rho_star - d)) * 180 / pi;
  CAPTURE(lo, hi, res.alpha_height_deg);
  CHECK(res.alpha_height_deg >= lo);
  CHECK(res.alpha_height_deg <= hi);
}

TEST_CASE("an inverted bowl: metric A is the least-squares slope of its flank in the window",
          "[dem][analysis][repose]") {
  // z_top = H0 (1 - (rho/R)^p): flat rounded top, steep flanks ("inverted bowl", paper Figs. 3, 5).
  // Expected: the continuous least-squares slope of the profile over the rho interval where
  // 0.15 H0 <= z <= 0.85 H0, computed by Simpson's rule (independent of the binning code).
  // Tolerance: the change of that slope when either end of the interval moves by one bin (the
  // discrete window can include or drop a bin at each end), plus the sampling bound of the cone
  // test with the steepest flank slope in the window, |f'(rho_b)| = p H0 rho_b^(p-1) / R^p.
  const double p = GENERATE(3.0, 5.0);
  const double H0 = 25e-3;
  const auto f = [=](double rho) { return H0 * (1 - std::pow(rho / R, p)); };
  const synth::surface bowl = [=](double rho, double) { return f(rho); };
  synth::beads b = synth::shell(bowl, R, s, rad);
  b.append(synth::fill(bowl, R, rad));
  const an::repose_result res = measure(b);

  const double ra = R * std::pow(0.15, 1 / p), rb = R * std::pow(0.85, 1 / p);
  const double slope = synth::ls_slope(f, ra, rb);
  const double expected = std::atan(-slope) * 180 / pi;
  double tol = 0;
  for (double da : {-d, d})
    for (double db : {-d, d})
      tol = std::max(tol, std::abs(std::atan(-synth::ls_slope(f, ra + da, rb + db)) * 180 / pi - expected));
  const double fmax = p * H0 * std::pow(rb, p - 1) / std::pow(R, p);
  const int n_min = int(std::floor((rb - ra - s) / d)) - 2;
  tol += synth::angle_bound_deg(-slope, synth::slope_bound(fmax * s / 2, d, n_min));
  CAPTURE(p, expected, tol, res.alpha_deg, res.alpha_silhouette_deg, res.alpha_height_deg);
  CHECK(std::abs(res.alpha_deg - expected) <= tol);
  CHECK(std::abs(res.alpha_silhouette_deg - expected) <= 2 * tol);

  // The mean profile of a bowl is concave (bulges above the chord), unlike a cone's straight
  // flank: over the fitted range the profile at mid-radius lies above the chord's midpoint.
  const auto z_at = [&](double rho) {
    for (const an::profile_bin& pb : res.profile)
      if (rho >= pb.rho_lo && rho < pb.rho_hi) return pb.z_mean;
    return -1.0;
  };
  const double zm = z_at(0.5 * (ra + rb)), chord = 0.5 * (z_at(ra) + z_at(rb));
  CHECK(zm > chord + 0.02 * H0);
}

TEST_CASE("the flat cap and runaway beads are outside the fit", "[dem][analysis][repose]") {
  const double t = std::tan(35 * pi / 180), a = R * t;
  // Truncated cone: flat top at 0.7 a. The window is 15-85 % of the new H_heap, i.e. on the flank.
  const synth::surface trunc = [=](double rho, double) { return std::min(a - t * rho, 0.7 * a); };
  synth::beads b = synth::shell(trunc, R, s, rad);
  const an::repose_result r1 = measure(b);
  CHECK(r1.window.H_heap == Approx(0.7 * a).epsilon(1e-12));
  const double tol = cone_tol_deg(t, 0.7 * a, s);
  CHECK(std::abs(r1.alpha_deg - 35.0) <= tol);

  // A rough plateau: the flat top alternates between 0.77 a and 0.63 a from one radial bin to
  // the next, as the per-sector maxima of a real flat-topped deposit fluctuate by about a bead.
  // H_heap = 0.77 a, so the window top is 0.6545 a and the low plateau bins (0.63 a) fall inside
  // the window; they lie inward of the last cap bin and must not be fitted. At most one bin near
  // the foot of the cap is off the cone, by at most the height span (0.6545 - 0.63) a; one
  // ordinate perturbed by e moves a least-squares slope by at most
  // e |x_k - xbar| / Sxx <= 6 e / (d n (n + 1)).
  const synth::surface rough = [=](double rho, double) {
    const double cap = 0.7 * a * (int(rho / d) % 2 ? 1.1 : 0.9);
    return std::min(a - t * rho, cap);
  };
  const an::repose_result rr = measure(synth::shell(rough, R, s, rad));
  const int n_rough = int(std::floor((0.7 * 0.77 * a / t - s) / d)) - 1;
  const double e_rough = (0.6545 - 0.63) * a;
  const double tol_rough = cone_tol_deg(t, 0.77 * a, s) +
                           synth::angle_bound_deg(t, 6 * e_rough / (d * n_rough * (n_rough + 1)));
  CAPTURE(rr.alpha_deg, rr.window.rho_min, tol_rough);
  CHECK(rr.window.H_heap == Approx(0.77 * a).epsilon(1e-9));
  CHECK(std::abs(rr.alpha_deg - 35.0) <= tol_rough);

  // Beads held at mid-height far outside the heap (as on a wall that was not removed), beyond an
  // empty bin: the "first empty bin" rule keeps them out of every sector fit.
  synth::beads stray = b;
  for (int k = 0; k < 36; ++k) {
    const double ph = 2 * pi * (k + 0.37) / 36, rho = R + 5 * d;
    stray.add(rho * std::cos(ph), rho * std::sin(ph), 0.4 * a - rad, rad);
  }
  const an::repose_result r2 = measure(stray);
  CHECK(r2.alpha_deg == Approx(r1.alpha_deg).epsilon(1e-12));
  for (std::size_t k = 0; k < r1.sectors.size(); ++k)
    CHECK(r2.sectors[k].fit.points == r1.sectors[k].fit.points);
}

TEST_CASE("metrics are invariant under rotation about the axis and a shift of the axis",
          "[dem][analysis][repose]") {
  // Asymmetric heap: the flank slope varies with azimuth, t(phi) = t0 (1 + 0.3 cos phi).
  const double t0 = std::tan(30 * pi / 180), a = 0.8 * R * t0;
  const synth::surface heap = [=](double rho, double ph) { return a - t0 * (1 + 0.3 * std::cos(ph)) * rho; };
  const synth::beads b = synth::shell(heap, R, s, rad);
  const an::repose_result r0 = measure(b);
  REQUIRE(r0.alpha_std_deg > 1.0);  // the asymmetry is visible between sectors

  SECTION("a rotation by one sector width permutes the sectors") {
    const double x0 = 7e-3, y0 = -3e-3;
    const synth::beads rb = synth::transformed(b, 2 * pi / 12, x0, y0);
    an::repose_options o;
    o.axis_x = x0;
    o.axis_y = y0;
    const an::repose_result r1 = measure(rb, o);
    for (int k = 0; k < 12; ++k) {
      CHECK(r1.sectors[(k + 1) % 12].alpha_deg == Approx(r0.sectors[k].alpha_deg).epsilon(1e-9));
      CHECK(r1.sectors[(k + 1) % 12].fit.points == r0.sectors[k].fit.points);
    }
    CHECK(r1.alpha_deg == Approx(r0.alpha_deg).epsilon(1e-9));
    CHECK(r1.alpha_std_deg == Approx(r0.alpha_std_deg).epsilon(1e-9));
    // 6 silhouette planes 30 deg apart: the rotation maps the set of flanks onto itself.
    CHECK(r1.alpha_silhouette_deg == Approx(r0.alpha_silhouette_deg).epsilon(1e-9));
    CHECK(r1.alpha_height_deg == Approx(r0.alpha_height_deg).epsilon(1e-9));
  }
  SECTION("an arbitrary rotation of a cone changes nothing beyond the sampling bound") {
    const double t = std::tan(40 * pi / 180), ac = R * t;
    const synth::surface cone = [=](double rho, double) { return ac - t * rho; };
    const synth::beads c = synth::shell(cone, R, s, rad);
    const an::repose_result c0 = measure(c);
    const synth::beads cr = synth::transformed(c, 0.2917, -4e-3, 11e-3);
    an::repose_options o;
    o.axis_x = -4e-3;
    o.axis_y = 11e-3;
    const an::repose_result c1 = measure(cr, o);
    const double tol = cone_tol_deg(t, ac, s);
    CHECK(std::abs(c1.alpha_deg - c0.alpha_deg) <= 2 * tol);
    CHECK(std::abs(c1.alpha_silhouette_deg - c0.alpha_silhouette_deg) <= 2 * cone_tol_deg(t, ac, 2 * s));
    // Metric C uses only rho and heights: exactly invariant up to rounding of hypot.
    CHECK(c1.R_base == Approx(c0.R_base).epsilon(1e-9));
  }
}

TEST_CASE("float input gives the same angles as double", "[dem][analysis][repose]") {
  const double t = std::tan(35 * pi / 180), a = R * t;
  const synth::surface cone = [=](double rho, double) { return a - t * rho; };
  const synth::beads b = synth::shell(cone, R, s, rad);
  std::vector<float> x(b.x.begin(), b.x.end()), y(b.y.begin(), b.y.end()), z(b.z.begin(), b.z.end()),
      r(b.r.begin(), b.r.end());
  const an::repose_result rd = measure(b), rf = an::measure_repose_angle(x, y, z, r);
  // float rounding moves positions by ~1e-9 m << s, so the angle stays within the sampling bound.
  CHECK(std::abs(rf.alpha_deg - rd.alpha_deg) <= cone_tol_deg(t, a, s));
}

TEST_CASE("empty and degenerate deposits give a clear error, not NaN", "[dem][analysis][repose]") {
  using Catch::Matchers::Contains;
  const std::vector<double> none;
  CHECK_THROWS_WITH(an::measure_repose_angle(none, none, none, none), Contains("empty"));

  // One bead: H_heap = 2r, its top is above the window, nothing to fit.
  const std::vector<double> one{0.0}, zr{rad}, rr{rad};
  CHECK_THROWS_AS(an::measure_repose_angle(one, one, zr, rr), an::heap_error);

  // A flat monolayer: every top at 2r, nothing inside [0.15, 0.85] * 2r.
  synth::beads flat;
  for (int i = -10; i <= 10; ++i)
    for (int j = -10; j <= 10; ++j) flat.add(i * d, j * d, rad, rad);
  CHECK_THROWS_WITH(measure(flat), Contains("metric A") && Contains("too flat"));

  // Beads below the base plane.
  an::repose_options below;
  below.base_z = 1.0;
  CHECK_THROWS_WITH(measure(flat, below), Contains("no height"));

  // Non-finite coordinates and non-positive radii are named.
  synth::beads bad = flat;
  bad.z[5] = std::numeric_limits<double>::quiet_NaN();
  CHECK_THROWS_WITH(measure(bad), Contains("particle 5") && Contains("non-finite"));
  bad = flat;
  bad.r[7] = 0;
  CHECK_THROWS_WITH(measure(bad), Contains("particle 7") && Contains("radius"));

  // Mismatched array lengths.
  CHECK_THROWS_AS(an::measure_repose_angle(one, one, zr, none), an::heap_error);

  // A bead absurdly far out (a made-up checkpoint, found by the checkpoint fuzz harness):
  // rho_max / d = 1e229 / 2e-3 radial bins overflowed the conversion to size_t (undefined
  // behaviour, reported by the ASan + UBSan build) or asked for that many bins.
  for (const double far : {1.22584e229, 1e12}) {
    bad = flat;
    bad.x[3] = far;
    CAPTURE(far);
    CHECK_THROWS_WITH(measure(bad), Contains("not a heap"));
  }

  // A heap that metric A can fit but metric B cannot is reported, not thrown. On the 35 deg cone
  // every sector keeps 13 radial bins in the window and every flank 12 slabs (the slab centres
  // sit d/2 further in than the bin centres), so min_bins = 13 leaves A valid and B empty.
  {
    const double t = std::tan(35 * pi / 180), a = R * t;
    const synth::surface cone = [=](double rho, double) { return a - t * rho; };
    const synth::beads b = synth::shell(cone, R, s, rad);
    an::repose_options ob;
    ob.min_bins = 13;
    const an::repose_result rb = measure(b, ob);
    CHECK(rb.sectors_used > 0);
    CHECK_FALSE(rb.silhouette_valid);
    CHECK(rb.alpha_silhouette_deg == 0);
    REQUIRE_FALSE(rb.warnings.empty());
    CHECK_THAT(rb.warnings.front(), Contains("metric B"));
  }

  // Invalid options name the parameter.
  an::repose_options o;
  o.sectors = 0;
  CHECK_THROWS_AS(measure(flat, o), capillary::invalid_argument);
  o = {};
  o.window_lo = 0.9;
  o.window_hi = 0.5;
  CHECK_THROWS_WITH(measure(flat, o), Contains("window_hi"));
}

TEST_CASE("a small heap of a few hundred beads gives finite numbers everywhere", "[dem][analysis][repose]") {
  // A coarse cone (pitch 1.5 mm, 12 mm base radius): the sampling bound is loose, but every
  // reported field must be finite and the angle in the right range.
  const double t = std::tan(30 * pi / 180), a = 12e-3 * t;
  const synth::surface cone = [=](double rho, double) { return a - t * rho; };
  synth::beads b = synth::shell(cone, 12e-3, 1.5e-3, rad);
  b.append(synth::fill(cone, 12e-3, rad));
  REQUIRE(b.size() < 1000);
  const an::repose_result res = measure(b);
  for (double v : {res.alpha_deg, res.alpha_std_deg, res.alpha_pooled_deg, res.alpha_silhouette_deg,
                   res.alpha_silhouette_std_deg, res.alpha_height_deg, res.R_base, res.R_top})
    CHECK(std::isfinite(v));
  for (const an::profile_bin& pb : res.profile) {
    CHECK(std::isfinite(pb.z_mean));
    CHECK(std::isfinite(pb.z_std));
  }
  CHECK(res.alpha_deg > 20);
  CHECK(res.alpha_deg < 40);
}

}  // namespace repose_angle_test
