#include <hebbsim/bus.hpp>
#include <stdexcept>

namespace hebbsim {

void Bus::publish(const std::string& name, Signal signal) {
  if (signal.values.size() != signal.channels.size())
    throw std::invalid_argument("signal '" + name + "': " + std::to_string(signal.values.size()) +
                                " values for " + std::to_string(signal.channels.size()) +
                                " channels");
  pending_values_.erase(name);  // a publish after a set() wins
  pending_[name] = std::move(signal);
}

void Bus::set(const std::string& name, const std::vector<double>& values) {
  // Only the values travel: channel lists (names, ranges) are copied once, at publish.
  size_t channels = 0;
  if (auto it = pending_.find(name); it != pending_.end()) {
    channels = it->second.channels.size();
  } else if (auto cur = current_.find(name); cur != current_.end()) {
    channels = cur->second.channels.size();
  } else {
    throw std::invalid_argument("signal '" + name + "' was never published");
  }
  if (values.size() != channels)
    throw std::invalid_argument("signal '" + name + "': " + std::to_string(values.size()) + " values for " +
                                std::to_string(channels) + " channels");
  if (auto it = pending_.find(name); it != pending_.end()) {
    it->second.values = values;
  } else {
    pending_values_[name] = values;
  }
}

bool Bus::has(const std::string& name) const { return current_.count(name) > 0; }

const Signal* Bus::find(const std::string& name) const {
  auto it = current_.find(name);
  return it == current_.end() ? nullptr : &it->second;
}

const Signal& Bus::get(const std::string& name) const {
  if (const Signal* s = find(name)) return *s;
  std::string there;
  for (const auto& [n, s] : current_) there += (there.empty() ? "" : ", ") + n;
  throw std::runtime_error("no signal '" + name +
                           "' on the bus (there are: " + (there.empty() ? "none" : there) + ")");
}

std::vector<std::string> Bus::names() const {
  std::vector<std::string> out;
  for (const auto& [n, s] : current_) out.push_back(n);
  return out;
}

void Bus::commit() {
  for (auto& [n, s] : pending_) current_[n] = std::move(s);
  for (auto& [n, v] : pending_values_) current_[n].values.swap(v);
  pending_.clear();
  pending_values_.clear();
}

void Bus::clear() {
  current_.clear();
  pending_.clear();
  pending_values_.clear();
}

}  // namespace hebbsim
