// SPDX-License-Identifier: MIT
/// \file
/// \brief capillary.laws(), capillary.force(), capillary.rupture_distance(): the CLI's law
///        table (examples/cli/law_table.hpp) evaluated over broadcast NumPy arrays, four
///        pairs per kernel call with the Eigen batch policy (capillary/simd/eigen.hpp) when
///        it is available.
#include "arguments.hpp"

#include "law_table.hpp"

#include <capillary/bound_law.hpp>
#include <capillary/constants.hpp>
#include <capillary/laws.hpp>
#if defined(CAPILLARY_PY_SIMD)
#  include <capillary/simd/eigen.hpp>
#endif

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <string>

namespace capillary_py {

namespace {

namespace cli = capillary_cli;

// Column order of a force evaluation.
enum : std::size_t { fc_r1, fc_r2, fc_gap, fc_volume, fc_gamma, fc_theta, n_force_columns };

/// Calls f(Tag{}) for the entry of the type list whose name is `name` (known to exist).
template <class List, class F>
void with_type(List list, const std::string& name, F&& f) {
  capillary::for_each_type(list, [&](auto tag) {
    if (name == decltype(tag)::name) f(tag);
  });
}

/// The valid range of each force input, as `capillary force` checks them (the library's
/// validate(): finite, r > 0, gamma >= 0, V >= 0, 0 <= theta < pi/2; and the CLI's gap >= 0).
struct input_range {
  double lo;
  bool open_lo;  ///< lo < x (else lo <= x)
  double hi;     ///< x < hi (infinity: no bound beyond finiteness)
  bool holds(double x) const { return std::isfinite(x) && (open_lo ? x > lo : x >= lo) && x < hi; }
};
constexpr double inf = std::numeric_limits<double>::infinity();
constexpr input_range ranges[n_force_columns] = {
    {0, true, inf}, {0, true, inf}, {0, false, inf}, {0, false, inf}, {0, false, inf},
    {0, false, capillary::constants<double>::pi / 2}};

/// The library's checks, pair by pair, so that bad input gets its own message (throws).
void validate_each(const std::vector<column>& c, bool wall, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i) {
    const double r1 = c[fc_r1].at(i), gap = c[fc_gap].at(i);
    const cli::geometry g = wall ? cli::geometry::sphere_wall(r1, gap) : cli::geometry::spheres(r1, c[fc_r2].at(i), gap);
    cli::validate_force_inputs(g, cli::fluid{c[fc_gamma].at(i), c[fc_theta].at(i)}, c[fc_volume].at(i));
  }
}

/// out[i] = k(geometry, fluid, volume) of pair i, for a law's force or a criterion's distance,
/// after checking every input (bad input: validate_each()'s exception, nothing returned).
///
/// With the Eigen batch policy, four pairs per kernel call, and the check folded into the same
/// pass (the data is read once): the least value of the inputs (grouped by lower bound), the
/// largest theta, and the sum of the inputs, finite only if each is. Only when that quick check
/// fails does validate_each() look for the culprit.
///
/// Four lanes, not the eight of the C++ benchmark's kernel: in the portable (SSE2) build a
/// value of batch<8> takes four registers, and the kernel's values with the check's running
/// accumulators spill to the stack; with four lanes they fit (callgrind, docs/performance.md
/// "Python module"). Every operation is lane by lane, so the results are the same bits.
#if defined(CAPILLARY_PY_SIMD)
constexpr std::size_t lanes = 4;
using batch = capillary::batch<int(lanes)>;

/// What the quick input check gathers while the kernel runs, in as few registers as the ranges
/// allow (every lower bound is 0; fewer accumulators, fewer spills in the kernel's loop): the
/// least radius (must be > 0), the least of the other inputs (must be >= 0), the largest theta,
/// and the sum of the inputs, which is finite only if every input is (or, with every input
/// finite, the sum overflows: then validate_each() finds nothing wrong and the result stands).
struct input_summary {
  using acc = Eigen::Array2d;  ///< two lanes: one SSE register, whatever the batch width
  acc least_radius = acc::Constant(inf);
  acc least_other = acc::Constant(inf);
  acc largest_theta = acc::Constant(-inf);
  acc sum = acc::Zero();
  /// Whether every input gathered lies in its range (ranges[]).
  bool holds() const {
    return ((sum - sum) == 0.0).all() && least_radius.minCoeff() > 0 && least_other.minCoeff() >= 0 &&
           largest_theta.maxCoeff() < ranges[fc_theta].hi;
  }
};
static_assert(ranges[fc_r1].lo == 0 && ranges[fc_r1].open_lo && ranges[fc_r2].lo == 0 && ranges[fc_r2].open_lo &&
                  ranges[fc_gap].lo == 0 && !ranges[fc_gap].open_lo && ranges[fc_volume].lo == 0 &&
                  !ranges[fc_volume].open_lo && ranges[fc_gamma].lo == 0 && !ranges[fc_gamma].open_lo &&
                  ranges[fc_theta].lo == 0 && !ranges[fc_theta].open_lo,
              "input_summary groups the columns by these lower bounds");

/// A batch's least, largest and sum, folded to two lanes.
inline input_summary::acc fold_min(const batch& b) { return b.segment<2>(0).min(b.segment<2>(2)); }
inline input_summary::acc fold_max(const batch& b) { return b.segment<2>(0).max(b.segment<2>(2)); }
inline input_summary::acc fold_sum(const batch& b) { return b.segment<2>(0) + b.segment<2>(2); }
static_assert(lanes == 4, "fold_min/fold_max/fold_sum take four lanes");

/// Adds the per-pair columns r1, r2, gap, V of one batch to the summary.
inline void gather(input_summary& s, const batch* in) {
  s.least_radius = s.least_radius.min(fold_min(in[fc_r1].min(in[fc_r2])));
  s.least_other = s.least_other.min(fold_min(in[fc_gap].min(in[fc_volume])));
  s.sum += fold_sum((in[fc_r1] + in[fc_r2]) + (in[fc_gap] + in[fc_volume]));
}

/// out[i] for the batches i = 0, 4, ..., < n (n a multiple of 4). Column col is read at
/// p[col] + i * step[col] (step 0: a constant, four copies). One loop with every call inlined
/// ([[gnu::flatten]]): in this translation unit of many laws GCC otherwise leaves the law's
/// helpers out of line, which cost about half of the kernel's time (docs/performance.md).
template <bool Wall, class Kernel>
[[gnu::flatten]] void batches(const Kernel& k, const double* const* p, const std::size_t* step,
                              std::size_t n, double* out, input_summary& s) {
  using U = capillary::raw<batch>;
  for (std::size_t i = 0; i < n; i += lanes) {
    batch in[n_force_columns];
    for (std::size_t col = 0; col < n_force_columns; ++col) in[col] = Eigen::Map<const batch>(p[col] + i * step[col]);
    gather(s, in);
    s.least_other = s.least_other.min(fold_min(in[fc_gamma].min(in[fc_theta])));
    s.sum += fold_sum(in[fc_gamma] + in[fc_theta]);
    s.largest_theta = s.largest_theta.max(fold_max(in[fc_theta]));
    const auto g = Wall ? capillary::pair_geometry<U>::sphere_wall(in[fc_r1], in[fc_gap])
                        : capillary::pair_geometry<U>::spheres(in[fc_r1], in[fc_r2], in[fc_gap]);
    Eigen::Map<batch>(out + i) =
        k.template operator()<U>(g, capillary::fluid<U>{in[fc_gamma], in[fc_theta]}, in[fc_volume]);
  }
}

/// batches() when gamma and theta are one value for every pair: the kernel bound to that fluid
/// (`bound`: the law's fluid factor, gamma cos(theta), evaluated once, as capillary::bound_law
/// does for a DEM) and only the four per-pair columns read and checked (the constants were
/// checked once, before).
template <bool Wall, class Bound>
[[gnu::flatten]] void batches_one_fluid(const Bound& bound, const double* const* p, const std::size_t* step,
                                        std::size_t n, double* out, input_summary& s) {
  using U = capillary::raw<batch>;
  const double* at[fc_gamma];  // advanced by pointer increments (not i * step: a multiply per column)
  std::size_t stride[fc_gamma];
  for (std::size_t col = 0; col < fc_gamma; ++col) {
    at[col] = p[col];
    stride[col] = lanes * step[col];
  }
  for (std::size_t i = 0; i < n; i += lanes) {
    batch in[fc_gamma];
    for (std::size_t col = 0; col < fc_gamma; ++col) {
      in[col] = Eigen::Map<const batch>(at[col]);
      at[col] += stride[col];
    }
    gather(s, in);
    const auto g = Wall ? capillary::pair_geometry<U>::sphere_wall(in[fc_r1], in[fc_gap])
                        : capillary::pair_geometry<U>::spheres(in[fc_r1], in[fc_r2], in[fc_gap]);
    Eigen::Map<batch>(out + i) = bound(g, in[fc_volume]);
  }
}
#endif

/// out[i] = k(geometry, fluid, volume) of pair i, for a law's force or a criterion's distance,
/// after checking every input (bad input: validate_each()'s exception, nothing returned).
///
/// With the Eigen batch policy, four pairs per kernel call, and the check folded into the same
/// pass (the data is read once, input_summary); only when that quick check fails does
/// validate_each() look for the culprit, for its message.
template <class Kernel>
void evaluate(const Kernel& k, const std::vector<column>& c, bool wall, std::size_t n, double* out) {
  for (std::size_t col = 0; col < n_force_columns; ++col)
    if (!c[col].p && !(wall && col == fc_r2) && !ranges[col].holds(c[col].c)) validate_each(c, wall, n);
  if (n == 0) return;
#if defined(CAPILLARY_PY_SIMD)
  // Constants as four copies; the ignored r2 of a wall as r1 (which is checked).
  double constant[n_force_columns][lanes];
  const double* p[n_force_columns];
  std::size_t step[n_force_columns];
  for (std::size_t col = 0; col < n_force_columns; ++col) {
    const column& from = wall && col == fc_r2 ? c[fc_r1] : c[col];
    std::fill(constant[col], constant[col] + lanes, from.c);
    p[col] = from.p ? from.p : constant[col];
    step[col] = from.p ? 1 : 0;
  }
  input_summary s;
  using U = capillary::raw<batch>;
  const bool one_fluid = !c[fc_gamma].p && !c[fc_theta].p;
  const auto bound = k.template bind<U>(
      capillary::fluid<U>{batch::Constant(c[fc_gamma].c), batch::Constant(c[fc_theta].c)});
  const auto run = [&](std::size_t count, double* to) {
    if (one_fluid && wall) batches_one_fluid<true>(bound, p, step, count, to, s);
    else if (one_fluid) batches_one_fluid<false>(bound, p, step, count, to, s);
    else if (wall) batches<true>(k, p, step, count, to, s);
    else batches<false>(k, p, step, count, to, s);
  };
  run(n - n % lanes, out);
  if (const std::size_t full = n - n % lanes; full < n) {  // the tail: one batch padded with the last pair
    double tail[n_force_columns][lanes], r[lanes];
    for (std::size_t col = 0; col < n_force_columns; ++col) {
      for (std::size_t j = 0; j < lanes; ++j) tail[col][j] = p[col][std::min(full + j, n - 1) * step[col]];
      p[col] = tail[col];
      step[col] = 0;  // one batch: the offset is 0 anyway
    }
    run(lanes, r);
    std::copy(r, r + (n - full), out + full);
  }
  if (!s.holds()) validate_each(c, wall, n);
#else
  validate_each(c, wall, n);
  using U = capillary::raw<double>;
  for (std::size_t i = 0; i < n; ++i) {
    const double r1 = c[fc_r1].at(i), gap = c[fc_gap].at(i);
    const auto g = wall ? cli::geometry::sphere_wall(r1, gap) : cli::geometry::spheres(r1, c[fc_r2].at(i), gap);
    out[i] = k.template operator()<U>(g, capillary::fluid<U>{c[fc_gamma].at(i), c[fc_theta].at(i)}, c[fc_volume].at(i));
  }
#endif
}

template <class L>
struct force_kernel {
  L law;
  template <class U>
  auto operator()(const capillary::pair_geometry<U>& g, const capillary::fluid<U>& f,
                  const typename U::volume& V) const {
    return law.template force<U>(g, f, V);
  }
  /// The force of every pair in fluid f: (g, V) -> law.force(g, f, V), with f's part evaluated
  /// once (capillary::bind).
  template <class U>
  auto bind(const capillary::fluid<U>& f) const {
    return [b = capillary::bind(law, f)](const capillary::pair_geometry<U>& g, const typename U::volume& V) {
      return b.force(g, V);
    };
  }
};

template <class C>
struct distance_kernel {
  C crit;
  template <class U>
  auto operator()(const capillary::pair_geometry<U>& g, const capillary::fluid<U>& f,
                  const typename U::volume& V) const {
    return crit.template distance<U>(g, f, V);
  }
  /// The rupture distance of every pair in fluid f: (g, V) -> crit.distance(g, f, V).
  template <class U>
  auto bind(const capillary::fluid<U>& f) const {
    return [crit = crit, f](const capillary::pair_geometry<U>& g, const typename U::volume& V) {
      return crit.template distance<U>(g, f, V);
    };
  }
};

/// r2 is ignored for wall = True (None accepted); required otherwise.
py::handle r2_or_ignored(const py::object& r2, bool wall, const py::object& r1) {
  if (wall) return r1;
  if (r2.is_none()) throw py::value_error("r2 is required unless wall=True (sphere 1 against a flat wall)");
  return r2;
}

py::object laws() {
  py::list out;
  for (const cli::law_entry& l : cli::law_table())
    out.append(to_python(cli::json{{"name", l.name},
                                   {"citation_key", l.citation_key},
                                   {"citation", l.citation},
                                   {"validity", l.validity},
                                   {"default_rupture", l.default_rupture},
                                   {"parameters", l.default_parameters}}));
  return out;
}

py::object rupture_criteria() {
  py::list out;
  for (const cli::rupture_entry& r : cli::rupture_table())
    out.append(to_python(cli::json{{"name", r.name}, {"citation_key", r.citation_key}, {"citation", r.citation}}));
  return out;
}

py::object force(const std::string& law, const py::object& r1, const py::object& r2, const py::object& gap,
                 const py::object& volume, const py::object& gamma, const py::object& theta, bool wall,
                 const py::object& lambda, const py::object& wall_reading) {
  const cli::law_entry& entry = cli::find_law(law);
  cli::law_options lo;
  if (!lambda.is_none()) {
    if (entry.default_parameters.contains("lambda")) lo.lambda = py::cast<double>(lambda);
    else warn("law '" + entry.name + "' has no parameter lambda; lambda_ ignored");
  }
  if (!wall_reading.is_none()) {
    const cli::law_options parsed{std::nullopt, cli::wall_reading_from(py::cast<std::string>(wall_reading))};
    if (entry.default_parameters.contains("wall")) lo.wall = parsed.wall;
    else warn("law '" + entry.name + "' has no wall reading; wall_reading ignored");
  }
  const arguments a({{"r1", r1}, {"r2", r2_or_ignored(r2, wall, r1)}, {"gap", gap}, {"volume", volume},
                     {"gamma", gamma}, {"theta", theta}});
  arguments::output o = a.make_output();
  double* out = o.ptr();
  with_type(capillary::all_laws{}, entry.name, [&](auto tag) {
    using L = decltype(tag);
    const force_kernel<L> k{cli::detail::make_law<L>(lo)};
    py::gil_scoped_release unlocked;
    evaluate(k, a.columns(), wall, a.size(), out);
  });
  return a.result(o);
}

py::object rupture_distance(const std::string& criterion, const py::object& r1, const py::object& r2,
                            const py::object& volume, const py::object& theta, bool wall) {
  const cli::rupture_entry& entry = cli::find_rupture(criterion);
  // No criterion depends on gamma or on the gap: both enter as 0.
  const py::float_ zero(0.0);
  const arguments a({{"r1", r1}, {"r2", r2_or_ignored(r2, wall, r1)}, {"gap", zero}, {"volume", volume},
                     {"gamma", zero}, {"theta", theta}});
  arguments::output o = a.make_output();
  double* out = o.ptr();
  with_type(capillary::all_rupture_criteria{}, entry.name, [&](auto tag) {
    using C = decltype(tag);
    const distance_kernel<C> k{C{}};
    py::gil_scoped_release unlocked;
    evaluate(k, a.columns(), wall, a.size(), out);
  });
  return a.result(o);
}

std::string names(bool laws_not_criteria) {
  std::string s;
  if (laws_not_criteria)
    for (const cli::law_entry& l : cli::law_table()) s += (s.empty() ? "" : ", ") + l.name;
  else
    for (const cli::rupture_entry& r : cli::rupture_table()) s += (s.empty() ? "" : ", ") + r.name;
  return s;
}

}  // namespace

