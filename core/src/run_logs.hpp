// attempts.csv and trajectories.csv, written as the run goes, by whole rows (AppendFile):
// a full disk stops the run naming the file, and no row is ever cut.
#pragma once

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <hebbsim/files.hpp>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "report/csv.hpp"
#include "sim_world.hpp"

namespace hebbsim {

inline std::string num(double v) { return fmt::format("{:.6g}", v); }

// attempts.csv: fixed columns, then the tasks' annotations in order of first appearance.
// An annotation first seen after the header was written goes into `extra` as key=value.
class AttemptLog {
 public:
  explicit AttemptLog(const std::string& path) : file_(path) {}

  void write(const AttemptInfo& a, bool success, const std::string& reason, double duration,
             double robot_from, double stopped_at,
             const std::vector<std::pair<std::string, std::string>>& annotations) {
    std::ostringstream out;
    if (!header_written_) {
      for (const auto& [c, v] : annotations) columns_.push_back(c);
      out << "attempt,phase,index,success,reason,duration_s,takeover_s,robot_from_s,stopped_at_s";
      for (const auto& c : columns_) out << "," << csv_field(c);
      out << ",extra\n";
      header_written_ = true;
    }
    out << a.number << "," << csv_field(a.phase) << "," << a.index << "," << (success ? 1 : 0)
        << "," << csv_field(reason) << "," << num(duration) << ","
        << (a.takeover_s < 0 ? "" : num(a.takeover_s)) << ","
        << (robot_from < 0 ? "" : num(robot_from)) << ","
        << (stopped_at < 0 ? "" : num(stopped_at));
    std::string extra;
    for (const auto& c : columns_) {
      std::string v;
      for (const auto& [k, val] : annotations)
        if (k == c) v = val;
      out << "," << csv_field(v);
    }
    for (const auto& [k, v] : annotations)
      if (std::find(columns_.begin(), columns_.end(), k) == columns_.end())
        extra += (extra.empty() ? "" : ";") + k + "=" + v;
    out << "," << csv_field(extra) << "\n";
    file_.add(out.str());
    file_.flush();
  }

 private:
  AppendFile file_;
  bool header_written_ = false;
  std::vector<std::string> columns_;
};

// trajectories.csv: joint angles (deg), palm position and object positions over time.
class TrajectoryLog {
 public:
  TrajectoryLog(const std::string& path, const SimWorld& world) : file_(path) {
    std::ostringstream out;
    out << "attempt,phase,t,actor";
    for (const auto& j : world.joint_names()) out << "," << j;
    out << ",hand_x,hand_y,hand_z";
    for (const auto& o : world.object_names()) out << "," << o << "_x," << o << "_y," << o << "_z";
    out << "\n";
    file_.add(out.str());
  }
  void write(const AttemptInfo& a, bool robot, const SimWorld& world) {
    std::ostringstream out;
    out << a.number << "," << csv_field(a.phase) << "," << num(a.time_s) << ","
        << (robot ? "robot" : "teacher");
    for (size_t j = 0; j < world.joint_names().size(); ++j)
      out << "," << num(world.joint_angle(static_cast<int>(j)) * 180.0 / M_PI);
    Eigen::Vector3d h = world.hand_pose().translation();
    out << "," << num(h.x()) << "," << num(h.y()) << "," << num(h.z());
    for (size_t o = 0; o < world.object_names().size(); ++o) {
      Eigen::Vector3d p = world.object_pose(static_cast<int>(o)).translation();
      out << "," << num(p.x()) << "," << num(p.y()) << "," << num(p.z());
    }
    out << "\n";
    file_.add(out.str());
  }
  void flush() { file_.flush(); }  // at the end of every attempt

 private:
  AppendFile file_;
};

}  // namespace hebbsim
