#include <cmath>
#include <hebbsim/bus.hpp>
#include <map>
#include <stdexcept>

namespace hebbsim {

struct Bus::Store {
  std::map<std::string, Signal> current;
  std::map<std::string, Signal> pending;                      // published this phase
  std::map<std::string, std::vector<double>> pending_values;  // set() on committed signals
};

Bus::Bus() : store_(std::make_shared<Store>()) {}

Bus::Bus(std::shared_ptr<Store> store, const BusPorts* ports)
    : store_(std::move(store)), ports_(ports) {}

Bus Bus::client(const BusPorts* ports) const {
  // A plugin's handle makes no other: nothing gets round what it declared.
  if (ports_) throw std::logic_error(ports_->client + " may not make another client of the bus");
  if (!ports) throw std::logic_error("a bus client needs its ports (what it declared)");
  return Bus(store_, ports);
}

void Bus::check(const std::string& name, bool write) const {
  if (!ports_) return;
  const std::set<std::string>& allowed = write ? ports_->publishes : ports_->reads;
  if (allowed.count(name)) return;
  // A plugin may read back what it publishes.
  if (!write && ports_->publishes.count(name)) return;
  throw std::logic_error(ports_->client + (write ? " publishes '" : " reads '") + name +
                         "', which it did not declare (declare it in configure() with " +
                         (write ? "ctx.publishes" : "ctx.reads") + ")");
}

namespace {

// NaN is a signal's "no value" (a goal not set, an RMSE while the robot acts); infinity is
// never a value, and is refused where it is written, naming the signal.
void check_finite(const std::string& name, const std::vector<double>& values) {
  for (size_t i = 0; i < values.size(); ++i)
    if (std::isinf(values[i]))
      throw std::invalid_argument("signal '" + name + "': value " + std::to_string(i) + " is " +
                                  (values[i] > 0 ? "inf" : "-inf") +
                                  ", not a number (NaN would stand for no value)");
}

}  // namespace

void Bus::publish(const std::string& name, Signal signal) {
  check(name, true);
  check_finite(name, signal.values);
  if (signal.values.size() != signal.channels.size())
    throw std::invalid_argument("signal '" + name + "': " + std::to_string(signal.values.size()) +
                                " values for " + std::to_string(signal.channels.size()) +
                                " channels");
  store_->pending_values.erase(name);  // a publish after a set() wins
  store_->pending[name] = std::move(signal);
}

void Bus::set(const std::string& name, const std::vector<double>& values) {
  check(name, true);
  check_finite(name, values);
  // Only the values travel: channel lists (names, ranges) are copied once, at publish.
  Store& s = *store_;
  size_t channels = 0;
  auto pending = s.pending.find(name);
  if (pending != s.pending.end()) {
    channels = pending->second.channels.size();
  } else if (auto cur = s.current.find(name); cur != s.current.end()) {
    channels = cur->second.channels.size();
  } else {
    throw std::invalid_argument("signal '" + name + "' was never published");
  }
  if (values.size() != channels)
    throw std::invalid_argument("signal '" + name + "': " + std::to_string(values.size()) +
                                " values for " + std::to_string(channels) + " channels");
  if (pending != s.pending.end())
    pending->second.values = values;
  else
    s.pending_values[name] = values;
}

bool Bus::has(const std::string& name) const { return find(name) != nullptr; }

const Signal* Bus::find(const std::string& name) const {
  check(name, false);
  auto it = store_->current.find(name);
  return it == store_->current.end() ? nullptr : &it->second;
}

const Signal& Bus::get(const std::string& name) const {
  if (const Signal* s = find(name)) return *s;
  std::string there;
  for (const auto& [n, s] : store_->current) there += (there.empty() ? "" : ", ") + n;
  throw std::runtime_error("no signal '" + name +
                           "' on the bus (there are: " + (there.empty() ? "none" : there) + ")");
}

std::vector<std::string> Bus::names() const {
  std::vector<std::string> out;
  for (const auto& [n, s] : store_->current) out.push_back(n);
  return out;
}

void Bus::commit() {
  if (ports_) throw std::logic_error(ports_->client + " may not commit the bus");
  Store& s = *store_;
  for (auto& [n, sig] : s.pending) s.current[n] = std::move(sig);
  for (auto& [n, v] : s.pending_values) s.current[n].values.swap(v);
  s.pending.clear();
  s.pending_values.clear();
}

}  // namespace hebbsim
