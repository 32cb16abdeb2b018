// SPDX-License-Identifier: MIT
/// \file
/// \brief The exact Young-Laplace bridge force as a kernel: interpolation in dimensionless
///        tables of capillary::meniscus solutions (`laws::exact_table`), and the exact rupture
///        distance from the same tables (`laws::exact_rupture`).
///
/// Reference: the exact axisymmetric pendular bridge of include/capillary/meniscus/ (docs/meniscus.md),
///            equal contact angle on both solids, gravity neglected. The tables are in
///            laws/exact_table_data.hpp, written by examples/exact_table_generate.cpp and checked
///            in with their provenance (command, solver options, grid, commit, date); nothing is
///            computed or read at run time, and the core needs no GSL.
/// Geometry:  h is the full surface-to-surface gap; R_h = 2 r1 r2 / (r1 + r2) (R_h = 2 r1 for a
///            plate); V* = V / R_h^3 for spheres and V / r1^3 for the plate; q = r_small / r_large.
/// Variables (all dimensionless, docs/laws/exact_table.md):
///   b = sqrt(2 V / (pi R_h)) (the toroidal neck-scale of the gap), W(h) = asinh(h / b),
///   w = W(h) / W(h_r) in [0, 1], v = 1 - sqrt(1 - w). asinh makes the force smooth where it
///   changes on the scale b (h << h_r for small V*); the square root absorbs the square-root
///   behaviour of the force at the fold (rupture), where dF/dh is unbounded.
///   Tabulated: W(h_r)(V*, theta, q) and ln(F / (2 pi R_h gamma))(V*, theta, q, v).
/// Interpolation: cubic (4-point Lagrange, uniform nodes) in log10 V* and in tau = sqrt(theta)
///   (near theta = 0 the rupture distance grows like theta^1.5: smooth in tau); linear in
///   sigma = sqrt(1 - q) between its nodes (uniform in sigma: the rupture distance has a
///   square-root cusp at q = 1 for larger angles, where the fold of near-symmetric bridges
///   approaches the symmetric branch point); in v a cubic Hermite whose slopes are those of the 4-point Lagrange
///   cubic, limited (Fritsch-Carlson: sign of the secant, at most 3x the secant) so that the
///   force is monotone in the gap; the plate has its own table.
/// Range:     see `exact_table::range` (V*, theta, q); the gap is unrestricted.
///   - h <= 0 (contact, overlap): the force at contact.
///   - h >= h_r (the tabulated exact rupture distance): the force at rupture, constant. As every
///     law here, the force is returned as if the bridge exists; rupture is a criterion's job
///     (`exact_rupture`, this file, reads the same table).
///   - V* , theta or q outside the range: clamped to the nearest edge of the table (finite,
///     >= 0, monotone in the gap, but not the exact bridge). `exact_table::in_range()` tells,
///     `exact_table::check()` throws capillary::invalid_argument naming the parameter.
///   - V <= 0: 0. A NaN gap or angle gives NaN.
/// Accuracy:  against direct meniscus solves at points between the nodes (docs/laws/exact_table.md,
///            tests/exact_table/): force within 0.2 % (measured max 0.16 %) for h <= 0.99 h_r,
///            theta <= 50 deg, over the whole V* and ratio range and the plate (0.5-0.6 % at
///            0.999 h_r; ~0.3 % near contact for 50-60 deg and V* > 0.05); rupture distance
///            within 0.06 %.
/// Sign:      returns the attractive force magnitude (>= 0).
/// Policies:  evaluated in double for every policy (float inputs are widened); a batch is
///            evaluated lane by lane.
#pragma once

#include <capillary/config.hpp>
#include <capillary/constants.hpp>
#include <capillary/errors.hpp>
#include <capillary/fluid.hpp>
#include <capillary/geometry.hpp>
#include <capillary/laws/exact_table_data.hpp>
#include <capillary/math.hpp>
#include <capillary/units.hpp>

#include <cmath>
#include <limits>
#include <sstream>
#include <string>
#include <type_traits>

