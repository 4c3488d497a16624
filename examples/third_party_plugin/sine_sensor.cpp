// An example sensor from outside the hebbsim tree: a sine wave of configurable frequency
// on the bus, with the metadata a network needs to encode it. It writes what it sensed
// to sine_sensor.csv, so you can see it ran: through the SDK's AppendFile, which grows by
// whole rows and names the file when the disk is full (hebbsim/files.hpp).
#include <cmath>
#include <hebbsim/files.hpp>
#include <hebbsim/plugin.hpp>
#include <sstream>

namespace {

class SineSensor : public hebbsim::Plugin {
 public:
  static std::vector<hebbsim::ParamSpec> parameters() {
    using hebbsim::ParamSpec, hebbsim::ParamType;
    return {ParamSpec{"frequency_hz", ParamType::Double, "0.5", "frequency of the wave"}.above(0),
            ParamSpec{"neurons", ParamType::Int, "21", "population size suggested to networks"}.in(
                1, 10000),
            {"signal", ParamType::String, "sine", "bus signal to publish on"}};
  }
  void configure(const hebbsim::Params& params, hebbsim::Context& ctx) override {
    frequency_ = params.get_double("frequency_hz");
    channel_ = {"sine", -1.0, 1.0, static_cast<int>(params.get_int("neurons")), ""};
    signal_ = params.get_string("signal");
    ctx.publishes(signal_, params.where("signal"), {channel_});  // what it publishes, declared
  }
  void start(hebbsim::Context& ctx) override {
    ctx.bus().publish(signal_, {{channel_}, {0.0}});
    log_ = hebbsim::AppendFile(ctx.output_dir() + "/sine_sensor.csv");
    log_.add("attempt,t,value\n");
  }
  void step(hebbsim::Context& ctx) override {
    const double t = ctx.attempt().time_s;
    const double v = std::sin(2 * M_PI * frequency_ * t);
    ctx.bus().set(signal_, {v});
    std::ostringstream row;
    row << ctx.attempt().number << "," << t << "," << v << "\n";
    log_.add(row.str());
  }
  void end_attempt(bool, hebbsim::Context&) override { log_.flush(); }
  void finish(hebbsim::Context&) override { log_.flush(); }

 private:
  double frequency_ = 0.5;
  hebbsim::Channel channel_;
  std::string signal_;
  hebbsim::AppendFile log_;
};

}  // namespace

HEBBSIM_PLUGIN(SineSensor, Sensor, "sine_sensor", "example out-of-tree sensor: a sine wave");
