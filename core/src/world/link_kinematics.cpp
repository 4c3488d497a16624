// Simbody's Pin kinematics, operation for operation: see link_kinematics.hpp.
#include "world/link_kinematics.hpp"

#include <cmath>

namespace hebbsim::world {

using SimTK::Rotation;
using SimTK::SpatialVec;
using SimTK::Transform;
using SimTK::Vec3;

LinkKinematics::LinkKinematics(std::vector<Link> links)
    : links_(std::move(links)),
      X_FM_(links_.size()),
      X_PB_(links_.size()),
      poses_(links_.size()),
      velocities_(links_.size(), SpatialVec(Vec3(0), Vec3(0))) {}

// As Simbody realizes Position for a Pin: its cosine and sine of q, X_FM about z,
// X_FB = X_FM X_MB, X_PB = X_PF X_FB, X_GB = X_GP X_PB.
void LinkKinematics::set_angles(const std::vector<double>& angles) {
  for (std::size_t b = 1; b < links_.size(); ++b) {
    const Link& l = links_[b];
    const double q = angles[l.joint];
    Transform& X_FM = X_FM_[b];
    X_FM.updR().setRotationFromAngleAboutZ(std::cos(q), std::sin(q));
    X_FM.updP() = 0;
    const Transform X_FB = X_FM * l.X_MB;
    X_PB_[b] = l.X_PF * X_FB;
    poses_[b] = poses_[l.parent] * X_PB_[b];
  }
  velocities_current_ = false;
}

void LinkKinematics::set_rates(const std::vector<double>& rates) {
  rates_ = rates;
  velocities_current_ = false;
}

const SpatialVec& LinkKinematics::velocity(SimTK::MobilizedBodyIndex body) const {
  if (!velocities_current_) compute_velocities();
  return velocities_[body];
}

// As Simbody realizes Velocity for a Pin (H_FM = (z, 0)): the velocity Jacobian
// H_PB_G = R_GF (H_FM + H_MB) of its Position stage, V_PB_G = H_PB_G u, and
// V_GB = ~Phi(p_PB_G) V_GP + V_PB_G with p_PB_G = R_GP p_PB.
void LinkKinematics::compute_velocities() const {
  using HType = SimTK::Mat<2, 1, Vec3>;
  HType H_FM;
  H_FM(0) = SpatialVec(Vec3(0, 0, 1), Vec3(0));
  for (std::size_t b = 1; b < links_.size(); ++b) {
    const Link& l = links_[b];
    const Rotation& R_GP = poses_[l.parent].R();
    const Vec3 r_MB_F = X_FM_[b].R() * l.X_MB.p();
    // Simbody writes H_MB's rows (H_MB[1] = ...); element access does the same arithmetic
    // without binding a two-element row reference to the last element (UBSan).
    HType H_MB;
    H_MB(0, 0) = Vec3(0);
    H_MB(1, 0) = ~SimTK::crossMat(r_MB_F) * H_FM(0, 0);
    const Rotation R_GF = R_GP * l.X_PF.R();
    const HType H_PB_G = R_GF * (H_FM + H_MB);
    const SpatialVec V_PB_G = H_PB_G * SimTK::Vec1(rates_[l.joint]);
    const SimTK::PhiMatrix phi(R_GP * X_PB_[b].p());
    velocities_[b] = ~phi * velocities_[l.parent] + V_PB_G;
  }
  velocities_current_ = true;
}

}  // namespace hebbsim::world
