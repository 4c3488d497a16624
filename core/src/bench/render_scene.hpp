// The scene the render benchmarks draw when no world is at hand: a table, the red cube and
// a stand-in for the iCub's visible parts (about the primitive count of the real robot),
// seen by the left eye looking down at the table.
#pragma once

#include <hebbsim/world.hpp>
#include <vector>

namespace hebbsim {

std::vector<Visual> bench_render_scene();
Eigen::Isometry3d bench_eye_pose(double gaze_yaw_rad);  // the eye turned a little per frame

}  // namespace hebbsim
