// The network plugins (predictive_hebbian, hebbian) run alone by the test kit
// (hebbsim/testing.hpp): synthetic signals on the bus in, network.* signals and files out.
// Many tests read the afferent code through the prediction network: with weights loaded
// as an identity matrix, network.activation is the afferent activation itself.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <hebbsim/config.hpp>
#include <hebbsim/signals.hpp>
#include <hebbsim/testing.hpp>
#include <memory>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "bench/network.hpp"
#include "kit.hpp"

namespace hebbsim {
namespace {

namespace fs = std::filesystem;
constexpr double kPi = 3.14159265358979323846;

// ---- small helpers --------------------------------------------------------------------

struct Table {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  double num(std::size_t row, const std::string& column) const {
    return std::stod(str(row, column));
  }
  std::string str(std::size_t row, const std::string& column) const {
    for (std::size_t c = 0; c < header.size(); ++c)
      if (header[c] == column) return rows.at(row).at(c);
    throw std::runtime_error("no column " + column);
  }
};

Table read_table(const std::string& name) {
  std::ifstream in(std::string(HEBBSIM_TEST_TABLES) + "/" + name);
  if (!in) throw std::runtime_error("cannot open table " + name);
  Table t;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> fields;
    std::stringstream ss(line);
    std::string f;
    while (std::getline(ss, f, ',')) fields.push_back(f);
    (t.header.empty() ? t.header : t.rows.emplace_back()) = fields;
  }
  return t;
}

std::string read_bytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// An .npy writer independent of the plugin's (so loading is checked against the format).
void write_npy(const fs::path& path, std::size_t rows, std::size_t cols,
               const std::vector<float>& w) {
  std::string header = "{'descr': '<f4', 'fortran_order': False, 'shape': (" +
                       std::to_string(rows) + ", " + std::to_string(cols) + "), }";
  while ((10 + header.size() + 1) % 64 != 0) header += ' ';
  header += '\n';
  std::ofstream out(path, std::ios::binary);
  out.write("\x93NUMPY\x01\x00", 8);
  const char len[2] = {static_cast<char>(header.size() & 0xff),
                       static_cast<char>(header.size() >> 8)};
  out.write(len, 2);
  out << header;
  out.write(reinterpret_cast<const char*>(w.data()), static_cast<std::streamsize>(w.size() * 4));
}

double gaussian(double value, double min, double max, int neurons, int k) {
  const double sigma = (max - min) / (2.0 * neurons);
  const double centre = neurons == 1 ? 0.5 * (min + max) : min + k * (max - min) / (neurons - 1);
  return std::exp(-(centre - value) * (centre - value) / (2 * sigma * sigma));
}

Signal table2_teacher() {
  Signal s;
  const char* names[] = {"shoulder_pitch", "shoulder_roll", "elbow",
                         "wrist_prosup",   "wrist_pitch",   "wrist_yaw"};
  const int neurons[] = {45, 45, 45, 33, 33, 33};
  for (int j = 0; j < 6; ++j)
    s.channels.push_back(
        {names[j], j == 5 ? -20.0 : -15.0, j == 5 ? 20.0 : 15.0, neurons[j], "deg/s"});
  s.values.assign(6, 0.0);
  return s;
}

fs::path scratch_root() {
  return fs::temp_directory_path() / ("hebbsim_test_network_" + std::to_string(::getpid()));
}

fs::path fresh_dir(const std::string& name) {
  const fs::path dir = scratch_root() / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// Removes this process's scratch directories when the tests are done.
class ScratchCleanup : public ::testing::Environment {
 public:
  void TearDown() override { fs::remove_all(scratch_root()); }
};
const ::testing::Environment* const kScratchCleanup =
    ::testing::AddGlobalTestEnvironment(new ScratchCleanup);

// Phases for Net: one that learns, one that does not (hypothesis labels given or not).
PhaseSpec learning(const std::string& name = "train", bool hypothesis = false) {
  PhaseSpec p = testing::phase(name, -1, true);
  p.hypothesis = hypothesis;
  return p;
}
PhaseSpec trying(const std::string& name = "test", bool hypothesis = false) {
  PhaseSpec p = testing::phase(name);
  p.hypothesis = hypothesis;
  return p;
}

// One network plugin run as `hebbsim run` runs it (one tick per step at its rate, seed 7),
// the test standing in for its inputs (declared with input() before start(); the arbiter's
// control.actor is one) and for the task's verdict (end()).
class Net {
 public:
  Net(const std::string& plugin, const std::string& params_yaml, const fs::path& dir,
      double rate_hz = 20, std::vector<PhaseSpec> phases = {learning(), trying()})
      : run_(nullptr, {7, rate_hz, rate_hz, dir.string()}) {
    Node given = parse_yaml_string(params_yaml, "test");
    if (!given.has("publish_activation")) given["publish_activation"] = Node::scalar("true");
    const PluginType& lib = testing::library(plugin);
    run_.add("network", lib.kind, lib.create(), Params(lib.parameters, given, plugin), 0, plugin);
    run_.input(signals::kActor, {{{"actor", 0, 1, 0, ""}}, {signals::kTeacher}});
    run_.set_phases(std::move(phases));
  }
  void input(const std::string& signal, Signal initial) { run_.input(signal, std::move(initial)); }
  void set(const std::string& signal, const std::vector<double>& values) {
    run_.set(signal, values);
  }
  void start() { run_.start(); }
  // An attempt of the first phase that learns (or does not), or of `phase`.
  void begin(bool learn, bool robot = false) { begin_in(learn ? "train" : "test", robot); }
  void begin_in(const std::string& phase, bool robot = false) {
    set_robot(robot);
    run_.begin(phase);
  }
  // Who acts, as the arbiter says it (control.actor).
  void set_robot(bool robot) {
    run_.set(signals::kActor, {robot ? signals::kRobot : signals::kTeacher});
  }
  void step() { run_.tick(); }    // inputs set since the last step
  void to_time(double seconds) {  // steps until the attempt is that far (at least one)
    do run_.tick();
    while (run_.attempt_info().time_s < seconds - 1e-9);
  }
  void end(bool success) {
    run_.decide(success, success ? "the test's success" : "the test's failure");
    run_.end();
  }
  void end_phase() { run_.end_phase(); }  // weights_PHASE.npy of the last attempt's phase
  const AttemptInfo& attempt() const { return run_.attempt_info(); }
  const std::vector<double>& out(const std::string& name) {
    return run_.bus().get("network." + name).values;
  }

 private:
  testing::TestRun run_;
};

// Identity weights (afferent j -> efferent j), written as .npy.
std::string identity_weights(const fs::path& dir, std::size_t n) {
  std::vector<float> w(n * n, 0.0f);
  for (std::size_t j = 0; j < n; ++j) w[j * n + j] = 1.0f;
  const fs::path path = dir / "identity.npy";
  write_npy(path, n, n, w);
  return path.string();
}

// ---- tests ------------------------------------------------------------------------------

TEST(Network, PopulationCodeMatchesTable) {
  const Table t = read_table("network_population_code.csv");
  ASSERT_FALSE(t.rows.empty());
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    const double value = t.num(r, "value"), min = t.num(r, "min"), max = t.num(r, "max");
    const int neurons = static_cast<int>(t.num(r, "neurons")),
              k = static_cast<int>(t.num(r, "neuron"));
    const double expected = t.num(r, "activation");
    for (const char* kernel : {"dense", "sparse"}) {
      SCOPED_TRACE("row " + std::to_string(r) + " kernel " + kernel);
      const fs::path dir = fresh_dir("code");
      Net net("predictive_hebbian",
              std::string("{inputs: [s], hypotheses: '', delays: [0], kernel: ") + kernel +
                  ", load_weights: " + identity_weights(dir, neurons) + "}",
              dir);
      net.input("s", coded_signal("c", 1, min, max, neurons, "u"));
      net.input("teacher.command", coded_signal("j", 1, -1, 1, neurons, "u"));
      net.start();
      net.begin(false, true);
      net.set("s", {value});
      net.step();
      const double got = net.out("activation").at(k);
      // The sparse kernel drops activations below its cutoff (1e-6).
      const double want = std::string(kernel) == "sparse" && expected < 1e-6 ? 0.0 : expected;
      EXPECT_NEAR(got, want, 1e-6 * std::max(1e-3, want));
    }
  }
}

TEST(Network, CodesOverrideTheChannelMetadata) {
  // The bus says 35 neurons over [-100, 100]; `codes` makes channel c0 11 neurons over
  // [0, 10] and every other channel of s 5 neurons over [-1, 1].
  const fs::path dir = fresh_dir("codes");
  Net net("predictive_hebbian",
          "{inputs: [s], hypotheses: '', delays: [0], cutoff: 0, load_weights: " +
              identity_weights(dir, 16) +
              ", codes: {s: {neurons: 5, min: -1, max: 1, c0: {neurons: 11, min: 0, max: 10}}}}",
          dir);
  net.input("s", coded_signal("c", 2, -100, 100, 35, "deg"));
  net.input("teacher.command", coded_signal("j", 1, -1, 1, 16, "u"));
  net.start();
  net.begin(false, true);
  net.set("s", {6.3, -0.2});
  net.step();
  const std::vector<double>& a = net.out("activation");
  for (int k = 0; k < 11; ++k) EXPECT_NEAR(a.at(k), gaussian(6.3, 0, 10, 11, k), 1e-6) << k;
  for (int k = 0; k < 5; ++k) EXPECT_NEAR(a.at(11 + k), gaussian(-0.2, -1, 1, 5, k), 1e-6) << k;
}

TEST(Network, DelayQueueReadsTheSampleFromExactlyTheDelayAgo) {
  const Table t = read_table("network_delays.csv");
  ASSERT_FALSE(t.rows.empty());
  auto sample = [](int k) { return -60.0 + 0.7 * k; };  // distinct, far from the range ends
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    SCOPED_TRACE("row " + std::to_string(r));
    const double delay = t.num(r, "delay_s"), rate = t.num(r, "rate_hz");
    const int steps = static_cast<int>(t.num(r, "steps")),
              source = static_cast<int>(t.num(r, "source"));
    const fs::path dir = fresh_dir("delay");
    std::ostringstream params;
    params << "{inputs: [s], hypotheses: '', decoder: gaussian, delays: [" << delay
           << "], load_weights: " << identity_weights(dir, 101) << "}";
    Net net("predictive_hebbian", params.str(), dir, rate);
    net.input("s", coded_signal("c", 1, -100, 100, 101, "deg"));
    net.input("teacher.command", coded_signal("j", 1, -100, 100, 101, "deg"));
    net.start();
    // A first attempt fills the queue with other values: nothing may leak into the next.
    net.begin(false, true);
    for (int k = 0; k < 80; ++k) {
      net.set("s", {50.0 - k});
      net.step();
    }
    net.end(true);
    net.begin(false, true);
    for (int k = 0; k <= steps; ++k) {
      net.set("s", {sample(k)});
      net.step();
    }
    // The Gaussian decoder recovers the coded value from the (identity-mapped) activation.
    EXPECT_NEAR(net.out("command").at(0), sample(source), 1e-3);
  }
}

