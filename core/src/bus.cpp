#include <hebbsim/bus.hpp>
#include <stdexcept>

namespace hebbsim {

void Bus::publish(const std::string& name, Signal signal) {
  if (signal.values.size() != signal.channels.size())
    throw std::invalid_argument("signal '" + name + "': " + std::to_string(signal.values.size()) +
                                " values for " + std::to_string(signal.channels.size()) +
                                " channels");
  pending_[name] = std::move(signal);
}

void Bus::set(const std::string& name, const std::vector<double>& values) {
  auto it = pending_.find(name);
  if (it == pending_.end()) {
    auto cur = current_.find(name);
    if (cur == current_.end())
      throw std::invalid_argument("signal '" + name + "' was never published");
    it = pending_.emplace(name, cur->second).first;
  }
  if (values.size() != it->second.channels.size())
    throw std::invalid_argument("signal '" + name + "': " + std::to_string(values.size()) +
                                " values for " + std::to_string(it->second.channels.size()) +
                                " channels");
  it->second.values = values;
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
  pending_.clear();
}

void Bus::clear() {
  current_.clear();
  pending_.clear();
}

}  // namespace hebbsim
