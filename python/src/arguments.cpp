// SPDX-License-Identifier: MIT
/// \file
/// \brief arguments.hpp: broadcasting, outputs, warnings, JSON to Python.
#include "arguments.hpp"

#include <cstring>
#include <stdexcept>

namespace capillary_py {

namespace {

bool is_number(py::handle h) { return PyFloat_Check(h.ptr()) || PyLong_Check(h.ptr()); }

std::string shape_text(const std::vector<py::ssize_t>& s) {
  std::string t = "(";
  for (std::size_t i = 0; i < s.size(); ++i) t += std::to_string(s[i]) + (s.size() == 1 ? "," : i + 1 < s.size() ? ", " : "");
  return t + ")";
}

std::vector<py::ssize_t> shape_of(const py::array& a) { return std::vector<py::ssize_t>(a.shape(), a.shape() + a.ndim()); }

}  // namespace

arguments::arguments(const std::vector<std::pair<const char*, py::handle>>& args) {
  cols_.resize(args.size());
  for (const auto& a : args) scalar_ = scalar_ && is_number(a.second);
  if (scalar_) {
    for (std::size_t k = 0; k < args.size(); ++k) cols_[k].c = py::cast<double>(args[k].second);
    return;
  }
  py::module_ np = py::module_::import("numpy");
  std::vector<py::array> arrays;
  py::list shapes;
  for (const auto& [name, value] : args) {
    py::object a;
    try {
      a = np.attr("asarray")(value, py::arg("dtype") = "float64");
    } catch (py::error_already_set& e) {
      throw py::type_error(std::string(name) + " must be a float or an array of floats: " + e.what());
    }
    arrays.push_back(a.cast<py::array>());
    shapes.append(a.attr("shape"));
  }
  try {
    shape_ = np.attr("broadcast_shapes")(*shapes).cast<std::vector<py::ssize_t>>();
  } catch (py::error_already_set& e) {
    std::string what = "the arguments do not broadcast to one shape:";
    for (std::size_t k = 0; k < args.size(); ++k)
      what += std::string(k ? ", " : " ") + args[k].first + " " + shape_text(shape_of(arrays[k]));
    throw py::value_error(what);
  }
  n_ = 1;
  for (py::ssize_t d : shape_) n_ *= std::size_t(d);
  py::tuple shape_tuple = py::cast(shape_);
  for (std::size_t k = 0; k < args.size(); ++k) {
    py::array a = arrays[k];
    if (a.size() == 1) {
      cols_[k].c = a.attr("reshape")(-1).attr("item")(0).cast<double>();
      continue;
    }
    if (shape_of(a) != shape_) a = np.attr("broadcast_to")(a, shape_tuple);
    auto c = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(np.attr("ascontiguousarray")(a));
    if (!c) throw py::error_already_set();
    cols_[k].p = c.data();
    keep_.push_back(c);
  }
}

arguments::output arguments::make_output() const {
  output o;
  if (scalar_) {
    return o;
  }
  py::array_t<double> a(shape_);
  o.data = a.mutable_data();
  o.array = a;
  return o;
}

py::object arguments::result(const output& o) const {
  if (scalar_) return py::float_(o.value);
  if (shape_.empty()) return py::float_(*static_cast<const double*>(o.array.cast<py::array>().data()));
  return o.array;
}

py::object arguments::bool_result(const std::vector<bool>& v) const {
  if (scalar_ || shape_.empty()) return py::bool_(v.at(0));
  py::array_t<bool> a(shape_);
  bool* d = a.mutable_data();
  for (std::size_t i = 0; i < n_; ++i) d[i] = v[i];
  return a;
}

py::object arguments::input(std::size_t k) const {
  if (scalar_ || shape_.empty()) return py::float_(cols_[k].at(0));
  py::array_t<double> a(shape_);
  double* d = a.mutable_data();
  for (std::size_t i = 0; i < n_; ++i) d[i] = cols_[k].at(i);
  return a;
}

void warn(const std::string& message) {
  if (PyErr_WarnEx(PyExc_UserWarning, message.c_str(), 2) != 0) throw py::error_already_set();
}

void warn_deprecated(const std::string& message) {
  if (PyErr_WarnEx(PyExc_DeprecationWarning, message.c_str(), 2) != 0) throw py::error_already_set();
}

py::object to_python(const nlohmann::ordered_json& j) {
  switch (j.type()) {
    case nlohmann::json::value_t::null: return py::none();
    case nlohmann::json::value_t::boolean: return py::bool_(j.get<bool>());
    case nlohmann::json::value_t::number_integer: return py::int_(j.get<long long>());
    case nlohmann::json::value_t::number_unsigned: return py::int_(j.get<unsigned long long>());
    case nlohmann::json::value_t::number_float: return py::float_(j.get<double>());
    case nlohmann::json::value_t::string: return py::str(j.get<std::string>());
    case nlohmann::json::value_t::array: {
      py::list l;
      for (const auto& x : j) l.append(to_python(x));
      return l;
    }
    case nlohmann::json::value_t::object: {
      py::dict d;
      for (auto it = j.begin(); it != j.end(); ++it) d[py::str(it.key())] = to_python(it.value());
      return d;
    }
    default: return py::none();
  }
}

}  // namespace capillary_py
