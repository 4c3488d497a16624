#include "run_dir.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>
#include <xxhash.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <hebbsim/config.hpp>
#include <hebbsim/files.hpp>
#include <map>

#include "report/csv.hpp"

namespace fs = std::filesystem;

namespace hebbsim {

namespace {

constexpr const char* kLock = ".lock";
constexpr const char* kStatus = "status.json";

void write_status(const std::string& dir, const nlohmann::ordered_json& status) {
  write_file_atomically(dir + "/" + kStatus, status.dump(2) + "\n");
}

// Whether a live process holds `path` (an flock is released when its holder dies, however
// it dies): a dead run is told from a running one by this alone.
bool lock_is_held(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return false;
  const bool held = ::flock(fd, LOCK_SH | LOCK_NB) != 0 && errno == EWOULDBLOCK;
  ::close(fd);
  return held;
}

}  // namespace

FileLock::FileLock(const std::string& path, bool exclusive, const std::string& what)
    : fd_(::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644)) {
  if (fd_ < 0) throw FileError(path, std::string("cannot open the lock: ") + std::strerror(errno));
  if (::flock(fd_, (exclusive ? LOCK_EX : LOCK_SH) | LOCK_NB) != 0) {
    ::close(fd_);
    throw ConfigError({"<command line: --out>", 0, 0},
                      what + " is in use by another hebbsim process (" + path +
                          " is locked): wait for it to end, or choose another --out");
  }
}

FileLock::~FileLock() {
  if (fd_ >= 0) ::close(fd_);  // closing releases the lock
}

namespace {

// Whether `dir` holds what a hebbsim run writes (its status.json or resolved experiment):
// only such a directory's files may be removed.
bool holds_a_run(const fs::path& dir) {
  return fs::exists(dir / kStatus) || fs::exists(dir / "config.resolved.yaml");
}

bool is_complete(const fs::path& dir) {
  try {
    const nlohmann::json status = read_json_file((dir / kStatus).string());
    return status.is_object() && status.value("status", "") == "complete";
  } catch (const std::exception&) {
    return false;
  }
}

void refuse_foreign(const fs::path& dir) {
  std::error_code ec;
  if (!fs::exists(dir, ec)) return;
  if (!fs::is_directory(dir, ec))
    throw ConfigError({"<command line: --out>", 0, 0},
                      dir.string() + " is not a directory: give --out a directory");
  for (const auto& e : fs::directory_iterator(dir, ec))
    if (e.path().filename() != kLock && !holds_a_run(dir))
      throw ConfigError({"<command line: --out>", 0, 0},
                        dir.string() + " holds files that no hebbsim run wrote (" +
                            e.path().filename().string() +
                            ", ...): give --out an empty or new directory");
}

}  // namespace

RunDir::RunDir(const std::string& dir) {
  const fs::path p = fs::absolute(dir).lexically_normal();
  const fs::path d = p.filename().empty() ? p.parent_path() : p;
  dir_ = d.string();
  const std::string cwd = fs::current_path().lexically_normal().string() + "/";
  if (d == d.root_path() || cwd.rfind(dir_ + "/", 0) == 0)
    throw ConfigError({"<command line: --out>", 0, 0},
                      dir +
                          " is the working directory or holds it, and a run replaces its "
                          "directory: give --out another one");
  refuse_foreign(d);
  writes_into_ = is_complete(d) ? staging_path(dir_, true) : dir_;
  refuse_foreign(writes_into_);
}

RunDir::~RunDir() = default;

std::string RunDir::place(const std::string& artefact, const std::string& option) const {
  const Location at{"<command line: " + option + ">", 0, 0};
  std::error_code ec;
  if (artefact.empty() || fs::is_directory(artefact, ec))
    throw ConfigError(at, "'" + artefact + "' is a directory, not a file name");
  const fs::path a = fs::absolute(artefact).lexically_normal();
  const fs::path rel = a.lexically_relative(dir_);
  if (!rel.empty() && *rel.begin() != ".." && rel != ".")
    return (fs::path(writes_into_) / rel).string();
  const fs::path parent = a.parent_path();
  if (!fs::is_directory(parent, ec) || ::access(parent.c_str(), W_OK) != 0)
    throw ConfigError(
        at, "cannot write " + artefact + ": " + parent.string() +
                (fs::is_directory(parent, ec) ? " is not writable" : " is not a directory"));
  return artefact;
}