TEST(Network, OneStepIsLmsForPredictiveAndHebbianForBaseline) {
  const Table t = read_table("network_lms.csv");
  ASSERT_FALSE(t.rows.empty());
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    SCOPED_TRACE("row " + std::to_string(r));
    const std::string plugin = t.str(r, "plugin");
    const double eta = t.num(r, "eta"), x = t.num(r, "x"), y = t.num(r, "y"),
                 cutoff = t.num(r, "cutoff");
    const int n_channels = static_cast<int>(t.num(r, "channels"));
    std::ostringstream params;
    const bool normalized = t.str(r, "normalized") == "true";
    params << "{inputs: [s], hypotheses: '', delays: [0], eta: " << eta
           << ", kernel: " << t.str(r, "kernel") << ", cutoff: " << cutoff
           << ", normalized: " << t.str(r, "normalized") << "}";
    Net net(plugin, params.str(), fresh_dir("lms"));
    net.input("s", coded_signal("c", n_channels, -100, 100, 35, "deg"));
    net.input("teacher.command", table2_teacher());
    net.start();
    double norm2 = 0;  // |u|^2 of this input, with the plugin's cutoff
    for (int k = 0; k < 35; ++k) {
      const double a = gaussian(x, -100, 100, 35, k);
      if (a >= cutoff) norm2 += n_channels * a * a;
    }
    const double step_gain = normalized ? eta : eta * norm2;  // eta_effective * |u|^2
    std::vector<double> e;                                    // the teacher's code
    const Signal teacher = table2_teacher();
    for (const Channel& c : teacher.channels)
      for (int k = 0; k < c.neurons; ++k) e.push_back(gaussian(y, c.min, c.max, c.neurons, k));

    net.begin(true);
    net.set("s", std::vector<double>(n_channels, x));
    net.set("teacher.command", std::vector<double>(6, y));
    std::vector<std::vector<double>> preds;
    for (int s = 0; s < 3; ++s) {
      net.step();
      preds.push_back(net.out("activation"));
    }
    ASSERT_EQ(preds[0].size(), e.size());
    const double factor = 1 - step_gain;
    const double tolerance = 1e-5;  // float32 weights, sums over up to ~400 active neurons
    for (std::size_t i = 0; i < e.size(); ++i) {
      EXPECT_EQ(preds[0][i], 0.0);  // zero weights predict nothing
      if (plugin == "predictive_hebbian") {
        EXPECT_NEAR(e[i] - preds[1][i], factor * e[i], tolerance);
        EXPECT_NEAR(e[i] - preds[2][i], factor * factor * e[i], tolerance);
      } else {
        EXPECT_NEAR(preds[1][i], step_gain * e[i], tolerance);
        EXPECT_NEAR(preds[2][i], 2 * step_gain * e[i], tolerance);
      }
    }
  }
}

