#pragma once
// Pose helpers for the rig plant. plant/ must not include control/, so the few conversions the
// rig needs are repeated here (control/payload/pose6.h has the same conventions):
//   Pose6 = [x y z roll pitch yaw] (m, rad), R = Rz(yaw) Ry(pitch) Rx(roll);
//   omega_W = T(rpy) * rpy_dot.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace moth::plant::rigpose {

inline Eigen::Quaterniond quat_of_rpy(const Eigen::Vector3d& rpy) noexcept {
  return Eigen::Quaterniond(Eigen::AngleAxisd(rpy(2), Eigen::Vector3d::UnitZ()) *
                            Eigen::AngleAxisd(rpy(1), Eigen::Vector3d::UnitY()) *
                            Eigen::AngleAxisd(rpy(0), Eigen::Vector3d::UnitX()));
}

inline Eigen::Vector3d rpy_of(const Eigen::Quaterniond& q) noexcept {
  const Eigen::Matrix3d R = q.toRotationMatrix();
  return {std::atan2(R(2, 1), R(2, 2)), std::asin(std::clamp(-R(2, 0), -1.0, 1.0)),
          std::atan2(R(1, 0), R(0, 0))};
}

// omega_W = T(rpy) * rpy_dot.
inline Eigen::Vector3d omega_of_rpy_rate(const Eigen::Vector3d& rpy,
                                         const Eigen::Vector3d& rpy_dot) noexcept {
  const double cp = std::cos(rpy(1)), sp = std::sin(rpy(1));
  const double cy = std::cos(rpy(2)), sy = std::sin(rpy(2));
  return {cy * cp * rpy_dot(0) - sy * rpy_dot(1), sy * cp * rpy_dot(0) + cy * rpy_dot(1),
          -sp * rpy_dot(0) + rpy_dot(2)};
}

// Rotation vector theta with R_a = Exp(theta) R_b (world frame), |theta| <= pi.
inline Eigen::Vector3d rotation_difference(const Eigen::Quaterniond& q_a,
                                           const Eigen::Quaterniond& q_b) noexcept {
  Eigen::Quaterniond d = q_a * q_b.conjugate();
  if (d.w() < 0.0) d.coeffs() = -d.coeffs();  // the short way round
  const double s = d.vec().norm();
  if (s < 1e-12) return 2.0 * d.vec();  // small angle: theta = 2 * vec, to rounding
  return (2.0 * std::atan2(s, d.w()) / s) * d.vec();
}

// Exp(theta) as a quaternion.
inline Eigen::Quaterniond quat_exp(const Eigen::Vector3d& theta) noexcept {
  const double angle = theta.norm();
  if (angle < 1e-12) {
    Eigen::Quaterniond q(1.0, 0.5 * theta(0), 0.5 * theta(1), 0.5 * theta(2));
    return q.normalized();
  }
  return Eigen::Quaterniond(Eigen::AngleAxisd(angle, theta / angle));
}

}  // namespace moth::plant::rigpose
