#pragma once
// x = [r; phi] and v = [r_dot; omega] of thesis §2.3.2, and the matrix B(phi) with v = B x_dot.
//
// phi is roll-pitch-yaw, R = Rz(yaw)*Ry(pitch)*Rx(roll). Then
//   omega_W = T(phi) * phi_dot,  T = [[c(y)c(p), -s(y), 0], [s(y)c(p), c(y), 0], [-s(p), 0, 1]]
// and B(phi) = diag(E, T(phi)). T is singular at pitch = ±pi/2 (gimbal lock): the inverse
// reports that instead of returning garbage. Nothing here uses small-angle shortcuts.
#include <Eigen/Core>
#include <Eigen/Geometry>

#include "control/payload/payload_dynamics.h"

namespace moth::control {

// Pose of the payload's body frame as [p_WB; roll pitch yaw].
[[nodiscard]] Pose6 pose6_of(const PayloadState& state) noexcept;
// Twist [v_WB_W; w_WB_W] (world frame, the v of the thesis).
[[nodiscard]] Vector6 twist6_of(const PayloadState& state) noexcept;

[[nodiscard]] Eigen::Vector3d rpy_of(const Eigen::Quaterniond& quat) noexcept;
[[nodiscard]] Eigen::Quaterniond quat_of_rpy(const Eigen::Vector3d& rpy_rad) noexcept;

// omega_W = T(phi) * phi_dot.
[[nodiscard]] Eigen::Matrix3d rpy_rate_to_omega(const Eigen::Vector3d& rpy_rad) noexcept;
// B(phi) = diag(E, T(phi)): v = B * x_dot.
[[nodiscard]] Eigen::Matrix<double, 6, 6> b_matrix(const Pose6& x) noexcept;
// x_dot = B(phi)^-1 * v. Returns false (out untouched) within min_cos_pitch of gimbal lock.
[[nodiscard]] bool x_dot_of(const Pose6& x, const Vector6& v, Vector6& x_dot,
                            double min_cos_pitch = 1e-6) noexcept;

}  // namespace moth::control
