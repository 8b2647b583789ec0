#include "control/humanoid/sole_support.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>

namespace moth::control::humanoid {
namespace {

// The range of k * x over x in [lo, hi].
void scaled_range(double k, double lo, double hi, double* out_lo, double* out_hi) {
  const double a = k * lo, b = k * hi;
  *out_lo += std::min(a, b);
  *out_hi += std::max(a, b);
}

}  // namespace

void centre_of_pressure(const GeneratorConfig& config, int foot, const Vector6& foot_wrench_sole,
                        Eigen::Vector2d& cop_m, double& edge_margin_m) {
  const double fz = foot_wrench_sole[2];
  if (!config.sole_support_set || !foot_wrench_sole.allFinite() ||
      !(fz >= config.cop_min_normal_force_N)) {
    cop_m.setConstant(std::numeric_limits<double>::quiet_NaN());
    edge_margin_m = std::numeric_limits<double>::quiet_NaN();
    return;
  }
  cop_m << -foot_wrench_sole[4] / fz, foot_wrench_sole[3] / fz;
  const SoleRectangle& r = config.sole_support[static_cast<std::size_t>(foot)];
  edge_margin_m = std::min(
      {cop_m.x() - r.x_min_m, r.x_max_m - cop_m.x(), cop_m.y() - r.y_min_m, r.y_max_m - cop_m.y()});
}

void ankle_torque_window(const GeneratorModel& model, const rbd::Data& kinematics,
                         const std::array<Vector6, 2>& foot_wrench_sole, ConstVecRef phi_dot,
                         VecRef tau_lo_Nm, VecRef tau_hi_Nm) {
  tau_lo_Nm = model.tau_min_Nm;
  tau_hi_Nm = model.tau_max_Nm;
  const GeneratorConfig& cfg = model.config;
  if (!cfg.ankle_cop_window) return;
  for (std::size_t f = 0; f < 2; ++f) {
    if (!foot_wrench_sole[f].allFinite()) continue;  // no measurement: the effort window
    const SoleRectangle& r = cfg.sole_support[f];
    const Vector3 force = foot_wrench_sole[f].head<3>();
    const Vector3 moment = foot_wrench_sole[f].tail<3>();
    const double fz = std::max(force.z(), cfg.cop_min_normal_force_N);
    const double m = cfg.cop_margin_m;
    // M_x = y_cop f_z, M_y = -x_cop f_z over the shrunk rectangle.
    const double mx_lo = (r.y_min_m + m) * fz, mx_hi = (r.y_max_m - m) * fz;
    const double my_lo = -(r.x_max_m - m) * fz, my_hi = -(r.x_min_m + m) * fz;
    const rbd::Transform& sole = kinematics.oMf[static_cast<std::size_t>(model.sole_frame[f])];
    for (const int j : model.ankle_joint[f]) {
      if (j < 0) continue;
      const std::size_t body = static_cast<std::size_t>(j + 1);
      const rbd::Transform& joint = kinematics.oMi[body];
      const Vector3 a = sole.R.transpose() * (joint.R * model.robot.joint_axis[body]);
      const Vector3 p = sole.R.transpose() * (joint.p - sole.p);
      // tau = -a . (M - p x f): the yaw moment and the force's lever as measured, M_x and M_y
      // over the rectangle.
      const double fixed = -a.z() * moment.z() + a.dot(p.cross(force));
      double lo = fixed, hi = fixed;
      scaled_range(-a.x(), mx_lo, mx_hi, &lo, &hi);
      scaled_range(-a.y(), my_lo, my_hi, &lo, &hi);
      const auto jj = static_cast<Eigen::Index>(j);
      const double damping_Nm = model.servo_damping[jj] * phi_dot[jj];
      lo += damping_Nm;
      hi += damping_Nm;
      lo = std::max(lo, model.tau_min_Nm[jj]);
      hi = std::min(hi, model.tau_max_Nm[jj]);
      if (lo > hi)
        lo = hi = std::clamp(0.5 * (lo + hi), model.tau_min_Nm[jj], model.tau_max_Nm[jj]);
      tau_lo_Nm[jj] = lo;
      tau_hi_Nm[jj] = hi;
    }
  }
}

}  // namespace moth::control::humanoid
