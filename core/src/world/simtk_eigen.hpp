// The Simbody names the world's code uses, and conversions between Eigen's and Simbody's
// frames and vectors.
#pragma once

#include <simbody/Simbody.h>

#include <Eigen/Geometry>

namespace hebbsim::world {

using SimTK::MobilizedBodyIndex;
using SimTK::Transform;
using SimTK::Vec3;

inline Transform to_simtk(const Eigen::Isometry3d& X) {
  SimTK::Mat33 R;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) R(r, c) = X.linear()(r, c);
  return Transform(SimTK::Rotation(R, true),
                   Vec3(X.translation().x(), X.translation().y(), X.translation().z()));
}

inline Eigen::Isometry3d from_simtk(const Transform& X) {
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) out.linear()(r, c) = X.R().asMat33()(r, c);
    out.translation()[r] = X.p()[r];
  }
  return out;
}

inline Eigen::Vector3d from_simtk(const Vec3& v) { return {v[0], v[1], v[2]}; }
inline Vec3 to_simtk(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

}  // namespace hebbsim::world
