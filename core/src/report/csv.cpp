#include "report/csv.hpp"

#include <cmath>
#include <hebbsim/files.hpp>
#include <sstream>
#include <stdexcept>

namespace hebbsim {

namespace {

// Splits one record; a quoted field may contain commas and doubled quotes.
std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out(1);
  bool quoted = false;
  for (size_t i = 0; i < line.size(); ++i) {
    char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"')
        out.back() += '"', ++i;
      else if (c == '"')
        quoted = false;
      else
        out.back() += c;
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      out.emplace_back();
    } else if (c != '\r') {
      out.back() += c;
    }
  }
  return out;
}

}  // namespace

CsvTable CsvTable::read(const std::string& path) {
  std::istringstream in(read_file(path, std::size_t(1) << 30));
  CsvTable t;
  std::string line;
  if (std::getline(in, line)) t.header_ = split(line);
  while (std::getline(in, line))
    if (!line.empty()) t.rows_.push_back(split(line));
  return t;
}

int CsvTable::index(const std::string& column) const {
  for (size_t i = 0; i < header_.size(); ++i)
    if (header_[i] == column) return static_cast<int>(i);
  return -1;
}

const std::string& CsvTable::at(size_t row, const std::string& column) const {
  static const std::string empty;
  int i = index(column);
  if (i < 0) throw std::runtime_error("no column '" + column + "'");
  const auto& r = rows_.at(row);
  return static_cast<size_t>(i) < r.size() ? r[i] : empty;
}

double CsvTable::number(size_t row, const std::string& column) const {
  const std::string& s = at(row, column);
  return s.empty() ? std::nan("") : std::stod(s);
}

}  // namespace hebbsim
