// The person's input device (hebbsim/device.hpp) as a sensor: at every step it publishes
// the velocity the person asks of the palm and the buttons held, the share-control button
// as the person's control.request to the arbiter, and writes them to device_trace.csv,
// which `device: trace` plays back exactly.
#include <hebbsim/files.hpp>
#include <hebbsim/plugin.hpp>
#include <hebbsim/signals.hpp>

#include "backend.hpp"
#include "trace_format.hpp"

namespace hebbsim::devices {

class Device : public Plugin {
 public:
  static std::vector<ParamSpec> parameters() {
    return {
        {"device", ParamType::String, "keyboard",
         "keyboard (the teach window), gamepad (SDL2), spacenav (spacenavd) or trace (a "
         "recorded device_trace.csv)"},
        {"signal", ParamType::String, signals::kDevice, "bus signal to publish on"},
        ParamSpec{"speed", ParamType::Double, "0.04",
                  "palm speed at full deflection or a held key (m/s)"}
            .above(0),
        ParamSpec{"angular_speed", ParamType::Double, "0.5", "rotation at full deflection (rad/s)"}
            .at_least(0),
        {"trace", ParamType::Path, "''", "the trace a `trace` device plays back"},
        ParamSpec{"gamepad", ParamType::Int, "0", "which game controller, from 0"}.at_least(0),
        ParamSpec{"dead_zone", ParamType::Double, "0.15", "stick deflections below this are 0"}
            .at_least(0)
            .below(1),
        {"record", ParamType::Bool, "true", "write device_trace.csv"},
    };
  }

  void configure(const Params& params, Context& ctx) override {
    signal_ = params.get_string("signal");
    speed_ = params.get_double("speed");
    angular_speed_ = params.get_double("angular_speed");
    const std::string& kind = params.get_string("device");
    if (kind == "keyboard" || kind == "gamepad" || kind == "spacenav")
      backend_ = open_input(kind, params);
    else if (kind == "trace")
      backend_ = make_trace(params);
    else
      params.fail("device", "'" + kind + "' is not one of keyboard, gamepad, spacenav, trace");
    record_ = params.get_bool("record");
    ctx.publishes(signal_, params.where("signal"), DeviceInput::channels());
    ctx.publishes(signals::kRequest, {}, {kRequestChannel});
  }

  void start(Context& ctx) override {
    ctx.bus().publish(signal_, {DeviceInput::channels(), DeviceInput{}.values()});
    ctx.bus().publish(signals::kRequest, {{kRequestChannel}, {0.0}});
    if (record_) {
      trace_ = AppendFile(ctx.output_dir() + "/device_trace.csv");
      trace_.add(std::string(kTraceHeader) + "\n");
    }
  }

  void step(Context& ctx) override {
    DeviceInput in = backend_->read(ctx.attempt());
    if (backend_->scaled()) {
      in.linear *= speed_;
      in.angular *= angular_speed_;
    }
    ctx.bus().set(signal_, in.values());
    ctx.bus().set(signals::kRequest, {in.held(DeviceInput::kShareControl) ? 1.0 : 0.0});
    if (record_) trace_.add(trace_row(ctx.attempt().number, ctx.attempt().time_s, in));
  }

  // Whole rows, an attempt at a time (a full disk stops the run naming the file).
  void end_attempt(bool, Context&) override { trace_.flush(); }
  void finish(Context&) override { trace_.flush(); }

 private:
  inline static const Channel kRequestChannel{"handover", 0, 1, 0, ""};  // 1 while held

  std::unique_ptr<Backend> backend_;
  std::string signal_;
  double speed_ = 0.04, angular_speed_ = 0.5;
  bool record_ = true;
  AppendFile trace_;
};

}  // namespace hebbsim::devices

HEBBSIM_PLUGIN(hebbsim::devices::Device, Sensor, "device",
               "a person's input device (keyboard, gamepad, SpaceNavigator, or a recorded trace): "
               "the palm velocity asked and the buttons held");
