// SPDX-License-Identifier: MIT
/// \file
/// \brief Argument handling shared by the bindings: NumPy broadcasting of the dimensional
///        arguments into plain columns (a constant or a contiguous float64 array), results
///        as a float (every argument a Python number) or a numpy.ndarray, JSON to Python.
///
/// A call whose arguments are all Python floats/ints never imports NumPy; any other argument
/// goes through numpy.asarray(dtype=float64), numpy.broadcast_shapes and, for an argument of
/// another shape, numpy.broadcast_to + ascontiguousarray (a copy only then).
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <nlohmann/json.hpp>

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace capillary_py {

namespace py = pybind11;

/// One argument after broadcasting: a constant, or n contiguous values.
struct column {
  const double* p = nullptr;
  double c = 0;
  double at(std::size_t i) const { return p ? p[i] : c; }
};

/// The broadcast arguments of one call.
class arguments {
 public:
  /// `args`: (parameter name, Python value) in order.
  explicit arguments(const std::vector<std::pair<const char*, py::handle>>& args);

  bool scalar() const { return scalar_; }
  std::size_t size() const { return n_; }
  const column& operator[](std::size_t k) const { return cols_[k]; }
  const std::vector<column>& columns() const { return cols_; }
  const std::vector<py::ssize_t>& shape() const { return shape_; }

  /// An output buffer of the broadcast shape, and its Python value (a float when every
  /// argument was a number or the shape is ()).
  struct output {
    py::object array;  ///< numpy.ndarray, or None in scalar mode
    double value = 0;  ///< scalar mode storage
    double* data = nullptr;
    double* ptr() { return data ? data : &value; }
  };
  output make_output() const;
  py::object result(const output& o) const;
  /// A bool output (arrays of bool).
  py::object bool_result(const std::vector<bool>& v) const;
  /// The input k as a Python value of the broadcast shape (an array) or a float.
  py::object input(std::size_t k) const;

 private:
  bool scalar_ = true;
  std::size_t n_ = 1;
  std::vector<py::ssize_t> shape_;
  std::vector<column> cols_;
  std::vector<py::object> keep_;  ///< arrays the columns point into
};

/// A Python warning (UserWarning) with this text; raises if warnings are errors.
void warn(const std::string& message);
/// A DeprecationWarning with this text (an old keyword that still works).
void warn_deprecated(const std::string& message);

/// A JSON value as Python objects (dict, list, float, int, bool, str, None).
py::object to_python(const nlohmann::ordered_json& j);

/// The commit the module was built from (commit.cpp), as `capillary repose` reports it.
const char* build_commit();

/// The bindings' parts (one file each).
void bind_laws(py::module_& m);
void bind_predict(py::module_& m);
void bind_meniscus(py::module_& m);
void bind_repose(py::module_& m);

}  // namespace capillary_py
