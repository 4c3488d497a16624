// Teaching without a person: `hebbsim teach` on a recorded input trace (headless, SDL's
// offscreen driver) reproduces a teaching run bit for bit; `hebbsim replay` trains from a
// recorded dataset as the run that recorded it did; Python reads the dataset with h5py.
// The live keyboard session under Xvfb is tests/teach_keyboard.sh.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>

#include "report/csv.hpp"
#include "test_support.hpp"

using namespace hebbsim::test;
namespace fs = std::filesystem;

namespace {

const std::string kSource = HEBBSIM_SOURCE_DIR;
const std::string kShort =
    " --quiet --set phases.train.attempts=3 --set phases.train.time_limit_s=6"
    " --set phases.test.attempts=2";

std::string dir(const std::string& name) {
  const std::string d = ::testing::TempDir() + "/teach_" + name;
  fs::remove_all(d);
  return d;
}

Result teach(const std::string& trace, const std::string& out) {
  setenv("SDL_VIDEODRIVER", "offscreen", 1);
  return run_hebbsim("teach " + kSource + "/configs/condition1.yaml --device trace --trace " +
                     trace + " --speed 0 --no-report" + kShort + " --out " + out);
}

TEST(Teach, ARecordedTraceReproducesTheRunBitForBit) {
  const std::string a = dir("a"), b = dir("b");
  Result first = teach(kTables + "/teach/reach.csv", a);
  ASSERT_EQ(first.exit_code, 0) << first.output;
  Result again = teach(a + "/device_trace.csv", b);
  ASSERT_EQ(again.exit_code, 0) << again.output;
  for (const char* f : {"attempts.csv", "trajectories.csv", "summary.json", "device_trace.csv",
                        "weights_train.npy", "weights_test.npy", "prediction_rmse.csv"})
    EXPECT_EQ(read_file(a + "/" + f), read_file(b + "/" + f)) << f;
  // The person's input moved the palm forward, and control went to the robot and back.
  const hebbsim::CsvTable t = hebbsim::CsvTable::read(a + "/trajectories.csv");
  double x_start = 0, x_at_2s = 0;
  bool robot = false, teacher_after_robot = false;
  for (size_t i = 0; i < t.rows(); ++i) {
    if (t.at(i, "attempt") != "0") continue;
    const double time = std::stod(t.at(i, "t"));
    if (std::abs(time - 0.1) < 1e-9) x_start = std::stod(t.at(i, "hand_x"));
    if (std::abs(time - 2.1) < 1e-9) x_at_2s = std::stod(t.at(i, "hand_x"));
    if (t.at(i, "actor") == "robot") robot = true;
    if (robot && t.at(i, "actor") == "teacher") teacher_after_robot = true;
  }
  EXPECT_LT(x_at_2s, x_start - 0.03) << "forward is -x";
  EXPECT_TRUE(robot && teacher_after_robot);
  const hebbsim::CsvTable attempts = hebbsim::CsvTable::read(a + "/attempts.csv");
  EXPECT_EQ(attempts.at(0, "handovers"), "2");
}

// `teach --load-weights`: the session starts from those weights and still has its person
// (the device and the manual teacher), as without them.
TEST(Teach, LoadedWeightsKeepThePerson) {
  const std::string a = dir("weights_from"), b = dir("weights_loaded");
  ASSERT_EQ(teach(kTables + "/teach/reach.csv", a).exit_code, 0);
  setenv("SDL_VIDEODRIVER", "offscreen", 1);
  Result r = run_hebbsim("teach " + kSource + "/configs/condition1.yaml --device trace --trace " +
                         kTables + "/teach/reach.csv --speed 0 --no-report" + kShort +
                         " --load-weights " + a + "/weights_test.npy --out " + b);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string config = read_file(b + "/config.resolved.yaml");
  EXPECT_NE(config.find("load_weights: " + a + "/weights_test.npy"), std::string::npos) << config;
  EXPECT_NE(config.find("teach/reach.csv"), std::string::npos) << "the person's trace:\n" << config;
  EXPECT_TRUE(fs::exists(b + "/device_trace.csv"));
}

// `teach --joints`: the device's axes turn the joints (joint_drag). A trace holding the
// first axis (vx, at -full deflection) for 1 s turns the shoulder pitch at up to -15 deg/s
// and nothing else.
TEST(Teach, JointsModeTurnsTheJointOfEachDeviceAxis) {
  setenv("SDL_VIDEODRIVER", "offscreen", 1);
  const std::string out = dir("joints");
  Result r = run_hebbsim("teach " + kSource +
                         "/configs/cup_moving.yaml --joints --device trace --trace " + kTables +
                         "/teach/joint_drag.csv --speed 0 --no-report --quiet"
                         " --set phases.train.attempts=1 --set phases.train.time_limit_s=3"
                         " --set phases.test.attempts=0 --out " +
                         out);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const hebbsim::CsvTable t = hebbsim::CsvTable::read(out + "/trajectories.csv");
  std::map<std::string, double> first, last;
  for (size_t i = 0; i < t.rows(); ++i)
    for (const char* j :
         {"shoulder_pitch", "shoulder_roll", "elbow", "wrist_prosup", "wrist_pitch", "wrist_yaw"}) {
      if (!first.count(j)) first[j] = std::stod(t.at(i, j));
      last[j] = std::stod(t.at(i, j));
    }
  EXPECT_LT(last["shoulder_pitch"] - first["shoulder_pitch"], -10);  // -vx: pitch down
  EXPECT_GT(last["shoulder_pitch"] - first["shoulder_pitch"], -16);
  for (const char* j : {"shoulder_roll", "elbow", "wrist_prosup", "wrist_pitch", "wrist_yaw"})
    EXPECT_NEAR(last[j], first[j], 0.5) << j;
}

std::string replace_all(std::string s, const std::string& from, const std::string& to) {
  for (size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size()))
    s.replace(at, from.size(), to);
  return s;
}

