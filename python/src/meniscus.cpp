// SPDX-License-Identifier: MIT
/// \file
/// \brief capillary.meniscus(): the exact Young-Laplace bridge (capillary/meniscus/solver.hpp,
///        GSL) with the CLI's input checks (examples/cli/meniscus_input.hpp), for a float or
///        for every element of broadcast arrays.
#include "arguments.hpp"

#if defined(CAPILLARY_PY_MENISCUS)

#include "meniscus_input.hpp"

#include <capillary/meniscus/gsl.hpp>
#include <capillary/meniscus/solver.hpp>

#include <cmath>
#include <string>
#include <vector>

namespace capillary_py {

namespace {

namespace m = capillary::meniscus;

/// What meniscus() returns: numbers (float or array), status, and the profile.
struct meniscus_result {
  py::object force, force_contact_line, pressure, rupture_distance, neck_radius, half_filling_angle_1,
      half_filling_angle_2, contact_radius_1, contact_radius_2, volume, status, rupture_status, message, x, y;
};

enum : std::size_t { mc_r1, mc_r2, mc_gap, mc_volume, mc_gamma, mc_theta, mc_theta2 };

py::object profile_array(const m::bridge& b, bool axial) {
  if (b.state != m::status::success) return py::none();
  py::array_t<double> a(py::ssize_t(b.profile.size()));
  double* d = a.mutable_data();
  for (std::size_t i = 0; i < b.profile.size(); ++i) d[i] = axial ? b.profile[i].z : b.profile[i].r;
  return a;
}

meniscus_result solve_all(const py::object& r1, const py::object& r2, const py::object& gap, const py::object& volume,
                          const py::object& gamma, const py::object& theta, bool wall, const py::object& theta2,
                          bool rupture) {
  if (!wall && r2.is_none()) throw py::value_error("r2 is required unless wall=True (sphere 1 against a flat plate)");
  const arguments a({{"r1", r1}, {"r2", wall ? py::handle(r1) : py::handle(r2)}, {"gap", gap}, {"volume", volume},
                     {"gamma", gamma}, {"theta", theta}, {"theta2", theta2.is_none() ? py::handle(theta) : py::handle(theta2)}});
  const std::size_t n = a.size();
  std::vector<m::bridge_input> in(n);
  for (std::size_t i = 0; i < n; ++i) {
    m::bridge_input& b = in[i];
    b.r1 = a[mc_r1].at(i);
    b.wall = wall;
    b.r2 = wall ? b.r1 : a[mc_r2].at(i);
    b.gap = a[mc_gap].at(i);
    b.volume = a[mc_volume].at(i);
    b.surface_tension = a[mc_gamma].at(i);
    b.theta1 = a[mc_theta].at(i);
    b.theta2 = a[mc_theta2].at(i);
    capillary_cli::check_meniscus_input(b);
  }
  // The CLI's settings: the volume cross-check for one bridge, none for a batch (CSV mode).
  m::options opt;
  opt.cross_check = a.scalar() || a.shape().empty();
  m::young_laplace_solver solver(opt);
  std::vector<m::bridge> out(n);
  std::vector<double> rd(n, NAN);
  std::vector<m::status> rs(n, m::status::success);
  {
    // GSL reports errors as codes, not abort(), while this guard is alive (process-global:
    // the GIL is kept so that no other Python thread swaps the handler meanwhile).
    const m::gsl_handler_guard guard;
    for (std::size_t i = 0; i < n; ++i) {
      out[i] = m::solve(solver, in[i]);
      if (rupture) rd[i] = m::rupture_distance(solver, in[i], &rs[i]);
      if (PyErr_CheckSignals() != 0) throw py::error_already_set();
    }
  }
  const auto numbers = [&](auto get) -> py::object {
    arguments::output o = a.make_output();
    double* d = o.ptr();
    for (std::size_t i = 0; i < n; ++i) d[i] = get(i);
    if (a.scalar() || a.shape().empty()) return std::isfinite(d[0]) ? a.result(o) : py::none();
    return o.array;
  };
  const auto objects = [&](auto get) -> py::object {
    if (a.scalar() || a.shape().empty()) return get(0);
    py::list l;
    for (std::size_t i = 0; i < n; ++i) l.append(get(i));
    py::module_ np = py::module_::import("numpy");
    py::object arr = np.attr("empty")(py::int_(n), py::arg("dtype") = "object");
    for (std::size_t i = 0; i < n; ++i) arr[py::int_(i)] = l[i];
    return arr.attr("reshape")(py::cast(a.shape()));
  };
  meniscus_result r;
  r.force = numbers([&](std::size_t i) { return out[i].force; });
  r.force_contact_line = numbers([&](std::size_t i) { return out[i].force_contact_line; });
  r.pressure = numbers([&](std::size_t i) { return out[i].pressure; });
  r.rupture_distance = numbers([&](std::size_t i) { return rd[i]; });
  r.neck_radius = numbers([&](std::size_t i) { return out[i].neck_radius; });
  r.half_filling_angle_1 = numbers([&](std::size_t i) { return out[i].half_filling_angle1; });
  r.half_filling_angle_2 = numbers([&](std::size_t i) { return out[i].half_filling_angle2; });
  r.contact_radius_1 = numbers([&](std::size_t i) { return out[i].contact_radius1; });
  r.contact_radius_2 = numbers([&](std::size_t i) { return out[i].contact_radius2; });
  r.volume = numbers([&](std::size_t i) { return out[i].volume; });
  r.status = objects([&](std::size_t i) -> py::object { return py::str(m::to_string(out[i].state)); });
  r.rupture_status = objects([&](std::size_t i) -> py::object {
    return py::str(rupture ? m::to_string(rs[i]) : "not computed");
  });
  r.message = objects([&](std::size_t i) -> py::object { return py::str(out[i].message); });
  r.x = objects([&](std::size_t i) { return profile_array(out[i], true); });
  r.y = objects([&](std::size_t i) { return profile_array(out[i], false); });
  return r;
}

}  // namespace

void bind_meniscus(py::module_& mod) {
  using namespace pybind11::literals;
  py::class_<meniscus_result> c(mod, "Meniscus",
                                "Result of meniscus(): SI numbers (None, or NaN in arrays, unless status is "
                                "'success'), the status and the meridian profile.");
  const auto field = [&](const char* name, py::object meniscus_result::*p, const char* doc) {
    c.def_readonly(name, p, doc);
  };
  field("force", &meniscus_result::force, "attractive axial force at the neck [N]");
  field("force_contact_line", &meniscus_result::force_contact_line,
        "the same force evaluated at the contact line on sphere 1 [N]");
  field("pressure", &meniscus_result::pressure, "Laplace pressure p_in - p_out [Pa] (negative: suction)");
  field("rupture_distance", &meniscus_result::rupture_distance,
        "largest gap at which a stable bridge of this volume exists [m]");
  field("neck_radius", &meniscus_result::neck_radius, "neck radius [m]");
  field("half_filling_angle_1", &meniscus_result::half_filling_angle_1, "half-filling angle on sphere 1 [rad]");
  field("half_filling_angle_2", &meniscus_result::half_filling_angle_2,
        "half-filling angle on sphere 2 [rad] (0 for a plate)");
  field("contact_radius_1", &meniscus_result::contact_radius_1, "contact-line radius on sphere 1 [m]");
  field("contact_radius_2", &meniscus_result::contact_radius_2, "contact-line radius on sphere 2 / the plate [m]");
  field("volume", &meniscus_result::volume, "volume of the computed profile [m^3]");
  field("status", &meniscus_result::status, "'success', 'no_solution', 'no_convergence' or 'invalid_input'");
  field("rupture_status", &meniscus_result::rupture_status, "status of the rupture-distance search");
  field("message", &meniscus_result::message, "the solver's message ('' on success)");
  field("x", &meniscus_result::x,
        "profile: axial coordinate z of the meridian [m] (z = 0 at the top of sphere 1, sphere 2 or the plate "
        "at z = gap), from the contact line on sphere 1 to the one on sphere 2; None unless success");
  field("y", &meniscus_result::y, "profile: radius r of the meridian [m] at each x; None unless success");
  c.def("__repr__", [](const meniscus_result& r) {
    return "Meniscus(status=" + py::repr(r.status).cast<std::string>() + ", force=" +
           py::repr(r.force).cast<std::string>() + ", rupture_distance=" + py::repr(r.rupture_distance).cast<std::string>() +
           ")";
  });
  mod.def("meniscus", &solve_all,
          "meniscus(r1, r2, gap, volume, gamma, theta, *, wall=False, theta2=None, rupture=True) -> Meniscus\n\n"
          "The exact axisymmetric Young-Laplace pendular bridge (gravity neglected, stable branch), as\n"
          "`capillary meniscus`; see docs/meniscus.md.\n\n"
          "r1       radius of sphere 1 [m], > 0\n"
          "r2       radius of sphere 2 [m], > 0; ignored (may be None) when wall=True\n"
          "gap      surface-to-surface gap h [m], >= 0\n"
          "volume   liquid volume V [m^3], > 0\n"
          "gamma    surface tension [N/m], > 0\n"
          "theta    contact angle on sphere 1 [rad], [0, pi/2)\n"
          "wall     sphere 1 against a flat plate instead of sphere 2\n"
          "theta2   contact angle on sphere 2 / the plate [rad] (default: theta)\n"
          "rupture  also compute the rupture distance (it costs many solves)\n\n"
          "Arrays broadcast like NumPy: the numbers are then arrays (NaN where status is not\n"
          "'success'), status an object array of str, x and y object arrays of profiles.",
          "r1"_a, "r2"_a, "gap"_a, "volume"_a, "gamma"_a, "theta"_a, py::kw_only(), "wall"_a = false,
          "theta2"_a = py::none(), "rupture"_a = true);
}

}  // namespace capillary_py

#else

namespace capillary_py {
void bind_meniscus(py::module_&) {}
}  // namespace capillary_py

#endif
