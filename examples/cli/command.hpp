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

#include "diagnostics.hpp"
#include "quantity_option.hpp"

#include <cmath>
#include <functional>
#include <iostream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace capillary_cli {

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

/// An old spelling of an option that keeps working, with a warning naming the new one
/// (examples/cli/README.md, "Deprecated spellings"): `predict --rmin` is `--r-min`.
struct deprecated_spelling {
  std::string command;   ///< "predict"
  std::string old_flag;  ///< "--rmin"
  std::string new_flag;  ///< "--r-min"
};

/// Every deprecated spelling (main.cpp warns when one is given).
inline std::vector<deprecated_spelling>& deprecated_spellings() {
  static std::vector<deprecated_spelling> list;
  return list;
}

/// "--new,--old" for CLI11 (both names of one option), with `old` recorded as deprecated.
inline std::string with_deprecated(const CLI::App& sub, const std::string& new_flag, const std::string& old_flag) {
  deprecated_spellings().push_back({sub.get_name(), old_flag, new_flag});
  return new_flag + "," + old_flag;
}

/// The warning for the deprecated spellings among `args` (the words after the subcommand;
/// "--old=value" counts), one line each; empty when none is used.
inline std::vector<std::string> deprecation_warnings(const std::string& command, const std::vector<std::string>& args) {
  std::vector<std::string> out;
  for (const deprecated_spelling& d : deprecated_spellings()) {
    if (d.command != command) continue;
    for (const std::string& a : args)
      if (a == d.old_flag || a.rfind(d.old_flag + "=", 0) == 0) {
        out.push_back(d.old_flag + " is a deprecated spelling of " + d.new_flag + "; it still works, use " +
                      d.new_flag);
        break;
      }
  }
  return out;
}

/// A static object of this type in a cmd_*.cpp registers the subcommand.
struct register_command {
  register_command(std::string name, std::string description, std::function<run_callback(CLI::App&)> setup) {
    commands().push_back({std::move(name), std::move(description), std::move(setup)});
  }
};

}  // namespace capillary_cli
