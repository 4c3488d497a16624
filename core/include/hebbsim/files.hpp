// Files that hostile paths cannot hang and failed writes cannot half-destroy: reads take
// regular files only and are bounded; final files are written whole under a temporary name
// and renamed; logs grow by whole rows. Every error names the real file and the reason.
#pragma once

#include <cstddef>
#include <hebbsim/export.hpp>
#include <stdexcept>
#include <string>

namespace hebbsim {

// A file that could not be read or written; what() is "FILE: reason".
class HEBBSIM_API FileError : public std::runtime_error {
 public:
  FileError(const std::string& path, const std::string& reason);
  ~FileError() override;  // out of line: the vtable lives in libhebbsim
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

// The whole of `path`. Refuses what is not a regular file (a device such as /dev/zero, a
// FIFO, a directory) and a file longer than `max_bytes`, without reading it.
HEBBSIM_API std::string read_file(const std::string& path, std::size_t max_bytes);

// `bytes` into `path`, whole or not at all: written to a temporary beside it, flushed to
// the disk, renamed over `path`. On failure `path` keeps what it had.
HEBBSIM_API void write_file_atomically(const std::string& path, const std::string& bytes);

// Names that become file and directory names (experiments, plugin instances, phases,
// studies): 1 to 64 of [A-Za-z0-9_.-], not starting with '.'. Never "..", never a '/'.
HEBBSIM_API bool is_safe_name(const std::string& name);
inline constexpr const char* kSafeNameRule =
    "1 to 64 letters, digits, '_', '-' or '.', not starting with '.'";

// A CSV (or any line-based) log that grows by whole rows: rows are collected with add() and
// written by flush() in one go; when the disk refuses them, the file is cut back to its last
// whole row and FileError names it.
class HEBBSIM_API AppendFile {
 public:
  AppendFile() = default;
  explicit AppendFile(const std::string& path);  // created empty (truncated)
  ~AppendFile();
  AppendFile(AppendFile&& other) noexcept;
  AppendFile& operator=(AppendFile&& other) noexcept;
  AppendFile(const AppendFile&) = delete;
  AppendFile& operator=(const AppendFile&) = delete;

  void add(const std::string& rows) { pending_ += rows; }
  void flush();
  const std::string& path() const { return path_; }

 private:
  std::string path_, pending_;
  int fd_ = -1;
  long long size_ = 0;  // bytes of whole rows on disk
};

}  // namespace hebbsim
