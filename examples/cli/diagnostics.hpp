// SPDX-License-Identifier: MIT
/// \file
/// \brief The CLI's error, warning and output path, without CLI11: shared by the subcommands,
///        the headers they share with the Python module, and the repose run library.
///
/// - capillary_cli::bad_input (fail()) for bad input: the front end prints one line,
///   "capillary <cmd>: <message>", and exits with code 2 (exit_bad_input);
/// - warn() prints "capillary <cmd>: warning: <message>" on stderr and carries on;
/// - print_json() writes one JSON object on stdout and refuses non-finite numbers.
#pragma once

#include "bad_input.hpp"

#include <capillary/version.hpp>

#include <nlohmann/json.hpp>

#include <cmath>
#include <iostream>
#include <stdexcept>
#include <string>

namespace capillary_cli {

/// JSON type of the CLI's output: keys stay in insertion order.
using json = nlohmann::ordered_json;

/// Exit code for bad input (parameter out of range, unknown name, unparsable value).
inline constexpr int exit_bad_input = 2;
/// Exit code for a result the program refuses to print (a non-finite number).
inline constexpr int exit_internal = 1;

/// A result that cannot be printed (NaN or infinity): a bug, not the user's fault.
class internal_error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Name of the running subcommand, for message prefixes ("capillary force: ...").
inline std::string& current_command() {
  static std::string name;
  return name;
}

/// Replaces line breaks so that every diagnostic is exactly one line.
inline std::string one_line(std::string s) {
  for (char& c : s)
    if (c == '\n' || c == '\r') c = ' ';
  while (!s.empty() && s.back() == ' ') s.pop_back();
  return s;
}

inline std::string message_prefix() {
  return current_command().empty() ? std::string("capillary: ") : "capillary " + current_command() + ": ";
}

/// A warning on stderr; the command carries on.
inline void warn(const std::string& message) {
  std::cerr << message_prefix() << "warning: " << one_line(message) << '\n';
}

/// The one-line error for bad input; returns exit_bad_input.
inline int report_bad_input(const std::string& message) {
  std::cerr << message_prefix() << one_line(message) << '\n';
  return exit_bad_input;
}

/// Output settings shared by every command (set from global flags in main.cpp).
struct output_settings {
  int indent = -1;  ///< -1: one line; >= 0: pretty-printed with this indent (--pretty)
};
inline output_settings& output() {
  static output_settings s;
  return s;
}

/// Throws internal_error if `j` holds a non-finite number anywhere (nlohmann would print
/// NaN and infinity as null; the CLI never prints them at all).
inline void require_finite(const json& j, const std::string& path = "") {
  if (j.is_number_float() && !std::isfinite(j.get<double>()))
    throw internal_error("the result " + (path.empty() ? std::string("value") : path) +
                         " is not a finite number for these inputs; nothing printed");
  if (j.is_object())
    for (auto it = j.begin(); it != j.end(); ++it) require_finite(it.value(), path.empty() ? it.key() : path + "." + it.key());
  if (j.is_array())
    for (std::size_t i = 0; i < j.size(); ++i) require_finite(j[i], path + "[" + std::to_string(i) + "]");
}

/// The object `j` with "version" (the program's, e.g. "0.1.0") as its first key, as every
/// JSON object the CLI prints or writes carries it; `j` itself if it has one or is no object.
inline json with_version(const json& j) {
  if (!j.is_object() || j.contains("version")) return j;
  json v = {{"version", CAPILLARY_VERSION_STRING}};
  v.update(j);
  return v;
}

/// Writes one JSON object on stdout, with its "version" (with_version). nlohmann::json prints
/// a double in its shortest form that reads back as exactly the same double (up to 17
/// significant digits), so no precision is lost (tests/cli checks the round trip).
inline void print_json(const json& j) {
  require_finite(j);
  std::cout << with_version(j).dump(output().indent) << '\n';
}

}  // namespace capillary_cli
