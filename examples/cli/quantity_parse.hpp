// SPDX-License-Identifier: MIT
/// \file
/// \brief Unit-aware parsing of command-line values into SI doubles (shared by every subcommand).
///
/// A value is a number with an optional unit, with or without a space: "1e-3", "1mm",
/// "1 mm", "20deg", "1%", "5nL", "72mN/m", "10us". A plain number is in SI (m, m^3, N/m, a
/// fraction, kg/m^3, m/s^2, s, m/s, kg, Pa, Pa s) unless the caller states another plain unit (a
/// CSV column whose name carries the unit, theta_deg: degrees). An angle is the exception:
/// its plain number is refused (a bare 0 excepted), since "20" could mean degrees or
/// radians; the user writes 20deg or 0.35rad. "nan" and "inf" parse as numbers, so that the library's range
/// checks (validate.hpp) reject them with the range in the message: a parse error here is
/// about the spelling only, the range is the library's business.
///
/// Standard library only (the fuzz harness tests/fuzz/quantity.fuzz.cpp builds on it alone);
/// the CLI11 option that uses it is add_quantity() in quantity_option.hpp. For text from
/// elsewhere (a CSV cell):
///   double v = capillary_cli::parse_quantity("5nL", quantity_kind::volume, "volume");
#pragma once

#include <capillary/constants.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <optional>
#include <string_view>
#include <utility>
#include <vector>

