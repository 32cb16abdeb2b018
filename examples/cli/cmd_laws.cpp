// SPDX-License-Identifier: MIT
/// \file
/// \brief `capillary laws`: every force law (citation, validity, default rupture, parameters)
///        and every rupture criterion, from capillary::all_laws / all_rupture_criteria.
#include "command.hpp"
#include "law_table.hpp"

#include <iostream>
#include <memory>
#include <string>

namespace cli_laws {  // named, not anonymous: the CLI files are compiled as one unit (CMakeLists.txt)

namespace cli = capillary_cli;

cli::run_callback setup(CLI::App& sub) {
  auto text = std::make_shared<bool>(false);
  sub.add_flag("--text", *text, "A readable table instead of JSON");
  sub.footer("JSON: {\"laws\": [{name, citation_key, citation, validity, default_rupture, parameters}],\n"
             "       \"rupture_criteria\": [{name, citation_key, citation}]}");
  return [text]() -> int {
    if (*text) {
      for (const cli::law_entry& l : cli::law_table()) {
        std::cout << l.name << "\n  citation:  " << l.citation << "\n  validity:  " << l.validity
                  << "\n  rupture:   " << l.default_rupture << " (default)\n  parameters:";
        if (l.default_parameters.empty()) std::cout << " none";
        for (auto it = l.default_parameters.begin(); it != l.default_parameters.end(); ++it)
          std::cout << ' ' << it.key() << " = " << it.value().dump();
        std::cout << "\n";
      }
      std::cout << "rupture criteria:\n";
      for (const cli::rupture_entry& r : cli::rupture_table()) std::cout << "  " << r.name << ": " << r.citation << "\n";
      return 0;
    }
    cli::json laws = cli::json::array(), rupture = cli::json::array();
    for (const cli::law_entry& l : cli::law_table())
      laws.push_back({{"name", l.name},
                      {"citation_key", l.citation_key},
                      {"citation", l.citation},
                      {"validity", l.validity},
                      {"default_rupture", l.default_rupture},
                      {"parameters", l.default_parameters}});
    for (const cli::rupture_entry& r : cli::rupture_table())
      rupture.push_back({{"name", r.name}, {"citation_key", r.citation_key}, {"citation", r.citation}});
    cli::print_json({{"laws", laws}, {"rupture_criteria", rupture}});
    return 0;
  };
}

const cli::register_command reg{"laws", "List the force laws and rupture criteria", setup};

}  // namespace cli_laws
