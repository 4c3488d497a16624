// hebbsim sweep over MPI ranks: the same bytes as one job; a killed rank loses only what it
// was running. Skipped where mpirun is missing or hebbsim was built without MPI.
#include <dirent.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <thread>

#include "test_support.hpp"

namespace fs = std::filesystem;
using namespace hebbsim::test;

extern char** environ;

namespace {

// Under ASan, no leak check in the ranks (their hebbsim children included): OpenMPI's
// components leak at MPI_Finalize and are unloaded before LSan reports, so those stacks can
// be neither named nor suppressed (scripts/lsan.supp). Memory errors and UB still fail.
const std::string kMpirun =
    "env ASAN_OPTIONS=detect_leaks=0 mpirun --oversubscribe --allow-run-as-root";

std::string sweep_args(const std::string& file, const std::string& out) {
  return "sweep " + kTables + "/sweep/" + file + " --quiet --out " + out + " --plugin-path " +
         kTestPlugins;
}

Result run_mpi(int ranks, const std::string& args) {
  return run_hebbsim_with(kMpirun + " -n " + std::to_string(ranks), args);
}

// Built with MPI (the MPI options exist) and mpirun installed.
bool have_mpi() {
  return run_hebbsim("sweep --help").output.find("--rank-timeout") != std::string::npos &&
         std::system("command -v mpirun > /dev/null") == 0;
}

// The processes whose parent is `pid`.
std::vector<pid_t> children_of(pid_t pid) {
  std::vector<pid_t> out;
  for (const auto& e : fs::directory_iterator("/proc")) {
    const std::string name = e.path().filename().string();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    std::istringstream stat(read_file(e.path().string() + "/stat"));
    std::string pid_s, comm, state;
    pid_t ppid = 0;
    stat >> pid_s >> comm >> state >> ppid;
    if (ppid == pid) out.push_back(std::stoi(name));
  }
  return out;
}

bool has_env(pid_t pid, const std::string& entry) {
  const std::string env = read_file("/proc/" + std::to_string(pid) + "/environ");
  return env.find(std::string(1, '\0') + entry + std::string(1, '\0')) != std::string::npos;
}

// Whether `pid` has a `hebbsim run` child (not only the trial loads of its plugin scan).
bool runs_a_run(pid_t pid) {
  for (pid_t child : children_of(pid))
    if (read_file("/proc/" + std::to_string(child) + "/cmdline").find(std::string("run") + '\0') !=
        std::string::npos)
      return true;
  return false;
}

// Starts mpirun, waits until rank 1 has a run going, kills rank 1; returns mpirun's output.
Result kill_rank_one_mid_run(const std::string& mpirun_args, const std::string& log) {
  const std::string cmd = "exec " + kMpirun + " " + mpirun_args + " > " + log + " 2>&1";
  std::vector<char*> argv = {const_cast<char*>("sh"), const_cast<char*>("-c"),
                             const_cast<char*>(cmd.c_str()), nullptr};
  pid_t mpirun = 0;
  EXPECT_EQ(posix_spawn(&mpirun, "/bin/sh", nullptr, nullptr, argv.data(), environ), 0);
  bool killed = false;
  for (int i = 0; i < 1000 && !killed; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
    for (pid_t rank : children_of(mpirun))
      if (has_env(rank, "OMPI_COMM_WORLD_RANK=1") && runs_a_run(rank)) {
        kill(rank, SIGKILL);
        killed = true;
      }
  }
  EXPECT_TRUE(killed) << "rank 1 never ran anything";
  int status = 0;
  waitpid(mpirun, &status, 0);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, read_file(log)};
}

// The slow sweep with --jobs 2 into OUT_ref: what a sweep that lost a rank must end up with.
std::string slow_reference(const std::string& out) {
  const std::string dir = out + "_ref";
  fs::remove_all(dir);
  EXPECT_EQ(run_hebbsim(sweep_args("slow.yaml", dir) + " --jobs 2").exit_code, 0);
  return dir;
}

}  // namespace

TEST(MpiSweep, ThreeRanksWriteTheBytesOfOneJob) {
  const std::string one = ::testing::TempDir() + "/mpi_one",
                    three = ::testing::TempDir() + "/mpi_three";
  fs::remove_all(one), fs::remove_all(three);
  if (!have_mpi()) GTEST_SKIP() << "no MPI";
  Result mpi = run_mpi(3, sweep_args("sweep.yaml", three));
  ASSERT_EQ(mpi.exit_code, 0) << mpi.output;
  Result local = run_hebbsim(sweep_args("sweep.yaml", one) + " --jobs 1");
  ASSERT_EQ(local.exit_code, 0) << local.output;
  for (const char* f : {"/results.csv", "/table.md", "/sweep.json"})
    EXPECT_EQ(read_file(three + f), read_file(one + f)) << f;
}

