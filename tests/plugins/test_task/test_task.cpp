// A world-free task for scheduler tests: each attempt succeeds with probability
// `p_success` after a random duration, drawn from the plugin's own stream. It also records
// what it saw (ticks, snapshot values) so tests can check the scheduler's promises.
#include <fstream>
#include <hebbsim/plugin.hpp>

namespace {

class TestTask : public hebbsim::Plugin {
 public:
  static std::vector<hebbsim::ParamSpec> parameters() {
    return {
        hebbsim::ParamSpec{"p_success", hebbsim::ParamType::Double, "0.5",
                           "probability that an attempt succeeds"}
            .in(0, 1),
        hebbsim::ParamSpec{"max_s", hebbsim::ParamType::Double, "2.0",
                           "attempts end at a random time up to this"}
            .in(0, 1e6),
        {"label", hebbsim::ParamType::String, "", "required: a word written into attempts.csv"}};
  }
  void configure(const hebbsim::Params& params, hebbsim::Context&) override {
    p_ = params.get_double("p_success");
    max_s_ = params.get_double("max_s");
    label_ = params.get_string("label");
  }
  void begin_attempt(hebbsim::Context& ctx) override {
    std::uniform_real_distribution<double> u(0.0, 1.0);
    end_s_ = 0.1 + u(ctx.rng()) * max_s_;
    success_ = u(ctx.rng()) < p_;
    steps_ = 0;
    ctx.annotate("label", label_);
  }
  void step(hebbsim::Context& ctx) override {
    ++steps_;
    if (ctx.attempt().time_s >= end_s_) {
      ctx.annotate("steps", std::to_string(steps_));
      ctx.end_attempt(success_, success_ ? "drawn success" : "drawn failure");
    }
  }

 private:
  double p_ = 0.5, max_s_ = 2.0, end_s_ = 1.0;
  bool success_ = false;
  int steps_ = 0;
  std::string label_;
};

}  // namespace

HEBBSIM_PLUGIN(TestTask, Task, "test_task", "test-only task with random outcomes");
