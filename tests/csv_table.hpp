// Rows of a test table (tests/tables/*.csv): a header line, then one case per line; blank
// lines and lines starting with '#' are skipped. Cells are read by column name.
#pragma once

#include <cctype>
#include <fstream>
#include <map>
#include <ostream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace hebbsim::testing {

class CsvRow {
 public:
  CsvRow(std::map<std::string, std::string> cells, int line)
      : cells_(std::move(cells)), line_(line) {}
  const std::string& str(const std::string& column) const {
    auto it = cells_.find(column);
    if (it == cells_.end()) throw std::out_of_range("no column " + column);
    return it->second;
  }
  // Prose or YAML in a cell: cells cannot hold commas, so the table writes ';' for them.
  std::string text(const std::string& column) const {
    std::string s = str(column);
    for (char& c : s)
      if (c == ';') c = ',';
    return s;
  }
  double num(const std::string& column) const { return std::stod(str(column)); }
  int integer(const std::string& column) const { return std::stoi(str(column)); }
  // A space-separated list of integers ("" = none).
  std::vector<int> ints(const std::string& column) const {
    std::vector<int> out;
    std::istringstream in(str(column));
    for (int v; in >> v;) out.push_back(v);
    return out;
  }
  int line() const { return line_; }

 private:
  std::map<std::string, std::string> cells_;
  int line_;
};

// How GoogleTest shows a row (a test's parameter): where it is in its table.
inline void PrintTo(const CsvRow& row, std::ostream* os) { *os << "line " << row.line(); }

// A test's name from a row: its `column` cell (without an extension) as an identifier, and
// its line, since one cell may stand in several rows.
inline std::string test_name(const CsvRow& row, const std::string& column) {
  std::string cell = row.str(column);
  if (const size_t dot = cell.rfind('.'); dot != std::string::npos && dot > 0) cell.resize(dot);
  std::string name;
  for (char c : cell) name += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
  return name + "_line" + std::to_string(row.line());
}

inline std::vector<CsvRow> read_table(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open table " + path);
  auto split = [](const std::string& line) {
    std::vector<std::string> cells;
    std::string cell;
    std::istringstream s(line);
    while (std::getline(s, cell, ',')) {
      const auto b = cell.find_first_not_of(" \t"), e = cell.find_last_not_of(" \t\r");
      cells.push_back(b == std::string::npos ? "" : cell.substr(b, e - b + 1));
    }
    if (!line.empty() && line.back() == ',') cells.emplace_back();
    return cells;
  };
  std::vector<std::string> header;
  std::vector<CsvRow> rows;
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    if (line.find_first_not_of(" \t\r") == std::string::npos || line[0] == '#') continue;
    std::vector<std::string> cells = split(line);
    if (header.empty()) {
      header = cells;
      continue;
    }
    if (cells.size() != header.size())
      throw std::runtime_error(path + ":" + std::to_string(number) + ": " +
                               std::to_string(cells.size()) + " cells, header has " +
                               std::to_string(header.size()));
    std::map<std::string, std::string> named;
    for (size_t i = 0; i < cells.size(); ++i) named[header[i]] = cells[i];
    rows.emplace_back(std::move(named), number);
  }
  if (rows.empty()) throw std::runtime_error("table " + path + " has no rows");
  return rows;
}

}  // namespace hebbsim::testing
