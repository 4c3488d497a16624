// The robot's link poses and spatial velocities in ground, computed from its joint angles
// and rates with Simbody's own arithmetic for a tree of Pin mobilizers, operation for
// operation: bit for bit what realizing the robot system gives (getBodyTransform,
// getBodyVelocity; WorldKinematics.LinkKinematicsIsSimbodysToTheBit checks every bit).
//
// Why: the guards and contact need only these, every step. Realizing the robot system for
// them (its inertias, velocity Jacobians and cache bookkeeping besides) was a fifth of a
// physics step for the poses, and a tenth of a whole run for the velocities of a link that
// touches an object.
#pragma once

#include <simbody/Simbody.h>

#include <vector>

namespace hebbsim::world {

class LinkKinematics {
 public:
  // Body b's inboard Pin: its parent body, its joint (the index into the angles and rates)
  // and Simbody's fixed frames X_PF and X_MB. Entry 0 is Ground; a parent comes before its
  // children, as in Simbody's body order.
  struct Link {
    SimTK::MobilizedBodyIndex parent;
    int joint = -1;
    SimTK::Transform X_PF, X_MB;
  };

  LinkKinematics() = default;
  explicit LinkKinematics(std::vector<Link> links);

  // The poses at these angles (per joint); the velocities follow when next asked for.
  void set_angles(const std::vector<double>& angles);
  void set_rates(const std::vector<double>& rates);

  int size() const { return static_cast<int>(links_.size()); }
  const Link& link(SimTK::MobilizedBodyIndex body) const { return links_[body]; }
  const SimTK::Transform& pose(SimTK::MobilizedBodyIndex body) const { return poses_[body]; }
  const SimTK::SpatialVec& velocity(SimTK::MobilizedBodyIndex body) const;

 private:
  void compute_velocities() const;

  std::vector<Link> links_;
  std::vector<double> rates_;
  std::vector<SimTK::Transform> X_FM_, X_PB_, poses_;  // per body, from the angles
  mutable std::vector<SimTK::SpatialVec> velocities_;
  mutable bool velocities_current_ = false;
};

}  // namespace hebbsim::world