void RunDir::take() {
  fs::create_directories(dir_);
  locks_.push_back(
      std::make_unique<FileLock>(dir_ + "/" + kLock, true, "output directory " + dir_));
  if (writes_into_ != dir_) {
    fs::create_directories(writes_into_);
    // Readers of the staging tell a live run from a dead one by its own lock.
    locks_.push_back(
        std::make_unique<FileLock>(writes_into_ + "/" + kLock, true, "output directory " + dir_));
  }
  refuse_foreign(writes_into_);  // again, now that nobody else can write there
  write_status(writes_into_, {{"status", "running"}});
  for (const auto& e : fs::directory_iterator(writes_into_))
    if (e.path().filename() != kLock && e.path().filename() != kStatus) fs::remove_all(e.path());
}

void RunDir::complete() {
  nlohmann::ordered_json files = nlohmann::ordered_json::object();
  std::vector<fs::path> paths;
  for (const auto& e : fs::recursive_directory_iterator(writes_into_))
    // timing.json aside: its wall-clock figures are the one output two runs of a seed differ in.
    if (e.is_regular_file() && e.path().filename() != kLock && e.path().filename() != kStatus &&
        e.path().filename() != "timing.json")
      paths.push_back(e.path());
  std::sort(paths.begin(), paths.end());
  for (const fs::path& p : paths)
    files[fs::relative(p, writes_into_).string()] = {
        {"size", static_cast<std::uint64_t>(fs::file_size(p))}, {"hash", file_hash(p.string())}};
  write_status(writes_into_, {{"status", "complete"}, {"files", files}});
  if (writes_into_ != dir_) StagedOutput(dir_, true).commit();
}

void RunDir::fail(const std::string& error) {
  if (locks_.empty()) return;  // not taken: nothing was written
  try {
    write_status(writes_into_, {{"status", "failed"}, {"error", error}});
  } catch (const std::exception&) {
    // A full disk may refuse this too: status.json then still says "running", which is
    // as true (the run did not complete).
  }
}

void RunDir::interrupt(const std::string& signal) {
  if (locks_.empty()) return;
  try {
    write_status(writes_into_, {{"status", "interrupted"}, {"signal", signal}});
  } catch (const std::exception&) {
    // As in fail(): "running" stays, and is not "complete" either.
  }
}

std::string file_hash(const std::string& path) {
  InputFile file(path, std::uint64_t(1) << 40);
  XXH3_state_t* state = XXH3_createState();
  XXH3_64bits_reset(state);
  char buf[1 << 16];
  ssize_t n = 0;
  while ((n = ::read(file.fd(), buf, sizeof buf)) > 0) XXH3_64bits_update(state, buf, n);
  const XXH64_hash_t h = XXH3_64bits_digest(state);
  XXH3_freeState(state);
  if (n < 0) throw ConfigError({path, 0, 0}, std::string("cannot read: ") + std::strerror(errno));
  char text[32];
  std::snprintf(text, sizeof text, "xxh3:%016llx", static_cast<unsigned long long>(h));
  return text;
}

nlohmann::json read_json_file(const std::string& path, std::size_t max_bytes) {
  const std::string text = read_file(path, max_bytes);
  // hebbsim's JSON nests a few levels: deeper is refused before it can exhaust a stack.
  const auto shallow = [&](int depth, nlohmann::json::parse_event_t, nlohmann::json&) {
    if (depth > kMaxYamlDepth)
      throw ConfigError({path, 0, 0}, "not valid JSON here: nested deeper than " +
                                          std::to_string(kMaxYamlDepth) + " levels");
    return true;
  };
  try {
    return nlohmann::json::parse(text, shallow);
  } catch (const nlohmann::json::parse_error& e) {
    throw ConfigError(location_of(path, text, e.byte > 0 ? e.byte - 1 : 0),
                      std::string("not valid JSON: ") + e.what());
  } catch (const nlohmann::json::exception& e) {
    // A number too large for a double ("1e999") is out_of_range, and carries no offset.
    throw ConfigError({path, 0, 0}, std::string("not valid JSON: ") + e.what());
  }
}

