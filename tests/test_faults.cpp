// Kills and full disks: what a run or a sweep leaves behind, and that resuming gives the
// bytes of an uninterrupted run.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/mount.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <random>
#include <thread>

#include "run_dir.hpp"
#include "test_support.hpp"

using namespace hebbsim::test;
namespace fs = std::filesystem;

namespace {

// `hebbsim ARGS` as a child process (its output to `log`), so that it can be killed.
pid_t start_hebbsim(const std::vector<std::string>& args, const std::string& log) {
  const pid_t pid = fork();
  if (pid == 0) {
    std::vector<char*> argv{const_cast<char*>(HEBBSIM_EXE)};
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    freopen(log.c_str(), "w", stdout);
    dup2(fileno(stdout), 2);
    execv(HEBBSIM_EXE, argv.data());
    _exit(127);
  }
  return pid;
}

// No file of a finished run is cut: every file its status.json lists has its size.
void expect_whole_runs(const std::string& out) {
  if (!fs::exists(out)) return;  // killed before it made its directory: nothing written
  for (const auto& e : fs::recursive_directory_iterator(out)) {
    if (e.path().filename() != "status.json") continue;
    const std::string dir = e.path().parent_path().string();
    if (dir.find(".partial") != std::string::npos) continue;  // staged: never counted
    const auto status = nlohmann::json::parse(read_file(e.path().string()));
    ASSERT_EQ(status["status"], "complete") << dir;
    for (const auto& [file, said] : status["files"].items()) {
      EXPECT_EQ(fs::file_size(dir + "/" + file), said["size"].get<std::uintmax_t>())
          << dir << "/" << file;
      EXPECT_EQ(hebbsim::file_hash(dir + "/" + file), said["hash"]) << dir << "/" << file;
    }
  }
}

// Processes still writing into `out` (their command line names it).
int writers_into(const std::string& out) {
  int n = 0;
  for (const auto& p : fs::directory_iterator("/proc")) {
    const std::string cmdline = read_file(p.path().string() + "/cmdline");
    if (cmdline.find(out) != std::string::npos) ++n;
  }
  return n;
}

#if defined(__SANITIZE_ADDRESS__)
constexpr int kSlowdown = 4;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
constexpr int kSlowdown = 4;
#else
constexpr int kSlowdown = 1;
#endif
#else
constexpr int kSlowdown = 1;
#endif

const std::vector<std::string> kSweep = {"sweep",      kTables + "/hostile/kill_sweep.yaml",
                                         "--jobs",     "2",
                                         "--quiet",    "--plugin-path",
                                         kTestPlugins, "--out"};

}  // namespace

// kill -9 of a sweep at a seeded schedule of moments, each time resumed: the tables are
// the uninterrupted sweep's bytes, no finished run is cut, no child outlives the sweep.
TEST(Kill, SweepKilledAndResumedEqualsUninterrupted) {
  const std::string base = ::testing::TempDir() + "/kill_sweep";
  fs::remove_all(base);
  fs::create_directories(base);
  const std::string ref = base + "/ref", out = base + "/out";
  auto args = [](const std::string& dir) {
    std::vector<std::string> a = kSweep;
    a.push_back(dir);
    return a;
  };
  int status = 0;
  waitpid(start_hebbsim(args(ref), base + "/ref.log"), &status, 0);
  ASSERT_EQ(WEXITSTATUS(status), 0) << read_file(base + "/ref.log");

  std::mt19937 schedule(14);
  // Under ASan a process takes seconds to start: the same moments, later by that much.
  std::uniform_int_distribution<int> ms(150 * kSlowdown, 1500 * kSlowdown);
  for (int k = 0; k < 4; ++k) {
    const pid_t sweep = start_hebbsim(args(out), base + "/killed.log");
    std::this_thread::sleep_for(std::chrono::milliseconds(ms(schedule)));
    kill(sweep, SIGKILL);
    waitpid(sweep, &status, 0);
    // Its children die with it (PR_SET_PDEATHSIG): nothing goes on writing.
    for (int i = 0; i < 50 && writers_into(out) > 0; ++i)
      std::this_thread::sleep_for(std::chrono::milliseconds(40));
    EXPECT_EQ(writers_into(out), 0) << "after kill " << k;
    expect_whole_runs(out);
  }
  waitpid(start_hebbsim(args(out), base + "/resumed.log"), &status, 0);
  ASSERT_EQ(WEXITSTATUS(status), 0) << read_file(base + "/resumed.log");
  for (const char* f : {"results.csv", "table.md", "sweep.json"})
    EXPECT_EQ(read_file(out + "/" + f), read_file(ref + "/" + f)) << f;
  expect_whole_runs(out);
}

