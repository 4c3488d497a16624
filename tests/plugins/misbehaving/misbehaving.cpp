// A world-free task that breaks the rules on purpose, chosen by `fault`: the scheduler must
// stop it with a message that names the plugin, never crash or carry on silently.
#include <cmath>
#include <csignal>
#include <hebbsim/plugin.hpp>
#include <stdexcept>

namespace {

class Misbehaving : public hebbsim::Plugin {
 public:
  static std::vector<hebbsim::ParamSpec> parameters() {
    return {{"fault", hebbsim::ParamType::String, "none",
             "none, throw_int (in step), throw_std (in step), throw_later (in step of the "
             "second attempt), undeclared_publish, undeclared_read, unrestricted_bus, commit, "
             "declare_late (in start), end_attempt_late, inf_signal (in step), segfault (in "
             "step: a crash)"},
            {"signal", hebbsim::ParamType::String, "misbehaving.out", "what it publishes"}};
  }
  void configure(const hebbsim::Params& params, hebbsim::Context& ctx) override {
    fault_ = params.get_string("fault");
    signal_ = params.get_string("signal");
    ctx.publishes(signal_, params.where("signal"));
  }
  void start(hebbsim::Context& ctx) override {
    if (fault_ == "declare_late") ctx.reads("encoders");
    ctx.bus().publish(signal_, {{{"x", 0, 1, 0, ""}}, {0.0}});
  }
  void step(hebbsim::Context& ctx) override {
    if (fault_ == "throw_int") throw 42;
    if (fault_ == "throw_std" || (fault_ == "throw_later" && ctx.attempt().number > 0))
      throw std::runtime_error("misbehaving on purpose");
    if (fault_ == "undeclared_publish")
      ctx.bus().publish("elsewhere", {{{"x", 0, 1, 0, ""}}, {1.0}});
    if (fault_ == "undeclared_read") ctx.bus().find("encoders");
    if (fault_ == "unrestricted_bus") ctx.bus().client(nullptr).publish("elsewhere", {});
    if (fault_ == "commit") ctx.bus().commit();
    if (fault_ == "inf_signal") ctx.bus().set(signal_, {HUGE_VAL});
    if (fault_ == "segfault") {
      // The default action, as a crash without handlers has: under ASan (which handles
      // SIGSEGV itself and exits 1) the process still dies by the signal.
      std::signal(SIGSEGV, SIG_DFL);
      std::raise(SIGSEGV);
    }
    if (ctx.attempt().time_s >= 0.5) ctx.end_attempt(true, "done");
  }
  void end_attempt(bool, hebbsim::Context& ctx) override {
    if (fault_ == "end_attempt_late") ctx.edit_world();
  }

 private:
  std::string fault_, signal_;
};

}  // namespace

HEBBSIM_PLUGIN(Misbehaving, Task, "misbehaving", "a task that breaks the rules (tests)");
