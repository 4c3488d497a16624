#include "teach/person.hpp"

#include <algorithm>

namespace hebbsim {

namespace {

const Location kHere{"<hebbsim teach>", 0, 0};

Node text(const std::string& s) { return Node::scalar(s, kHere); }

bool names_rule(const Node& entry, const std::string& rule) {
  const Node& name = entry.is_map() ? entry.at("rule") : entry;
  return name.is_scalar() && name.text() == rule;
}

}  // namespace

void put_a_person_in(Node& config, const ExperimentSpec& written, const std::string& device,
                     const std::string& trace, const std::string& teacher) {
  Node& plugins = config["plugins"];
  std::string device_instance;
  for (const PluginInstance& p : written.plugins) {
    if (p.type.kind == Kind::Teacher && p.type.name != teacher) {
      plugins.erase(p.name);
      plugins[p.name]["plugin"] = text(teacher);
    }
    if (p.type.name == "device") device_instance = p.name;
    if (p.type.name == "takeover") {
      Node& params = plugins[p.name]["params"];
      Node rules = params.has("rules") ? params.at("rules")
                                       : parse_yaml_string("[takeover, stop]", "<default rules>");
      if (std::none_of(rules.items().begin(), rules.items().end(),
                       [](const Node& r) { return names_rule(r, "share_control"); })) {
        Node with = Node::of_type(Node::Type::Sequence, rules.where());
        bool added = false;
        for (const Node& r : rules.items()) {
          if (!added && names_rule(r, "stop")) with.push_back(text("share_control")), added = true;
          with.push_back(r);
        }
        if (!added) with.push_back(text("share_control"));
        params["rules"] = with;
      }
    }
  }
  if (device_instance.empty()) {
    device_instance = "device";
    plugins[device_instance]["plugin"] = text("device");
  }
  Node& params = plugins[device_instance]["params"];
  params["device"] = text(device);
  if (!trace.empty()) params["trace"] = Node::scalar(trace, {"<command line: --trace>", 0, 0});
}

}  // namespace hebbsim