// kill -9 of one run: status.json still says "running"; the same command again writes the
// bytes of a run never killed (timing.json aside).
TEST(Kill, RunKilledThenRedone) {
  const std::string base = ::testing::TempDir() + "/kill_run";
  fs::remove_all(base);
  const std::vector<std::string> run = {"run",
                                        kTables + "/experiments/good.yaml",
                                        "--quiet",
                                        "--plugin-path",
                                        kTestPlugins,
                                        "--set",
                                        "physics_hz=200000",
                                        "--set",
                                        "control_hz=200000",
                                        "--out"};
  auto with_out = [&](const std::string& dir) {
    std::vector<std::string> a = run;
    a.push_back(dir);
    return a;
  };
  int status = 0;
  waitpid(start_hebbsim(with_out(base + "/ref"), base + ".ref.log"), &status, 0);
  ASSERT_EQ(WEXITSTATUS(status), 0);
  const pid_t pid = start_hebbsim(with_out(base + "/out"), base + ".log");
  // Killed mid-run: once it has written its first attempt (start-up time varies with load).
  for (int i = 0; i < 400 && !fs::exists(base + "/out/attempts.csv"); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(25));
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  kill(pid, SIGKILL);
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the run ended before it was killed: make it longer";
  EXPECT_NE(read_file(base + "/out/status.json").find("running"), std::string::npos);
  EXPECT_FALSE(fs::exists(base + "/out/summary.json"));
  waitpid(start_hebbsim(with_out(base + "/out"), base + ".log"), &status, 0);
  ASSERT_EQ(WEXITSTATUS(status), 0) << read_file(base + ".log");
  for (const auto& e : fs::directory_iterator(base + "/ref")) {
    if (e.path().filename() == "timing.json") continue;
    EXPECT_EQ(read_file(base + "/out/" + e.path().filename().string()),
              read_file(e.path().string()))
        << e.path().filename();
  }
}

namespace {

// A run that writes far more than `prefix` lets it (a full disk, or a file size limit).
void expect_stopped_at_once(const std::string& prefix, const std::string& out,
                            const std::string& reason) {
  const Result r = run_hebbsim_with(
      prefix, "run " + kTables + "/experiments/good.yaml --quiet --out " + out + " --plugin-path " +
                  kTestPlugins + " --set phases.train.attempts=1000000");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("attempts.csv: cannot write: " + reason), std::string::npos) << r.output;
  const std::string csv = read_file(out + "/attempts.csv");
  ASSERT_FALSE(csv.empty());
  EXPECT_EQ(csv.back(), '\n') << "a row was cut";
  // Stopped at the first refused row, not after a million attempts.
  EXPECT_LT(std::count(csv.begin(), csv.end(), '\n'), 100000);
  EXPECT_FALSE(fs::exists(out + "/summary.json"));
}

}  // namespace

TEST(FullDisk, SmallTmpfs) {
  const std::string mnt = ::testing::TempDir() + "/full_disk";
  fs::create_directories(mnt);
  umount(mnt.c_str());
  if (mount("tmpfs", mnt.c_str(), "tmpfs", 0, "size=64k") != 0)
    GTEST_SKIP() << "cannot mount a 64 KiB tmpfs at " << mnt << " (" << std::strerror(errno)
                 << "; needs root with CAP_SYS_ADMIN): the file size limit test covers the same";
  expect_stopped_at_once("", mnt + "/out", "No space left on device");
  // What the disk refused is reported; what the run said is still there to read.
  EXPECT_TRUE(fs::exists(mnt + "/out/status.json"));
  umount(mnt.c_str());
}

TEST(FullDisk, FileSizeLimit) {
  // SIGXFSZ ignored (as the shell passes it on), writes past 64 KiB fail with EFBIG.
  const std::string out = ::testing::TempDir() + "/fsize";
  fs::remove_all(out);
  expect_stopped_at_once("trap '' XFSZ; ulimit -f 64;", out, "File too large");
}