namespace capillary_cli {

/// What a value measures; decides the accepted units.
enum class quantity_kind {
  length, volume, surface_tension, angle, fraction, mass_density, acceleration, time, speed, mass, pressure, viscosity,
  number
};

struct unit_factor {
  const char* unit;  ///< spelling after the number
  double mul;        ///< SI value = number * mul / div; prefixes divide ("mm": div = 1e3) so
  double div;        ///< that "72mN/m" is 0.072 (correctly rounded), not 72 * 1e-3
};

/// Accepted units of a kind, SI first. The first `primary` entries are shown in help texts;
/// the rest are accepted spellings (synonyms and a few extra prefixes).
struct unit_table {
  const char* kind_name;  ///< "a length"
  const char* si_unit;    ///< "m": what a plain number means (an angle: the SI unit, though a plain number is refused)
  std::size_t primary;    ///< number of entries listed in help
  std::vector<unit_factor> units;
};

inline const unit_table& units_of(quantity_kind k) {
  static const double pi = capillary::constants<double>::pi;
  static const unit_table length{"a length", "m", 4,
      {{"m", 1, 1}, {"mm", 1, 1e3}, {"um", 1, 1e6}, {"nm", 1, 1e9}, {"cm", 1, 1e2},
       {"\xC2\xB5m", 1, 1e6}, {"\xCE\xBCm", 1, 1e6}}};
  static const unit_table volume{"a volume", "m^3", 4,
      {{"m3", 1, 1}, {"mm3", 1, 1e9}, {"uL", 1, 1e9}, {"nL", 1, 1e12}, {"m^3", 1, 1}, {"cm3", 1, 1e6},
       {"cm^3", 1, 1e6}, {"mm^3", 1, 1e9}, {"um3", 1, 1e18}, {"um^3", 1, 1e18}, {"L", 1, 1e3}, {"mL", 1, 1e6},
       {"pL", 1, 1e15}, {"l", 1, 1e3}, {"ml", 1, 1e6}, {"ul", 1, 1e9}, {"nl", 1, 1e12}, {"pl", 1, 1e15},
       {"\xC2\xB5L", 1, 1e9}, {"\xCE\xBCL", 1, 1e9}}};
  static const unit_table tension{"a surface tension", "N/m", 2, {{"N/m", 1, 1}, {"mN/m", 1, 1e3}}};
  static const unit_table angle{"an angle", "rad", 2, {{"deg", pi, 180}, {"rad", 1, 1}, {"\xC2\xB0", pi, 180}}};
  static const unit_table fraction{"a water content", "a fraction (0.01 = 1%)", 1, {{"%", 1, 100}}};
  static const unit_table density{"a mass density", "kg/m^3", 2,
      {{"kg/m3", 1, 1}, {"g/cm3", 1e3, 1}, {"kg/m^3", 1, 1}, {"g/cm^3", 1e3, 1}}};
  static const unit_table accel{"an acceleration", "m/s^2", 1, {{"m/s2", 1, 1}, {"m/s^2", 1, 1}}};
  static const unit_table time{"a time", "s", 4, {{"s", 1, 1}, {"ms", 1, 1e3}, {"us", 1, 1e6}, {"min", 60, 1},
                                                  {"\xC2\xB5s", 1, 1e6}, {"\xCE\xBCs", 1, 1e6}, {"h", 3600, 1}}};
  static const unit_table speed{"a speed", "m/s", 3, {{"m/s", 1, 1}, {"mm/s", 1, 1e3}, {"cm/s", 1, 1e2}}};
  static const unit_table mass{"a mass", "kg", 2, {{"kg", 1, 1}, {"g", 1, 1e3}, {"mg", 1, 1e6}}};
  static const unit_table pressure{"a pressure", "Pa", 4,
      {{"Pa", 1, 1}, {"kPa", 1e3, 1}, {"MPa", 1e6, 1}, {"GPa", 1e9, 1}}};
  static const unit_table viscosity{"a viscosity", "Pa s", 2,
      {{"Pa.s", 1, 1}, {"mPa.s", 1, 1e3}, {"Pa*s", 1, 1}, {"mPa*s", 1, 1e3}, {"Pas", 1, 1}, {"mPas", 1, 1e3},
       {"cP", 1, 1e3}}};
  static const unit_table number{"a number", "a plain number", 0, {}};
  switch (k) {
    case quantity_kind::length: return length;
    case quantity_kind::volume: return volume;
    case quantity_kind::surface_tension: return tension;
    case quantity_kind::angle: return angle;
    case quantity_kind::fraction: return fraction;
    case quantity_kind::mass_density: return density;
    case quantity_kind::acceleration: return accel;
    case quantity_kind::time: return time;
    case quantity_kind::speed: return speed;
    case quantity_kind::mass: return mass;
    case quantity_kind::pressure: return pressure;
    case quantity_kind::viscosity: return viscosity;
    case quantity_kind::number: break;
  }
  return number;
}

/// Whether a number without unit is accepted for this kind (an angle: no, except 0 and the
/// non-finite values, which mean the same in every unit).
inline bool plain_number_allowed(quantity_kind k) noexcept { return k != quantity_kind::angle; }

/// "m, mm, um, nm; a plain number is in m" (for help texts and error messages).
inline std::string units_help(quantity_kind k) {
  const unit_table& t = units_of(k);
  std::string s;
  for (std::size_t i = 0; i < t.primary && i < t.units.size(); ++i) s += (i ? ", " : "") + std::string(t.units[i].unit);
  if (t.units.empty()) return "a plain number";
  if (!plain_number_allowed(k)) return s + "; the unit is required (a plain 0 excepted)";
  return s + "; a plain number is " + (k == quantity_kind::fraction ? "" : "in ") + t.si_unit;
}

/// Parses `text` as a number with an optional unit. Returns {true, SI value} or
/// {false, error message naming `parameter`, the text and the accepted units}.
/// `plain_scale`: absent, a number without unit follows the kind's rule (SI; refused for an
/// angle unless it is 0); given, a number without unit is multiplied by it (a CSV column
/// theta_deg passes the degree; 1 = SI).
inline std::pair<bool, std::string> try_parse_quantity(std::string_view text, quantity_kind kind,
                                                       std::string_view parameter, double& out,
                                                       std::optional<double> plain_scale = std::nullopt) {
  const auto is_space = [](char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; };
  std::size_t b = 0, e = text.size();
  while (b < e && is_space(text[b])) ++b;
  while (e > b && is_space(text[e - 1])) --e;
  const std::string t(text.substr(b, e - b));
  const unit_table& table = units_of(kind);
  const auto error = [&](const std::string& why) {
    return std::make_pair(false, "invalid " + std::string(parameter) + " = '" + t + "': " + why + "; " +
                                     std::string(table.kind_name) + " takes " + units_help(kind));
  };
  if (t.empty()) return error("empty value");
  // strtod in the "C" locale (the program never calls setlocale): accepts 1e-3, .5, +2, nan, inf.
  char* end = nullptr;
  const double v = std::strtod(t.c_str(), &end);
  if (end == t.c_str()) return error("not a number");
  std::size_t u = static_cast<std::size_t>(end - t.c_str());
  while (u < t.size() && is_space(t[u])) ++u;
  const std::string unit = t.substr(u);
  if (unit.empty()) {
    if (!plain_scale && !plain_number_allowed(kind) && v != 0 && std::isfinite(v))  // nan, inf: the range check's
      return error("a plain number is ambiguous for an angle, write " + t + "deg or " + t + "rad");
    out = v * plain_scale.value_or(1.0);
    return {true, {}};
  }
  for (const unit_factor& f : table.units) {
    if (unit == f.unit) {
      out = v * f.mul / f.div;
      return {true, {}};
    }
  }
  return error("unknown unit '" + unit + "'");
}

/// Thrown by parse_quantity; the message is one line naming parameter, value and units.
class quantity_error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Throwing form of try_parse_quantity (for CSV cells and other text).
inline double parse_quantity(std::string_view text, quantity_kind kind, std::string_view parameter,
                             std::optional<double> plain_scale = std::nullopt) {
  double v = 0;
  auto [ok, msg] = try_parse_quantity(text, kind, parameter, v, plain_scale);
  if (!ok) throw quantity_error(msg);
  return v;
}

/// The SI value as text that converts back to exactly the same double.
inline std::string exact_text(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

}  // namespace capillary_cli