namespace capillary::laws {

namespace exact_table_detail {

namespace data = exact_table_data;

constexpr double pi = constants<double>::pi;
constexpr double inv_ln10 = 0.434294481903251827651128918916605082;
constexpr int n_geometries = data::n_ratio + 1;
constexpr double x_step = (data::log10_vstar_max - data::log10_vstar_min) / (data::n_vstar - 1);
static_assert(data::n_ratio >= 2, "exact_table_data: at least two sphere-sphere nodes");

/// sqrt of a constant expression (Newton; for the node spacing in sigma = sqrt(1 - q)).
constexpr double const_sqrt(double a, double x = 1, int k = 0) {
  return k == 60 ? x : const_sqrt(a, 0.5 * (x + a / x), k + 1);
}
constexpr double sigma_step = const_sqrt(1 - data::ratio_min) / (data::n_ratio - 1);
constexpr double tau_step = const_sqrt(data::theta_max) / (data::n_theta - 1);
// Position in node units = coordinate * scale - offset (multiplications instead of divisions).
constexpr double x_scale = inv_ln10 / x_step, x_offset = data::log10_vstar_min / x_step;
constexpr double tau_scale = 1 / tau_step, sigma_scale = 1 / sigma_step, v_scale = data::n_gap - 1;

static_assert(data::n_vstar >= 4 && data::n_theta >= 4 && data::n_gap >= 4,
              "exact_table_data: cubic interpolation needs 4 nodes per axis");
static_assert(sizeof(data::rupture) / sizeof(double) == std::size_t(n_geometries) * data::n_vstar * data::n_theta);
static_assert(sizeof(data::log_force) / sizeof(double) ==
              std::size_t(n_geometries) * data::n_vstar * data::n_theta * data::n_gap);

/// Clamp to [lo, hi]; NaN goes to lo (so that no NaN ever becomes an index).
/// Written as max then min (maxsd/minsd, no branch: the clamps are hit at random in a workload).
CAPILLARY_FN double clamp(double x, double lo, double hi) noexcept {
  const double y = lo < x ? x : lo;  // NaN -> lo
  return hi < y ? hi : y;
}

/// 4-point Lagrange stencil on a uniform axis of n nodes: first node j and weights.
struct stencil {
  int j;
  double w[4];
};
/// t = position in node units, already clamped to [0, n - 1].
CAPILLARY_FN stencil lagrange(double t, int n) noexcept {
  int i = int(t);
  if (i > n - 2) i = n - 2;
  int j = i - 1;
  if (j < 0) j = 0;
  if (j > n - 4) j = n - 4;
  const double u = t - j;  // in [0, 3]
  const double a = u, b = u - 1, c = u - 2, d = u - 3;
  constexpr double sixth = 1.0 / 6;
  return {j, {-b * c * d * sixth, a * c * d * 0.5, -a * b * d * 0.5, a * b * c * sixth}};
}

/// Interpolation in v of four values g[0..3] at the nodes j..j+3: cubic Hermite on the cell
/// containing t with the slopes of the Lagrange cubic through the four values, limited so that
/// the result is monotone on the cell whenever the four values are (Fritsch & Carlson 1980,
/// SIAM J. Numer. Anal. 17, 238: slope of the secant's sign, at most 3x the secant).
CAPILLARY_FN double hermite_monotone(const double* g, int j, double t) noexcept {
  int i = int(t);
  if (i > data::n_gap - 2) i = data::n_gap - 2;
  const int c = i - j;  // cell [g[c], g[c+1]], c in {0, 1, 2}
  const double s = t - i;
  // Derivatives of the Lagrange cubic through g[0..3] at the local nodes c and c + 1, from its
  // Newton form P(u) = g0 + d1 u + d2 u(u-1)/2 + d3 u(u-1)(u-2)/6 (u = local node index):
  // P'(u) = d1 + d2 (u - 1/2) + d3 (u^2 - 2u + 2/3) / 2. Branch-free in c (a switch on c is
  // mispredicted for random gaps).
  const double d1 = g[1] - g[0], d2 = (g[2] - g[1]) - d1, d3 = (g[3] - g[2]) - (g[2] - g[1]) - d2;
  const auto slope = [d1, d2, d3](double u) { return d1 + d2 * (u - 0.5) + d3 * ((u * u - 2 * u) * 0.5 + 1.0 / 3); };
  const double y0 = g[c], y1 = g[c + 1], delta = y1 - y0;
  double d0 = slope(double(c)), d1s = slope(double(c + 1));
  const double lim = 3 * std::abs(delta);
  d0 = d0 * delta > 0 ? (std::abs(d0) > lim ? std::copysign(lim, delta) : d0) : 0.0;
  d1s = d1s * delta > 0 ? (std::abs(d1s) > lim ? std::copysign(lim, delta) : d1s) : 0.0;
  const double s2 = s * s, s3 = s2 * s;
  return (2 * s3 - 3 * s2 + 1) * y0 + (s3 - 2 * s2 + s) * d0 + (-2 * s3 + 3 * s2) * y1 + (s3 - s2) * d1s;
}

/// Dimensionless inputs of one evaluation (SI doubles in, clamped to the table).
struct point {
  double R_h;          ///< 2 r1 r2 / (r1 + r2), 2 r1 for a plate
  double inv_b;        ///< 1 / b, b = sqrt(2 V / (pi R_h))
  stencil sx, st;      ///< log10 V* and theta stencils
  int g0, g1;          ///< the two geometry slices (q nodes) ...
  double lambda;       ///< ... and the weight of g1 (linear in sigma = sqrt(1 - q))
};

/// R_h = 2 r1 r2 / (r1 + r2), with the plate limit 2 r1 (also for r2 = inf).
CAPILLARY_FN double harmonic(double r1, double r2, bool wall) noexcept {
  return wall || std::isinf(r2) ? 2 * r1 : 2 * r1 * r2 / (r1 + r2);
}

CAPILLARY_FN point locate(double r1, double r2, bool wall, double V, double theta) noexcept {
  point p{};
  p.R_h = harmonic(r1, r2, wall);
  const double R_v = wall ? r1 : p.R_h;
  p.inv_b = std::sqrt(pi * p.R_h / (2 * V));
  const double tx = std::log(V / (R_v * R_v * R_v)) * x_scale - x_offset;  // log10 V* in node units
  p.sx = lagrange(clamp(tx, 0, data::n_vstar - 1), data::n_vstar);
  // theta nodes are uniform in tau = sqrt(theta) (the rupture distance grows like theta^1.5).
  p.st = lagrange(clamp(std::sqrt(theta > 0 ? theta : 0.0) * tau_scale, 0, data::n_theta - 1), data::n_theta);
  if (wall) {
    p.g0 = p.g1 = data::n_ratio;
    p.lambda = 0;
  } else {
    // Nodes uniform in sigma = sqrt(1 - q), node 0 at q = 1 (see exact_table_data.hpp).
    const double q = r1 < r2 ? r1 / r2 : r2 / r1;
    const double tq = clamp(std::sqrt(1 - q) * sigma_scale, 0, data::n_ratio - 1);
    int k = int(tq);
    if (k > data::n_ratio - 2) k = data::n_ratio - 2;
    p.g0 = k;
    p.g1 = k + 1;
    p.lambda = tq - k;
  }
  return p;
}

/// Tensor interpolation (Lagrange in x and tau, linear in sigma) of `count` consecutive
/// values (count <= 4) starting at offset `off` within a node of a [g][x][theta](*stride)
/// table: each geometry slice is interpolated in (x, tau) and the two are blended at the end
/// (half the operations of blending every node). The sums are written as short trees
/// (independent partial sums): without -ffast-math the compiler keeps the order.
/// For a plate g0 = g1 and lambda = 0, and the second slice is skipped.
template <int count>
CAPILLARY_FN void interp(const double* table, int stride, const point& p, int off, double* out) noexcept {
  const std::size_t xs = std::size_t(data::n_theta) * std::size_t(stride);
  const std::size_t s = std::size_t(stride);
  const auto slice = [&](int g, double* res) {
    const double* b = table +
                      ((std::size_t(g) * data::n_vstar + std::size_t(p.sx.j)) * data::n_theta + std::size_t(p.st.j)) * s +
                      std::size_t(off);
    double row[4][count];
    for (int a = 0; a < 4; ++a)
      for (int m = 0; m < count; ++m) {
        const double* r = b + std::size_t(a) * xs + std::size_t(m);
        row[a][m] = (p.st.w[0] * r[0] + p.st.w[1] * r[s]) + (p.st.w[2] * r[2 * s] + p.st.w[3] * r[3 * s]);
      }
    for (int m = 0; m < count; ++m)
      res[m] = (p.sx.w[0] * row[0][m] + p.sx.w[1] * row[1][m]) + (p.sx.w[2] * row[2][m] + p.sx.w[3] * row[3][m]);
  };
  slice(p.g0, out);
  if (p.g1 != p.g0) {
    double o1[count];
    slice(p.g1, o1);
    for (int m = 0; m < count; ++m) out[m] += p.lambda * (o1[m] - out[m]);
  }
}

/// W(h_r) = asinh(h_r / b) at the point.
CAPILLARY_FN double rupture_w(const point& p) noexcept {
  double W;
  interp<1>(data::rupture, 1, p, 0, &W);
  return W;
}

/// asinh(x) for x >= 0 (the explicit formula; |error| a few ulp, cheaper than std::asinh).
CAPILLARY_FN double asinh_pos(double x) noexcept { return std::log(x + std::sqrt(x * x + 1)); }

/// F / (2 pi R_h gamma) for SI inputs; 0 for V <= 0 (or NaN V).
CAPILLARY_FN double force_hat(double r1, double r2, bool wall, double h, double V, double theta, double* R_h) noexcept {
  *R_h = harmonic(r1, r2, wall);
  if (!(V > 0)) return 0;
  if (std::isnan(h) || std::isnan(theta)) return std::numeric_limits<double>::quiet_NaN();
  const point p = locate(r1, r2, wall, V, theta);
  const double W_r = rupture_w(p);
  const double w = h > 0 ? clamp(asinh_pos(h * p.inv_b) / W_r, 0, 1) : 0.0;
  double y;
  if (w >= 1 || w <= 0) {  // at rupture and beyond, or at contact: a node of v, no interpolation in v
    interp<1>(data::log_force, data::n_gap, p, w >= 1 ? data::n_gap - 1 : 0, &y);
  } else {
    const double v = 1 - std::sqrt(1 - w);
    const double t = clamp(v * v_scale, 0, data::n_gap - 1);
    const stencil sv = lagrange(t, data::n_gap);
    double g[4];
    interp<4>(data::log_force, data::n_gap, p, sv.j, g);
    y = hermite_monotone(g, sv.j, t);
  }
  return std::exp(y);
}

/// Rupture distance h_r [m] for SI inputs (0 for V <= 0).
CAPILLARY_FN double rupture_si(double r1, double r2, bool wall, double V, double theta) noexcept {
  if (!(V > 0)) return 0;
  if (std::isnan(theta)) return std::numeric_limits<double>::quiet_NaN();
  const point p = locate(r1, r2, wall, V, theta);
  return std::sinh(rupture_w(p)) / p.inv_b;
}

template <class T>
constexpr bool is_scalar_v = std::is_arithmetic_v<T>;

/// Apply f(lane values...) -> double to scalar or batch arguments (Eigen arrays: lane by lane).
template <class T, class F, class... A>
CAPILLARY_FN T per_lane(F&& f, const T& first, const A&... rest) noexcept {
  if constexpr (is_scalar_v<T>) {
    return T(f(double(first), double(rest)...));
  } else {
    T out = first;
    for (decltype(out.size()) k = 0; k < out.size(); ++k) out.coeffRef(k) = f(double(first.coeff(k)), double(rest.coeff(k))...);
    return out;
  }
}

}  // namespace exact_table_detail

struct exact_rupture;

/// The exact pendular bridge force, interpolated in checked-in tables (header comment above).
struct exact_table {
  static constexpr const char* name = "exact_table";
  static constexpr const char* citation_key = "capillary::meniscus (tabulated)";
  static constexpr const char* citation =
      "exact axisymmetric Young-Laplace pendular bridge (include/capillary/meniscus, docs/meniscus.md), "
      "tabulated by examples/exact_table_generate.cpp in laws/exact_table_data.hpp";
  static constexpr const char* validity =
      "V*, theta, r_small/r_large inside exact_table::range (clamped outside); any gap; equal contact angles";
  using default_rupture = exact_rupture;  // below