// ---- --record, replay and teach: killed (-9), interrupted (SIGTERM), out of disk.
namespace {

// A run of good.yaml slow enough to be caught in the middle (half a million ticks a second).
std::vector<std::string> slow_run(const std::string& command, const std::string& out) {
  return {command,
          kTables + "/experiments/good.yaml",
          "--quiet",
          "--plugin-path",
          kTestPlugins,
          "--set",
          "physics_hz=500000",
          "--set",
          "control_hz=500000",
          "--out",
          out};
}

std::vector<std::string> with(std::vector<std::string> args, const std::vector<std::string>& more) {
  args.insert(args.end(), more.begin(), more.end());
  return args;
}

// Starts hebbsim, waits until `file` exists (the run is under way: start-up time varies with
// load), then sends `signal`; its wait status.
int signal_once_there(const std::vector<std::string>& args, const std::string& file, int signal,
                      const std::string& log) {
  const pid_t pid = start_hebbsim(args, log);
  for (int i = 0; i < 1200 && !fs::exists(file); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(25));
  kill(pid, signal);
  int status = 0;
  waitpid(pid, &status, 0);
  return status;
}

std::string status_of(const std::string& dir) {
  return nlohmann::json::parse(read_file(dir + "/status.json")).value("status", "?");
}

// A dataset of good.yaml's training phase, and a copy of it to compare with.
std::string recorded_dataset(const std::string& base) {
  fs::remove_all(base);
  fs::create_directories(base);
  const Result r =
      run_hebbsim("run " + kTables + "/experiments/good.yaml --quiet --plugin-path " +
                  kTestPlugins + " --record " + base + "/demos.h5 --out " + base + "/recorded");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  fs::copy_file(base + "/demos.h5", base + "/demos.before");
  return base + "/demos.h5";
}

}  // namespace

// kill -9 while recording: the earlier dataset is as it was, the demonstrations so far are in
// its staging file, the run says running. SIGTERM: the same, the run says interrupted, exit
// 143.
TEST(Kill, RecordKilledOrInterruptedKeepsTheEarlierDataset) {
  const std::string base = ::testing::TempDir() + "/kill_record";
  const std::string demos = recorded_dataset(base);
  for (const int sig : {SIGKILL, SIGTERM}) {
    const std::string out = base + "/out" + std::to_string(sig);
    fs::remove(base + "/demos.partial.h5");  // what the run before left: not this one's
    const int status = signal_once_there(with(slow_run("run", out), {"--record", demos}),
                                         base + "/demos.partial.h5", sig, out + ".log");
    if (sig == SIGKILL) {
      EXPECT_TRUE(WIFSIGNALED(status)) << read_file(out + ".log");
      EXPECT_EQ(status_of(out), "running");
    } else {
      EXPECT_EQ(WEXITSTATUS(status), 128 + SIGTERM) << read_file(out + ".log");
      EXPECT_EQ(status_of(out), "interrupted");
      EXPECT_NE(read_file(out + ".log").find("interrupted by SIGTERM"), std::string::npos);
    }
    EXPECT_EQ(read_file(demos), read_file(base + "/demos.before"));
    EXPECT_TRUE(fs::exists(base + "/demos.partial.h5"));
  }
}

// Replay into a directory holding a complete run: killed or interrupted, that run is as it
// was (the replay is staged in OUT.partial, which says how it ended).
TEST(Kill, ReplayKilledOrInterruptedKeepsTheEarlierRun) {
  const std::string base = ::testing::TempDir() + "/kill_replay";
  const std::string demos = recorded_dataset(base);
  const std::string out = base + "/out";
  const Result first =
      run_hebbsim("replay " + demos + " " + kTables +
                  "/experiments/good.yaml --quiet --plugin-path " + kTestPlugins + " --out " + out);
  ASSERT_EQ(first.exit_code, 0) << first.output;
  const std::string summary = read_file(out + "/summary.json");
  // Only the test phase runs live: made slow (the dataset's rates are other ones, so it is
  // accepted as another experiment's), and long enough to be caught.
  std::vector<std::string> replay =
      with(slow_run("replay", out), {"--any-experiment", "--set", "phases.test.attempts=40"});
  replay.insert(replay.begin() + 1, demos);  // replay DEMOS EXPERIMENT ...
  for (const int sig : {SIGKILL, SIGTERM}) {
    fs::remove_all(out + ".partial");  // what the replay before left: not this one's
    const int status =
        signal_once_there(replay, out + ".partial/attempts.csv", sig, base + "/replay.log");
    EXPECT_EQ(WIFSIGNALED(status) ? WTERMSIG(status) : WEXITSTATUS(status) - 128, sig)
        << read_file(base + "/replay.log");
    EXPECT_EQ(status_of(out + ".partial"), sig == SIGKILL ? "running" : "interrupted");
    EXPECT_EQ(status_of(out), "complete");
    EXPECT_EQ(read_file(out + "/summary.json"), summary);
  }
}

