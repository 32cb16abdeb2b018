// SPDX-License-Identifier: MIT
/// \file
/// \brief The extension module capillary._capillary; python/capillary/__init__.py re-exports it.
#include "arguments.hpp"

#include "diagnostics.hpp"

#include <capillary/errors.hpp>
#include <capillary/version.hpp>

PYBIND11_MODULE(_capillary, m) {
  m.doc() = "capillary: liquid-bridge force laws, Bond-number and repose-angle predictions, the exact "
            "meniscus and the hollow-cylinder DEM test (SI units throughout).";
  m.attr("__version__") = CAPILLARY_VERSION_STRING;
  // Bad input: the C++ message (parameter, value, valid range) as ValueError.
  pybind11::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const capillary::invalid_argument& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const capillary_cli::bad_input& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const capillary_cli::internal_error& e) {
      PyErr_SetString(PyExc_ArithmeticError, e.what());
    }
  });
  capillary_py::bind_laws(m);
  capillary_py::bind_predict(m);
  capillary_py::bind_meniscus(m);
  capillary_py::bind_repose(m);
}