// Every file of a sweep that records demonstrations (demos_from: demos.h5 in the source
// runs) is the same over two ranks as with one job, but the wall-clock figures: timing.json,
// sweep_timing.json and the line of each run's log that says how fast it ran.
TEST(MpiSweep, TwoRanksRecordingDemonstrationsWriteTheBytesOfOneJob) {
  const std::string one = ::testing::TempDir() + "/mpi_demos_one",
                    two = ::testing::TempDir() + "/mpi_demos_two";
  fs::remove_all(one), fs::remove_all(two);
  if (!have_mpi()) GTEST_SKIP() << "no MPI";
  Result mpi = run_mpi(2, sweep_args("demos.yaml", two));
  ASSERT_EQ(mpi.exit_code, 0) << mpi.output;
  Result local = run_hebbsim(sweep_args("demos.yaml", one) + " --jobs 1");
  ASSERT_EQ(local.exit_code, 0) << local.output;
  auto without_timing = [](const std::string& text) {
    std::istringstream in(text);
    std::string out, line;
    while (std::getline(in, line))
      if (line.rfind("simulated ", 0) != 0) out += line + "\n";
    return out;
  };
  int files = 0, recordings = 0;
  for (const auto& e : fs::recursive_directory_iterator(one)) {
    if (!e.is_regular_file()) continue;
    const std::string rel = fs::relative(e.path(), one).string(), name = e.path().filename();
    if (name == "timing.json" || name == "sweep_timing.json") continue;
    ASSERT_TRUE(fs::exists(two + "/" + rel)) << rel;
    const std::string a = read_file(e.path().string()), b = read_file(two + "/" + rel);
    if (name == "log.txt")
      EXPECT_EQ(without_timing(a), without_timing(b)) << rel;
    else
      EXPECT_TRUE(a == b) << rel << " differs";
    ++files;
    recordings += name == "demos.h5";
  }
  EXPECT_EQ(recordings, 1);  // the source study's first grid cell, which the others learn from
  EXPECT_GT(files, 40);
}

TEST(MpiSweep, AKilledRankLosesOnlyItsRunsAndARerunFinishes) {
  if (!have_mpi()) GTEST_SKIP() << "no MPI";
  const std::string out = ::testing::TempDir() + "/mpi_kill", ref = slow_reference(out);
  fs::remove_all(out);

  // Plain mpirun ends the job when a rank dies: rank 0 writes what finished and names the rest.
  Result killed = kill_rank_one_mid_run(
      "-n 3 " + std::string(HEBBSIM_EXE) + " " + sweep_args("slow.yaml", out), out + ".log");
  EXPECT_NE(killed.exit_code, 0) << killed.output;
  const std::string partial = read_file(out + "/table.md");
  EXPECT_NE(partial, read_file(ref + "/table.md")) << killed.output;
  EXPECT_NE(partial.find("of 3 seeds"), std::string::npos) << partial;  // no half-written run
  EXPECT_NE(killed.output.find("not finished: slow seed"), std::string::npos) << killed.output;

  Result rerun = run_mpi(3, sweep_args("slow.yaml", out));
  ASSERT_EQ(rerun.exit_code, 0) << rerun.output;
  EXPECT_EQ(read_file(out + "/table.md"), read_file(ref + "/table.md"));
  EXPECT_EQ(read_file(out + "/results.csv"), read_file(ref + "/results.csv"));
}

TEST(MpiSweep, WithRecoveryTheLostRunIsQueuedAgainOnAnotherRank) {
  if (!have_mpi()) GTEST_SKIP() << "no MPI";
  const std::string out = ::testing::TempDir() + "/mpi_recover", ref = slow_reference(out);
  fs::remove_all(out);
  // With progress lines: the rerun's line names the rank its first try was lost with.
  std::string args = sweep_args("slow.yaml", out);
  args.erase(args.find(" --quiet"), 8);
  Result r = kill_rank_one_mid_run("--mca orte_enable_recovery 1 -n 3 " + std::string(HEBBSIM_EXE) +
                                       " " + args + " --heartbeat 0.2 --rank-timeout 1.5",
                                   out + ".log");
  EXPECT_NE(r.output.find("rank 1 has not answered"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("done (again: its first try on rank 1 was lost with its rank)"),
            std::string::npos)
      << r.output;
  EXPECT_EQ(r.output.find("not finished"), std::string::npos) << r.output;
  EXPECT_EQ(read_file(out + "/table.md"), read_file(ref + "/table.md")) << r.output;
  EXPECT_EQ(read_file(out + "/results.csv"), read_file(ref + "/results.csv"));
}
