#pragma once
// Friction of a foot (thesis eq. 4.10, 4.18). f is the force of the ground on the robot, z up.
#include <Eigen/Core>

#include "control/rbd/spatial.h"

namespace moth::control::humanoid {

// The thesis' non-slip index, Cond = mu f_z - sqrt(f_x^2 + f_y^2) (eq. 4.18) [N]: > 0 inside the
// friction cone.
[[nodiscard]] double non_slip_margin_N(double mu, const rbd::Vector3& f);

// Tangential direction t (unit, in the floor plane) of eq. 4.10's linearisation at the previous
// force: along its tangential part, or +x (the thesis' push axis) when that part is negligible.
[[nodiscard]] Eigen::Vector2d friction_direction(const rbd::Vector3& previous_force);

// The rows of eq. 4.10 linearised at t, with f = A x + b affine in the decision variables
// (A: 3 x n). side_fraction = 0: two rows, mu f_z -/+ t.f_xy >= 0 (the thesis' form at its
// linearisation point). side_fraction = delta > 0: four rows, c mu f_z -/+ t.f_xy >= 0 and
// delta mu f_z -/+ n.f_xy >= 0 with c = sqrt(1 - delta^2), n = t rotated by 90 degrees: a
// rectangle inscribed in the cone. Writes rows (2 or 4 x n) and their lower sides (upper sides
// are +inf).
void friction_rows(double mu, double side_fraction, const Eigen::Vector2d& t,
                   const Eigen::Ref<const rbd::Matrix3X>& A, const rbd::Vector3& b,
                   Eigen::Ref<Eigen::MatrixXd> rows, Eigen::Ref<Eigen::VectorXd> lower);

}  // namespace moth::control::humanoid
