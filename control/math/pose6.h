#pragma once
// Pose conversions for x = [r; phi] and v = [r_dot; omega] (thesis §2.3.2), and the matrix
// B(phi) with v = B x_dot. One definition for control, plant and hil.
//
// phi is roll-pitch-yaw, R = Rz(yaw)*Ry(pitch)*Rx(roll). Then
//   omega_W = T(phi) * phi_dot,  T = [[c(y)c(p), -s(y), 0], [s(y)c(p), c(y), 0], [-s(p), 0, 1]]
// and B(phi) = diag(E, T(phi)). T is singular at pitch = ±pi/2 (gimbal lock): the inverse
// reports that instead of returning garbage. Nothing here uses small-angle shortcuts.
// Everything is fixed-size and allocation-free (RT-safe).
#include <Eigen/Core>
#include <Eigen/Geometry>

#include "control/math/vector6.h"

namespace moth::control {

// Roll-pitch-yaw (rad) of an orientation (normalised first), and back.
[[nodiscard]] Eigen::Vector3d rpy_of(const Eigen::Quaterniond& quat) noexcept;
[[nodiscard]] Eigen::Quaterniond quat_of_rpy(const Eigen::Vector3d& rpy_rad) noexcept;

// omega_W = T(phi) * phi_dot: the matrix T, and its product with phi_dot.
[[nodiscard]] Eigen::Matrix3d rpy_rate_to_omega(const Eigen::Vector3d& rpy_rad) noexcept;
[[nodiscard]] Eigen::Vector3d omega_of_rpy_rate(const Eigen::Vector3d& rpy_rad,
                                                const Eigen::Vector3d& rpy_rate_radps) noexcept;
// B(phi) = diag(E, T(phi)): v = B * x_dot.
[[nodiscard]] Matrix6 b_matrix(const Pose6& x) noexcept;
// x_dot = B(phi)^-1 * v. Returns false (out untouched) within min_cos_pitch of gimbal lock.
[[nodiscard]] bool x_dot_of(const Pose6& x, const Twist6& v, PoseRate6& x_dot,
                            double min_cos_pitch = 1e-6) noexcept;

// Rotation vector theta (rad, world frame) with R_a = Exp(theta) R_b, |theta| <= pi: the short
// way round, exact for any angle.
[[nodiscard]] Eigen::Vector3d rotation_difference(const Eigen::Quaterniond& q_a,
                                                  const Eigen::Quaterniond& q_b) noexcept;
// Exp(theta) as a unit quaternion.
[[nodiscard]] Eigen::Quaterniond quat_exp(const Eigen::Vector3d& theta_rad) noexcept;

}  // namespace moth::control
