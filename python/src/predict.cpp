// SPDX-License-Identifier: MIT
/// \file
/// \brief capillary.predict(): `capillary predict` (examples/cli/predict.hpp) for every
///        element of the broadcast arguments; the same keys as the CLI's JSON object, each
///        number an array of the broadcast shape (or a float).
#include "arguments.hpp"

#include "predict.hpp"

#include <string>
#include <vector>

namespace capillary_py {

namespace {

namespace cli = capillary_cli;

enum : std::size_t { pc_w, pc_gamma, pc_theta, pc_r_min, pc_rho_s, pc_rho_w, pc_g, pc_lambda, pc_n_avg };

/// The numbers and bools of a JSON value, depth first.
void flatten(const cli::json& j, std::vector<double>& out) {
  if (j.is_number()) out.push_back(j.get<double>());
  else if (j.is_boolean()) out.push_back(j.get<bool>() ? 1.0 : 0.0);
  else if (j.is_structured())
    for (const auto& x : j) flatten(x, out);
}

/// `first` with its k-th number/bool replaced by the array of leaves[k] (depth first).
py::object rebuild(const cli::json& first, const std::vector<std::vector<double>>& leaves, std::size_t& k,
                   const std::vector<py::ssize_t>& shape) {
  if (first.is_number()) {
    py::array_t<double> a(shape);
    std::copy(leaves[k].begin(), leaves[k].end(), a.mutable_data());
    ++k;
    return a;
  }
  if (first.is_boolean()) {
    py::array_t<bool> a(shape);
    bool* d = a.mutable_data();
    for (std::size_t i = 0; i < leaves[k].size(); ++i) d[i] = leaves[k][i] != 0;
    ++k;
    return a;
  }
  if (first.is_object()) {
    py::dict d;
    for (auto it = first.begin(); it != first.end(); ++it) d[py::str(it.key())] = rebuild(it.value(), leaves, k, shape);
    return d;
  }
  return to_python(first);
}

py::object predict(const py::object& w, const py::object& gamma, const py::object& theta, const py::object& r_min,
                   const py::object& rho_s, const py::object& rho_w, const py::object& g, const py::object& lambda,
                   const py::object& n_avg, std::string bond_convention, const py::object& convention) {
  if (!convention.is_none()) {  // the keyword's old name (the CLI's --convention), still accepted
    warn_deprecated("predict(convention=...) is deprecated; use bond_convention=...");
    bond_convention = py::cast<std::string>(convention);
  }
  const arguments a({{"w", w}, {"gamma", gamma}, {"theta", theta}, {"r_min", r_min}, {"rho_s", rho_s},
                     {"rho_w", rho_w}, {"g", g}, {"lambda", lambda}, {"n_avg", n_avg}});
  const auto inputs = [&](std::size_t i) {
    cli::predict_inputs in;
    in.w = a[pc_w].at(i);
    in.gamma = a[pc_gamma].at(i);
    in.theta = a[pc_theta].at(i);
    in.r_min = a[pc_r_min].at(i);
    in.rho_s = a[pc_rho_s].at(i);
    in.rho_w = a[pc_rho_w].at(i);
    in.g = a[pc_g].at(i);
    in.lambda = a[pc_lambda].at(i);
    in.n_avg = a[pc_n_avg].at(i);
    in.bond_convention = bond_convention;
    return in;
  };
  std::string first_warning;
  std::size_t n_warnings = 0;
  cli::json first;
  std::vector<std::vector<double>> leaves;
  {
    py::gil_scoped_release unlocked;
    std::vector<double> flat;
    for (std::size_t i = 0; i < a.size(); ++i) {
      const cli::predict_inputs in = inputs(i);
      const cli::prediction p = cli::predict(in);
      const std::string warning = cli::range_warning(in, p);
      if (!warning.empty() && n_warnings++ == 0) first_warning = warning;
      cli::json j = cli::to_json(in, p);
      cli::require_finite(j);
      if (a.scalar() || a.shape().empty()) {
        first = std::move(j);
        break;
      }
      flat.clear();
      flatten(j, flat);
      if (i == 0) {
        first = std::move(j);
        leaves.assign(flat.size(), std::vector<double>(a.size()));
      }
      for (std::size_t k = 0; k < flat.size(); ++k) leaves[k][i] = flat[k];
    }
  }
  if (n_warnings == 1) warn(first_warning);
  if (n_warnings > 1) warn(first_warning + " (and " + std::to_string(n_warnings - 1) + " more of " +
                           std::to_string(a.size()) + " values)");
  if (a.scalar() || a.shape().empty()) return to_python(first);
  if (a.size() == 0) {  // an empty broadcast shape: the keys of one prediction, empty arrays
    first = cli::to_json(cli::predict_inputs{}, cli::predict(cli::predict_inputs{}));
    std::vector<double> flat;
    flatten(first, flat);
    leaves.assign(flat.size(), {});
  }
  std::size_t k = 0;
  return rebuild(first, leaves, k, a.shape());
}

}  // namespace

void bind_predict(py::module_& m) {
  using namespace pybind11::literals;
  m.def("predict", &predict,
        "predict(w, *, gamma=0.072, theta=0.0, r_min=1e-3, rho_s=2500, rho_w=1000, g=9.81,\n"
        "        lambda_=0.1, n_avg=6, bond_convention='printed') -> dict\n\n"
        "Bond number (paper Eqs. 8-12) and repose angle (Eq. 13) from the water content, as\n"
        "`capillary predict`: Bo = F_max / W with F_max the toroidal force (Eq. 9) of a bridge of\n"
        "the Eq. 11 volume at h = lambda R_min and W the weight of the smallest particle.\n\n"
        "w           water content m_w/m_s, [0, 1] (0.01 = 1 %)\n"
        "gamma       surface tension [N/m]\n"
        "theta       contact angle [rad], [0, pi/2)\n"
        "r_min       radius of the smallest particle R_min [m]\n"
        "rho_s       solid density [kg/m^3]\n"
        "rho_w       liquid density [kg/m^3]\n"
        "g           gravitational acceleration [m/s^2]\n"
        "lambda_     minimum-gap coefficient (Eqs. 4, 9)\n"
        "n_avg       average bridges per particle N_avg (Eq. 11)\n"
        "bond_convention  'printed' (Eq. 12 as printed, with an extra pi in X; the Eq. 13 fit\n"
        "            used it) or 'consistent' (Eq. 11 substituted into Eq. 10); `convention=`\n"
        "            is its deprecated old name (DeprecationWarning)\n\n"
        "Returns the keys of `capillary predict`'s JSON but version: Bo, alpha_deg [deg], bond_convention,\n"
        "bridge_volume_m3, f_max_N, weight_N, X, eq11_volume_m3, volume_ratio, toroidal_range,\n"
        "inputs. Numeric arguments broadcast like NumPy: every number of the result is then an\n"
        "array of the broadcast shape. A volume beyond the toroidal law's range warns\n"
        "(UserWarning), as the CLI does. Example: predict(0.01)['alpha_deg'] -> 28.25...",
        "w"_a, py::kw_only(), "gamma"_a = 0.072, "theta"_a = 0.0, "r_min"_a = 1e-3, "rho_s"_a = 2500.0,
        "rho_w"_a = 1000.0, "g"_a = 9.81, "lambda_"_a = 0.1, "n_avg"_a = 6.0, "bond_convention"_a = "printed",
        "convention"_a = py::none());
}

}  // namespace capillary_py
