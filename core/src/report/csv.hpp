// The CSV files hebbsim writes (header row, RFC 4180 quoting): csv_field writes a field,
// CsvTable reads a file back through the door (files.hpp).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace hebbsim {

// A field as CSV writes it: quoted when it holds a comma, a quote or a line break.
std::string csv_field(const std::string& s);

class CsvTable {
 public:
  // At most kMaxBytes. A ConfigError naming the file (and its line) when it cannot be read
  // or is not a table: a row with more fields than the header, a quote that never ends.
  static CsvTable read(const std::string& path);
  static constexpr std::uint64_t kMaxBytes = std::uint64_t(256) << 20;

  const std::vector<std::string>& header() const { return header_; }
  size_t rows() const { return row_start_.size(); }
  bool has(const std::string& column) const { return index(column) >= 0; }
  std::string at(size_t row, const std::string& column) const;
  // NaN when empty; anything else that is not a number is an error naming file and line.
  double number(size_t row, const std::string& column) const;

 private:
  int index(const std::string& column) const;
  // Every field of every row in one buffer: a field is [start, start + size) of text_, a
  // row its fields from row_start_[row] (8 bytes a field, whatever the file holds).
  struct Field {
    std::uint32_t start, size;
  };
  std::string path_, text_;
  std::vector<std::string> header_;
  std::vector<Field> fields_;
  std::vector<std::uint32_t> row_start_;
  std::vector<int> lines_;  // the file's line of each row
};

}  // namespace hebbsim
