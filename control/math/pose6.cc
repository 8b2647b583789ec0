#include "control/math/pose6.h"

#include <algorithm>
#include <cmath>

namespace moth::control {

Eigen::Vector3d rpy_of(const Eigen::Quaterniond& quat) noexcept {
  const Eigen::Matrix3d R = quat.normalized().toRotationMatrix();
  // R = Rz(yaw) Ry(pitch) Rx(roll): R(2,0) = -sin(pitch), R(2,1)/R(2,2) = tan(roll),
  // R(1,0)/R(0,0) = tan(yaw). The clamp guards asin against |R(2,0)| = 1 + rounding.
  const double pitch = std::asin(std::clamp(-R(2, 0), -1.0, 1.0));
  const double roll = std::atan2(R(2, 1), R(2, 2));
  const double yaw = std::atan2(R(1, 0), R(0, 0));
  return {roll, pitch, yaw};
}

Eigen::Quaterniond quat_of_rpy(const Eigen::Vector3d& rpy_rad) noexcept {
  return Eigen::Quaterniond(Eigen::AngleAxisd(rpy_rad(2), Eigen::Vector3d::UnitZ()) *
                            Eigen::AngleAxisd(rpy_rad(1), Eigen::Vector3d::UnitY()) *
                            Eigen::AngleAxisd(rpy_rad(0), Eigen::Vector3d::UnitX()));
}

Eigen::Matrix3d rpy_rate_to_omega(const Eigen::Vector3d& rpy_rad) noexcept {
  // omega_W = yaw_dot*ez + Rz*(pitch_dot*ey) + Rz*Ry*(roll_dot*ex).
  const double cp = std::cos(rpy_rad(1));
  const double sp = std::sin(rpy_rad(1));
  const double cy = std::cos(rpy_rad(2));
  const double sy = std::sin(rpy_rad(2));
  Eigen::Matrix3d T;
  T << cy * cp, -sy, 0.0,  //
      sy * cp, cy, 0.0,    //
      -sp, 0.0, 1.0;
  return T;
}

Eigen::Vector3d omega_of_rpy_rate(const Eigen::Vector3d& rpy_rad,
                                  const Eigen::Vector3d& rpy_rate_radps) noexcept {
  // T(rpy) * rpy_rate written out (no products with T's zeros).
  const double cp = std::cos(rpy_rad(1)), sp = std::sin(rpy_rad(1));
  const double cy = std::cos(rpy_rad(2)), sy = std::sin(rpy_rad(2));
  const Eigen::Vector3d& r = rpy_rate_radps;
  return {cy * cp * r(0) - sy * r(1), sy * cp * r(0) + cy * r(1), -sp * r(0) + r(2)};
}

Matrix6 b_matrix(const Pose6& x) noexcept {
  Matrix6 B = Matrix6::Zero();
  B.topLeftCorner<3, 3>().setIdentity();
  B.bottomRightCorner<3, 3>() = rpy_rate_to_omega(x.tail<3>());
  return B;
}

bool x_dot_of(const Pose6& x, const Twist6& v, PoseRate6& x_dot, double min_cos_pitch) noexcept {
  const double cp = std::cos(x(4));
  if (std::abs(cp) < min_cos_pitch) return false;
  const double sp = std::sin(x(4));
  const double cy = std::cos(x(5));
  const double sy = std::sin(x(5));
  const double wx = v(3);
  const double wy = v(4);
  const double wz = v(5);
  // Closed-form T^-1 * omega (T as in rpy_rate_to_omega).
  const double roll_dot = (cy * wx + sy * wy) / cp;
  const double pitch_dot = -sy * wx + cy * wy;
  const double yaw_dot = wz + sp * roll_dot;
  x_dot.head<3>() = v.head<3>();
  x_dot(3) = roll_dot;
  x_dot(4) = pitch_dot;
  x_dot(5) = yaw_dot;
  return true;
}

Eigen::Vector3d rotation_difference(const Eigen::Quaterniond& q_a,
                                    const Eigen::Quaterniond& q_b) noexcept {
  Eigen::Quaterniond d = q_a * q_b.conjugate();
  if (d.w() < 0.0) d.coeffs() = -d.coeffs();  // the short way round
  const double s = d.vec().norm();
  if (s < 1e-12) return 2.0 * d.vec();  // small angle: theta = 2 * vec, to rounding
  return (2.0 * std::atan2(s, d.w()) / s) * d.vec();
}

Eigen::Quaterniond quat_exp(const Eigen::Vector3d& theta_rad) noexcept {
  const double angle = theta_rad.norm();
  if (angle < 1e-12) {  // first order: (1, theta/2), normalised
    Eigen::Quaterniond q(1.0, 0.5 * theta_rad(0), 0.5 * theta_rad(1), 0.5 * theta_rad(2));
    return q.normalized();
  }
  return Eigen::Quaterniond(Eigen::AngleAxisd(angle, theta_rad / angle));
}

}  // namespace moth::control
