// SPDX-License-Identifier: MIT
/// \file
/// \brief A command-line option taking a value with a unit (quantity_parse.hpp), stored in SI.
///
/// Use from a subcommand:
///   double gap = 0;
///   capillary_cli::add_quantity(sub, "--gap", gap, capillary_cli::quantity_kind::length,
///                               "surface-to-surface gap h")->required();
#pragma once

#include "quantity_parse.hpp"

#include <CLI/CLI.hpp>

#include <string>

namespace capillary_cli {

/// Adds `--flag VALUE` to `app`, storing the SI value in `target`. The unit is parsed while
/// CLI11 parses (a spelling error is a CLI11 validation error naming the option); ranges
/// are left to the library's validate(). `default_text` is shown in --help (e.g. "72mN/m");
/// `target` keeps its initial value when the option is absent.
inline CLI::Option* add_quantity(CLI::App& app, const std::string& flag, double& target, quantity_kind kind,
                                 const std::string& help, const std::string& default_text = {}) {
  // the parameter as error messages name it: the first spelling without "--" ("--r-min,--rmin": r-min)
  const std::string first = flag.substr(0, flag.find(','));
  const std::string name = first.substr(first.find_first_not_of('-'));
  CLI::Validator to_si(
      [kind, name](std::string& s) -> std::string {
        double v = 0;
        auto [ok, msg] = try_parse_quantity(s, kind, name, v);
        if (!ok) return msg;
        s = exact_text(v);
        return {};
      },
      "", "unit");
  CLI::Option* opt = app.add_option(flag, target, help + " [" + units_help(kind) + "]")->transform(to_si);
  opt->type_name(kind == quantity_kind::number ? "NUMBER" : "VALUE[UNIT]");
  if (!default_text.empty()) opt->default_str(default_text);
  return opt;
}

}  // namespace capillary_cli
