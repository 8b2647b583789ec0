#include "plant/ode/friction.h"

#include <cmath>

namespace moth::plant::ode {
namespace {

Eigen::Vector3d tangential(const Eigen::Vector3d& v, const Eigen::Vector3d& n) {
  return v - n.dot(v) * n;
}

// Any unit tangent: world x (or y, if the normal is near x) projected on the contact plane.
Eigen::Vector3d some_tangent(const Eigen::Vector3d& n) {
  const Eigen::Vector3d seed =
      std::abs(n.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  return tangential(seed, n).normalized();
}

}  // namespace

FrictionChoice choose_friction(const FrictionModel& model, const Eigen::Vector3d& normal_W,
                               const Eigen::Vector3d& slip_velocity_W,
                               const Eigen::Vector3d& previous_tangential_force_W) {
  FrictionChoice choice;
  if (!model.align_with_load) {
    choice.sliding = tangential(slip_velocity_W, normal_W).norm() > model.slip_speed_threshold_mps;
    choice.mu = choice.mu2 = choice.sliding ? model.mu_kinetic : model.mu_static;
    choice.fdir1_W = some_tangent(normal_W);
    return choice;
  }
  const Eigen::Vector3d slip = tangential(slip_velocity_W, normal_W);
  const double speed = slip.norm();
  if (speed > model.slip_speed_threshold_mps) {
    choice.sliding = true;
    choice.mu = model.mu_kinetic;
    choice.mu2 = 0.0;
    choice.fdir1_W = slip / speed;
    return choice;
  }
  choice.mu = model.mu_static;
  choice.mu2 = model.mu_static;
  const Eigen::Vector3d load = tangential(previous_tangential_force_W, normal_W);
  // Below 1e-9 N the previous direction is noise; any axis is as good.
  choice.fdir1_W = load.norm() > 1e-9 ? Eigen::Vector3d(load.normalized()) : some_tangent(normal_W);
  return choice;
}

}  // namespace moth::plant::ode
