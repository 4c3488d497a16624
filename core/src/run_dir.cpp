#include "run_dir.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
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

RunDir::RunDir(const std::string& dir) : dir_(dir) {
  fs::create_directories(dir);
  lock_ = std::make_unique<FileLock>(dir + "/" + kLock, true, "output directory " + dir);
  // Only what an earlier run left is removed: a directory of other files is someone's.
  const bool earlier_run =
      fs::exists(dir + "/" + kStatus) || fs::exists(dir + "/config.resolved.yaml");
  std::vector<fs::path> old;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().filename() != kLock) old.push_back(e.path());
  if (!old.empty() && !earlier_run)
    throw ConfigError({"<command line: --out>", 0, 0},
                      dir + " holds files that no hebbsim run wrote (" +
                          old.front().filename().string() +
                          ", ...): give --out an empty or new directory");
  write_status(dir, {{"status", "running"}});
  for (const fs::path& p : old)
    if (p.filename() != kStatus) fs::remove_all(p);
}

void RunDir::complete() {
  nlohmann::ordered_json files = nlohmann::ordered_json::object();
  std::vector<fs::path> paths;
  for (const auto& e : fs::recursive_directory_iterator(dir_))
    // timing.json aside: its wall-clock figures are the one output two runs of a seed differ in.
    if (e.is_regular_file() && e.path().filename() != kLock && e.path().filename() != kStatus &&
        e.path().filename() != "timing.json")
      paths.push_back(e.path());
  std::sort(paths.begin(), paths.end());
  for (const fs::path& p : paths)
    files[fs::relative(p, dir_).string()] = static_cast<std::uint64_t>(fs::file_size(p));
  write_status(dir_, {{"status", "complete"}, {"files", files}});
}

void RunDir::fail(const std::string& error) {
  try {
    write_status(dir_, {{"status", "failed"}, {"error", error}});
  } catch (const std::exception&) {
    // A full disk may refuse this too: status.json then still says "running", which is
    // as true (the run did not complete).
  }
}

nlohmann::json read_json_file(const std::string& path, std::size_t max_bytes) {
  const std::string text = read_file(path, max_bytes);
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    throw ConfigError(location_of(path, text, e.byte > 0 ? e.byte - 1 : 0),
                      std::string("not valid JSON: ") + e.what());
  } catch (const nlohmann::json::exception& e) {
    // A number too large for a double ("1e999") is out_of_range, and carries no offset.
    throw ConfigError({path, 0, 0}, std::string("not valid JSON: ") + e.what());
  }
}

std::vector<std::pair<std::string, std::pair<int, int>>> checked_phase_counts(
    const std::string& dir) {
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
