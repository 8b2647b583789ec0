// The relaxed QP, solved only when the exact one fails (README.md, "Feasibility"). Measured on
// push-1robot: every infeasibility certificate of the exact QP combined the 8 rows of eq. 4.8
// and the 6 rows holding the other sole with the joint-acceleration bounds of eq. 4.16. Eq. 4.8,
// B_c p_ddot_hand = B_c p_ddot_d, is the one that asks for an acceleration (the other sole's rows
// only damp a relative velocity), so it is the one relaxed: a slack per row, penalised
// w |s|^2 and eliminated (s is the row's residual), i.e. the rows move into the objective as
// w |B_c (J_FtH phi_ddot + J_FtH_dot phi_dot) - B_c p_ddot_d|^2. The other sole, the cone's rows,
// the hands' x/z rows, the friction rows and eq. 4.16 stay hard: softening those too (tried)
// made every QP feasible but let the feet slide (push-1robot: 0.5-0.8 m, Cond -2000 N), and the
// braking fallback (generator.cc) is the safer answer to a state none of them admits.
// w = relaxed_slack_weight (1e6) against w2 = 1e3 on the hands' x/z objective.
#include <cmath>

#include "control/humanoid/generator_detail.h"

namespace moth::control::humanoid::detail {

qp::QpStatus solve_relaxed_qp(const GeneratorModel& model, GeneratorData& data) {
  const GeneratorConfig& cfg = model.config;
  const int n = model.n;
  const int task_rows = 4 + n;
  const double sw = std::sqrt(cfg.relaxed_slack_weight);
  data.C_relaxed.topRows(task_rows) = data.C;
  data.e_relaxed.head(task_rows) = data.e;
  data.C_relaxed.bottomRows(8) = sw * data.A_eq.block(model.eq_hand, 0, 8, n);
  data.e_relaxed.tail(8) = -sw * data.b_eq.segment(model.eq_hand, 8);

  // H and g of the exact QP plus the slack rows' terms; the cone's rho block is unchanged.
  data.H_relaxed = data.H;
  data.g_relaxed = data.g;
  const auto slack = data.C_relaxed.bottomRows(8);
  data.H_relaxed.topLeftCorner(n, n).noalias() += slack.transpose() * slack;
  data.g_relaxed.head(n).noalias() += slack.transpose() * data.e_relaxed.tail(8);
  data.A_eq_relaxed = data.A_eq.bottomRows(model.m_eq - 8);
  data.b_eq_relaxed = data.b_eq.tail(model.m_eq - 8);

  // The slack rows act on phi_ddot only: task rows of the structured factor.
  data.factor_relaxed_ok = false;
  if (data.factor_ok) {
    const bool torque = cfg.kind != GeneratorKind::kQpNoJointTorque;
    data.J0_relaxed = data.J0;
    data.factor_relaxed_ok =
        data.factor.compute(torque ? data.rbd.Hstar : data.identity_n, data.d, data.C_relaxed,
                            data.J0_relaxed.topLeftCorner(n, n));
  }
  const qp::QpProblemView view =
      data.factor_relaxed_ok
          ? qp::QpProblemView(data.H_relaxed, data.g_relaxed, data.A_eq_relaxed, data.b_eq_relaxed,
                              data.A, data.lb_A, data.ub_A, data.lb, data.ub,
                              qp::HessianForm::kInverseFactor, data.J0_relaxed)
          : qp::QpProblemView(data.H_relaxed, data.g_relaxed, data.A_eq_relaxed, data.b_eq_relaxed,
                              data.A, data.lb_A, data.ub_A, data.lb, data.ub);
  qp::QpSettings settings = data.settings;
  settings.warm_start = data.warm_relaxed ? qp::WarmStart::kFromWorkingSet : qp::WarmStart::kCold;
  const qp::QpStatus status = data.solver_relaxed.solve(view, settings, data.result_relaxed);
  data.warm_relaxed = cfg.warm_start && status == qp::QpStatus::kOptimal;
  return status;
}

}  // namespace moth::control::humanoid::detail
