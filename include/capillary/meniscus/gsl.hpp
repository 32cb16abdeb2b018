// SPDX-License-Identifier: MIT
/// \file
/// \brief Thin RAII wrappers of the GSL objects the meniscus solver uses, captureless
///        callback thunks, a bracketed Brent root find and a scoped error-handler guard.
///
/// GSL is a C library: its callbacks are a function pointer plus a `void*`. Every callback
/// here is a captureless thunk `thunk<F>` instantiated for the functor type, and the `void*`
/// points at the functor, so no `std::function` (and no allocation) sits on the hot path.
///
/// GSL's error handler is process-global and aborts by default. Nothing in capillary changes
/// it: the solver avoids the calls that raise GSL errors it can foresee (e.g. it brackets a
/// root before `gsl_root_fsolver_set`) and treats every GSL error return as a failed step. A program
/// that wants a GSL error reported as a status rather than an abort installs a
/// `gsl_handler_guard` for a scope (not thread-safe: the handler is global, GSL manual
/// "Error Handling"). CMake component: `capillary::meniscus` (links GSL::gsl).
#pragma once

#include <capillary/require_cxx17.hpp>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_integration.h>
#include <gsl/gsl_odeiv2.h>
#include <gsl/gsl_roots.h>

#include <cmath>
#include <cstddef>
#include <memory>

namespace capillary::meniscus {

/// Scoped replacement of GSL's process-wide error handler; the destructor restores the
/// previous handler (whatever it was). Default: `gsl_set_error_handler_off` semantics (GSL
/// functions then return their error code instead of calling abort()). Not thread-safe.
class gsl_handler_guard {
 public:
  explicit gsl_handler_guard(gsl_error_handler_t* handler = &gsl_handler_guard::ignore) noexcept
      : previous_(gsl_set_error_handler(handler)) {}
  ~gsl_handler_guard() { gsl_set_error_handler(previous_); }
  gsl_handler_guard(const gsl_handler_guard&) = delete;
  gsl_handler_guard& operator=(const gsl_handler_guard&) = delete;

  /// A handler that does nothing (the error code is still returned by the GSL call).
  static void ignore(const char*, const char*, int, int) noexcept {}

 private:
  gsl_error_handler_t* previous_;
};

namespace gsl {

/// Deleters for std::unique_ptr over GSL objects.
struct deleter {
  void operator()(gsl_odeiv2_step* p) const noexcept { gsl_odeiv2_step_free(p); }
  void operator()(gsl_odeiv2_control* p) const noexcept { gsl_odeiv2_control_free(p); }
  void operator()(gsl_odeiv2_evolve* p) const noexcept { gsl_odeiv2_evolve_free(p); }
  void operator()(gsl_root_fsolver* p) const noexcept { gsl_root_fsolver_free(p); }
  void operator()(gsl_integration_workspace* p) const noexcept { gsl_integration_workspace_free(p); }
};
template <class T>
using handle = std::unique_ptr<T, deleter>;

/// `double f(double)` thunk: `params` points at an F with `double operator()(double)`.
template <class F>
double function_thunk(double x, void* params) {
  return (*static_cast<F*>(params))(x);
}
/// A gsl_function viewing `f` (which must outlive it).
template <class F>
gsl_function make_function(F& f) noexcept {
  gsl_function g;
  g.function = &function_thunk<F>;
  g.params = &f;
  return g;
}

/// ODE right-hand-side thunk: F has `int operator()(double t, const double* y, double* dydt)`.
template <class F>
int ode_thunk(double t, const double y[], double dydt[], void* params) {
  return (*static_cast<F*>(params))(t, y, dydt);
}
/// A gsl_odeiv2_system viewing `f` (no Jacobian: only explicit steppers are used).
template <class F>
gsl_odeiv2_system make_system(F& f, std::size_t dim) noexcept {
  gsl_odeiv2_system s;
  s.function = &ode_thunk<F>;
  s.jacobian = nullptr;
  s.dimension = dim;
  s.params = &f;
  return s;
}

/// Result of a bracketed 1-D root find.
struct root_result {
  double x = 0;
  int iterations = 0;
  int gsl_status = GSL_SUCCESS;
};

/// Brent root find of f on [lo, hi]. The end points are evaluated first (and cached, so GSL's
/// own evaluation costs nothing); without a sign change the result is GSL_EINVAL and GSL is
/// not called (it would invoke the error handler). Converged when the bracket satisfies
/// gsl_root_test_interval(epsabs, epsrel) or |f| <= ftol.
template <class F>
root_result brent_root(gsl_root_fsolver* solver, F& f, double lo, double hi, double epsabs, double epsrel,
                       double ftol, int max_iter) {
  // Remembers the end points and the last evaluation (Brent's iterate ends by evaluating f
  // at the new root).
  struct last_value {
    F* f;
    double x, fx;
    double xa, fa, xb, fb;
    double operator()(double t) {
      if (t == xa) return fa;
      if (t == xb) return fb;
      x = t;
      fx = (*f)(t);
      return fx;
    }
  } lf{&f, 0.0, 1.0, NAN, NAN, NAN, NAN};
  root_result out;
  out.x = lo;
  const double flo = f(lo), fhi = f(hi);
  if (!(flo == flo && fhi == fhi) || (flo > 0 && fhi > 0) || (flo < 0 && fhi < 0)) {
    out.gsl_status = GSL_EINVAL;
    return out;
  }
  if (flo == 0 || fhi == 0) {
    out.x = flo == 0 ? lo : hi;
    return out;
  }
  lf.xa = lo;
  lf.fa = flo;
  lf.xb = hi;
  lf.fb = fhi;
  gsl_function g = make_function(lf);
  int rc = gsl_root_fsolver_set(solver, &g, lo, hi);
  lf.xa = lf.xb = NAN;
  if (rc != GSL_SUCCESS) {
    out.gsl_status = rc;
    return out;
  }
  rc = GSL_CONTINUE;
  for (out.iterations = 1; out.iterations <= max_iter; ++out.iterations) {
    rc = gsl_root_fsolver_iterate(solver);
    if (rc != GSL_SUCCESS) break;
    out.x = gsl_root_fsolver_root(solver);
    const double a = gsl_root_fsolver_x_lower(solver), b = gsl_root_fsolver_x_upper(solver);
    rc = gsl_root_test_interval(a, b, epsabs, epsrel);
    if (rc == GSL_SUCCESS) break;
    if (ftol > 0 && lf.x == out.x && (lf.fx < 0 ? -lf.fx : lf.fx) <= ftol) {
      rc = GSL_SUCCESS;
      break;
    }
  }
  if (out.iterations > max_iter) rc = GSL_EMAXITER;
  out.gsl_status = rc;
  return out;
}

}  // namespace gsl
}  // namespace capillary::meniscus
