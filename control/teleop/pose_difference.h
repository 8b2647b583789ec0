#pragma once
// The 6-D pose difference x_a - x_b of thesis eq. 2.2 and 2.7, with the roll-pitch-yaw part
// wrapped into (-pi, pi] so that a pose near yaw = pi and one near yaw = -pi are close, not 2*pi
// apart. Poses are [x y z roll pitch yaw] (m, rad), as in control/math/pose6.h.
#include <cmath>
#include <numbers>

#include "control/math/pose6.h"

namespace moth::control {

[[nodiscard]] inline double wrap_angle_rad(double a) noexcept {
  a = std::remainder(a, 2.0 * std::numbers::pi);  // [-pi, pi]
  return a <= -std::numbers::pi ? a + 2.0 * std::numbers::pi : a;
}

[[nodiscard]] inline Vector6 pose_difference(const Pose6& a, const Pose6& b) noexcept {
  Vector6 d = a - b;
  for (int i = 3; i < 6; ++i) d(i) = wrap_angle_rad(d(i));
  return d;
}

// x_next = x + B(phi)^-1 * v * dt (thesis eq. 2.6 and 2.10): the explicit position update of the
// virtual arm and the virtual payload. False (x untouched) at gimbal lock (pitch = +-pi/2), where
// B is singular.
[[nodiscard]] inline bool advance_pose(Pose6& x, const Twist6& v, double dt_s) noexcept {
  PoseRate6 x_dot;
  if (!x_dot_of(x, v, x_dot)) return false;
  x += x_dot * dt_s;
  for (int i = 3; i < 6; ++i) x(i) = wrap_angle_rad(x(i));
  return true;
}

}  // namespace moth::control
