#include "control/humanoid/friction.h"

#include <cmath>

namespace moth::control::humanoid {

double non_slip_margin_N(double mu, const rbd::Vector3& f) {
  return mu * f.z() - std::hypot(f.x(), f.y());
}

Eigen::Vector2d friction_direction(const rbd::Vector3& previous_force) {
  const Eigen::Vector2d tangential = previous_force.head<2>();
  const double norm = tangential.norm();
  if (!(norm > 1e-6 * (1.0 + std::abs(previous_force.z())))) return {1.0, 0.0};
  return tangential / norm;
}

void friction_rows(double mu, double side_fraction, const Eigen::Vector2d& t,
                   const Eigen::Ref<const rbd::Matrix3X>& A, const rbd::Vector3& b,
                   Eigen::Ref<Eigen::MatrixXd> rows, Eigen::Ref<Eigen::VectorXd> lower) {
  const bool sides = side_fraction > 0.0;
  const double along = sides ? std::sqrt(1.0 - side_fraction * side_fraction) : 1.0;
  const Eigen::Vector2d dirs[2] = {t, Eigen::Vector2d(-t.y(), t.x())};
  const double coefficient[2] = {along * mu, side_fraction * mu};
  for (int d = 0; d < (sides ? 2 : 1); ++d) {
    const Eigen::Vector2d& u = dirs[d];
    const double bu = u.x() * b.x() + u.y() * b.y();
    for (int s = 0; s < 2; ++s) {
      const int r = 2 * d + s;
      const double sign = s == 0 ? -1.0 : 1.0;  // c f_z -/+ u.f_xy >= 0
      rows.row(r) = coefficient[d] * A.row(2) + sign * (u.x() * A.row(0) + u.y() * A.row(1));
      lower[r] = -(coefficient[d] * b.z() + sign * bu);
    }
  }
}

}  // namespace moth::control::humanoid
