#pragma once
// Where a humanoid's base goes so that it stands on a flat floor (z = 0) with flat soles, from
// the rbd model's sole frames at the initial joint positions (not a constant height, so a
// crouched q0 or another robot lands on its soles too). Configure time.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>

#include "control/rbd/model.h"

namespace moth::plant::ode {

struct StandingPose {
  Eigen::Vector3d p_WB{Eigen::Vector3d::Zero()};  // root origin in world
  Eigen::Quaterniond quat_WB{Eigen::Quaterniond::Identity()};
};

// The base is turned by yaw about world z after the smallest tilt that makes the right sole's
// z axis vertical (identity when q0 keeps the soles parallel to the waist), and raised so the
// right sole origin is on the floor; its origin is put at (base_x, base_y). Throws
// std::invalid_argument naming the robot when the left sole is then not flat (more than
// 1 mrad) or not on the floor (more than 0.1 mm): both soles cannot stand flat in that pose.
StandingPose standing_pose(const control::rbd::Model& model, const Eigen::VectorXd& q0_rad,
                           const std::string& left_sole, const std::string& right_sole,
                           double base_x_m, double base_y_m, double yaw_rad);

}  // namespace moth::plant::ode
