// SPDX-License-Identifier: MIT
/// \file
/// \brief CSV batch mode shared by `force --csv` and `meniscus --csv`: comma-separated, no
///        quoting (the inputs are numbers); a header naming the columns, each row echoed with
///        the command's result columns appended, errors naming the file and the line.
#pragma once

#include "diagnostics.hpp"
#include "quantity_parse.hpp"

#include <capillary/errors.hpp>

#include <cstddef>
#include <fstream>
#include <iostream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

namespace capillary_cli {

/// Cells of one CSV line; a trailing comma gives a trailing empty cell.
inline std::vector<std::string> split_csv(const std::string& line) {
  std::vector<std::string> out;
  std::string cell;
  std::istringstream is(line);
  while (std::getline(is, cell, ',')) out.push_back(cell);
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

/// The text without leading and trailing blanks and tabs.
inline std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t");
  if (b == std::string::npos) return {};
  return s.substr(b, s.find_last_not_of(" \t") - b + 1);
}

/// One data row, its cells looked up by column name (the batch's required and optional
/// columns, in the order given to run_csv_batch).
class csv_row {
 public:
  csv_row(const std::vector<std::string>& cells, const std::vector<std::size_t>& index) : cells_(cells), index_(index) {}
  /// Cell of column k (required or optional, in declaration order); "" for an absent optional one.
  const std::string& operator[](std::size_t k) const {
    static const std::string empty;
    return index_[k] == npos ? empty : cells_[index_[k]];
  }
  static constexpr std::size_t npos = std::numeric_limits<std::size_t>::max();

 private:
  const std::vector<std::string>& cells_;
  const std::vector<std::size_t>& index_;
};

/// The CSV batch loop of the CLI. `path` is a file or "-" (stdin). The header must name every
/// column of `required` (any order, other columns are kept and echoed); `optional` columns may
/// be absent. Each data row is echoed with "," + row(csv_row) appended; the output header gets
/// "," + appended_header. Blank lines are skipped, CRLF accepted. Bad input (missing column,
/// wrong field count, an invalid value: capillary::invalid_argument or quantity_error from
/// `row`) fails with the source and line number; nothing is printed unless every row is good.
template <class RowFn>
int run_csv_batch(const std::string& path, const std::vector<std::string>& required,
                  const std::vector<std::string>& optional, const std::string& appended_header, RowFn&& row) {
  std::ifstream file;
  std::istream* in = &std::cin;
  const std::string source = path == "-" ? std::string("<stdin>") : path;
  if (path != "-") {
    file.open(path);
    if (!file) fail("invalid csv = '" + path + "': cannot open the file for reading");
    in = &file;
  }
  std::string names;
  for (const std::string& c : required) names += (names.empty() ? "" : ",") + c;
  std::vector<std::string> columns = required;
  columns.insert(columns.end(), optional.begin(), optional.end());
  std::vector<std::size_t> index(columns.size(), csv_row::npos);
  std::size_t n_fields = 0, line_no = 0;
  bool header_seen = false;
  std::string line, out;
  while (std::getline(*in, line)) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (trim(line).empty()) continue;
    const std::vector<std::string> cells = split_csv(line);
    const std::string where = " (" + source + " line " + std::to_string(line_no) + ")";
    if (!header_seen) {
      header_seen = true;
      n_fields = cells.size();
      for (std::size_t i = 0; i < cells.size(); ++i)
        for (std::size_t c = 0; c < columns.size(); ++c)
          if (trim(cells[i]) == columns[c]) index[c] = i;
      for (std::size_t c = 0; c < required.size(); ++c)
        if (index[c] == csv_row::npos)
          fail("invalid csv header: column '" + required[c] + "' is missing; the header must name " + names + where);
      out += line + "," + appended_header + "\n";
      continue;
    }
    if (cells.size() != n_fields)
      fail("invalid csv row: " + std::to_string(cells.size()) + " fields, the header has " + std::to_string(n_fields) +
           where);
    try {
      out += line + "," + row(csv_row(cells, index)) + "\n";
    } catch (const capillary::invalid_argument& e) {
      fail(e.what() + where);
    } catch (const quantity_error& e) {
      fail(e.what() + where);
    }
  }
  if (!header_seen) fail("invalid csv = '" + path + "': empty, expected a header " + names);
  std::cout << out;
  return 0;
}

}  // namespace capillary_cli
