// A run's figures: where its attempts started, the trajectories (Fig. 6-8), the palm's distance
// to a carried cup (see figures.hpp; the figures over a sweep's conditions are in
// figures_sweep.cpp).
#include "report/figures.hpp"

#include <fmt/format.h>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <hebbsim/files.hpp>
#include <iterator>
#include <map>
#include <optional>
#include <set>
#include <sstream>

#include "report/csv.hpp"
#include "report/plot.hpp"
#include "run_dir.hpp"
#include "world/scene.hpp"

namespace fs = std::filesystem;

namespace hebbsim {

namespace {

void require(const std::string& path) {
  if (!fs::exists(path)) throw std::runtime_error("no " + path);
}

const char* kNeck[] = {"neck_pitch", "neck_yaw"};  // the paper's Fig. 7

// The arm's commanded joints in order, as the scene of the run's experiment declares them
// (config.resolved.yaml names it).
std::vector<std::string> arm_joints(const std::string& run) {
  const Node config = parse_yaml_file(run + "/config.resolved.yaml");
  const Node* scene = config.find("scene");
  if (!scene || scene->is_null()) throw std::runtime_error(run + " ran without a scene");
  std::vector<std::string> joints;
  for (const ArmJoint& j : scene::load(scene->text()).command) joints.push_back(j.joint);
  if (joints.empty()) throw std::runtime_error(scene->text() + " declares no robot.command");
  return joints;
}

// Per attempt of a run: phase, success and why, target, takeover, the cube's start (NaN
// when the task has none).
struct AttemptRow {
  std::string phase, target, reason;
  bool success = false;
  double takeover = -1;
  double start_x = NAN, start_y = NAN;
};

std::map<int, AttemptRow> read_attempts(const std::string& run) {
  const CsvTable t = CsvTable::read(run + "/attempts.csv");
  std::map<int, AttemptRow> out;
  for (size_t r = 0; r < t.rows(); ++r) {
    AttemptRow a;
    a.phase = t.at(r, "phase");
    a.success = t.at(r, "success") == "1";
    a.reason = t.at(r, "reason");
    a.target = t.has("target") ? t.at(r, "target") : "";
    if (t.has("start_x") && t.has("start_y"))
      a.start_x = t.number(r, "start_x"), a.start_y = t.number(r, "start_y");
    double tk = t.number(r, "takeover_s");
    a.takeover = std::isnan(tk) ? -1 : tk;
    out[std::stoi(t.at(r, "attempt"))] = a;
  }
  return out;
}

}  // namespace

namespace {

// The ends the start map tells apart, by a word of the attempt's reason.
struct Outcome {
  const char* name;
  int colour;
  const char* colour_name;
  const char* in_reason;
};
constexpr Outcome kOutcomes[] = {{"success", plot::Green, "green", ""},
                                 {"robot stopped", plot::Orange, "orange", "stopped"},
                                 {"time limit", plot::Purple, "purple", "time limit"},
                                 {"off the table", plot::Red, "red", "off the table"},
                                 {"wrong target", plot::Blue, "blue", "wrong target"},
                                 {"other", plot::Grey, "grey", ""}};

const Outcome& outcome_of(bool success, const std::string& reason) {
  if (success) return kOutcomes[0];
  const auto last = std::end(kOutcomes) - 1;
  const auto o = std::find_if(std::begin(kOutcomes) + 1, last, [&](const Outcome& o) {
    return reason.find(o.in_reason) != std::string::npos;
  });
  return *o;  // `last` (other) when no word matched
}

// "NAME: successes/attempts", from a sweep condition's or a run phase's JSON entry.
std::string starts_title(const std::string& name, const nlohmann::json& rate) {
  return fmt::format("{}: {}/{}", name, rate["successes"].get<int>(), rate["attempts"].get<int>());
}

}  // namespace

std::vector<StartsPanel> starts_of_sweep(const nlohmann::json& sweep, const std::string& dir) {
  std::vector<StartsPanel> panels;
  for (const auto& c : sweep["conditions"]) {
    StartsPanel p;
    std::string name = c["condition"].get<std::string>();
    if (c.contains("cell"))
      for (const auto& v : c["cell"]) name += " " + v.get<std::string>();
    p.title = starts_title(name, c);
    p.phase = c["phase"].get<std::string>();
    for (const auto& s : c["per_seed"])
      if (s.contains("run"))  // not in a sweep.json written before runs were named
        p.runs.push_back(dir + "/" + s["run"].get<std::string>());
    panels.push_back(std::move(p));
  }
  return panels;
}

std::vector<StartsPanel> starts_of_run(const nlohmann::json& summary, const std::string& dir) {
  std::vector<StartsPanel> panels;
  for (const auto& p : summary["phases"]) {  // training too: where the teacher failed
    const std::string name = p["name"].get<std::string>();
    panels.push_back({starts_title(name, p), {dir}, name});
  }
  return panels;
}

std::optional<ReportFigure> figure_starts(const std::vector<StartsPanel>& panels,
                                          const std::string& out) {
  const char* symbols[] = {"●", "▲", "■", "◆"};  // per target, in the order first seen
  std::vector<std::string> targets;              // over all panels: one symbol each everywhere
  std::set<const Outcome*> seen;
  // Each run read once for all its conditions (conditions 1 and 2 share one).
  std::map<std::string, std::map<int, AttemptRow>> attempts_of;
  plot::Figure f;
  for (const StartsPanel& panel : panels) {
    plot::Panel p;
    for (const std::string& run : panel.runs) {
      auto read = attempts_of.find(run);
      if (read == attempts_of.end()) read = attempts_of.emplace(run, read_attempts(run)).first;
      for (const auto& [index, a] : read->second) {
        if (a.phase != panel.phase || std::isnan(a.start_x) || std::isnan(a.start_y)) continue;
        auto it = std::find(targets.begin(), targets.end(), a.target);
        if (it == targets.end()) it = targets.insert(targets.end(), a.target);
        const size_t symbol = std::min<size_t>(it - targets.begin(), std::size(symbols) - 1);
        const Outcome& o = outcome_of(a.success, a.reason);
        seen.insert(&o);
        // A top view with the robot below: its right (+y) to the right, ahead (-x) up.
        p.markers.push_back(
            {1000 * a.start_y, -1000 * a.start_x, o.colour, "", symbols[symbol], 0.7});
      }
    }
    if (p.markers.empty()) continue;
    p.title = panel.title;
    p.xlabel = "y (mm), to the robot's right";
    p.xtick = 20;
    p.ylabel = "-x (mm), ahead";
    f.panels.push_back(std::move(p));
  }
  if (f.panels.empty()) return std::nullopt;
  // One scale for every panel, each centred on its own starts: a wider square looks wider.
  struct Box {
    double x0, x1, y0, y1;
  };
  auto box = [](const plot::Panel& p) {
    Box b{p.markers[0].x, p.markers[0].x, p.markers[0].y, p.markers[0].y};
    for (const plot::Marker& m : p.markers) {
      b.x0 = std::min(b.x0, m.x), b.x1 = std::max(b.x1, m.x);
      b.y0 = std::min(b.y0, m.y), b.y1 = std::max(b.y1, m.y);
    }
    return b;
  };
  std::vector<Box> boxes;
  double side = 10;  // mm, at least
  for (const plot::Panel& p : f.panels) {
    const Box& b = boxes.emplace_back(box(p));
    side = std::max({side, b.x1 - b.x0, b.y1 - b.y0});
  }
  for (size_t i = 0; i < f.panels.size(); ++i) {
    plot::Panel& p = f.panels[i];
    const Box& b = boxes[i];
    const double cx = (b.x0 + b.x1) / 2, cy = (b.y0 + b.y1) / 2, half = 0.6 * side;
    p.xmin = cx - half, p.xmax = cx + half, p.ymin = cy - half, p.ymax = cy + half;
  }
  f.columns = static_cast<int>(std::min<size_t>(4, f.panels.size()));
  f.rows = static_cast<int>((f.panels.size() + f.columns - 1) / f.columns);
  f.width = 480 * f.columns, f.height = 470 * f.rows;
  plot::save_figure(f, out + "/starts");
  std::string colours, marks;
  for (const Outcome& o : kOutcomes)
    if (seen.count(&o))
      colours += std::string(colours.empty() ? "" : ", ") + o.colour_name + " " + o.name;
  for (size_t i = 0; i < targets.size() && i < std::size(symbols); ++i)
    marks += std::string(marks.empty() ? "" : ", ") + symbols[i] + " " +
             (targets[i].empty() ? "no target" : "target " + targets[i]);
  return ReportFigure{"starts",
                      "Where each attempt started and how it ended: a top view of the start "
                      "square per condition of a sweep (its seeds pooled) or phase of a run, the "
                      "robot below, one scale for all. " +
                          colours + "; " + marks +
                          ". Failures that gather in part of the square would show here"};
}

namespace {

// A run's trajectories.csv, its rows grouped by attempt, with the attempts and their targets
// (sorted: the first drawn red and solid, the others cyan and dashed).
struct Trajectories {
  std::map<int, AttemptRow> attempts;
  CsvTable table;
  std::vector<std::string> targets;
  std::map<int, std::vector<size_t>> rows_of;

