#include "inspect/graph.hpp"

#include <fmt/format.h>
#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <hebbsim/files.hpp>
#include <iterator>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

namespace hebbsim {

namespace {

std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) out += (c == '"' || c == '\\') ? std::string("\\") + c : std::string(1, c);
  return out + "\"";
}

std::string node_id(const std::string& kind, const std::string& name) {
  return quoted(kind + ":" + name);
}

const char* kPhaseColour[kKinds] = {"#fde2c8", "#d8ecd3", "#dbe6f6",
                                    "#efdcf2", "#f6e9c4", "#e3e3e3"};

// What the edges' styles mean: each a short sample edge with its meaning.
std::string legend() {
  const char* kinds[][2] = {{"style=solid", "read (required)"},
                            {"style=dashed", "read if published (optional)"},
                            {"color=\"#aaaaaa\"", "read a tick later (published after it)"},
                            {"style=dotted", "looks at the world, or shared while active"},
                            {"color=\"#c0392b\"", "commands the world"}};
  std::ostringstream out;
  out << "  subgraph cluster_legend {\n    label=\"edges\"; style=solid; color=\"#bbbbbb\";\n";
  for (size_t i = 0; i < std::size(kinds); ++i)
    out << fmt::format(
        "    \"legend:{0}\" [shape=point, width=0.05];\n"
        "    \"legend:{0}:text\" [shape=plaintext, fontsize=9, height=0.2, label=\"{1}\"];\n"
        "    \"legend:{0}\" -> \"legend:{0}:text\" [{2}];\n",
        i, kinds[i][1], kinds[i][0]);
  out << "  }\n";
  return out.str();
}

// Signals: who publishes (or shares) each, and which are drawn (read ones too).
struct SignalUse {
  std::set<std::string> signals;
  std::map<std::string, std::string> publisher;  // signal -> plugin node
};

SignalUse signal_use(const std::vector<PluginWiring>& wiring, const Bus& bus) {
  SignalUse use;
  for (const PluginWiring& w : wiring) {
    const std::string me = node_id("plugin", w.instance->name);
    for (const auto& p : w.publishes)
      use.signals.insert(p.signal), use.publisher.emplace(p.signal, me);
    for (const auto& p : w.reads)
      if (bus.find(p.signal)) use.signals.insert(p.signal);
    for (const auto& [own, shared] : w.shares)
      use.signals.insert(shared), use.publisher.emplace(shared, me);
  }
  return use;
}

std::string signal_node(const Bus& bus, const std::string& s) {
  const Signal* sig = bus.find(s);
  const size_t channels = sig ? sig->channels.size() : 0;
  const bool shared = s.rfind("task.", 0) == 0;
  return fmt::format(
      "{} [shape=ellipse, style=filled, fillcolor=\"{}\", label={}];\n", node_id("signal", s),
      shared ? "#fff3b0" : "#f4f4f4",
      quoted(fmt::format("{}\n{} channel{}", s, channels, channels == 1 ? "" : "s")));
}

// Who publishes, reads, shares; the actuators' commands and the world looked at.
std::string edges(const std::vector<PluginWiring>& wiring, const SignalUse& use,
                  std::map<std::string, int>& column_of) {
  std::ostringstream dot;
  // A read from the same or a later column is the value of the tick before: drawn grey,
  // without pulling the layout backwards.
  std::map<std::string, int> signal_column;
  for (const auto& [signal, by] : use.publisher) signal_column[signal] = column_of[by];
  for (const PluginWiring& w : wiring) {
    const std::string me = node_id("plugin", w.instance->name);
    for (const auto& p : w.publishes)
      dot << "  " << me << " -> " << node_id("signal", p.signal) << ";\n";
    for (const auto& p : w.reads) {
      if (!use.signals.count(p.signal)) continue;
      const bool feedback = signal_column[p.signal] >= column_of[me];
      dot << "  " << node_id("signal", p.signal) << " -> " << me << " ["
          << (p.need == Need::Optional ? "style=dashed" : "style=solid")
          << (feedback ? ", constraint=false, color=\"#aaaaaa\"" : "") << "];\n";
    }
    for (const auto& [own, shared] : w.shares)
      dot << "  " << node_id("signal", own) << " -> " << node_id("signal", shared)
          << " [style=dotted, label=\"if active\"];\n";
    if (w.instance->kind == Kind::Actuator)
      dot << "  " << me << " -> " << node_id("world", "")
          << " [color=\"#c0392b\", label=\"commands\"];\n";
    else if (w.uses_world)
      dot << "  " << node_id("world", "") << " -> " << me << " [style=dotted, arrowhead=open];\n";
  }
  return dot.str();
}

}  // namespace

