// An example sensor from outside the hebbsim tree: a sine wave of configurable frequency
// on the bus, with the metadata a network needs to encode it. It writes what it sensed
// to sine_sensor.csv, so you can see it ran.
#include <hebbsim/plugin.hpp>

#include <cmath>
#include <fstream>

namespace {

class SineSensor : public hebbsim::Plugin {
 public:
  static std::vector<hebbsim::ParamSpec> parameters() {
    return {{"frequency_hz", hebbsim::ParamType::Double, "0.5", "frequency of the wave"},
            {"neurons", hebbsim::ParamType::Int, "21", "population size suggested to networks"}};
  }
  void configure(const hebbsim::Params& params, hebbsim::Context&) override {
    frequency_ = params.get_double("frequency_hz");
    if (frequency_ <= 0) params.fail("frequency_hz", "must be positive");
    neurons_ = static_cast<int>(params.get_int("neurons"));
  }
  void start(hebbsim::Context& ctx) override {
    hebbsim::Signal s;
    s.channels.push_back({"sine", -1.0, 1.0, neurons_, ""});
    s.values.push_back(0.0);
    ctx.bus().publish("sine", s);
    log_.open(ctx.output_dir() + "/sine_sensor.csv");
    log_ << "attempt,t,value\n";
  }
  void step(hebbsim::Context& ctx) override {
    const double t = ctx.attempt().time_s;
    const double v = std::sin(2 * M_PI * frequency_ * t);
    ctx.bus().set("sine", {v});
    log_ << ctx.attempt().number << "," << t << "," << v << "\n";
  }

 private:
  double frequency_ = 0.5;
  int neurons_ = 21;
  std::ofstream log_;
};

}  // namespace

HEBBSIM_PLUGIN(SineSensor, Sensor, "sine_sensor", "example out-of-tree sensor: a sine wave")
