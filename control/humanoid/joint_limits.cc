#include "control/humanoid/joint_limits.h"

#include <algorithm>
#include <utility>

namespace moth::control::humanoid {
namespace {

// eq. 4.15: the torque window around the measured phi intersected with the structural range.
// tau_lo <= tau_hi is the torque window (the effort limits, or narrower: sole_support.h). When
// the two do not meet: with phi outside the range, the reference that pulls back with the full
// torque; inside it (a window that does not hold 0, near a limit), the limit the window points
// at (the structure wins over the narrowed torque).
void position_window(const GeneratorModel& m, int j, double phi, double tau_lo, double tau_hi,
                     double* lo, double* hi) {
  *lo = std::max(phi + tau_lo / m.servo_gain[j], m.position_min[j]);
  *hi = std::min(phi + tau_hi / m.servo_gain[j], m.position_max[j]);
  if (*lo > *hi) {
    double back = 0.0;
    if (phi > m.position_max[j] || phi < m.position_min[j]) {
      const double reach = m.tau_max_Nm[j] / m.servo_gain[j];
      back = phi > m.position_max[j] ? phi - reach : phi + reach;
    } else {
      back = phi + tau_lo / m.servo_gain[j] > m.position_max[j] ? m.position_max[j]
                                                                : m.position_min[j];
    }
    *lo = back;
    *hi = back;
  }
}

}  // namespace

void joint_acceleration_bounds(const GeneratorModel& model, ConstVecRef phi, ConstVecRef phi_dot,
                               VecRef lb, VecRef ub) {
  // Eq. 4.16 on the measured state is the reference form with the reference at the measurement.
  reference_acceleration_bounds(model, phi, phi, phi_dot, lb, ub);
}

void reference_acceleration_bounds(const GeneratorModel& model, ConstVecRef phi,
                                   ConstVecRef phi_ref, ConstVecRef phi_dot_ref, VecRef lb,
                                   VecRef ub) {
  reference_acceleration_bounds(model, phi, phi_ref, phi_dot_ref, model.tau_min_Nm,
                                model.tau_max_Nm, lb, ub);
}

void reference_acceleration_bounds(const GeneratorModel& model, ConstVecRef phi,
                                   ConstVecRef phi_ref, ConstVecRef phi_dot_ref,
                                   ConstVecRef tau_lo_Nm, ConstVecRef tau_hi_Nm, VecRef lb,
                                   VecRef ub) {
  const double mu_p = model.config.limit_position_gain_per_s2;
  const double mu_v = model.config.limit_velocity_gain_per_s;
  for (int j = 0; j < model.n; ++j) {
    double lo = 0.0, hi = 0.0;
    position_window(model, j, phi[j], tau_lo_Nm[j], tau_hi_Nm[j], &lo, &hi);
    const double v_max = model.velocity_max[j];
    double l = std::max(mu_p * (lo - phi_ref[j]), mu_v * (-v_max - phi_dot_ref[j]));
    double u = std::min(mu_p * (hi - phi_ref[j]), mu_v * (v_max - phi_dot_ref[j]));
    if (l > u) std::swap(l, u);
    lb[j] = l;
    ub[j] = u;
  }
}

void integrate_reference(const GeneratorModel& model, ConstVecRef phi, ConstVecRef phi_ddot,
                         VecRef phi_ref, VecRef phi_dot_ref) {
  integrate_reference(model, phi, phi_ddot, model.tau_min_Nm, model.tau_max_Nm, phi_ref,
                      phi_dot_ref);
}

void integrate_reference(const GeneratorModel& model, ConstVecRef phi, ConstVecRef phi_ddot,
                         ConstVecRef tau_lo_Nm, ConstVecRef tau_hi_Nm, VecRef phi_ref,
                         VecRef phi_dot_ref) {
  const double dt = model.config.dt_s;
  for (int j = 0; j < model.n; ++j) {
    const double previous = phi_ref[j];
    phi_dot_ref[j] += phi_ddot[j] * dt;
    const double next = previous + phi_dot_ref[j] * dt;
    double lo = 0.0, hi = 0.0;
    position_window(model, j, phi[j], tau_lo_Nm[j], tau_hi_Nm[j], &lo, &hi);
    const double clamped = std::clamp(next, lo, hi);
    if (clamped != next) phi_dot_ref[j] = (clamped - previous) / dt;
    phi_ref[j] = clamped;
  }
}

}  // namespace moth::control::humanoid
