#pragma once
// KKT residuals of a candidate primal-dual pair, in the problem's own (unnormalised) units.
// Used by the solver for its result and its final accuracy check; allocation-free.
#include <Eigen/Core>

#include "control/qp/problem.h"

namespace moth::control::qp {

struct KktResiduals {
  double stationarity{};  // ‖Hx + g − A_eqᵀλ_eq − Aᵀλ_A − λ_x‖∞
  double stationarity_scale{};  // max(1, ‖Hx‖∞, ‖g‖∞, ‖A_eqᵀλ_eq‖∞, ‖Aᵀλ_A‖∞, ‖λ_x‖∞)
  double primal{};           // largest violation of any constraint
  double primal_relative{};  // largest violation / (1 + |bound|), rows normalised to |a| = 1
  double dual{};             // largest multiplier of the wrong sign (or on an infinite side)
  double complementarity{};  // largest |λ_i|·(distance to the side its sign selects)
  double objective{};        // ½xᵀHx + gᵀx
};

// `work_n` needs n entries, `work_m` max(m_eq, m_in) entries.
KktResiduals kkt_residuals(const QpProblemView& p, const Eigen::Ref<const Eigen::VectorXd>& x,
                           const Eigen::Ref<const Eigen::VectorXd>& lambda_eq,
                           const Eigen::Ref<const Eigen::VectorXd>& lambda_A,
                           const Eigen::Ref<const Eigen::VectorXd>& lambda_x,
                           Eigen::Ref<Eigen::VectorXd> work_n, Eigen::Ref<Eigen::VectorXd> work_n2,
                           Eigen::Ref<Eigen::VectorXd> work_m);

}  // namespace moth::control::qp