TEST(Network, PredictionGetsLearnedWeightsEverySyncPeriod) {
  // sync_period 0.5 s at 20 Hz: 10 learning steps on stale (zero) predictions, then a copy.
  const double eta = 0.01, x = 0, y = 0;
  Net net("predictive_hebbian",
          "{inputs: [s], hypotheses: '', delays: [0], cutoff: 0, sync_period: 0.5, eta: 0.01}",
          fresh_dir("sync"));
  net.input("s", coded_signal("c", 1, -50, 50, 35, "deg"));
  net.input("teacher.command", table2_teacher());
  net.start();
  double norm2 = 0;
  for (int k = 0; k < 35; ++k) norm2 += std::pow(gaussian(x, -50, 50, 35, k), 2);
  net.begin(true);
  net.set("teacher.command", std::vector<double>(6, y));
  const std::size_t peak = 22;  // shoulder_pitch neuron at 0 deg/s
  for (int s = 0; s < 10; ++s) {
    net.step();
    EXPECT_EQ(net.out("activation").at(peak), 0.0) << "step " << s;
  }
  net.step();  // sees the weights after 10 updates, each with e_pred = 0
  EXPECT_NEAR(net.out("activation").at(peak), 10 * eta * norm2, 1e-5);
}

TEST(Network, LearnsAMappingThatNeedsTheDelayedInput) {
  // y(t) = 10 cos(2 pi t / 5) from x(t) = 40 sin(2 pi t / 5): not a function of x(t)
  // alone (x rises and falls through the same values), but of x(t) and x(t - 1.5 s).
  const fs::path dir = fresh_dir("mapping");
  Net net("predictive_hebbian", "{inputs: [s], hypotheses: '', delays: [0, 1.5], eta: 0.2}", dir);
  net.input("s", coded_signal("c", 1, -50, 50, 35, "deg"));
  net.input("teacher.command", coded_signal("j", 1, -15, 15, 45, "deg/s"));
  net.start();
  auto run = [&](bool learn, double shift) {
    net.begin(learn);
    double sq = 0;
    int n = 0;
    for (int k = 0; k < 240; ++k) {
      const double t = k / 20.0 + shift;
      net.set("s", {40 * std::sin(2 * kPi * t / 5)});
      net.set("teacher.command", {10 * std::cos(2 * kPi * t / 5)});
      net.step();
      if (k >= 30) {  // once the delayed input is real
        sq += std::pow(net.out("rmse").at(0), 2);
        ++n;
      }
    }
    net.end(true);
    return std::sqrt(sq / n);
  };
  const double before = run(false, 0.3);
  for (int a = 0; a < 15; ++a) run(true, 0.37 * a);
  const double after = run(false, 0.3);
  EXPECT_GT(before, 5.0);
  EXPECT_LT(after, 0.6);  // WTA resolution: half a neuron spacing is 0.34 deg/s
  // The per-attempt RMSE file has a row per attempt.
  std::ifstream csv(dir / "prediction_rmse.csv");
  int lines = 0;
  for (std::string line; std::getline(csv, line);) ++lines;
  EXPECT_EQ(lines, 1 + 17);
}