void bind_laws(py::module_& m) {
  using namespace pybind11::literals;
  m.def("laws", &laws,
        "laws() -> list of dict\n\n"
        "Every force law, as `capillary laws` lists them: name, citation_key, citation,\n"
        "validity, default_rupture (the law's rupture criterion) and parameters (the law's\n"
        "default parameter values, e.g. lambda).");
  m.def("rupture_criteria", &rupture_criteria,
        "rupture_criteria() -> list of dict\n\n"
        "Every rupture criterion (name, citation_key, citation), as `capillary laws` lists them.");
  const std::string force_doc =
      "force(law, r1, r2, gap, volume, gamma, theta, *, wall=False, lambda_=None, wall_reading=None)\n\n"
      "Capillary force [N] of a liquid bridge with the named law (the attractive force as if\n"
      "the bridge exists; compare gap with rupture_distance() for whether it does).\n\n"
      "law           force law: " + names(true) + " (see laws())\n"
      "r1            radius of sphere 1 [m], > 0\n"
      "r2            radius of sphere 2 [m], > 0; ignored (may be None) when wall=True\n"
      "gap           surface-to-surface gap h [m], >= 0\n"
      "volume        liquid-bridge volume V [m^3], >= 0\n"
      "gamma         surface tension [N/m], >= 0 (water: 0.072)\n"
      "theta         contact angle [rad], [0, pi/2)\n"
      "wall          sphere 1 against a flat wall instead of sphere 2\n"
      "lambda_       minimum-gap coefficient of Eq. 4 (laws with a lambda; default: the law's)\n"
      "wall_reading  particle-wall reading of Eq. 3, 'harmonic' or 'printed' (laws with one)\n\n"
      "Every dimensional argument is a float or an array; arrays broadcast like NumPy and the\n"
      "result is a numpy.ndarray of the broadcast shape (a float when every argument is a float).\n"
      "Bad input raises ValueError naming the parameter, its value and the valid range.\n"
      "Example: force('toroidal', 1e-3, 1e-3, 10e-6, 5e-12, 0.072, np.radians(20))";
  m.def("force", &force, force_doc.c_str(), "law"_a, "r1"_a, "r2"_a, "gap"_a, "volume"_a, "gamma"_a, "theta"_a,
        py::kw_only(), "wall"_a = false, "lambda_"_a = py::none(), "wall_reading"_a = py::none());
  const std::string rupture_doc =
      "rupture_distance(criterion, r1, r2, volume, theta, *, wall=False)\n\n"
      "Rupture distance [m] of a liquid bridge: the bridge exists while gap <= this.\n\n"
      "criterion  rupture criterion: " + names(false) + "\n"
      "           (each law's default is laws()[i]['default_rupture'])\n"
      "r1         radius of sphere 1 [m], > 0\n"
      "r2         radius of sphere 2 [m], > 0; ignored (may be None) when wall=True\n"
      "volume     liquid-bridge volume V [m^3], >= 0\n"
      "theta      contact angle [rad], [0, pi/2)\n"
      "wall       sphere 1 against a flat wall instead of sphere 2\n\n"
      "Arrays broadcast like NumPy (see force()).";
  m.def("rupture_distance", &rupture_distance, rupture_doc.c_str(), "criterion"_a, "r1"_a, "r2"_a, "volume"_a,
        "theta"_a, py::kw_only(), "wall"_a = false);
}

}  // namespace capillary_py
