#include "plant/rig/grip_coupling.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "plant/rig/rig_pose.h"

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

Eigen::Matrix<double, 6, 1> grip_wrench_W(const GripCouplingModel& model,
                                          const Eigen::Vector3d& hand_position_m,
                                          const Eigen::Quaterniond& hand_orientation,
                                          const Eigen::Matrix<double, 6, 1>& hand_velocity,
                                          const Eigen::Matrix<double, 6, 1>& grip_pose,
                                          const Eigen::Matrix<double, 6, 1>& grip_rate) noexcept {
  const Eigen::Vector3d rpy = grip_pose.tail<3>();
  const Eigen::Quaterniond grip_orientation = rigpose::quat_of_rpy(rpy);
  Eigen::Matrix<double, 6, 1> deflection;
  deflection.head<3>() = hand_position_m - grip_pose.head<3>();
  deflection.tail<3>() = rigpose::rotation_difference(hand_orientation, grip_orientation);
  Eigen::Matrix<double, 6, 1> rate;
  rate.head<3>() = hand_velocity.head<3>() - grip_rate.head<3>();
  rate.tail<3>() = hand_velocity.tail<3>() - rigpose::omega_of_rpy_rate(rpy, grip_rate.tail<3>());
  return model.stiffness.cwiseProduct(deflection) + model.damping.cwiseProduct(rate);
}

}  // namespace moth::plant