TEST(Network, FailedAttemptLeavesTheWeightsExactlyAsBefore) {
  for (const char* sync : {"0", "0.5"}) {
    SCOPED_TRACE(std::string("sync_period ") + sync);
    const fs::path dir = fresh_dir(std::string("failed_") + sync);
    Net net("predictive_hebbian",
            std::string("{inputs: [s], hypotheses: '', eta: 0.05, sync_period: ") + sync + "}", dir,
            20, {learning("before"), learning("after")});
    net.input("s", coded_signal("c", 3, -50, 50, 35, "deg"));
    net.input("teacher.command", table2_teacher());
    net.start();
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> x(-50, 50), y(-15, 15);
    auto attempt = [&](const std::string& phase, bool success,
                       std::vector<double>* last_activation) {
      net.begin_in(phase);
      for (int k = 0; k < 100; ++k) {
        net.set("s", {x(rng), x(rng), x(rng)});
        net.set("teacher.command", std::vector<double>(6, y(rng)));
        net.step();
      }
      if (last_activation) *last_activation = net.out("activation");
      net.end(success);
    };
    attempt("before", true, nullptr);
    net.end_phase();
    std::vector<double> during;
    attempt("after", false, &during);
    net.end_phase();
    const std::string before = read_bytes(dir / "weights_before.npy");
    ASSERT_GT(before.size(), 128u);
    EXPECT_EQ(before, read_bytes(dir / "weights_after.npy"));
    // The failed attempt did learn (tentatively): its predictions were not all zero.
    double energy = 0;
    for (double a : during) energy += a * a;
    EXPECT_GT(energy, 0.0);
  }
}

