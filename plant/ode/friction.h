#pragma once
// Coulomb friction on ODE contacts with two coefficients and no preferred axes.
//
// ODE gives a contact one mu, and with dContactApprox1 bounds each of its two friction rows
// separately by mu * f_normal: a square pyramid aligned with fdir1, which holds up to
// sqrt(2) mu f_n along its diagonals. Each contact's friction is therefore chosen per step:
//   - sliding (tangential speed at the contact above the threshold): one friction row along
//     the slip velocity with mu_kinetic, none across it (mu2 = 0), i.e. Coulomb's kinetic force
//     opposite the slip, whatever its direction;
//   - stuck: both rows with mu_static, fdir1 along the tangential force the contact pair
//     carried in the previous step, so the pyramid's face (where it equals the cone) is where
//     the load is; along a steady load the pair starts to slide at mu_static f_n in any
//     direction. What is left is the lag of one step when the load turns, and the pyramid
//     itself for load components across the previous direction.
// The direction is taken per contact pair (foot-floor, object-floor), the speed per contact.
#include <Eigen/Core>

#include "plant/ode/push_pull_model.h"

namespace moth::plant::ode {

struct FrictionChoice {
  double mu = 0.0;                                    // first row (along fdir1)
  double mu2 = 0.0;                                   // second row
  Eigen::Vector3d fdir1_W{Eigen::Vector3d::UnitX()};  // unit, perpendicular to the normal
  bool sliding = false;
};

// normal_W: unit contact normal; slip_velocity_W: velocity of the moving body's material point
// at the contact relative to the other body; previous_tangential_force_W: the pair's friction
// force of the last step (any sign, zero when unknown).
FrictionChoice choose_friction(const FrictionModel& model, const Eigen::Vector3d& normal_W,
                               const Eigen::Vector3d& slip_velocity_W,
                               const Eigen::Vector3d& previous_tangential_force_W);

}  // namespace moth::plant::ode
