// A run's output directory as a transaction: owned by one process (a lock), cleared of an
// earlier run's files before the first write, marked by status.json from then on
// ("running", then "complete" with the size of every file, or "failed" with the error).
// Readers (report, sweep) take only complete runs and check what they read.
#pragma once

#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

namespace hebbsim {

// An flock(2) on `path` (created when missing), held while this lives. Throws ConfigError
// naming `what` when another process holds it.
class FileLock {
 public:
  FileLock(const std::string& path, bool exclusive, const std::string& what);
  ~FileLock();
  FileLock(const FileLock&) = delete;
  FileLock& operator=(const FileLock&) = delete;

 private:
  int fd_ = -1;
};

class RunDir {
 public:
  // Takes `dir` (created when missing). Refuses a directory another process writes into,
  // and one holding files that no hebbsim run wrote; removes an earlier run's files; writes
  // status.json "running".
  explicit RunDir(const std::string& dir);
  void complete();                      // status.json "complete", with every file's size
  void fail(const std::string& error);  // status.json "failed" (as far as the disk allows)

 private:
  std::string dir_;
  std::unique_ptr<FileLock> lock_;
};

// A JSON file (at most `max_bytes`); a syntax error is a ConfigError at FILE:LINE:COL.
nlohmann::json read_json_file(const std::string& path, std::size_t max_bytes = 16 << 20);

// What a complete run says: per phase, successes and attempts, checked against each other
// and against attempts.csv. Throws std::runtime_error naming the file and what is wrong
// (not complete, k > n, disagreeing files).
std::vector<std::pair<std::string, std::pair<int, int>>> checked_phase_counts(
    const std::string& dir);

}  // namespace hebbsim
