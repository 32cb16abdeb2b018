// SPDX-License-Identifier: MIT
// The CLI's readers of user files: the LAMMPS data reader of `bench-dem --bed` returns what
// the file says and refuses, naming the line, what the benchmark cannot run on; the CSV batch
// reader of `force --csv` / `meniscus --csv` echoes every row with its result and names the
// source and line of a bad one. Expected values are the numbers written in the inputs.
#include "csv.hpp"
#include "lammps_data.hpp"

#include <catch2/catch.hpp>

#include <sstream>
#include <string>
#include <vector>

namespace readers_test {  // one namespace per file: tests/CMakeLists.txt builds each target as one unit

namespace cli = capillary_cli;
using Catch::Matchers::Contains;

namespace {
const std::string data_header =
    "LAMMPS data file via write_data\n\n2 atoms\n1 atom types\n\n-0.03 0.03 xlo xhi\n\nAtoms # sphere\n\n";
}

TEST_CASE("LAMMPS data: atoms and velocities as written", "[cli][lammps]") {
  const std::string text = data_header +
                           "1 1 0.00225 2500 0.001 -0.002 0.003 0 0 0\n"
                           "5 1 0.002 2400 4e-3 5e-3 6e-3 0 0 0\r\n"
                           "\nVelocities\n\n5 0.1 0.2 0.3 1 2 3\n";
  const std::vector<cli::lammps_bead> b = cli::parse_lammps_data(text, "bed");
  REQUIRE(b.size() == 2);
  CHECK(b[0].d == 0.00225);
  CHECK(b[0].rho == 2500);
  CHECK(b[0].z == 0.003);
  CHECK(b[0].v[0] == 0);
  CHECK(b[1].x == 4e-3);
  CHECK(b[1].v[2] == 0.3);
  CHECK(b[1].om[1] == 2);
}

TEST_CASE("LAMMPS data: what the benchmark cannot run on is refused with the line", "[cli][lammps]") {
  const auto refusal = [](const std::string& atoms) {
    try {
      (void)cli::parse_lammps_data(data_header + atoms, "bed");
    } catch (const cli::bad_input& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  CHECK_THAT(refusal("1 1 0 2500 0 0 0\n"), Contains("invalid diameter") && Contains("bed line 10"));
  CHECK_THAT(refusal("1 1 -1e-3 2500 0 0 0\n"), Contains("invalid diameter"));
  CHECK_THAT(refusal("1 1 1e-3 0 0 0 0\n"), Contains("invalid density"));
  CHECK_THAT(refusal("1 1 1e-3 2500 0 0\n"), Contains("bad Atoms line"));
  CHECK_THAT(refusal("1 1 1e-3 2500 0 0 0\n1 1 1e-3 2500 1 0 0\n"), Contains("atom id 1 given twice"));
  CHECK_THAT(refusal("1 1 1e-3 2500 0 0 0\n\nVelocities\n\n2 0 0 0 0 0 0\n"), Contains("unknown atom id 2"));
  CHECK_THAT(refusal("1 1 1e-3 2500 0 0 0\n\nVelocities\n\n1 0 0\n"), Contains("bad Velocities line"));
  CHECK_THAT(refusal(""), Contains("no atoms in bed"));
}

TEST_CASE("CSV batch: rows echoed with the result, blank lines skipped, bad rows named", "[cli][csv]") {
  const auto run = [](const std::string& text) {
    std::istringstream in(text);
    return cli::read_csv_batch(in, "in.csv", {"a", "b"}, {"c"}, "sum", [](const cli::csv_row& r) {
      const double c = r[2].empty() ? 0.0 : cli::parse_quantity(r[2], cli::quantity_kind::length, "c");
      return cli::exact_text(cli::parse_quantity(r[0], cli::quantity_kind::length, "a") +
                             cli::parse_quantity(r[1], cli::quantity_kind::length, "b") + c);
    });
  };
  CHECK(run("b,a\n1,2\r\n\n  \n3mm,4 mm\n") == "b,a,sum\n1,2,3\n3mm,4 mm,0.0070000000000000001\n");
  CHECK(run("a,b,c\n1,2,0.5\n") == "a,b,c,sum\n1,2,0.5,3.5\n");
  CHECK_THROWS_WITH(run("a,c\n1,2\n"), Contains("column 'b' is missing") && Contains("in.csv line 1"));
  CHECK_THROWS_WITH(run("a,b\n1,2,3\n"), Contains("3 fields, the header has 2") && Contains("in.csv line 2"));
  CHECK_THROWS_WITH(run("a,b\n1,2\n1,2furlong\n"), Contains("unknown unit 'furlong'") && Contains("in.csv line 3"));
  CHECK_THROWS_WITH(run("\n\n"), Contains("empty, expected a header a,b"));
}

}  // namespace readers_test
