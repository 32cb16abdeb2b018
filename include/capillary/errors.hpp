// SPDX-License-Identifier: MIT
/// \file
/// \brief The exception raised for invalid arguments, and the checks that raise it.
///
/// Kernels are `noexcept` and never check; setup code validates once with these
/// helpers (or the `validate()` overloads in validate.hpp). The message always names the
/// parameter, its value and the valid range, e.g.
/// `invalid volume = -1e-09 m^3: valid range is [0, inf) m^3`.
#pragma once

#include <capillary/require_cxx17.hpp>

#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>

namespace capillary {

/// Thrown for an invalid input parameter; `what()` names parameter, value and range.
class invalid_argument : public std::invalid_argument {
 public:
  invalid_argument(std::string parameter, double value, std::string valid_range, std::string unit = {})
      : std::invalid_argument(format(parameter, value, valid_range, unit)),
        parameter_(std::move(parameter)), value_(value), valid_range_(std::move(valid_range)) {}

  const std::string& parameter() const noexcept { return parameter_; }
  double value() const noexcept { return value_; }
  const std::string& valid_range() const noexcept { return valid_range_; }

 private:
  static std::string format(const std::string& p, double v, const std::string& range, const std::string& unit) {
    std::ostringstream os;
    os.precision(12);
    os << "invalid " << p << " = " << v << (unit.empty() ? "" : " ") << unit << ": valid range is " << range
       << (unit.empty() ? "" : " ") << unit;
    return os.str();
  }
  std::string parameter_;
  double value_;
  std::string valid_range_;
};

namespace check {

/// Requires a finite value > 0 (radii, densities, gravity).
inline double positive(const char* name, double v, const char* unit = "") {
  if (!(std::isfinite(v) && v > 0)) throw invalid_argument(name, v, "(0, inf)", unit);
  return v;
}
/// Requires a finite value >= 0 (volumes, surface tension, lambda).
inline double non_negative(const char* name, double v, const char* unit = "") {
  if (!(std::isfinite(v) && v >= 0)) throw invalid_argument(name, v, "[0, inf)", unit);
  return v;
}
/// Requires a finite value (a gap may be negative: overlap).
inline double finite(const char* name, double v, const char* unit = "") {
  if (!std::isfinite(v)) throw invalid_argument(name, v, "(-inf, inf), finite", unit);
  return v;
}
/// Requires lo <= v < hi (half-open), or lo <= v <= hi when `closed_hi`.
inline double in_range(const char* name, double v, double lo, double hi, bool closed_hi, const char* unit = "") {
  const bool ok = std::isfinite(v) && v >= lo && (closed_hi ? v <= hi : v < hi);
  if (!ok) {
    std::ostringstream r;
    r.precision(12);
    r << "[" << lo << ", " << hi << (closed_hi ? "]" : ")");
    throw invalid_argument(name, v, r.str(), unit);
  }
  return v;
}

}  // namespace check
}  // namespace capillary
