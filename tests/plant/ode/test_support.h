#pragma once
// Shared helpers for the plant/ode tests: file locations and a random state within limits.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>
#include <random>
#include <string>

#include "plant/ode/urdf_world.h"

namespace moth::plant::ode::testing {

inline std::string robot_urdf(const std::string& name) {
  return std::string(MOTH_SOURCE_DIR) + "/config/robots/" + name;
}

inline std::string test_urdf(const std::string& name) {
  return std::string(MOTH_SOURCE_DIR) + "/tests/plant/ode/urdf/" + name;
}

// URDF <origin xyz rpy>: R = Rz(yaw) Ry(pitch) Rx(roll), then the translation.
inline Eigen::Isometry3d urdf_origin(double x, double y, double z, double roll, double pitch,
                                     double yaw) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  T.translation() = Eigen::Vector3d(x, y, z);
  return T;
}

// Joint positions drawn uniformly from the middle `fraction` of each joint's URDF range, and
// velocities uniform in +-qd_max. Fixed seed, so every run draws the same state.
inline void random_joint_state(const UrdfWorld& world, double fraction, double qd_max,
                               unsigned seed, Eigen::VectorXd& q, Eigen::VectorXd& qd) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const auto n = static_cast<Eigen::Index>(world.joint_count());
  q.resize(n);
  qd.resize(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const control::rbd::JointLimits& limits = world.model().limits[static_cast<std::size_t>(i)];
    const double lo = std::isfinite(limits.lower) ? limits.lower : -3.0;
    const double hi = std::isfinite(limits.upper) ? limits.upper : 3.0;
    q(i) = 0.5 * (lo + hi) + 0.5 * fraction * (hi - lo) * unit(rng);
    qd(i) = qd_max * unit(rng);
  }
}

}  // namespace moth::plant::ode::testing
