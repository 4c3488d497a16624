#include "teach/person.hpp"

#include "bench/bench.hpp"

namespace hebbsim {

void put_a_person_in(Node& config, const ExperimentSpec& written, const std::string& device,
                     const std::string& trace, bool joints) {
  const Node file = parse_yaml_file(data_file("configs/teach.yaml"));
  const Node& person = file.at("person");
  const Node& teacher = person.at(joints ? "joints_teacher" : "teacher");
  const Node& device_instance = person.at("device");
  const std::string device_plugin = device_instance.at("plugin").text();
  Node& plugins = config["plugins"];
  std::string device_name;
  for (const PluginInstance& p : written.plugins) {
    if (p.type.kind == Kind::Teacher && p.type.name != teacher.at("plugin").text()) {
      plugins.erase(p.name);
      plugins[p.name] = teacher;
    }
    if (p.type.name == device_plugin) device_name = p.name;
  }
  if (device_name.empty()) {
    device_name = device_plugin;
    plugins[device_name] = device_instance;
  }
  Node& params = plugins[device_name]["params"];
  params["device"] = Node::scalar(device, {"<command line: --device>", 0, 0});
  if (!trace.empty()) params["trace"] = Node::scalar(trace, {"<command line: --trace>", 0, 0});
}

}  // namespace hebbsim
