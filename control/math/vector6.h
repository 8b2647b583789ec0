#pragma once
// The 6-vectors of moth, one definition for every layer above rt (control, plant, hil, tools).
// They are one Eigen type under distinct names, so a declaration says which of them it holds:
// the name of the type gives the layout and the units, the name of the variable gives the frame
// (pose_in_rig, twist_W, wrench_S, ...). Linear part first everywhere.
#include <Eigen/Core>

namespace moth::control {

// A generic 6-vector, one entry per axis: gains, stiffnesses, limits, standard deviations.
using Vector6 = Eigen::Matrix<double, 6, 1>;
using Matrix6 = Eigen::Matrix<double, 6, 6>;

// A pose as [x y z (m); roll pitch yaw (rad)], orientation R = Rz(yaw) Ry(pitch) Rx(roll)
// (control/math/pose6.h converts).
using Pose6 = Vector6;
// The time derivative of a Pose6: [m/s; roll-pitch-yaw rates rad/s]. Not a twist: the angular
// velocity is omega = T(rpy) * rpy_dot (rpy_rate_to_omega).
using PoseRate6 = Vector6;
// A twist [v (m/s); omega (rad/s)]: the velocity of a point and the angular velocity.
using Twist6 = Vector6;
// A wrench [force (N); torque (N m)].
using Wrench6 = Vector6;

}  // namespace moth::control