// `hebbsim replay TRACE`: the session runs again from its trace alone. One test over the rows
// of tests/tables/trace_replay.csv, so that the session they replay is taught once.
TEST(Replay, ATraceReplaysItsSessionAlone) {
  // A short name: with longer --out paths, LeakSanitizer's exit scan of this teach child has
  // crashed on a stale dynamic-TLS entry (its tracer, SIGSEGV; not a leak or a memory error).
  const std::string session = dir("t");
  const Result taught = teach(kTables + "/teach/reach.csv", session);
  ASSERT_EQ(taught.exit_code, 0) << taught.output;
  const std::string recorded = read_file(session + "/device_trace.csv");
  ASSERT_EQ(recorded.rfind("# hebbsim teach session", 0), 0u)
      << "the session's trace has no header";
  const char* const outputs[] = {"attempts.csv",       "trajectories.csv",  "summary.json",
                                 "device_trace.csv",   "weights_train.npy", "weights_test.npy",
                                 "prediction_rmse.csv"};
  for (const CsvRow& row : read_table(kTables + "/trace_replay.csv")) {
    SCOPED_TRACE(row.str("name") + " (trace_replay.csv line " + std::to_string(row.line()) + ")");
    const std::string work = dir(row.str("name")), trace = work + "/in/device_trace.csv";
    fs::create_directories(work + "/in");
    std::string text = recorded;
    if (row.str("edit") == "strip")
      text = text.substr(text.find("\nattempt,") + 1);
    else if (!row.str("edit").empty())
      text.insert(text.find('\n') + 1, row.str("edit") + "\n");
    std::ofstream(trace, std::ios::binary) << text;
    const std::string args = replace_all(
        replace_all(row.str("args"), "{configs}", kSource + "/configs"), "{short}", kShort);
    const Result r = run_hebbsim("replay " + trace + " " + args + " --out " + work + "/out");
    EXPECT_EQ(r.exit_code, row.integer("exit_code")) << r.output;
    EXPECT_NE(r.output.find(row.text("expect")), std::string::npos)
        << "expected '" << row.text("expect") << "' in:\n"
        << r.output;
    // `session`: the session's outputs; `itself`: a replay of this replay's trace.
    std::string reference = session;
    if (row.str("same_as") == "itself") {
      reference = work + "/again";
      const Result again =
          run_hebbsim("replay " + work + "/out/device_trace.csv --quiet --out " + reference);
      EXPECT_EQ(again.exit_code, 0) << again.output;
    }
    if (!row.str("same_as").empty()) {
      for (const char* f : outputs)
        EXPECT_EQ(read_file(reference + "/" + f), read_file(work + "/out/" + f)) << f;
    }
  }
}

