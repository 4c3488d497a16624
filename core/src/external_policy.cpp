#include "external_policy.hpp"

#include <algorithm>
#include <cmath>
#include <hebbsim/signals.hpp>
#include <stdexcept>
#include <string>

namespace hebbsim {

namespace {

class ExternalPolicy : public Plugin {
 public:
  explicit ExternalPolicy(std::shared_ptr<ExternalCommand> source) : source_(std::move(source)) {}

  void configure(const Params&, Context& ctx) override {
    ctx.reads(signals::kTeacherCommand);
    ctx.publishes(signals::kNetworkCommand);
    ctx.publishes(signals::kNetworkStop, {}, {kStop});
  }
  void start(Context& ctx) override {
    Signal command = ctx.bus().get(signals::kTeacherCommand);
    command.values.assign(command.channels.size(), 0.0);
    ctx.bus().publish(signals::kNetworkCommand, command);
    ctx.bus().publish(signals::kNetworkStop, {{kStop}, {0.0}});
  }
  void step(Context& ctx) override {
    const size_t n = ctx.bus().get(signals::kNetworkCommand).channels.size();
    std::vector<double> command = source_->command;
    if (command.empty()) command.assign(n, 0.0);
    if (command.size() != n)
      throw std::invalid_argument("the command has " + std::to_string(command.size()) +
                                  " values, the arm " + std::to_string(n) + " joints");
    if (!std::all_of(command.begin(), command.end(), [](double v) { return std::isfinite(v); }))
      throw std::invalid_argument("the command is not finite");
    ctx.bus().set(signals::kNetworkCommand, command);
    ctx.bus().set(signals::kNetworkStop, {source_->stop ? 1.0 : 0.0});
  }

 private:
  static inline const Channel kStop{"stop", 0, 1, 0, ""};
  std::shared_ptr<ExternalCommand> source_;
};

}  // namespace

ExperimentSpec with_external_policy(ExperimentSpec spec, std::shared_ptr<ExternalCommand> source) {
  PluginInstance policy;
  policy.name = "policy";
  policy.type.name = "external";
  policy.type.kind = Kind::Network;
  policy.type.description = "the robot's command set by the host (hebbsim.Env)";
  policy.type.path = "(made by the host)";
  policy.type.made_by_host = [source] { return std::make_shared<ExternalPolicy>(source); };
  policy.params = Params({}, Node::of_type(Node::Type::Map, {}), "plugin instance 'policy'");
  policy.rate_hz = spec.control_hz;
  policy.period_ticks = std::llround(spec.physics_hz / spec.control_hz);
  auto network = std::find_if(spec.plugins.begin(), spec.plugins.end(),
                              [](const PluginInstance& p) { return p.type.kind == Kind::Network; });
  if (network != spec.plugins.end()) policy.where = network->where;
  spec.plugins.erase(
      std::remove_if(spec.plugins.begin(), spec.plugins.end(),
                     [](const PluginInstance& p) { return p.type.kind == Kind::Network; }),
      spec.plugins.end());
  // Phase order: after the teachers, before the arbiters.
  auto arbiter = std::find_if(spec.plugins.begin(), spec.plugins.end(),
                              [](const PluginInstance& p) { return p.type.kind == Kind::Arbiter; });
  spec.plugins.insert(arbiter, std::move(policy));
  return spec;
}

}  // namespace hebbsim
