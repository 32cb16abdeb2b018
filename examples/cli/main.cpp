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

namespace cli_main {  // named, not anonymous: the light CLI files are compiled as one unit (CMakeLists.txt)

/// The DEM commands run their OpenMP threads with OMP_WAIT_POLICY=passive unless the caller
/// chose a policy. With GCC's default (spin, then sleep) a thread waiting at the force pass's
/// hand-over spins on a core that the other thread, or another process on a shared machine,
/// needs: measured on the 2-core VM, a loaded machine ran the paper preset at 5e5
/// particle-steps/s with 2 spinning threads and 2.4e6 with passive ones (docs/performance.md).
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

}  // namespace cli_main

int main(int argc, char** argv) {
  namespace cli = capillary_cli;
  cli_main::prefer_passive_openmp_wait(argc, argv);
  CLI::App app{"capillary " CAPILLARY_VERSION_STRING
               ": liquid-bridge (capillary) force laws and the Bond-number / repose-angle predictor.\n"
               "Values take a unit or are plain SI numbers; output is one JSON object in SI units.",
               "capillary"};
  app.set_version_flag("--version", CAPILLARY_VERSION_STRING);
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
    return cli::report_bad_input(std::string(e.what()) + " (see --help)");
  }
  if (pretty) cli::output().indent = 2;

  for (auto& [sub, run] : runs) {
    if (!sub->parsed()) continue;
    cli::current_command() = sub->get_name();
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
