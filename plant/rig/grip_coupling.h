#pragma once
// The grip held by the slave arm through the F/T sensor (thesis §2.3.1: "an F/T sensor mounted
// between the grip and the HEXA-type motion table measures the force applied to the grip"): the
// compliance of the chain hand - grasp - sensor - grip as one spring-damper per axis, between
// where the arm's hand is (x_s) and where the tables actually put the grip (x_grip, their
// *actual* pose, not the commanded one: that lag is what delay-time compensation fights).
//
//   f = K_ft (x_s - x_grip) + D_ft (v_s - v_grip)      (DESIGN.md "The HIL loop's signs")
//
// f is the wrench the arm applies to the grip, world frame, at the grip point. The rotational
// part uses the rotation vector of R_s R_grip^T (exact for any angle), and angular velocities in
// the world frame; the grip's velocity comes from the tables as roll-pitch-yaw rates and is
// converted. The spring is relaxed when the hand and the grip coincide.
#include <Eigen/Core>
#include <Eigen/Geometry>

namespace moth::plant {

struct GripCouplingModel {
  using Vector6 = Eigen::Matrix<double, 6, 1>;
  Vector6 stiffness{(Vector6() << 5e4, 5e4, 5e4, 100.0, 100.0, 100.0).finished()};  // K_ft
  Vector6 damping{(Vector6() << 300.0, 300.0, 300.0, 5.0, 5.0, 5.0).finished()};    // D_ft
};

// Throws std::invalid_argument naming the field on a negative or non-finite entry.
void validate(const GripCouplingModel& model);

// The wrench on the grip, world frame [N; Nm]. grip_pose = [x y z roll pitch yaw], grip_rate its
// time derivative (as TableServo reports them). RT-safe.
[[nodiscard]] Eigen::Matrix<double, 6, 1> grip_wrench_W(
    const GripCouplingModel& model, const Eigen::Vector3d& hand_position_m,
    const Eigen::Quaterniond& hand_orientation, const Eigen::Matrix<double, 6, 1>& hand_velocity,
    const Eigen::Matrix<double, 6, 1>& grip_pose,
    const Eigen::Matrix<double, 6, 1>& grip_rate) noexcept;

}  // namespace moth::plant