  /// The table's range (outside it the inputs are clamped to its edge).
  struct range_t {
    double vstar_min, vstar_max;  ///< V / R^3, R = 2 r1 r2 / (r1 + r2) (spheres) or r1 (plate)
    double theta_max;             ///< rad; theta_min = 0
    double ratio_max;             ///< r_large / r_small (spheres), >= 1
  };
  static range_t range() noexcept {
    return {std::pow(10.0, exact_table_data::log10_vstar_min), std::pow(10.0, exact_table_data::log10_vstar_max),
            exact_table_data::theta_max, 1 / exact_table_data::ratio_min};
  }

  /// Attractive force magnitude of a bridge of volume V at the geometry's gap.
  template <class U>
  CAPILLARY_FN typename U::force force(const pair_geometry<U>& g, const fluid<U>& f,
                                       const typename U::volume& V) const noexcept {
    using T = typename U::scalar;
    const bool wall = g.wall;
    const T phi_R = exact_table_detail::per_lane<T>(
        [wall](double r1, double r2, double h, double v, double th, double gamma) {
          double R_h = 0;
          const double phi = exact_table_detail::force_hat(r1, r2, wall, h, v, th, &R_h);
          // V = 0: 0 even where gamma or R would make 0 * inf.
          return phi == 0 ? 0.0 : 2 * exact_table_detail::pi * R_h * gamma * phi;
        },
        T(si_value<U>(g.r1)), T(si_value<U>(g.r2)), T(si_value<U>(g.separation)), T(si_value<U>(V)),
        T(f.contact_angle_rad()), T(si_value<U>(f.surface_tension)));
    return U::template from_si<typename U::force>(phi_R);
  }