// teach (headless, a recorded trace at real time): SIGTERM ends it interrupted, exit 143,
// never "complete", and its dataset stays at its staging name; kill -9 leaves "running".
TEST(Kill, TeachKilledOrInterruptedIsNeverComplete) {
  setenv("SDL_VIDEODRIVER", "offscreen", 1);
  const std::string base = ::testing::TempDir() + "/kill_teach";
  fs::remove_all(base);
  for (const int sig : {SIGTERM, SIGKILL}) {
    const std::string out = base + "/out" + std::to_string(sig);
    const std::vector<std::string> teach = {
        "teach",       std::string(HEBBSIM_SOURCE_DIR) + "/configs/condition1.yaml",
        "--device",    "trace",
        "--trace",     kTables + "/teach/reach.csv",
        "--speed",     "1",
        "--no-report", "--quiet",
        "--out",       out};
    // status.json appears once the session is set up; the first attempt then takes seconds.
    const int status = signal_once_there(teach, out + "/status.json", sig, out + ".log");
    EXPECT_EQ(WIFSIGNALED(status) ? WTERMSIG(status) : WEXITSTATUS(status) - 128, sig)
        << read_file(out + ".log");
    EXPECT_EQ(status_of(out), sig == SIGKILL ? "running" : "interrupted");
    EXPECT_FALSE(fs::exists(out + "/demos.h5"));
  }
}

// Out of disk (a file size limit: every CI machine has one) while recording, replaying or
// teaching: exit 1 naming the file, nothing marked complete, the earlier dataset untouched.
TEST(FullDisk, RecordReplayAndTeachStopNamingTheFile) {
  const std::string base = ::testing::TempDir() + "/full_record";
  const std::string demos = recorded_dataset(base);
  const std::string limit = "trap '' XFSZ; ulimit -f 64;";
  const Result record = run_hebbsim_with(
      limit, "run " + kTables + "/experiments/good.yaml --quiet --plugin-path " + kTestPlugins +
                 " --set phases.train.attempts=400 --record " + demos + " --out " + base + "/r");
  EXPECT_EQ(record.exit_code, 1) << record.output;
  EXPECT_NE(record.output.find("demos.partial.h5: cannot write"), std::string::npos)
      << record.output;
  EXPECT_EQ(status_of(base + "/r"), "failed");
  EXPECT_EQ(read_file(demos), read_file(base + "/demos.before"));

  const Result replay = run_hebbsim_with(
      limit, "replay " + demos + " " + kTables + "/experiments/good.yaml --quiet --plugin-path " +
                 kTestPlugins + " --set phases.test.attempts=100000 --out " + base + "/p");
  EXPECT_EQ(replay.exit_code, 1) << replay.output;
  EXPECT_NE(replay.output.find("attempts.csv: cannot write: File too large"), std::string::npos)
      << replay.output;
  EXPECT_EQ(status_of(base + "/p"), "failed");

  const Result teach = run_hebbsim_with(
      limit + " SDL_VIDEODRIVER=offscreen",
      "teach " + std::string(HEBBSIM_SOURCE_DIR) +
          "/configs/condition1.yaml --device trace "
          "--trace " +
          kTables + "/teach/reach.csv --speed 0 --no-report --quiet --out " + base + "/t");
  EXPECT_EQ(teach.exit_code, 1) << teach.output;
  EXPECT_NE(teach.output.find("cannot write"), std::string::npos) << teach.output;
  EXPECT_EQ(status_of(base + "/t"), "failed");
  EXPECT_FALSE(fs::exists(base + "/t/demos.h5"));
}
