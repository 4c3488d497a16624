// Reading the CSV files hebbsim writes (header row, RFC 4180 quoting).
#pragma once

#include <string>
#include <vector>

namespace hebbsim {

class CsvTable {
 public:
  static CsvTable read(const std::string& path);  // throws when the file cannot be read

  const std::vector<std::string>& header() const { return header_; }
  size_t rows() const { return rows_.size(); }
  bool has(const std::string& column) const { return index(column) >= 0; }
  const std::string& at(size_t row, const std::string& column) const;
  double number(size_t row, const std::string& column) const;  // NaN when empty

 private:
  int index(const std::string& column) const;
  std::vector<std::string> header_;
  std::vector<std::vector<std::string>> rows_;
};

}  // namespace hebbsim
