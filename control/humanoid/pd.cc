// The conventional controller of eq. 4.17, phi_ddot_d = J_FtH^-1 (p_ddot_d - J_FtH_dot phi_dot),
// for both hands at once and, with hold_other_foot, the other sole held still relative to the
// support sole (so the stance stays closed, as the QP's equality does). The stacked task J is
// 12 or 18 x n, not square: the damped pseudo-inverse J^T (J J^T + lambda^2 I)^-1 gives the
// least-norm phi_ddot. No friction, no acceleration bounds: only the torque clamp of eq. 4.14
// on the reference (generator.cc), as in the thesis.
#include "control/humanoid/generator_detail.h"

namespace moth::control::humanoid::detail {

void solve_pd(const GeneratorModel& model, GeneratorData& data, GeneratorOut& out) {
  const GeneratorConfig& cfg = model.config;
  for (int h = 0; h < 2; ++h) {
    const auto hs = static_cast<std::size_t>(h);
    data.J_task.middleRows<6>(6 * h) = data.J_hand[hs];
    data.r_task.segment<6>(6 * h) = data.p_ddot_d[hs] - data.Jdot_hand_qd[hs];
  }
  if (cfg.hold_other_foot) {
    data.J_task.middleRows<6>(12) = data.J_foot;
    data.r_task.segment<6>(12).noalias() = -cfg.foot_hold_kv_per_s * (data.J_foot * data.qd);
    data.r_task.segment<6>(12) -= data.Jdot_foot_qd;
  }
  data.JJt.noalias() = data.J_task * data.J_task.transpose();
  data.JJt.diagonal().array() += cfg.pd_damping * cfg.pd_damping;
  data.JJt_ldlt.compute(data.JJt);
  data.y_task = data.r_task;
  data.JJt_ldlt.solveInPlace(data.y_task);
  out.phi_ddot.noalias() = data.J_task.transpose() * data.y_task;
}

}  // namespace moth::control::humanoid::detail
