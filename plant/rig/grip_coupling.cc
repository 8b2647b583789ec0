#include "plant/rig/grip_coupling.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "control/math/pose6.h"

namespace moth::plant {

void validate(const GripCouplingModel& model) {
  for (int i = 0; i < 6; ++i) {
    if (!std::isfinite(model.stiffness(i)) || model.stiffness(i) < 0.0) {
      throw std::invalid_argument("grip stiffness[" + std::to_string(i) +
                                  "]: expected a number >= 0, got " +
                                  std::to_string(model.stiffness(i)));
    }
    if (!std::isfinite(model.damping(i)) || model.damping(i) < 0.0) {
      throw std::invalid_argument("grip damping[" + std::to_string(i) +
                                  "]: expected a number >= 0, got " +
                                  std::to_string(model.damping(i)));
    }
  }
}

control::Wrench6 grip_wrench_W(const GripCouplingModel& model,
                               const Eigen::Vector3d& hand_position_W_m,
                               const Eigen::Quaterniond& hand_orientation_W,
                               const control::Twist6& hand_twist_W,
                               const control::Pose6& grip_pose_W,
                               const control::PoseRate6& grip_rate_W) noexcept {
  const Eigen::Vector3d rpy = grip_pose_W.tail<3>();
  const Eigen::Quaterniond grip_orientation_W = control::quat_of_rpy(rpy);
  control::Vector6 deflection;  // [m; rad], rotation vector
  deflection.head<3>() = hand_position_W_m - grip_pose_W.head<3>();
  deflection.tail<3>() = control::rotation_difference(hand_orientation_W, grip_orientation_W);
  control::Twist6 rate;  // hand twist minus grip twist
  rate.head<3>() = hand_twist_W.head<3>() - grip_rate_W.head<3>();
  rate.tail<3>() = hand_twist_W.tail<3>() - control::omega_of_rpy_rate(rpy, grip_rate_W.tail<3>());
  return model.stiffness.cwiseProduct(deflection) + model.damping.cwiseProduct(rate);
}

}  // namespace moth::plant