  explicit Trajectories(const std::string& run)
      : attempts(read_attempts(run)), table(CsvTable::read(run + "/trajectories.csv")) {
    for (const auto& [n, a] : attempts)
      if (std::find(targets.begin(), targets.end(), a.target) == targets.end())
        targets.push_back(a.target);
    std::sort(targets.begin(), targets.end());
    for (size_t r = 0; r < table.rows(); ++r)
      rows_of[std::stoi(table.at(r, "attempt"))].push_back(r);
  }
  void style(const std::string& target, plot::Line& l) const {
    size_t i = std::find(targets.begin(), targets.end(), target) - targets.begin();
    l.colour = i == 0 ? plot::Red : plot::Cyan;
    l.style = i == 0 ? 1 : 2;
    l.label = "target " + target;
  }
};

// One panel per joint: its angle over time in every successful attempt of `phase`.
void joint_figure(const Trajectories& tr, const std::string& run, const std::string& phase,
                  const std::vector<std::string>& joints, int columns, int rows,
                  const std::string& file) {
  plot::Figure f;
  f.columns = columns, f.rows = rows;
  f.width = 500 * columns, f.height = 330 * rows;
  double takeover = -1;
  for (const std::string& j : joints) {
    plot::Panel p;
    p.title = j;
    p.xlabel = "time (s)";
    p.ylabel = "angle (deg)";
    p.legend = (j == joints.front());
    for (const auto& [n, a] : tr.attempts) {
      if (a.phase != phase || !a.success) continue;
      plot::Line l;
      auto rows_of = tr.rows_of.find(n);
      if (rows_of != tr.rows_of.end())
        for (size_t r : rows_of->second)
          l.x.push_back(tr.table.number(r, "t")), l.y.push_back(tr.table.number(r, j));
      tr.style(a.target, l);
      p.lines.push_back(l);
      takeover = a.takeover;
    }
    if (takeover >= 0) p.vlines.push_back(takeover);
    f.panels.push_back(p);
  }
  if (f.panels.front().lines.empty())
    throw std::runtime_error("no successful attempt in phase '" + phase + "' of " + run);
  plot::save_figure(f, file);
}

// Fig. 8: the hand's path seen from above, the teacher's in training and the robot's (after
// it takes over) in `phase`.
void hand_paths_figure(const Trajectories& tr, const std::string& phase, const std::string& file) {
  plot::Figure f8;
  f8.width = 1000, f8.height = 700;
  plot::Panel p;
  p.title = "Hand paths, top view";
  p.xlabel = "y (m, robot's right)";
  p.ylabel = "x (m, backward)";
  p.legend = true;
  p.legend_outside = true;
  for (const auto& [n, a] : tr.attempts) {
    const bool training = a.takeover < 0, tested = a.phase == phase;
    if (!training && !tested) continue;
    plot::Line l;
    auto rows_of = tr.rows_of.find(n);
    if (rows_of != tr.rows_of.end())
      for (size_t r : rows_of->second) {
        if (tested && tr.table.at(r, "actor") != "robot") continue;
        l.x.push_back(tr.table.number(r, "hand_y")), l.y.push_back(tr.table.number(r, "hand_x"));
      }
    l.colour = training ? plot::Green : plot::Blue;
    l.style = training ? 1 : 2;
    l.label = training ? "teacher (training)" : "robot (" + phase + ")";
    p.lines.push_back(l);
  }
  f8.panels.push_back(p);
  plot::save_figure(f8, file);
}

}  // namespace

std::vector<ReportFigure> figures_trajectories(const std::string& run, const std::string& phase,
                                               const std::string& out) {
  require(run + "/trajectories.csv");
  const Trajectories tr(run);
  const std::vector<std::string> arm = arm_joints(run);
  joint_figure(tr, run, phase, arm, 2, static_cast<int>((arm.size() + 1) / 2),
               out + "/fig06_arm_joints");
  joint_figure(tr, run, phase, {std::begin(kNeck), std::end(kNeck)}, 2, 1,
               out + "/fig07_neck_joints");
  hand_paths_figure(tr, phase, out + "/fig08_hand_paths");
  return {{"fig06_arm_joints", "Fig. 6: arm joint angles of the successful " + phase +
                                   " attempts, by target (grey line: the robot takes over)"},
          {"fig07_neck_joints", "Fig. 7: neck pitch and yaw of the same attempts"},
          {"fig08_hand_paths",
           "Fig. 8: hand paths in the horizontal plane, teacher (training) and robot (after "
           "takeover)"}};
}

std::vector<std::pair<std::string, std::vector<std::string>>> following_runs(
    const std::string& dir) {
  auto follows = [](const std::string& run) {
    return fs::exists(run + "/attempts.csv") &&
           CsvTable::read(run + "/attempts.csv").has("follow_gap_end_m");
  };
  std::vector<std::pair<std::string, std::vector<std::string>>> found;
  if (follows(dir)) found.push_back({fs::path(dir).filename().string(), {dir}});
  if (!fs::is_directory(dir + "/runs")) return found;
  // In the sweep's order of its conditions (the order its file gives them); other folders
  // after them, by name.
  std::vector<fs::path> studies;
  for (const auto& e : fs::directory_iterator(dir + "/runs"))
    if (e.is_directory()) studies.push_back(e.path());
  std::sort(studies.begin(), studies.end());
  std::vector<std::string> order;
  if (fs::exists(dir + "/sweep.json"))
    for (const auto& c :
         read_json_file(dir + "/sweep.json").value("conditions", nlohmann::json::array()))
      if (c.contains("study")) order.push_back(c["study"].get<std::string>());
  auto rank = [&](const fs::path& p) {
    return std::find(order.begin(), order.end(), p.filename().string()) - order.begin();
  };
  std::stable_sort(studies.begin(), studies.end(),
                   [&](const fs::path& a, const fs::path& b) { return rank(a) < rank(b); });
  for (const fs::path& study : studies) {
    std::vector<std::string> runs;
    for (const auto& e : fs::directory_iterator(study))
      if (e.is_directory() && follows(e.path().string())) runs.push_back(e.path().string());
    std::sort(runs.begin(), runs.end());
    if (!runs.empty()) found.push_back({study.filename().string(), runs});
  }
  return found;
}

ReportFigure figure_following(
    const std::vector<std::pair<std::string, std::vector<std::string>>>& studies,
    const std::string& out) {
  if (studies.empty()) throw std::runtime_error("no run measured cup following");
  const int colours[] = {plot::Blue,   plot::Red,  plot::Green, plot::Orange,
                         plot::Purple, plot::Cyan, plot::Grey,  plot::LightGrey};
  // Up to three studies side by side, each a column of two panels.
  plot::Figure f;
  const size_t n = studies.size(), blocks = (n + 2) / 3;
  f.columns = static_cast<int>(std::min<size_t>(n, 3));
  f.rows = static_cast<int>(2 * blocks);
  f.width = 560 * f.columns, f.height = 430 * f.rows;
  std::vector<plot::Panel> along(studies.size()), gap(studies.size());
  for (size_t s = 0; s < studies.size(); ++s) {
    const auto& [label, runs] = studies[s];
    along[s].title = label + ": along the cup's path";
    along[s].xlabel = gap[s].xlabel = "time since the carry began (s)";
    along[s].ylabel = "m from where the cup was taken";
    gap[s].title = label + ": palm to cup centre";
    gap[s].ylabel = "distance (m, horizontal)";
    gap[s].ymin = 0;
    along[s].legend = gap[s].legend = s == 0;
    bool cup_drawn = false;
    for (size_t i = 0; i < runs.size(); ++i) {
      require(runs[i] + "/trajectories.csv");
      const CsvTable a = CsvTable::read(runs[i] + "/attempts.csv");
      const CsvTable t = CsvTable::read(runs[i] + "/trajectories.csv");
      std::string cup_x;
      for (const std::string& c : t.header())
        if (c.size() > 6 && c.compare(c.size() - 6, 6, ".cup_x") == 0) cup_x = c;
      if (cup_x.empty()) throw std::runtime_error("no cup in " + runs[i] + "/trajectories.csv");
      const std::string cup_y = cup_x.substr(0, cup_x.size() - 1) + "y";
      bool labelled = false;
      for (size_t r = 0; r < a.rows(); ++r) {
        if (a.at(r, "follow_gap_end_m").empty()) continue;
        const std::string attempt = a.at(r, "attempt");
        const double from = a.number(r, "takeover_s");
        std::vector<size_t> rows;
        for (size_t k = 0; k < t.rows(); ++k)
          if (t.at(k, "attempt") == attempt && t.number(k, "t") >= from) rows.push_back(k);
        if (rows.size() < 2) continue;
        auto xy = [&](size_t k, const std::string& x, const std::string& y) {
          return Eigen::Vector2d(t.number(k, x), t.number(k, y));
        };
        const Eigen::Vector2d cup0 = xy(rows.front(), cup_x, cup_y);
        Eigen::Vector2d dir = xy(rows.back(), cup_x, cup_y) - cup0;
        if (dir.norm() > 0) dir.normalize();
        plot::Line palm_along, cup_along, distance;
        for (size_t k : rows) {
          const double time = t.number(k, "t") - from;
          const Eigen::Vector2d palm = xy(k, "hand_x", "hand_y"), cup = xy(k, cup_x, cup_y);
          palm_along.x.push_back(time), palm_along.y.push_back((palm - cup0).dot(dir));
          cup_along.x.push_back(time), cup_along.y.push_back((cup - cup0).dot(dir));
          distance.x.push_back(time), distance.y.push_back((palm - cup).norm());
        }
        palm_along.colour = distance.colour = colours[i % std::size(colours)];
        if (!labelled) palm_along.label = distance.label = fs::path(runs[i]).filename().string();
        labelled = true;
        if (!cup_drawn) {  // the carry is the same in every attempt of a study
          cup_along.colour = plot::Black, cup_along.width = 3, cup_along.label = "cup";
          along[s].lines.push_back(cup_along);
          cup_drawn = true;
        }
        along[s].lines.push_back(palm_along);
        gap[s].lines.push_back(distance);
      }
    }
  }
  for (size_t b = 0; b < blocks; ++b)
    for (const auto* row : {&along, &gap})
      for (size_t c = 0; c < static_cast<size_t>(f.columns); ++c)
        f.panels.push_back(3 * b + c < n ? (*row)[3 * b + c] : plot::Panel{});
  plot::save_figure(f, out + "/fig19_following");
  return {"fig19_following",
          "Cup following (Fig. 19), every test attempt, one colour per seed. Top: the palm's "
          "position along the cup's path (the cup in black). Bottom: the palm's horizontal "
          "distance to the cup's centre (about 0.04 m: touching its side)",
          true};
}

}  // namespace hebbsim