// The .npy data of a weights file (header length at bytes 8-9, format 1.0).
std::vector<float> npy_data(const fs::path& path) {
  const std::string bytes = read_bytes(path);
  const std::size_t header =
      10 + static_cast<unsigned char>(bytes.at(8)) + 256 * static_cast<unsigned char>(bytes.at(9));
  std::vector<float> w((bytes.size() - header) / 4);
  std::memcpy(w.data(), bytes.data() + header, w.size() * 4);
  return w;
}

TEST(Network, LearnsEveryLearnPeriodAndPredictsEveryStep) {
  // learn_period 0.15 s at 20 Hz: learning on steps 0, 3, 6, ...; each step predicts first.
  const double eta = 0.01, x = 0;
  Net net("predictive_hebbian",
          "{inputs: [s], hypotheses: '', delays: [0], cutoff: 0, learn_period: 0.15, eta: 0.01}",
          fresh_dir("learn_period"));
  net.input("s", coded_signal("c", 1, -50, 50, 35, "deg"));
  net.input("teacher.command", table2_teacher());
  net.start();
  double norm2 = 0;
  for (int k = 0; k < 35; ++k) norm2 += std::pow(gaussian(x, -50, 50, 35, k), 2);
  const double gain = eta * norm2;  // one LMS step takes this share of the remaining error
  net.begin(true);
  net.set("teacher.command", std::vector<double>(6, 0.0));
  const std::size_t peak = 22;  // shoulder_pitch neuron at 0 deg/s (activation 1 in e)
  const int updates_seen[] = {0, 1, 1, 1, 2, 2, 2, 3};
  for (int step = 0; step < 8; ++step) {
    net.step();
    EXPECT_NEAR(net.out("activation").at(peak), 1 - std::pow(1 - gain, updates_seen[step]), 1e-5)
        << "step " << step;
  }
}

TEST(Network, LearnsOnlyWhileTheTeacherActsInALearningPhase) {
  const fs::path dir = fresh_dir("when");
  Net net("predictive_hebbian", "{inputs: [s], hypotheses: '', eta: 0.05}", dir, 20,
          {trying("test"), learning("robot"), learning("takeover")});
  net.input("s", coded_signal("c", 2, -50, 50, 35, "deg"));
  net.input("teacher.command", table2_teacher());
  net.start();
  auto attempt = [&](const std::string& phase, double takeover_step) {
    net.begin_in(phase);
    for (int k = 0; k < 40; ++k) {
      if (k == takeover_step) net.set_robot(true);
      net.set("s", {k - 20.0, 20.0 - k});
      net.set("teacher.command", std::vector<double>(6, 5.0));
      net.step();
    }
    net.end(true);
  };
  auto all_zero = [&](const std::string& phase) {
    net.end_phase();
    for (float w : npy_data(dir / ("weights_" + phase + ".npy")))
      if (w != 0) return false;
    return true;
  };
  attempt("test", -1);  // a test phase: the teacher acts, nothing is learned
  EXPECT_TRUE(all_zero("test"));
  attempt("robot", 0);  // a learning phase, but the robot acts from the start
  EXPECT_TRUE(all_zero("robot"));
  attempt("takeover", 20);  // the teacher acts for 1 s: learned
  EXPECT_FALSE(all_zero("takeover"));
}