std::string wiring_dot(const ExperimentSpec& spec, const Session& session) {
  std::ostringstream dot;
  dot << "digraph " << quoted(spec.name) << " {\n"
      << "  rankdir=LR; newrank=true; nodesep=0.25; ranksep=0.5;\n"
      << "  node [fontname=\"Helvetica\", fontsize=10];\n"
      << "  edge [fontname=\"Helvetica\", fontsize=8, color=\"#555555\"];\n"
      << "  label="
      << quoted(fmt::format("{}: physics {} Hz, control {} Hz", spec.name, spec.physics_hz,
                            spec.control_hz))
      << "; labelloc=t; fontname=\"Helvetica\";\n";
  const auto& wiring = session.wiring();
  const Bus& bus = session.bus();
  const SignalUse use = signal_use(wiring, bus);
  const auto& publisher = use.publisher;
  bool any_world = false;
  // Columns in the order the phases run in a tick; the world (physics) after the actuators.
  std::vector<std::vector<std::string>> columns;
  std::map<std::string, int> column_of;  // node -> column
  for (int k = 0; k < kKinds; ++k) {
    std::ostringstream body;
    std::vector<std::string> nodes;
    for (const PluginWiring& w : wiring) {
      if (static_cast<int>(w.instance->kind) != k) continue;
      const std::string id = node_id("plugin", w.instance->name);
      body << "    " << id << " [shape=box, style=\"rounded,filled\", fillcolor=\"white\", label="
           << quoted(fmt::format("{}\n{} · {} Hz", w.instance->name, w.instance->plugin,
                                 w.instance->rate_hz))
           << "];\n";
      std::string beside;  // its signals, in its column (one column per phase: a page wide)
      for (const auto& [signal, by] : publisher)
        if (by == id)
          body << "    " << signal_node(bus, signal), beside += "; " + node_id("signal", signal);
      if (!beside.empty()) body << "    {rank=same; " << id << beside << "}\n";
      nodes.push_back(id);
      any_world = any_world || w.uses_world || k == static_cast<int>(Kind::Actuator);
    }
    if (k == static_cast<int>(Kind::Sensor) && any_world) {
      columns.push_back({node_id("world", "")});
      column_of[columns.back().front()] = static_cast<int>(columns.size()) - 1;
    }
    if (nodes.empty()) continue;
    dot << "  subgraph cluster_" << k << " {\n    label=" << quoted(phase_of(static_cast<Kind>(k)))
        << "; style=filled; color=\"" << kPhaseColour[k] << "\";\n"
        << body.str() << "  }\n";
    for (const std::string& n : nodes) column_of[n] = static_cast<int>(columns.size());
    columns.push_back(nodes);
  }
  // Invisible edges hold the columns in order.
  for (size_t c = 0; c + 1 < columns.size(); ++c)
    for (const std::string& a : columns[c])
      for (const std::string& b : columns[c + 1])
        dot << "  " << a << " -> " << b << " [style=invis, weight=10];\n";
  if (bus.names().empty() && !any_world) {
    dot << "}\n";
    return dot.str();
  }
  if (any_world)
    dot << "  " << node_id("world", "")
        << " [shape=box3d, label=" << quoted(fmt::format("world\nphysics · {} Hz", spec.physics_hz))
        << "];\n";

  for (const std::string& s : use.signals)
    if (!publisher.count(s)) dot << "  " << signal_node(bus, s);  // no plugin publishes it
  dot << edges(wiring, use, column_of) << legend() << "}\n";
  return dot.str();
}

void write_graph(const std::string& path, const std::string& dot) {
  const std::string ext = std::filesystem::path(path).extension().string();
  if (ext == ".dot" || ext == ".gv") return write_file_atomically(path, dot);
  if (ext != ".svg" && ext != ".png")
    throw std::runtime_error("a graph is written as .dot, .svg or .png, not '" + path + "'");
  // Graphviz draws into the staging name; the drawing is put in place when dot succeeded.
  StagedOutput out(path);
  std::string shell_path = "'";
  for (char c : out.staging()) shell_path += c == '\'' ? std::string("'\\''") : std::string(1, c);
  const std::string command = "dot -T" + ext.substr(1) + " -o " + shell_path + "' 2>&1";
  std::FILE* pipe = popen(command.c_str(), "w");
  if (!pipe) throw std::runtime_error("cannot run Graphviz's dot");
  std::fputs(dot.c_str(), pipe);
  const int status = pclose(pipe);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
    throw std::runtime_error(
        WIFEXITED(status) && WEXITSTATUS(status) == 127
            ? "drawing " + path + " needs Graphviz's dot (apt-get install graphviz), or write .dot"
            : "Graphviz's dot failed to draw " + path);
  out.commit();
}

}  // namespace hebbsim