  /// True when V*, theta and the radius ratio are inside the table (scalar policies).
  template <class U>
  static bool in_range(const pair_geometry<U>& g, const fluid<U>& f, const typename U::volume& V) noexcept {
    return outside<U>(g, f, V) == parameter::none;
  }

  /// Throws capillary::invalid_argument naming the first parameter outside the table's range
  /// (scalar policies; validate() the inputs themselves first).
  template <class U>
  static void check(const pair_geometry<U>& g, const fluid<U>& f, const typename U::volume& V) {
    const range_t r = range();
    const auto interval = [](double lo, double hi) {
      std::ostringstream os;
      os.precision(6);
      os << "[" << lo << ", " << hi << "]";
      return os.str();
    };
    double value = 0;
    switch (outside<U>(g, f, V, &value)) {
      case parameter::none: return;
      case parameter::vstar:
        throw invalid_argument(g.wall ? "V/r1^3 (exact_table, plate)" : "V/R^3 (exact_table, R = 2 r1 r2/(r1 + r2))",
                               value, interval(r.vstar_min, r.vstar_max));
      case parameter::theta:
        throw invalid_argument("theta (exact_table)", value / constants<double>::deg,
                               interval(0, r.theta_max / constants<double>::deg), "deg");
      case parameter::ratio:
        throw invalid_argument("r_large/r_small (exact_table)", value, interval(1, r.ratio_max));
    }
  }

