// The QP of §4.2.2 in the solver's form, minimise 1/2 x^T H x + g^T x (F/2 of eq. 4.6), with
// x = phi_ddot (plus the cone coefficients rho for the friction-cone variant):
//   torque term   w1 |N (H* phi_ddot + c* + g*)|^2          (not in the QP w/o JT: eps |x|^2)
//   hand term     w2 |B_O (J_FtH phi_ddot + J_FtH_dot phi_dot - p_ddot_d)|^2, both hands
//   equalities    B_c (J_FtH phi_ddot + J_FtH_dot phi_dot) = B_c p_ddot_d      (eq. 4.8)
//                 other sole: J phi_ddot + J_dot phi_dot = -k_v J phi_dot (held on the floor)
//                 [cone] f_foot(phi_ddot) = sum_i rho_i beta_i                  (eq. 4.9)
//   rows          hand x, z acceleration bounds; [not cone] friction, eq. 4.10-4.11
//   bounds        phi_ddot within eq. 4.16 (on config.limit_state); [cone] rho >= 0
// H is factorised by StructuredHessianFactor from (H*, sqrt(w1) N, C) without forming it; H is
// formed as well, because the solver reads it for the objective and the KKT check.
#include <cmath>

#include "control/humanoid/friction.h"
#include "control/humanoid/generator_detail.h"
#include "control/humanoid/joint_limits.h"

namespace moth::control::humanoid::detail {
namespace {

inline std::size_t u(int i) { return static_cast<std::size_t>(i); }
constexpr int kBc[4] = {1, 3, 4, 5};  // B_c: y and the orientation rows
constexpr int kBo[2] = {0, 2};        // B_O: x and z

}  // namespace

void joint_bounds(const GeneratorModel& model, const GeneratorData& data, ConstVecRef phi,
                  VecRef lb, VecRef ub) {
  if (model.config.limit_state == LimitState::kReference) {
    reference_acceleration_bounds(model, phi, data.phi_ref, data.phi_dot_ref, data.tau_lo_Nm,
                                  data.tau_hi_Nm, lb, ub);
  } else {
    reference_acceleration_bounds(model, phi, phi, data.qd, data.tau_lo_Nm, data.tau_hi_Nm, lb, ub);
  }
}

void assemble_qp(const GeneratorModel& model, GeneratorData& data, const GeneratorIn& in) {
  const GeneratorConfig& cfg = model.config;
  const int n = model.n;
  const bool torque = cfg.kind != GeneratorKind::kQpNoJointTorque;
  const bool cone = cfg.kind == GeneratorKind::kQpFrictionCone;
  const double sw2 = std::sqrt(cfg.hand_weight);

  // Task rows C and their constant part e, residual C phi_ddot + e: the hands' x and z
  // (4 rows), then the posture term (n rows, sqrt(w3) I written once by the constructor).
  for (int h = 0; h < 2; ++h) {
    for (int k = 0; k < 2; ++k) {
      const int r = 2 * h + k;
      data.C.row(r) = sw2 * data.J_hand[u(h)].row(kBo[k]);
      data.e[r] = sw2 * (data.Jdot_hand_qd[u(h)][kBo[k]] - data.p_ddot_d[u(h)][kBo[k]]);
    }
  }
  const double sw3 = std::sqrt(cfg.posture_weight);
  data.e.tail(n) = -sw3 * (cfg.posture_kp_per_s2 * (data.posture - in.q.tail(n)) -
                           cfg.posture_kv_per_s * data.qd);

  auto Hxx = data.H.topLeftCorner(n, n);
  auto J0xx = data.J0.topLeftCorner(n, n);
  auto gx = data.g.head(n);
  bool factored = false;
  if (torque) {
    const double sw1 = std::sqrt(cfg.torque_weight);
    data.d = sw1 * model.inv_tau_max;
    data.NH.noalias() = data.d.asDiagonal() * data.rbd.Hstar;
    data.Ntau = data.d.cwiseProduct(data.tau_bias);
    Hxx.noalias() = data.NH.transpose() * data.NH;
    gx.noalias() = data.NH.transpose() * data.Ntau;
    factored = cfg.structured_factor && data.factor.compute(data.rbd.Hstar, data.d, data.C, J0xx);
  } else {
    const double eps = cfg.no_torque_regularisation;
    Hxx.setIdentity();
    Hxx *= eps;
    gx.setZero();
    data.d.setConstant(std::sqrt(eps));
    factored = cfg.structured_factor && data.factor.compute(data.identity_n, data.d, data.C, J0xx);
  }
  Hxx.noalias() += data.C.transpose() * data.C;
  gx.noalias() += data.C.transpose() * data.e;
  // Not factored (off, or rank deficient to working precision): the solver factorises the formed
  // H itself (and reports what it finds). The cone's rho block is diagonal either way.
  data.factor_ok = factored;

  // Equalities.
  for (int h = 0; h < 2; ++h) {
    for (int k = 0; k < 4; ++k) {
      const int r = model.eq_hand + 4 * h + k;
      data.A_eq.row(r).head(n) = data.J_hand[u(h)].row(kBc[k]);
      data.b_eq[r] = data.p_ddot_d[u(h)][kBc[k]] - data.Jdot_hand_qd[u(h)][kBc[k]];
    }
  }
  if (cfg.hold_other_foot) {
    data.A_eq.block(model.eq_foot, 0, 6, n) = data.J_foot;
    data.b_eq.segment<6>(model.eq_foot).noalias() =
        -cfg.foot_hold_kv_per_s * (data.J_foot * data.qd);
    data.b_eq.segment<6>(model.eq_foot) -= data.Jdot_foot_qd;
  }
  if (cone) {
    // A_f phi_ddot - B rho_f = -b_f; the -B blocks were written once by the constructor.
    for (int f = 0; f < 2; ++f) {
      data.A_eq.block(model.eq_cone + 3 * f, 0, 3, n) = data.A_foot[u(f)];
      data.b_eq.segment<3>(model.eq_cone + 3 * f) = -data.b_foot[u(f)];
    }
  }

  // Rows: hand x and z acceleration bounds.
  const double lo[2] = {cfg.hand_acc_x_min_m_s2, cfg.hand_acc_z_min_m_s2};
  const double hi[2] = {cfg.hand_acc_x_max_m_s2, cfg.hand_acc_z_max_m_s2};
  for (int h = 0; h < 2; ++h) {
    for (int k = 0; k < 2; ++k) {
      const int r = model.in_hand + 2 * h + k;
      const double bias = data.Jdot_hand_qd[u(h)][kBo[k]];
      data.A.row(r).head(n) = data.J_hand[u(h)].row(kBo[k]);
      data.lb_A[r] = lo[k] - bias;
      data.ub_A[r] = hi[k] - bias;
    }
  }
  if (!cone) {
    for (int f = 0; f < 2; ++f) {
      const Eigen::Vector2d t = friction_direction(data.previous_foot_force[u(f)]);
      const int rows = model.friction_rows_per_foot;
      const int first = model.in_friction + rows * f;
      friction_rows(cfg.friction_mu, cfg.friction_side_fraction, t, data.A_foot[u(f)],
                    data.b_foot[u(f)], data.A.block(first, 0, rows, n),
                    data.lb_A.segment(first, rows));
    }
  }

  // Bounds: eq. 4.16 (the cone coefficients' [0, inf) were written once).
  joint_bounds(model, data, data.phi_window, data.lb.head(n), data.ub.head(n));
}

}  // namespace moth::control::humanoid::detail
