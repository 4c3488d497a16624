// The two doors of every file hebbsim touches.
//
// In: every reader opens its file through InputFile. After links are followed it must be a
// regular file (not /dev/zero, a FIFO, a socket, a directory) no longer than the reader's
// limit; it is opened without blocking, and the parser gets a budget proportional to its
// size (ParseBudget): no input makes a reader allocate more than the input can justify.
// Refusals are ConfigErrors naming the file, so every command exits 2 on them.
//
// Out: every artefact is written under its staging name (staging_path) and renamed into
// place only when whole (StagedOutput, write_file_atomically): what was at the path before
// is untouched until then. Logs that grow while a run goes (attempts.csv) grow by whole rows
// (AppendFile).
#pragma once

#include <cstddef>
#include <cstdint>
#include <hebbsim/export.hpp>
#include <stdexcept>
#include <string>

namespace hebbsim {

// A file that could not be written; what() is "FILE: reason".
class HEBBSIM_API FileError : public std::runtime_error {
 public:
  FileError(const std::string& path, const std::string& reason);
  ~FileError() override;  // out of line: the vtable lives in libhebbsim
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

// What a parser may build from one input: a number of bytes fixed from the input's size.
class HEBBSIM_API ParseBudget {
 public:
  ParseBudget(std::string path, std::uint64_t bytes) : path_(std::move(path)), left_(bytes) {}
  // Charges `bytes` for `what` ("data/demo_0/time: 2147483648 samples"); a ConfigError
  // naming the file when the budget cannot pay, before anything is allocated.
  void take(std::uint64_t bytes, const std::string& what);
  std::uint64_t left() const { return left_; }

 private:
  std::string path_;
  std::uint64_t left_;
};

// One file opened for reading through the door (see above). Move-only; closes itself.
class HEBBSIM_API InputFile {
 public:
  InputFile(const std::string& path, std::uint64_t max_bytes);
  ~InputFile();
  InputFile(InputFile&& other) noexcept;
  InputFile& operator=(InputFile&&) = delete;
  InputFile(const InputFile&) = delete;
  InputFile& operator=(const InputFile&) = delete;

  const std::string& path() const { return path_; }
  std::uint64_t size() const { return size_; }
  int fd() const { return fd_; }  // for a library that reads the file itself
  // The whole file. One that grew past the limit since it was opened is refused.
  std::string read_all();
  // `per_byte` bytes per byte of the file, plus `slack`.
  ParseBudget budget(double per_byte, std::uint64_t slack) const;

 private:
  std::string path_;
  int fd_ = -1;
  std::uint64_t size_ = 0, max_bytes_ = 0;
};

// The whole of `path`, through InputFile.
HEBBSIM_API std::string read_file(const std::string& path, std::size_t max_bytes);

// Where an artefact is written until it is whole: beside it, "NAME.partial.EXT" for a file
// ("demos.h5" -> "demos.partial.h5"), "NAME.partial" for a directory.
HEBBSIM_API std::string staging_path(const std::string& path, bool directory = false);

// An artefact written at staging() and put at path() by commit(): flushed to the disk, then
// renamed (a directory is exchanged with the one there, which is then removed), the parent
// directory flushed. Without commit() (a failure, a signal) the staging is left to look at
// and path() keeps what it had.
class HEBBSIM_API StagedOutput {
 public:
  explicit StagedOutput(std::string path, bool directory = false);
  // Staged under another name than staging_path's (a sweep's run, staged per rank).
  StagedOutput(std::string path, std::string staging, bool directory)
      : path_(std::move(path)), staging_(std::move(staging)), directory_(directory) {}
  const std::string& path() const { return path_; }
  const std::string& staging() const { return staging_; }
  void commit();  // throws FileError

 private:
  std::string path_, staging_;
  bool directory_;
};

// `bytes` into `path`, whole or not at all (a StagedOutput of one file).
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