TEST(Network, WeightMeansPerDelayMatchTheWeightsFile) {
  const fs::path dir = fresh_dir("means");
  Net net("predictive_hebbian", "{inputs: [s], hypotheses: '', eta: 0.01, log_period: 0}", dir);
  net.input("s", coded_signal("c", 4, -50, 50, 35, "deg"));
  net.input("teacher.command", table2_teacher());
  net.start();
  net.begin(true);
  for (int k = 0; k < 100; ++k) {
    const double x = 40 * std::sin(k / 10.0);
    net.set("s", {x, -x, 0.5 * x, 10});
    net.set("teacher.command", std::vector<double>(6, 0.2 * x));
    net.step();
  }
  net.end(true);
  net.end_phase();
  const std::vector<float> w = npy_data(dir / "weights_train.npy");
  const std::size_t block = 4 * 35 * 234;  // one delay: 4 channels x 35 neurons x 234
  ASSERT_EQ(w.size(), 3 * block);
  std::ifstream csv(dir / "weight_means.csv");
  std::vector<std::vector<std::string>> rows;
  for (std::string line; std::getline(csv, line);) {
    std::vector<std::string> f;
    std::stringstream ss(line);
    for (std::string x; std::getline(ss, x, ',');) f.push_back(x);
    rows.push_back(f);
  }
  ASSERT_EQ(rows.front(), (std::vector<std::string>{"time_s", "learn_time_s", "phase", "attempt",
                                                    "delay_0", "delay_1.5", "delay_3"}));
  ASSERT_EQ(rows.size(), 1u + 100 + 1);  // header, every step, end of the attempt
  for (int d = 0; d < 3; ++d) {
    double sum = 0;
    for (std::size_t i = d * block; i < (d + 1) * block; ++i) sum += w[i];
    EXPECT_NEAR(std::stod(rows.back()[4 + d]), sum / block, 1e-9);
    // The per-step value (tracked incrementally) agrees with the exact one.
    EXPECT_NEAR(std::stod(rows[rows.size() - 2][4 + d]), sum / block,
                1e-6 * std::abs(sum / block) + 1e-9);
  }
  EXPECT_GT(std::stod(rows.back()[4]), 0.0);
}

TEST(Network, SaveThenLoadIsBitExact) {
  const fs::path dir = fresh_dir("save_load");
  const std::vector<PhaseSpec> with_hypotheses = {learning("train", true), trying("test", true)};
  std::vector<double> probe;
  auto setup = [](Net& net) {
    net.input("encoders", coded_signal("e", 8, -100, 100, 35, "deg"));
    net.input("pixels", coded_signal("p", 6, 120, 1600, 20, "px"));
    net.input("task.hypotheses", coded_signal("h", 2, 0, 1, 0, ""));
    net.input("teacher.command", table2_teacher());
    net.start();
  };
  auto probe_step = [](Net& net) {
    net.begin_in("test", true);
    net.set("encoders", std::vector<double>(8, 12.5));
    net.set("pixels", std::vector<double>(6, 700));
    net.set("task.hypotheses", {0, 1});
    net.step();
    return net.out("activation");
  };
  {
    Net net("predictive_hebbian", "{eta: 0.002, init_sd: 0.01}", dir, 20, with_hypotheses);
    setup(net);
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> x(-100, 100), px(120, 1600), y(-15, 15);
    net.begin(true);
    for (int k = 0; k < 100; ++k) {
      std::vector<double> e(8), p(6);
      for (double& v : e) v = x(rng);
      for (double& v : p) v = px(rng);
      net.set("encoders", e);
      net.set("pixels", p);
      net.set("task.hypotheses", {1, 0});
      net.set("teacher.command", std::vector<double>(6, y(rng)));
      net.step();
    }
    net.end(true);
    net.end_phase();
    probe = probe_step(net);
  }
  const fs::path saved = dir / "weights_train.npy";
  Net loaded("predictive_hebbian", "{load_weights: " + saved.string() + "}", dir, 20,
             {trying("reloaded"), trying("test", true)});
  setup(loaded);
  loaded.begin_in("reloaded");  // an attempt that learns nothing: the weights as loaded
  loaded.end(true);
  loaded.end_phase();
  EXPECT_EQ(read_bytes(saved), read_bytes(dir / "weights_reloaded.npy"));
  EXPECT_EQ(probe, probe_step(loaded));

  // The sidecar names every row and column; a network of another layout refuses the file.
  std::ifstream sidecar(dir / "weights_train.json");
  std::stringstream json;
  json << sidecar.rdbuf();
  EXPECT_NE(json.str().find("\"delay_s\": 1.5"), std::string::npos);
  EXPECT_NE(json.str().find("\"joint\": \"wrist_yaw\""), std::string::npos);
  Net other("predictive_hebbian", "{delays: [0, 1.5], load_weights: " + saved.string() + "}", dir);
  other.input("encoders", coded_signal("e", 8, -100, 100, 35, "deg"));
  other.input("pixels", coded_signal("p", 6, 120, 1600, 20, "px"));
  other.input("teacher.command", table2_teacher());
  EXPECT_THROW(other.start(), std::runtime_error);
}

