#include "inspect/describe.hpp"

#include <fmt/format.h>

#include <cmath>
#include <map>
#include <sstream>

namespace hebbsim {

namespace {

double degrees(double rad) { return rad * 180 / M_PI; }

}  // namespace

nlohmann::ordered_json describe(const ExperimentSpec& spec, Session& session) {
  using json = nlohmann::ordered_json;
  json out;
  out["experiment"] = spec.name;
  out["seed"] = spec.seed;
  out["physics_hz"] = spec.physics_hz;
  out["control_hz"] = spec.control_hz;

  json plugins = json::array();
  std::map<std::string, std::string> publisher;
  std::map<std::string, std::vector<std::string>> readers, sharers;
  for (size_t i = 0; i < session.wiring().size(); ++i) {
    const PluginWiring& w = session.wiring()[i];
    const PluginInstance& p = spec.plugins[i];  // the wiring is in the experiment's order
    plugins.push_back({{"instance", p.name},
                       {"plugin", p.type.name},
                       {"kind", to_string(p.type.kind)},
                       {"phase", phase_of(p.type.kind)},
                       {"rate_hz", p.rate_hz},
                       {"library", p.type.path}});
    for (const auto& port : w.publishes) publisher[port.signal] = p.name;
    for (const auto& port : w.reads)
      readers[port.signal].push_back(p.name + (port.need == Need::Optional ? " (optional)" : ""));
    for (const auto& [own, shared] : w.shares) sharers[shared].push_back(p.name + ": " + own);
  }
  out["plugins"] = plugins;

  if (const SimWorld* world = session.world()) {
    json joints = json::array();
    for (size_t j = 0; j < world->joint_names().size(); ++j) {
      const auto [lo, hi] = world->joint_limits(static_cast<int>(j));
      joints.push_back({{"index", j},
                        {"name", world->joint_names()[j]},
                        {"min_deg", degrees(lo)},
                        {"max_deg", degrees(hi)}});
    }
    json objects = json::array();
    const std::vector<std::string> names = world->object_names();
    for (size_t i = 0; i < names.size(); ++i) {
      const Eigen::Vector3d at = world->object_pose(static_cast<int>(i)).translation();
      objects.push_back({{"id", i}, {"name", names[i]}, {"spawn", {at.x(), at.y(), at.z()}}});
    }
    json cameras = json::array();
    for (const CameraSpec& c : world->cameras())
      cameras.push_back({{"name", c.name},
                         {"width", c.width},
                         {"height", c.height},
                         {"fx", c.fx},
                         {"fy", c.fy},
                         {"cx", c.cx},
                         {"cy", c.cy}});
    json arm = json::array();
    for (const ArmJoint& j : world->arm())
      arm.push_back({{"joint", j.joint}, {"max_speed_deg_s", j.max_speed}, {"neurons", j.neurons}});
    out["world"] = {{"joints", joints}, {"arm", arm}, {"objects", objects}, {"cameras", cameras}};
  }

  json signals = json::array();
  for (const std::string& name : session.bus().names()) {
    const Signal& s = session.bus().get(name);
    json channels = json::array();
    for (const Channel& c : s.channels)
      channels.push_back({{"name", c.name},
                          {"min", c.min},
                          {"max", c.max},
                          {"unit", c.unit},
                          {"neurons", c.neurons}});
    std::string from = publisher.count(name) ? publisher[name] : "";
    if (sharers.count(name)) from = "the protocol, for the active task";
    json entry = {{"name", name}, {"publisher", from}, {"readers", readers[name]}};
    if (sharers.count(name)) entry["shared_by"] = sharers[name];
    entry["channels"] = channels;
    signals.push_back(entry);
  }
  out["signals"] = signals;
  return out;
}

std::string describe_text(const nlohmann::ordered_json& d) {
  std::ostringstream out;
  out << fmt::format("experiment {} (seed {}): physics {} Hz, control {} Hz\n\n",
                     d["experiment"].get<std::string>(), d["seed"].get<std::uint64_t>(),
                     d["physics_hz"].get<double>(), d["control_hz"].get<double>());
  out << "plugins, in phase order:\n";
  for (const auto& p : d["plugins"])
    out << fmt::format("  {:<12} {:<20} {:<9} {:<14} {:>6} Hz  {}\n",
                       p["instance"].get<std::string>(), p["plugin"].get<std::string>(),
                       p["kind"].get<std::string>(), p["phase"].get<std::string>(),
                       p["rate_hz"].get<double>(), p["library"].get<std::string>());
  if (d.contains("world")) {
    const auto& w = d["world"];
    out << "\njoints (index name [min, max] deg):\n";
    for (const auto& j : w["joints"])
      out << fmt::format("  {:>2} {:<15} [{:.1f}, {:.1f}]\n", j["index"].get<int>(),
                         j["name"].get<std::string>(), j["min_deg"].get<double>(),
                         j["max_deg"].get<double>());
    out << "\nthe arm as commanded (the scene's robot.command), in channel order:\n";
    for (const auto& j : w["arm"])
      out << fmt::format("  {:<15} +-{:g} deg/s  {} neurons\n", j["joint"].get<std::string>(),
                         j["max_speed_deg_s"].get<double>(), j["neurons"].get<int>());
    out << "\nobjects (id name, where a reset puts it, m):\n";
    for (const auto& o : w["objects"])
      out << fmt::format("  {:>2} {:<28} ({:.3f}, {:.3f}, {:.3f})\n", o["id"].get<int>(),
                         o["name"].get<std::string>(), o["spawn"][0].get<double>(),
                         o["spawn"][1].get<double>(), o["spawn"][2].get<double>());
    out << "\ncameras:\n";
    for (const auto& c : w["cameras"])
      out << fmt::format("  {:<10} {}x{}  fx {:.6g} fy {:.6g} cx {:.6g} cy {:.6g}\n",
                         c["name"].get<std::string>(), c["width"].get<int>(),
                         c["height"].get<int>(), c["fx"].get<double>(), c["fy"].get<double>(),
                         c["cx"].get<double>(), c["cy"].get<double>());
  }
  out << "\nsignals:\n";
  for (const auto& s : d["signals"]) {
    std::string readers;
    for (const auto& r : s["readers"])
      readers += (readers.empty() ? "" : ", ") + r.get<std::string>();
    out << fmt::format("  {}  published by {}; read by {}\n", s["name"].get<std::string>(),
                       s["publisher"].get<std::string>().empty()
                           ? std::string("(nobody)")
                           : s["publisher"].get<std::string>(),
                       readers.empty() ? std::string("nobody") : readers);
    if (s.contains("shared_by"))
      for (const auto& c : s["shared_by"]) out << "      from " << c.get<std::string>() << "\n";
    const auto& channels = s["channels"];
    const size_t shown = channels.size() > 12 ? 6 : channels.size();
    for (size_t i = 0; i < shown; ++i) {
      const auto& c = channels[i];
      out << fmt::format(
          "    {:>3} {:<16} [{}, {}] {}{}\n", i, c["name"].get<std::string>(),
          c["min"].get<double>(), c["max"].get<double>(), c["unit"].get<std::string>(),
          c["neurons"].get<int>() > 0 ? fmt::format("  {} neurons", c["neurons"].get<int>())
                                      : std::string());
    }
    if (shown < channels.size())
      out << fmt::format("    ... {} channels in all (--json lists every one)\n", channels.size());
  }
  return out.str();
}

}  // namespace hebbsim
