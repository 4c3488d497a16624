// A run's output directory as a transaction. Planned first, touching nothing (every check
// that can refuse runs then); taken by one process (a lock) once the run is set up; marked
// by status.json from its first write ("running", then "complete" with every file's size and
// hash, "failed" with the error, or "interrupted" with the signal). An earlier complete run
// in the directory stays untouched until this one completes: the run is written into
// DIR.partial and exchanged with DIR at once. Readers (report, sweep) take only complete
// runs and check what they read against status.json.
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
  // Plans a run into `dir` from what is there now, writing nothing. Refuses (ConfigError)
  // a path that is not a directory, the working directory or one holding it, and a
  // directory holding files no hebbsim run wrote.
  explicit RunDir(const std::string& dir);
  ~RunDir();
  const std::string& path() const { return dir_; }  // absolute
  // Where the run writes: `dir`, or DIR.partial when `dir` holds a complete run.
  const std::string& writes_into() const { return writes_into_; }
  // Where an artefact (--record, --video) goes: a path inside `dir` into writes_into() with
  // the rest of the run, any other where it is. Refuses (ConfigError at `option`) a path
  // that cannot be written: a directory, or outside the run in a directory that is not
  // there or not writable.
  std::string place(const std::string& artefact, const std::string& option) const;
  // Once every check passed: the lock, an earlier unfinished run's files removed,
  // status.json "running". Refuses a directory another process writes into.
  void take();
  void complete();                            // status.json "complete", then in place
  void fail(const std::string& error);        // status.json "failed" (as far as the disk allows)
  void interrupt(const std::string& signal);  // status.json "interrupted"

 private:
  std::string dir_, writes_into_;
  std::vector<std::unique_ptr<FileLock>> locks_;  // taken: the run owns the directory
};

// A JSON file (at most `max_bytes`); a syntax error is a ConfigError at FILE:LINE:COL.
nlohmann::json read_json_file(const std::string& path, std::size_t max_bytes = 16 << 20);

// What a complete run says: per phase, successes and attempts, checked against each other,
// against attempts.csv, and every file status.json lists against its size (and, with
// `hashes`, its hash: what --gather, resume and report check). Throws std::runtime_error
// naming the file and what is wrong (not complete, k > n, a file missing, cut or changed).
std::vector<std::pair<std::string, std::pair<int, int>>> checked_phase_counts(
    const std::string& dir, bool hashes = false);

// "xxh3:" and the XXH3 64-bit hash of the file's bytes, in hex.
std::string file_hash(const std::string& path);

}  // namespace hebbsim