TEST(Network, StopFiresOnListedActivationPatterns) {
  const Table t = read_table("network_stop.csv");
  ASSERT_FALSE(t.rows.empty());
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    SCOPED_TRACE("row " + std::to_string(r));
    const fs::path dir = fresh_dir("stop");
    // One afferent neuron (a 1-neuron population at its centre: activation 1) whose weights
    // are the efferent activation pattern: the max of joint j is m_j, at its 4th neuron.
    const Signal teacher = table2_teacher();
    std::vector<float> w;
    for (std::size_t j = 0; j < 6; ++j) {
      const double m = t.num(r, "m" + std::to_string(j + 1));
      for (int k = 0; k < teacher.channels[j].neurons; ++k)
        w.push_back(static_cast<float>(k == 3 ? m : m - 0.5));
    }
    write_npy(dir / "pattern.npy", 1, w.size(), w);
    std::ostringstream params;
    params << "{inputs: [bias], hypotheses: '', delays: [0], stop_threshold: "
           << t.num(r, "stop_threshold") << ", load_weights: " << (dir / "pattern.npy").string()
           << "}";
    Net net("predictive_hebbian", params.str(), dir);
    net.input("bias", coded_signal("b", 1, 0, 2, 1, ""));
    net.input("teacher.command", teacher);
    net.start();
    net.begin(false, true);
    net.set("bias", {1.0});
    net.step();
    EXPECT_EQ(net.out("stop").at(0), t.num(r, "stop"));
    EXPECT_FLOAT_EQ(net.out("activation").at(3), w[3]);
  }
}

TEST(Network, HypothesisNeuronsFollowEq4OnlyWhenGiven) {
  const Table t = read_table("network_hypotheses.csv");
  ASSERT_FALSE(t.rows.empty());
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    SCOPED_TRACE("row " + std::to_string(r));
    const fs::path dir = fresh_dir("hyp");
    // Afferent: 1 bias neuron + 2 x 35 hypothesis neurons, mapped 1:1 to 71 efferent ones.
    std::ostringstream params;
    params << "{inputs: [bias], delays: [0], cutoff: 0, hypothesis_tau: " << t.num(r, "tau")
           << ", load_weights: " << identity_weights(dir, 71) << "}";
    const bool given = t.num(r, "hypothesis") != 0;
    Net net("predictive_hebbian", params.str(), dir, 20, {trying("test", given)});
    net.input("bias", coded_signal("b", 1, 0, 2, 1, ""));
    net.input("task.hypotheses", coded_signal("target_", 2, 0, 1, 0, ""));
    Signal teacher = coded_signal("j", 1, 0, 2, 1, "deg/s");
    teacher.channels.push_back({"h0", -1, 1, 35, ""});
    teacher.channels.push_back({"h1", -1, 1, 35, ""});
    teacher.values.assign(3, 0.0);
    net.input("teacher.command", teacher);
    net.start();
    net.begin(false, true);
    net.set("bias", {1.0});
    net.set("task.hypotheses", {t.num(r, "lambda0"), t.num(r, "lambda1")});
    net.to_time(t.num(r, "time_s"));  // a network first steps one tick into the attempt
    const std::vector<double>& a = net.out("activation");
    for (int h = 0; h < 2; ++h) {
      const double mu = t.num(r, "lambda" + std::to_string(h)) *
                        std::cos(2 * kPi * net.attempt().time_s / t.num(r, "tau"));
      for (int k = 0; k < 35; ++k) {
        const double want = given ? gaussian(mu, -1, 1, 35, k) : 0.0;
        EXPECT_NEAR(a.at(1 + h * 35 + k), want, 1e-6) << "hypothesis " << h << " neuron " << k;
      }
    }
  }
}

TEST(Network, DecodersRecoverTheCodedValue) {
  const double value = 3.3;  // between two centres of a 45-neuron code over [-15, 15]
  const double spacing = 30.0 / 44;
  for (const char* decoder : {"wta", "centroid", "gaussian"}) {
    SCOPED_TRACE(decoder);
    const fs::path dir = fresh_dir("decoder");
    Net net("predictive_hebbian",
            std::string("{inputs: [s], hypotheses: '', delays: [0], cutoff: 0, decoder: ") +
                decoder + ", load_weights: " + identity_weights(dir, 45) + "}",
            dir);
    net.input("s", coded_signal("c", 1, -15, 15, 45, "deg/s"));
    net.input("teacher.command", coded_signal("j", 1, -15, 15, 45, "deg/s"));
    net.start();
    net.begin(false, true);
    net.set("s", {value});
    net.step();
    const double got = net.out("command").at(0);
    const double nearest = -15 + std::round((value + 15) / spacing) * spacing;
    const std::string name = decoder;
    if (name == "wta") {
      EXPECT_NEAR(got, nearest, 1e-12);
    } else if (name == "centroid") {
      EXPECT_LT(std::abs(got - value), std::abs(nearest - value));
    } else {
      EXPECT_NEAR(got, value, 1e-4);
    }
  }
}