TEST(Replay, TrainsFromADatasetAsTheRunThatRecordedIt) {
  const std::string rec = dir("recorded"), rep = dir("replayed"), var = dir("variant");
  const std::string exp = kSource + "/configs/condition1.yaml --seed 1" + kShort;
  Result r = run_hebbsim("run " + exp + " --record " + rec + "/demos.h5 --out " + rec);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  Result p = run_hebbsim("replay " + rec + "/demos.h5 " + exp + " --out " + rep);
  ASSERT_EQ(p.exit_code, 0) << p.output;
  EXPECT_EQ(read_file(rec + "/weights_train.npy"), read_file(rep + "/weights_train.npy"));
  EXPECT_EQ(read_file(rec + "/weights_test.npy"), read_file(rep + "/weights_test.npy"));
  const hebbsim::CsvTable a = hebbsim::CsvTable::read(rec + "/attempts.csv");
  const hebbsim::CsvTable b = hebbsim::CsvTable::read(rep + "/attempts.csv");
  ASSERT_EQ(a.rows(), b.rows());
  for (size_t i = 0; i < a.rows(); ++i) {
    EXPECT_EQ(a.at(i, "success"), b.at(i, "success")) << "row " << i;
    if (a.at(i, "phase") == "test") {
      EXPECT_EQ(a.at(i, "reason"), b.at(i, "reason")) << "row " << i;
    }
  }
  // Another network from the same demonstrations: its own weights.
  Result v = run_hebbsim("replay " + rec + "/demos.h5 " + exp +
                         " --set plugins.network.params.eta=0.004 --out " + var);
  ASSERT_EQ(v.exit_code, 0) << v.output;
  EXPECT_NE(read_file(rec + "/weights_train.npy"), read_file(var + "/weights_train.npy"));
  // A phase of another length than the recording is refused where it is written.
  Result bad = run_hebbsim("replay " + rec + "/demos.h5 " + exp +
                           " --set phases.train.attempts=5 --out " + dir("bad"));
  EXPECT_EQ(bad.exit_code, 2) << bad.output;
  EXPECT_NE(bad.output.find("the demonstrations hold 3 attempts of phase 'train'"),
            std::string::npos)
      << bad.output;
  // A dataset alone: no experiment to learn it.
  Result alone = run_hebbsim("replay " + rec + "/demos.h5 --out " + dir("alone"));
  EXPECT_EQ(alone.exit_code, 2) << alone.output;
  EXPECT_NE(alone.output.find("needs the EXPERIMENT whose networks learn from it"),
            std::string::npos)
      << alone.output;
}

TEST(Demos, PythonReadsTheDatasetWithH5py) {
  if (std::system("/usr/bin/python3 -c 'import h5py' 2>/dev/null") != 0)
    GTEST_SKIP() << "python3-h5py is not installed (scripts/setup.sh installs it)";
  const std::string rec = dir("h5py");
  Result r = run_hebbsim("run " + kSource + "/configs/condition1.yaml" + kShort + " --record " +
                         rec + "/demos.h5 --out " + rec);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  FILE* pipe = popen(
      ("/usr/bin/python3 " + kSource + "/tests/read_demos.py " + rec + "/demos.h5 5 2>&1").c_str(),
      "r");
  char line[512] = "";
  std::string output;
  while (fgets(line, sizeof line, pipe)) output += line;
  EXPECT_EQ(pclose(pipe), 0) << output;
}

}  // namespace
