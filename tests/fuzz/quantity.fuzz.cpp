// SPDX-License-Identifier: MIT
// libFuzzer harness: the CLI's unit-aware value parser (examples/cli/quantity_parse.hpp) on
// arbitrary text, for every quantity kind. It must return {ok, value} or {false, message}
// and never crash; what it accepts must round-trip: the value printed by exact_text() parses
// back (as a plain SI number of the same kind) to the same double, bit for bit.
#include "quantity_parse.hpp"

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <string>
#include <string_view>

namespace cli = capillary_cli;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  constexpr cli::quantity_kind kinds[] = {
      cli::quantity_kind::length,       cli::quantity_kind::volume,       cli::quantity_kind::surface_tension,
      cli::quantity_kind::angle,        cli::quantity_kind::fraction,     cli::quantity_kind::mass_density,
      cli::quantity_kind::acceleration, cli::quantity_kind::time,         cli::quantity_kind::speed,
      cli::quantity_kind::mass,         cli::quantity_kind::pressure,     cli::quantity_kind::viscosity,
      cli::quantity_kind::number};
  for (const cli::quantity_kind k : kinds) {
    double v = 0;
    const auto [ok, message] = cli::try_parse_quantity(text, k, "value", v);
    if (!ok) {
      if (message.empty()) std::abort();  // a refusal always says why
      continue;
    }
    const std::string printed = cli::exact_text(v);
    double back = 0;
    if (!cli::try_parse_quantity(printed, k, "value", back, 1.0).first) std::abort();  // plain SI, angles too
    if (std::isnan(v) ? !std::isnan(back) : std::memcmp(&v, &back, sizeof v) != 0) std::abort();
  }
  return 0;
}