// The sparse kernel with cutoff 0 is the dense reference exactly; with the default cutoff
// (1e-6) it differs by what the dropped activations would have contributed.
TEST(Network, SparseKernelMatchesDenseReferenceAtPaperSize) {
  const char* variants[] = {"{kernel: dense", "{kernel: sparse, cutoff: 0", "{kernel: sparse"};
  std::vector<std::vector<double>> activations[3], commands[3];
  for (int v = 0; v < 3; ++v) {
    Net net("predictive_hebbian", std::string(variants[v]) + ", eta: 0.002, init_sd: 0.02}",
            fresh_dir("dense"), 20, {learning("train", true), trying("test", true)});
    net.input("encoders", coded_signal("e", 8, -100, 100, 35, "deg"));
    net.input("pixels", coded_signal("p", 54, 120, 1600, 20, "px"));
    net.input("task.hypotheses", coded_signal("h", 2, 0, 1, 0, ""));
    net.input("teacher.command", table2_teacher());
    net.start();
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> x(-100, 100), px(120, 1600), y(-15, 15);
    for (int a = 0; a < 2; ++a) {
      net.begin(a == 0, a != 0);
      for (int k = 0; k < 80; ++k) {
        std::vector<double> e(8), p(54);
        for (double& val : e) val = x(rng);
        for (double& val : p) val = px(rng);
        net.set("encoders", e);
        net.set("pixels", p);
        net.set("task.hypotheses", {1, 0});
        net.set("teacher.command", std::vector<double>(6, y(rng)));
        net.step();
        activations[v].push_back(net.out("activation"));
        commands[v].push_back(net.out("command"));
      }
      net.end(true);
    }
  }
  EXPECT_EQ(activations[0], activations[1]);
  EXPECT_EQ(commands[0], commands[1]);
  double max_diff = 0;
  for (std::size_t s = 0; s < activations[0].size(); ++s)
    for (std::size_t i = 0; i < activations[0][s].size(); ++i)
      max_diff = std::max(max_diff, std::abs(activations[0][s][i] - activations[2][s][i]));
  double max_command_diff = 0;
  for (std::size_t s = 0; s < commands[0].size(); ++s)
    for (std::size_t j = 0; j < commands[0][s].size(); ++j)
      max_command_diff =
          std::max(max_command_diff, std::abs(commands[0][s][j] - commands[2][s][j]));
  std::cout << "sparse (cutoff 1e-6) vs dense over " << activations[0].size()
            << " steps: max |activation difference| = " << max_diff
            << ", max |command difference| = " << max_command_diff << " deg/s\n";
  EXPECT_LT(max_diff, 1e-5);
}

TEST(Network, RejectsBadParameters) {
  const fs::path dir = fresh_dir("bad");
  // Out of their declared range: refused with the parameters, before the plugin sees them.
  for (const char* params : {"{cutoff: 1}", "{eta: -1}", "{delays: [0, 1e308]}"}) {
    SCOPED_TRACE(params);
    EXPECT_THROW(Net("predictive_hebbian", params, dir), ConfigError);
  }
  const char* cases[] = {"{delays: [0, 1.525]}", "{sync_period: 0.01}", "{learn_period: 0.01}",
                         "{decoder: median}", "{kernel: gpu}"};
  for (const char* params : cases) {
    SCOPED_TRACE(params);
    Net net("predictive_hebbian", params, dir);
    net.input("encoders", coded_signal("e", 8, -100, 100, 35, "deg"));
    net.input("pixels", coded_signal("p", 6, 120, 1600, 20, "px"));
    net.input("teacher.command", table2_teacher());
    EXPECT_THROW(net.start(), ConfigError);
  }
  Net net("predictive_hebbian", "{codes: {pixels: {nonexistent_channel: {neurons: 3}}}}", dir);
  net.input("encoders", coded_signal("e", 8, -100, 100, 35, "deg"));
  net.input("pixels", coded_signal("p", 6, 120, 1600, 20, "px"));
  net.input("teacher.command", table2_teacher());
  EXPECT_THROW(net.start(), ConfigError);
}

}  // namespace
}  // namespace hebbsim
