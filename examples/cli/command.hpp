// SPDX-License-Identifier: MIT
/// \file
/// \brief Subcommand registry of the `capillary` CLI, and the shared error/warning/output path.
///
/// A subcommand is one file `cmd_<name>.cpp` (picked up by the CMake glob) holding
///
///   namespace {
///   capillary_cli::run_callback setup(CLI::App& sub) {
///     auto opt = std::make_shared<my_options>();      // storage outlives setup()
///     capillary_cli::add_quantity(sub, "--gap", opt->gap, capillary_cli::quantity_kind::length, "gap h");
///     return [opt] { ...; capillary_cli::print_json(result); return 0; };
///   }
///   const capillary_cli::register_command reg{"name", "one-line description", setup};
///   }  // namespace
///
/// main.cpp creates one CLI11 subcommand per registered entry (sorted by name), calls its
/// setup, parses, and runs the callback of the subcommand that was given. Errors:
/// - throw capillary::invalid_argument (the library's validate()/check:: helpers) or
///   capillary_cli::bad_input (fail()) for bad input: main prints one line on stderr,
///   "capillary <cmd>: <message>", and exits with code 2 (exit_bad_input);
/// - CLI11 parse errors (unknown option, missing value, unit spelling) take the same path;
/// - warn() prints "capillary <cmd>: warning: <message>" on stderr and carries on.
/// Output: print_json() writes one JSON object on stdout and refuses non-finite numbers.
#pragma once

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "bad_input.hpp"
#include "quantity_option.hpp"

#include <cmath>
#include <functional>
#include <iostream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace capillary_cli {

/// JSON type of the CLI's output: keys stay in insertion order.
using json = nlohmann::ordered_json;

/// Exit code for bad input (parameter out of range, unknown name, unparsable value).
inline constexpr int exit_bad_input = 2;
/// Exit code for a result the program refuses to print (a non-finite number).
inline constexpr int exit_internal = 1;

/// What a subcommand's setup returns: the action to run once parsing succeeded.
using run_callback = std::function<int()>;

/// One registered subcommand.
struct command {
  std::string name;
  std::string description;
  std::function<run_callback(CLI::App&)> setup;  ///< adds options to the subcommand's App
};

/// Every registered subcommand, in registration order (unspecified across files).
inline std::vector<command>& commands() {
  static std::vector<command> list;
  return list;
}

/// A static object of this type in a cmd_*.cpp registers the subcommand.
struct register_command {
  register_command(std::string name, std::string description, std::function<run_callback(CLI::App&)> setup) {
    commands().push_back({std::move(name), std::move(description), std::move(setup)});
  }
};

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

/// Writes one JSON object on stdout. nlohmann::json prints a double in its shortest form
/// that reads back as exactly the same double (up to 17 significant digits), so no
/// precision is lost (tests/cli checks the round trip).
inline void print_json(const json& j) {
  require_finite(j);
  std::cout << j.dump(output().indent) << '\n';
}

}  // namespace capillary_cli
