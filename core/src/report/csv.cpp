#include "report/csv.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <hebbsim/config.hpp>
#include <hebbsim/files.hpp>

namespace hebbsim {

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\r\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

CsvTable CsvTable::read(const std::string& path) {
  InputFile file(path, kMaxBytes);
  // Fields cost 8 bytes each and rows 12 beside the text: ten times the file at most.
  ParseBudget budget = file.budget(10, 1 << 20);
  const std::string raw = file.read_all();
  CsvTable t;
  t.path_ = path;
  t.text_.reserve(raw.size());
  std::vector<Field> record{{0, 0}};
  bool quoted = false, any = false;
  int line = 1, record_line = 1;
  auto end_record = [&] {
    const bool empty = !any && record.size() == 1 && record[0].size == 0;
    if (t.header_.empty() && t.row_start_.empty()) {
      for (const Field& f : record) t.header_.push_back(t.text_.substr(f.start, f.size));
    } else if (!empty) {
      if (record.size() > t.header_.size())
        throw ConfigError({path, record_line, 1}, "a row of " + std::to_string(record.size()) +
                                                      " fields, the header has " +
                                                      std::to_string(t.header_.size()));
      budget.take(12, "a CSV row");
      t.row_start_.push_back(static_cast<std::uint32_t>(t.fields_.size()));
      t.fields_.insert(t.fields_.end(), record.begin(), record.end());
      t.lines_.push_back(record_line);
    }
    const auto at = static_cast<std::uint32_t>(t.text_.size());
    record.assign(1, Field{at, 0});
    any = false;
    record_line = line;
  };
  for (size_t i = 0; i < raw.size(); ++i) {
    const char c = raw[i];
    if (c == '\n') ++line;
    if (quoted) {
      if (c == '"' && !(i + 1 < raw.size() && raw[i + 1] == '"')) {
        quoted = false;
        continue;
      }
      if (c == '"') ++i;  // a doubled quote is one quote
      t.text_ += c;
      ++record.back().size;
      continue;
    }
    if (c == '"') {
      quoted = any = true;
    } else if (c == ',') {
      budget.take(8, "a CSV field");
      record.push_back({static_cast<std::uint32_t>(t.text_.size()), 0});
    } else if (c == '\n') {
      end_record();
    } else if (c != '\r') {
      t.text_ += c;
      ++record.back().size;
      any = true;
    }
  }
  if (quoted) throw ConfigError({path, record_line, 1}, "a quoted field that never ends");
  end_record();
  return t;
}

int CsvTable::index(const std::string& column) const {
  for (size_t i = 0; i < header_.size(); ++i)
    if (header_[i] == column) return static_cast<int>(i);
  return -1;
}

std::string CsvTable::at(size_t row, const std::string& column) const {
  const int i = index(column);
  if (i < 0) throw ConfigError({path_, 1, 1}, "no column '" + column + "'");
  const std::uint32_t first = row_start_.at(row);
  const std::uint32_t end = row + 1 < row_start_.size()
                                ? row_start_[row + 1]
                                : static_cast<std::uint32_t>(fields_.size());
  if (first + static_cast<std::uint32_t>(i) >= end) return "";
  const Field f = fields_[first + static_cast<std::uint32_t>(i)];
  return text_.substr(f.start, f.size);
}

double CsvTable::number(size_t row, const std::string& column) const {
  const std::string s = at(row, column);
  if (s.empty()) return std::nan("");
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(s.c_str(), &end);
  if (end != s.c_str() + s.size() || errno == ERANGE)
    throw ConfigError({path_, lines_.at(row), 1},
                      "column '" + column + "' holds '" + s + "', not a number");
  return v;
}

}  // namespace hebbsim
