// SPDX-License-Identifier: MIT
/// \file
/// \brief The CLI's own bad-input error (command.hpp: exit code 2, one line on stderr).
///        Standard library only, for the readers that the fuzz harnesses build without CLI11.
#pragma once

#include <stdexcept>
#include <string>

namespace capillary_cli {

/// Bad input found by the CLI itself (not by the library's validate()).
class bad_input : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

[[noreturn]] inline void fail(const std::string& message) { throw bad_input(message); }

}  // namespace capillary_cli
