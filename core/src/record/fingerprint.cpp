#include "record/fingerprint.hpp"

#include <xxhash.h>

#include <cstdio>
#include <nlohmann/json.hpp>

namespace hebbsim {

std::string hash_bytes(const std::string& bytes) {
  char text[32];
  std::snprintf(text, sizeof text, "xxh3:%016llx",
                static_cast<unsigned long long>(XXH3_64bits(bytes.data(), bytes.size())));
  return text;
}

std::string Fingerprint::parts_json() const { return nlohmann::json(parts).dump(); }

std::vector<std::string> Fingerprint::differences(const Fingerprint& other) const {
  std::vector<std::string> out;
  for (const auto& [part, hash] : parts) {
    const auto it = other.parts.find(part);
    if (it == other.parts.end() || it->second != hash) out.push_back(part);
  }
  for (const auto& [part, hash] : other.parts)
    if (!parts.count(part)) out.push_back(part);
  return out;
}

Node demonstration_config(const ExperimentSpec& e) {
  Node config = e.config;
  config.erase("seed");
  config.erase("experiment");
  config.erase("plugin_paths");  // where plugins were found, not what they do
  for (const PluginInstance& p : e.plugins)
    if (p.type.kind == Kind::Network) config["plugins"].erase(p.name);
  for (const PhaseSpec& p : e.phases) {
    if (!p.learn)
      config["phases"].erase(p.name);
    else
      config["phases"][p.name].erase("hypothesis");
  }
  return config;
}

Fingerprint demonstration_fingerprint(const ExperimentSpec& e) {
  Fingerprint f;
  Node config = demonstration_config(e);
  // How many attempts a learning phase has is checked on its own, with its own message.
  for (const PhaseSpec& p : e.phases)
    if (p.learn) config["phases"][p.name].erase("attempts");
  for (const auto& [key, value] : config.entries()) {
    if (key == "scene") continue;  // by its contents below: the config names it by path only
    if ((key == "plugins" || key == "phases") && value.is_map())
      for (const auto& [name, part] : value.entries())
        f.parts[key + "." + name] = hash_bytes(part.to_yaml());
    else
      f.parts[key] = hash_bytes(value.to_yaml());
  }
  if (!e.scene.empty()) f.parts["scene"] = hash_bytes(load_experiment(e.scene).to_yaml());
  std::string all;
  for (const auto& [part, hash] : f.parts) all += part + "=" + hash + "\n";
  f.hash = hash_bytes(all);
  return f;
}

}  // namespace hebbsim