 private:
  enum class parameter { none, vstar, theta, ratio };
  template <class U>
  static parameter outside(const pair_geometry<U>& g, const fluid<U>& f, const typename U::volume& V,
                           double* value = nullptr) noexcept {
    const range_t r = range();
    const double r1 = double(si_value<U>(g.r1)), r2 = double(si_value<U>(g.r2)), v = double(si_value<U>(V));
    const double th = double(f.contact_angle_rad());
    const double R = g.wall ? r1 : 2 * r1 * r2 / (r1 + r2);
    const double vstar = v / (R * R * R);
    const double ratio = r1 > r2 ? r1 / r2 : r2 / r1;
    constexpr double tol = 1e-12;  // the edges themselves are inside (rounding of 10^x)
    parameter p = parameter::none;
    double x = 0;
    if (!(vstar >= r.vstar_min * (1 - tol) && vstar <= r.vstar_max * (1 + tol))) p = parameter::vstar, x = vstar;
    else if (!(th >= 0 && th <= r.theta_max * (1 + tol))) p = parameter::theta, x = th;
    else if (!g.wall && !(ratio <= r.ratio_max * (1 + tol))) p = parameter::ratio, x = ratio;
    if (value) *value = x;
    return p;
  }
};

/// Rupture distance of the exact bridge, from the table of laws::exact_table (same range and
/// clamping; outside the range h_r = b sinh(W_r) with W_r at the table's edge).
struct exact_rupture {
  static constexpr const char* name = "exact";
  static constexpr const char* citation_key = "capillary::meniscus (tabulated)";
  static constexpr const char* citation =
      "rupture distance of the exact axisymmetric Young-Laplace bridge (include/capillary/meniscus), "
      "tabulated in laws/exact_table_data.hpp";

  /// Gap beyond which a bridge of volume V no longer exists.
  template <class U>
  CAPILLARY_FN typename U::length distance(const pair_geometry<U>& g, const fluid<U>& f,
                                           const typename U::volume& V) const noexcept {
    using T = typename U::scalar;
    const bool wall = g.wall;
    const T d = exact_table_detail::per_lane<T>(
        [wall](double r1, double r2, double v, double th) { return exact_table_detail::rupture_si(r1, r2, wall, v, th); },
        T(si_value<U>(g.r1)), T(si_value<U>(g.r2)), T(si_value<U>(V)), T(f.contact_angle_rad()));
    return U::template from_si<typename U::length>(d);
  }
};

}  // namespace capillary::laws
