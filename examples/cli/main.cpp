// SPDX-License-Identifier: MIT
/// \file
/// \brief Entry point of the `capillary` CLI: one CLI11 subcommand per registered command
///        (see command.hpp; the commands themselves live in cmd_*.cpp).
#include "command.hpp"

#include <capillary/errors.hpp>
#include <capillary/version.hpp>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <iostream>
#include <string>
#include <utility>
#include <vector>

#if defined(__linux__)
#  include <unistd.h>
#endif

namespace cli_main {  // named, not anonymous: the CLI files are compiled as one unit (CMakeLists.txt)

/// The DEM commands run their OpenMP threads with OMP_WAIT_POLICY=passive unless the caller
/// chose a policy. With GCC's default (spin, then sleep) a thread waiting at the force pass's
/// hand-over spins on a core that the other thread, or another process on a shared machine,
/// needs; on a loaded machine the difference is several-fold (docs/dem.md, "Result, paper
/// preset, w = 1 %").
/// libgomp reads the variable when it is loaded, before main, so the process replaces itself
/// once with the variable set; if that fails it continues with the default policy.
void prefer_passive_openmp_wait(int argc, char** argv) {
#if defined(__linux__)
  if (argc < 2 || std::getenv("OMP_WAIT_POLICY") != nullptr) return;
  if (std::strcmp(argv[1], "repose") != 0 && std::strcmp(argv[1], "bench-dem") != 0) return;
  if (::setenv("OMP_WAIT_POLICY", "passive", 1) != 0) return;
  ::execv("/proc/self/exe", argv);
#else
  (void)argc;
  (void)argv;
#endif
}

/// Levenshtein distance of a and b (for "did you mean").
std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diag = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}

/// "--name" for every long option of `a` and of the apps above it (the global flags).
std::vector<std::string> long_options(const CLI::App* a) {
  std::vector<std::string> names{"--help"};
  for (; a; a = a->get_parent())
    for (const CLI::Option* o : a->get_options())
      for (const std::string& n : o->get_lnames()) names.push_back("--" + n);
  return names;
}

/// The first word of the command line that looks like a long option and is none of `known`
/// (the part before an '=' counts), or "" when every one is known.
std::string first_unknown_option(int argc, char** argv, const std::vector<std::string>& known) {
  for (int k = 1; k < argc; ++k) {
    const std::string word = argv[k];
    if (word.rfind("--", 0) != 0 || word.size() == 2) continue;
    const std::string name = word.substr(0, word.find('='));
    if (std::find(known.begin(), known.end(), name) == known.end()) return name;
  }
  return {};
}

/// "unknown option --gama; did you mean --gamma?" (a suggestion within two edits), or ""
/// when the parse error is not about an unknown option.
std::string unknown_option_message(const CLI::App* sub, const CLI::App& app, int argc, char** argv) {
  const std::vector<std::string> known = long_options(sub ? sub : &app);
  const std::string name = first_unknown_option(argc, argv, known);
  if (name.empty()) return {};
  std::string best;
  std::size_t best_d = 3;
  for (const std::string& k : known) {
    const std::size_t d = edit_distance(name, k);
    if (d < best_d) { best_d = d; best = k; }
  }
  return "unknown option " + name + (best.empty() ? std::string() : "; did you mean " + best + "?");
}

}  // namespace cli_main

int main(int argc, char** argv) {
  namespace cli = capillary_cli;
  cli_main::prefer_passive_openmp_wait(argc, argv);
  CLI::App app{"capillary " CAPILLARY_VERSION_STRING
               ": liquid-bridge (capillary) force laws and the Bond-number / repose-angle predictor.\n"
               "Values take a unit or are plain SI numbers; output is one JSON object in SI units.",
               "capillary"};
  app.set_version_flag("--version", "capillary " CAPILLARY_VERSION_STRING);  // GNU: name and version
  app.require_subcommand(1);
  app.fallthrough();
  // Inherited by every subcommand's options: an option given twice takes its last value.
  app.option_defaults()->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);  // global flags (--pretty) are accepted after the subcommand too
  bool pretty = false;
  app.add_flag("--pretty", pretty, "Pretty-print the JSON output (indent 2)");

  std::vector<cli::command> commands = cli::commands();
  std::sort(commands.begin(), commands.end(),
            [](const cli::command& a, const cli::command& b) { return a.name < b.name; });
  std::vector<std::pair<CLI::App*, cli::run_callback>> runs;
  for (const cli::command& c : commands) {
    CLI::App* sub = app.add_subcommand(c.name, c.description);
    runs.emplace_back(sub, c.setup(*sub));
  }

  // An unknown first word would otherwise read "A subcommand is required".
  if (argc > 1 && argv[1][0] != '-') {
    std::string valid;
    bool known = false;
    for (const cli::command& c : commands) {
      known = known || c.name == argv[1];
      valid += (valid.empty() ? "" : ", ") + c.name;
    }
    if (!known) return cli::report_bad_input(std::string("invalid subcommand = '") + argv[1] + "': valid values are " + valid);
  }

  const auto parsed_name = [&app]() -> std::string {
    for (const CLI::App* s : app.get_subcommands()) return s->get_name();
    return {};
  };
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == static_cast<int>(CLI::ExitCodes::Success)) return app.exit(e);  // --help, --version
    cli::current_command() = parsed_name();
    const CLI::App* sub = nullptr;
    for (const CLI::App* s : app.get_subcommands()) sub = s;
    if (dynamic_cast<const CLI::ExtrasError*>(&e)) {
      const std::string unknown = cli_main::unknown_option_message(sub, app, argc, argv);
      if (!unknown.empty()) return cli::report_bad_input(unknown + " (see --help)");
    }
    return cli::report_bad_input(std::string(e.what()) + " (see --help)");
  }
  if (pretty) cli::output().indent = 2;

  for (auto& [sub, run] : runs) {
    if (!sub->parsed()) continue;
    cli::current_command() = sub->get_name();
    for (const std::string& w : cli::deprecation_warnings(sub->get_name(), std::vector<std::string>(argv + 1, argv + argc)))
      cli::warn(w);
    try {
      return run();
    } catch (const capillary::invalid_argument& e) {  // the library's validation
      return cli::report_bad_input(e.what());
    } catch (const cli::bad_input& e) {
      return cli::report_bad_input(e.what());
    } catch (const cli::quantity_error& e) {
      return cli::report_bad_input(e.what());
    } catch (const cli::internal_error& e) {
      std::cerr << cli::message_prefix() << "internal error: " << cli::one_line(e.what()) << '\n';
      return cli::exit_internal;
    } catch (const std::exception& e) {
      std::cerr << cli::message_prefix() << "error: " << cli::one_line(e.what()) << '\n';
      return cli::exit_internal;
    }
  }
  return cli::report_bad_input("no subcommand given (see --help)");
}
