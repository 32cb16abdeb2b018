// SPDX-License-Identifier: MIT
/// \file
/// \brief capillary.laws(), capillary.force(), capillary.rupture_distance(): the CLI's law
///        table (examples/cli/law_table.hpp) evaluated over broadcast NumPy arrays, eight
///        pairs per kernel call with the Eigen batch policy (capillary/simd/eigen.hpp) when
///        it is available.
#include "arguments.hpp"

#include "law_table.hpp"

#include <capillary/constants.hpp>
#include <capillary/laws.hpp>
#if defined(CAPILLARY_PY_SIMD)
#  include <capillary/simd/eigen.hpp>
#endif

#include <algorithm>
#include <limits>
#include <optional>
#include <string>

namespace capillary_py {

namespace {

namespace cli = capillary_cli;

// Column order of a force evaluation.
enum : std::size_t { c_r1, c_r2, c_gap, c_volume, c_gamma, c_theta, n_force_columns };

/// Calls f(Tag{}) for the entry of the type list whose name is `name` (known to exist).
template <class List, class F>
void with_type(List list, const std::string& name, F&& f) {
  capillary::for_each_type(list, [&](auto tag) {
    if (name == decltype(tag)::name) f(tag);
  });
}

/// lo <= x (closed) or lo < x, and x < hi, for every value of a column; NaN fails. One
/// branch-free pass (vectorised), so that valid arrays cost little to check.
bool all_within(const column& c, std::size_t n, double lo, bool closed_lo, double hi) {
  const auto ok = [&](double x) { return (closed_lo ? x >= lo : x > lo) && x < hi; };
  if (!c.p) return ok(c.c);
  bool all = true;
  for (std::size_t i = 0; i < n; ++i) all &= ok(c.p[i]);
  return all;
}

/// Validates every pair as `capillary force` does (the library's validate() and gap >= 0).
/// A quick pass with the same ranges first; the library's checks, element by element, only
/// when it fails, so that the error is the library's own message.
void validate_all(const std::vector<column>& c, bool wall, std::size_t n) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  const bool quick_ok = all_within(c[c_r1], n, 0, false, inf) && (wall || all_within(c[c_r2], n, 0, false, inf)) &&
                        all_within(c[c_gap], n, 0, true, inf) && all_within(c[c_volume], n, 0, true, inf) &&
                        all_within(c[c_gamma], n, 0, true, inf) &&
                        all_within(c[c_theta], n, 0, true, capillary::constants<double>::pi / 2);
  if (quick_ok) return;
  for (std::size_t i = 0; i < n; ++i) {
    const double r1 = c[c_r1].at(i), gap = c[c_gap].at(i);
    const cli::geometry g = wall ? cli::geometry::sphere_wall(r1, gap) : cli::geometry::spheres(r1, c[c_r2].at(i), gap);
    cli::validate_force_inputs(g, cli::fluid{c[c_gamma].at(i), c[c_theta].at(i)}, c[c_volume].at(i));
  }
}

/// out[i] = k(geometry, fluid, volume) of pair i, for a law's force or a criterion's distance.
template <class Kernel>
void evaluate(const Kernel& k, const std::vector<column>& c, bool wall, std::size_t n, double* out) {
#if defined(CAPILLARY_PY_SIMD)
  constexpr std::size_t lanes = 8;
  using B = capillary::batch<int(lanes)>;
  using U = capillary::raw<B>;
  const auto load = [](const column& col, std::size_t i) -> B {
    return col.p ? B(Eigen::Map<const B>(col.p + i)) : B(B::Constant(col.c));
  };
  const auto one = [&](const B& r1, const B& r2, const B& gap, const B& V, const B& gamma, const B& theta) -> B {
    const auto g = wall ? capillary::pair_geometry<U>::sphere_wall(r1, gap)
                        : capillary::pair_geometry<U>::spheres(r1, r2, gap);
    return k.template operator()<U>(g, capillary::fluid<U>{gamma, theta}, V);
  };
  std::size_t i = 0;
  for (; i + lanes <= n; i += lanes)
    Eigen::Map<B>(out + i) = one(load(c[c_r1], i), load(c[c_r2], i), load(c[c_gap], i), load(c[c_volume], i),
                                 load(c[c_gamma], i), load(c[c_theta], i));
  if (i < n) {  // the tail: one batch padded with the last pair
    B in[n_force_columns];
    for (std::size_t col = 0; col < n_force_columns; ++col)
      for (std::size_t j = 0; j < lanes; ++j) in[col][Eigen::Index(j)] = c[col].at(std::min(i + j, n - 1));
    const B r = one(in[c_r1], in[c_r2], in[c_gap], in[c_volume], in[c_gamma], in[c_theta]);
    for (std::size_t j = 0; i + j < n; ++j) out[i + j] = r[Eigen::Index(j)];
  }
#else
  using U = capillary::raw<double>;
  for (std::size_t i = 0; i < n; ++i) {
    const double r1 = c[c_r1].at(i), gap = c[c_gap].at(i);
    const auto g = wall ? cli::geometry::sphere_wall(r1, gap) : cli::geometry::spheres(r1, c[c_r2].at(i), gap);
    out[i] = k.template operator()<U>(g, capillary::fluid<U>{c[c_gamma].at(i), c[c_theta].at(i)}, c[c_volume].at(i));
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
};

template <class C>
struct distance_kernel {
  C crit;
  template <class U>
  auto operator()(const capillary::pair_geometry<U>& g, const capillary::fluid<U>& f,
                  const typename U::volume& V) const {
    return crit.template distance<U>(g, f, V);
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
    validate_all(a.columns(), wall, a.size());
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
    validate_all(a.columns(), wall, a.size());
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
