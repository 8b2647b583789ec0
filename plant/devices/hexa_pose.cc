#include "plant/devices/hexa_pose.h"

#include <Eigen/Geometry>

#include "control/math/pose6.h"

namespace moth::plant {

drivers::HexaPose hexa_pose_of(const drivers::HexaGeometry& geometry,
                               const control::Pose6& offset) noexcept {
  drivers::HexaPose pose;
  pose.p_BP_m = geometry.home.p_BP_m + offset.head<3>();
  pose.R_BP =
      geometry.home.R_BP * control::quat_of_rpy(offset.tail<3>()).normalized().toRotationMatrix();
  return pose;
}

control::Pose6 hexa_offset_of(const drivers::HexaGeometry& geometry,
                              const drivers::HexaPose& pose) noexcept {
  control::Pose6 offset;
  offset.head<3>() = pose.p_BP_m - geometry.home.p_BP_m;
  const Eigen::Matrix3d relative = geometry.home.R_BP.transpose() * pose.R_BP;
  offset.tail<3>() = control::rpy_of(Eigen::Quaterniond(relative).normalized());
  return offset;
}

}  // namespace moth::plant