std::vector<std::pair<std::string, std::pair<int, int>>> checked_phase_counts(
    const std::string& dir, bool hashes) {
  auto fail = [&](const std::string& why) { throw std::runtime_error(dir + ": " + why); };
  if (!fs::exists(dir + "/" + kStatus)) fail("no status.json: not a complete hebbsim run");
  const nlohmann::json status = read_json_file(dir + "/" + kStatus);
  const auto said = status.is_object() ? status.find("status") : status.end();
  const std::string state =
      said != status.end() && said->is_string() ? said->get<std::string>() : "?";
  if (state == "running")
    fail(lock_is_held(dir + "/" + kLock)
             ? "still running (its .lock is held by a live hebbsim process)"
             : "the run died before completing (status.json says 'running' and no process "
               "holds its .lock: killed, crashed or out of memory); run it again");
  if (state != "complete") {
    const auto error = status.find("error");
    fail("status.json says '" + state + "': the run did not complete" +
         (error != status.end() && error->is_string() ? " (" + error->get<std::string>() + ")"
                                                      : std::string()));
  }
  // Every file the run wrote is there as it wrote it (deleted, emptied, cut or changed since:
  // not a result).
  const auto files = status.find("files");
  if (files == status.end() || !files->is_object())
    fail("status.json says 'complete' but lists no files: not a whole hebbsim run");
  for (const auto& [name, said] : files->items()) {
    const std::string path = dir + "/" + name;
    const nlohmann::json size = said.is_object() ? said.value("size", nlohmann::json()) : said;
    std::error_code ec;
    if (!fs::is_regular_file(path, ec))
      fail(name + " is missing (status.json lists it, written by the run)");
    if (!size.is_number_unsigned() || fs::file_size(path, ec) != size.get<std::uint64_t>())
      fail(name + " has " + std::to_string(fs::file_size(path, ec)) + " bytes, status.json says " +
           size.dump() + ": it changed since the run completed");
    if (hashes && said.is_object() && said.contains("hash") && said["hash"] != file_hash(path))
      fail(name + " does not have the hash status.json says (" + said["hash"].dump() +
           "): it changed since the run completed");
  }
  const nlohmann::json summary = read_json_file(dir + "/summary.json");
  std::map<std::string, std::pair<int, int>> rows;  // phase -> successes, attempts (the CSV)
  const CsvTable csv = CsvTable::read(dir + "/attempts.csv");
  for (size_t i = 0; i < csv.rows(); ++i) {
    auto& [k, n] = rows[csv.at(i, "phase")];
    ++n;
    k += csv.at(i, "success") == "1";
  }
  std::vector<std::pair<std::string, std::pair<int, int>>> out;
  // A count is a JSON integer: a float such as 1e300 would not convert to one.
  auto count = [&](const nlohmann::json& p, const char* key, const std::string& name) {
    const nlohmann::json& v = p.at(key);
    if (!v.is_number_integer())
      fail("summary.json: phase '" + name + "': " + key + " is " + v.dump() + ", not a count");
    return v.get<long long>();
  };
  try {
    for (const auto& p : summary.at("phases")) {
      const std::string name = p.at("name").get<std::string>();
      const long long k = count(p, "successes", name), n = count(p, "attempts", name);
      if (k < 0 || n < 0 || k > n)
        fail("summary.json: phase '" + name + "' has " + std::to_string(k) + " successes of " +
             std::to_string(n) + " attempts");
      const auto [ck, cn] = rows[name];
      if (ck != k || cn != n)
        fail("summary.json says " + std::to_string(k) + "/" + std::to_string(n) + " in phase '" +
             name + "', attempts.csv " + std::to_string(ck) + "/" + std::to_string(cn));
      out.push_back({name, {static_cast<int>(k), static_cast<int>(n)}});
    }
  } catch (const nlohmann::json::exception& e) {
    fail(std::string("summary.json is not a hebbsim summary: ") + e.what());
  }
  return out;
}

}  // namespace hebbsim
