// Checks a weights sidecar against the network's own: see sidecar.hpp.
#include "sidecar.hpp"

#include <hebbsim/config.hpp>
#include <nlohmann/json.hpp>
#include <stdexcept>

namespace hebbsim::networks {

void check_sidecar(const std::string& path, const std::string& text, const std::string& ours_text) {
  nlohmann::json theirs;
  try {
    theirs = nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    throw ConfigError(location_of(path, text, e.byte > 0 ? e.byte - 1 : 0),
                      std::string("load_weights: not valid JSON: ") + e.what());
  } catch (const nlohmann::json::exception& e) {
    // A number too large for a double ("1e999") is out_of_range, and carries no offset.
    throw ConfigError({path, 0, 0}, std::string("load_weights: not valid JSON: ") + e.what());
  }
  if (!theirs.is_object()) throw ConfigError({path, 0, 0}, "load_weights: not a weights sidecar");
  const nlohmann::json ours = nlohmann::json::parse(ours_text);
  for (const char* key :
       {"format", "dtype", "shape", "layout", "delays_s", "rate_hz", "codes", "rows", "columns"}) {
    const auto it = theirs.find(key);
    if (it == theirs.end())
      throw ConfigError({path, 0, 0}, std::string("load_weights: has no '") + key + "'");
    const nlohmann::json& a = *it;
    const nlohmann::json& b = ours.at(key);
    if (a == b) continue;
    std::string what = std::string(key) + " is " + a.dump() + ", this network's " + b.dump();
    if (a.is_array() && b.is_array()) {  // name the first element that differs
      std::size_t r = 0;
      while (r < a.size() && r < b.size() && a[r] == b[r]) ++r;
      what = r < a.size() && r < b.size()
                 ? std::string(key) + "[" + std::to_string(r) + "] is " + a[r].dump() +
                       ", this network has " + b[r].dump()
                 : std::string(key) + " has " + std::to_string(a.size()) +
                       " entries, this network " + std::to_string(b.size());
    }
    throw ConfigError({path, 0, 0}, "load_weights: " + what);
  }
}

}  // namespace hebbsim::networks
