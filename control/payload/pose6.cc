#include "control/payload/pose6.h"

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

Pose6 pose6_of(const PayloadState& state) noexcept {
  Pose6 x;
  x.head<3>() = state.p_WB_m;
  x.tail<3>() = rpy_of(state.quat_WB);
  return x;
}

Vector6 twist6_of(const PayloadState& state) noexcept {
  Vector6 v;
  v.head<3>() = state.v_WB_W_mps;
  v.tail<3>() = angular_velocity_W_radps(state);
  return v;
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

Eigen::Matrix<double, 6, 6> b_matrix(const Pose6& x) noexcept {
  Eigen::Matrix<double, 6, 6> B = Eigen::Matrix<double, 6, 6>::Zero();
  B.topLeftCorner<3, 3>().setIdentity();
  B.bottomRightCorner<3, 3>() = rpy_rate_to_omega(x.tail<3>());
  return B;
}

bool x_dot_of(const Pose6& x, const Vector6& v, Vector6& x_dot, double min_cos_pitch) noexcept {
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

}  // namespace moth::control
