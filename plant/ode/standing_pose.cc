#include "plant/ode/standing_pose.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "control/rbd/data.h"
#include "control/rbd/kinematics.h"

namespace moth::plant::ode {

StandingPose standing_pose(const control::rbd::Model& model, const Eigen::VectorXd& q0_rad,
                           const std::string& left_sole, const std::string& right_sole,
                           double base_x_m, double base_y_m, double yaw_rad) {
  if (q0_rad.size() != model.njoints) {
    throw std::invalid_argument(model.source + ": initial pose has " +
                                std::to_string(q0_rad.size()) + " joint positions, expected " +
                                std::to_string(model.njoints));
  }
  const int left = control::rbd::frame_index(model, left_sole);
  const int right = control::rbd::frame_index(model, right_sole);
  if (left < 0 || right < 0) {
    throw std::invalid_argument(model.source + ": no sole frame '" +
                                (left < 0 ? left_sole : right_sole) + "'");
  }
  control::rbd::Data data(model);
  Eigen::VectorXd q = Eigen::VectorXd::Zero(model.nq);
  q(6) = 1.0;  // identity quaternion (x, y, z, w)
  q.tail(model.njoints) = q0_rad;
  control::rbd::forward_kinematics(model, data, q);
  const control::rbd::Transform& X_BR = data.oMf[static_cast<std::size_t>(right)];
  const control::rbd::Transform& X_BL = data.oMf[static_cast<std::size_t>(left)];

  const Eigen::Quaterniond tilt =
      Eigen::Quaterniond::FromTwoVectors(X_BR.R.col(2), Eigen::Vector3d::UnitZ());
  StandingPose pose;
  pose.quat_WB = Eigen::Quaterniond(Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ())) * tilt;
  pose.quat_WB.normalize();
  const Eigen::Matrix3d R_WB = pose.quat_WB.toRotationMatrix();
  pose.p_WB = Eigen::Vector3d(base_x_m, base_y_m, -(R_WB * X_BR.p).z());

  const Eigen::Vector3d left_z_W = R_WB * X_BL.R.col(2);
  const double left_tilt_rad = std::acos(std::min(1.0, left_z_W.z()));
  const double left_height_m = pose.p_WB.z() + (R_WB * X_BL.p).z();
  if (left_tilt_rad > 1e-3 || std::abs(left_height_m) > 1e-4) {
    std::ostringstream os;
    os << model.source << ": initial pose: with '" << right_sole << "' flat on the floor, '"
       << left_sole << "' is tilted by " << left_tilt_rad << " rad and " << left_height_m
       << " m above the floor (expected both soles flat on the floor: <= 1e-3 rad, <= 1e-4 m)";
    throw std::invalid_argument(os.str());
  }
  return pose;
}

}  // namespace moth::plant::ode
