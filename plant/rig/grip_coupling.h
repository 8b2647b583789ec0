#pragma once
// The grip held by the slave arm through the F/T sensor (thesis §2.3.1: "an F/T sensor mounted
// between the grip and the HEXA-type motion table measures the force applied to the grip"): the
// compliance of the chain hand - grasp - sensor - grip as one spring-damper per axis, between
// where the arm's hand is (x_s) and where the tables actually put the grip (x_grip, their
// *actual* pose, not the commanded one: that lag is what delay-time compensation fights).
//
//   f = K_ft (x_s - x_grip) + D_ft (v_s - v_grip)      (hil/space/README.md "The HIL loop's signs")
//
// f is the wrench the arm applies to the grip, world frame, at the grip point: positive along the
// direction the arm pulls, the f_s that drives the HIL payload (M dv/dt = f_s). The rotational
// part uses the rotation vector of R_s R_grip^T (exact for any angle), and angular velocities in
// the world frame; the grip's velocity comes from the tables as roll-pitch-yaw rates and is
// converted. The spring is relaxed when the hand and the grip coincide.
#include <Eigen/Core>
#include <Eigen/Geometry>

#include "control/math/vector6.h"

namespace moth::plant {

struct GripCouplingModel {
  // K_ft [N/m; Nm/rad] and D_ft [N s/m; Nm s/rad], per axis.
  control::Vector6 stiffness{(control::Vector6() << 5e4, 5e4, 5e4, 100.0, 100.0, 100.0).finished()};
  control::Vector6 damping{(control::Vector6() << 300.0, 300.0, 300.0, 5.0, 5.0, 5.0).finished()};
};

// Throws std::invalid_argument naming the field on a negative or non-finite entry.
void validate(const GripCouplingModel& model);

// The wrench on the grip, world frame [N; Nm]. hand_twist_W: the hand's [v; omega], world frame;
// grip_pose_W = [x y z roll pitch yaw], grip_rate_W its time derivative (as TableServo reports
// them). RT-safe.
[[nodiscard]] control::Wrench6 grip_wrench_W(const GripCouplingModel& model,
                                             const Eigen::Vector3d& hand_position_W_m,
                                             const Eigen::Quaterniond& hand_orientation_W,
                                             const control::Twist6& hand_twist_W,
                                             const control::Pose6& grip_pose_W,
                                             const control::PoseRate6& grip_rate_W) noexcept;

}  // namespace moth::plant
