#include "control/humanoid/generator.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "control/humanoid/friction.h"
#include "control/humanoid/generator_detail.h"
#include "control/humanoid/joint_limits.h"
#include "control/humanoid/sole_support.h"

namespace moth::control::humanoid {
namespace {

inline std::size_t u(int i) { return static_cast<std::size_t>(i); }

bool is_qp(const GeneratorModel& m) { return m.config.kind != GeneratorKind::kPd; }

bool record_this_cycle(const DumpSchedule& s, std::int64_t cycle) {
  if (s.capacity <= 0) return false;
  if (cycle < s.first_cycles) return true;
  return s.every_k > 0 && (cycle - s.first_cycles) % s.every_k == 0;
}

qp::QpProblemView problem_view(const GeneratorData& d) {
  if (d.factor_ok) {
    return qp::QpProblemView(d.H, d.g, d.A_eq, d.b_eq, d.A, d.lb_A, d.ub_A, d.lb, d.ub,
                             qp::HessianForm::kInverseFactor, d.J0);
  }
  return qp::QpProblemView(d.H, d.g, d.A_eq, d.b_eq, d.A, d.lb_A, d.ub_A, d.lb, d.ub);
}

}  // namespace

GeneratorIn::GeneratorIn(const GeneratorModel& model)
    : q(Eigen::VectorXd::Zero(model.robot.nq)), v(Eigen::VectorXd::Zero(model.robot.nv)) {
  q[6] = 1.0;
}

GeneratorOut::GeneratorOut(const GeneratorModel& model)
    : phi_ddot(Eigen::VectorXd::Zero(model.n)),
      phi_ref(Eigen::VectorXd::Zero(model.n)),
      phi_dot_ref(Eigen::VectorXd::Zero(model.n)),
      tau_n(Eigen::VectorXd::Zero(model.n)) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (std::size_t f = 0; f < 2; ++f) {
    cop_sole_m[f].setConstant(nan);
    cop_edge_margin_m[f] = nan;
  }
}

GeneratorData::GeneratorData(const GeneratorModel& model)
    : rbd(model.robot),
      rbd_ref(model.robot),
      q_ref(Eigen::VectorXd::Zero(model.robot.nq)),
      J_foot(6, model.n),
      J_scratch(6, model.n),
      tau_bias(model.n),
      qd(model.n),
      phi_ref(Eigen::VectorXd::Zero(model.n)),
      phi_dot_ref(Eigen::VectorXd::Zero(model.n)),
      qd_filtered(Eigen::VectorXd::Zero(model.n)),
      phi_window(Eigen::VectorXd::Zero(model.n)),
      tau_lo_Nm(model.tau_min_Nm),
      tau_hi_Nm(model.tau_max_Nm),
      posture(Eigen::VectorXd::Zero(model.n)) {
  const int n = model.n;
  for (int h = 0; h < 2; ++h) {
    J_hand[u(h)].resize(6, n);
    A_foot[u(h)].resize(3, n);
  }
  if (is_qp(model)) {
    const int nx = model.nx;
    H = Eigen::MatrixXd::Zero(nx, nx);
    J0 = Eigen::MatrixXd::Zero(nx, nx);
    g = Eigen::VectorXd::Zero(nx);
    A_eq = Eigen::MatrixXd::Zero(model.m_eq, nx);
    b_eq = Eigen::VectorXd::Zero(model.m_eq);
    A = Eigen::MatrixXd::Zero(model.m_in, nx);
    lb_A = Eigen::VectorXd::Constant(model.m_in, -qp::kInf);
    ub_A = Eigen::VectorXd::Constant(model.m_in, qp::kInf);
    lb = Eigen::VectorXd::Constant(nx, -qp::kInf);
    ub = Eigen::VectorXd::Constant(nx, qp::kInf);
    NH = Eigen::MatrixXd::Zero(n, n);
    C = Eigen::MatrixXd::Zero(4 + n, n);  // hand rows, then the posture rows
    e = Eigen::VectorXd::Zero(4 + n);
    d = Eigen::VectorXd::Zero(n);
    Ntau = Eigen::VectorXd::Zero(n);
    identity_n = Eigen::MatrixXd::Identity(n, n);
    factor.reserve(n, 4 + n + 8);  // the relaxed QP stacks the 8 rows of eq. 4.8 too
    C.bottomRows(n).diagonal().setConstant(std::sqrt(model.config.posture_weight));
    solver.reserve(nx, model.m_eq, model.m_in);
    result.reserve(nx, model.m_eq, model.m_in);
    C_relaxed = Eigen::MatrixXd::Zero(4 + n + 8, n);
    e_relaxed = Eigen::VectorXd::Zero(4 + n + 8);
    H_relaxed = Eigen::MatrixXd::Zero(nx, nx);
    J0_relaxed = Eigen::MatrixXd::Zero(nx, nx);
    g_relaxed = Eigen::VectorXd::Zero(nx);
    A_eq_relaxed = Eigen::MatrixXd::Zero(model.m_eq - 8, nx);
    b_eq_relaxed = Eigen::VectorXd::Zero(model.m_eq - 8);
    solver_relaxed.reserve(nx, model.m_eq - 8, model.m_in);
    result_relaxed.reserve(nx, model.m_eq - 8, model.m_in);
    settings.regularisation = 0.0;
    // What never changes between cycles is written here once: the cone's coefficient blocks
    // (-B in the equalities, eps I in H, eps^-1/2 I in J0, rho >= 0).
    if (model.config.kind == GeneratorKind::kQpFrictionCone) {
      const int edges = model.config.cone_edges;
      const double eps = model.config.cone_regularisation;
      for (int f = 0; f < 2; ++f) {
        A_eq.block(model.eq_cone + 3 * f, n + edges * f, 3, edges) = -model.cone_basis;
      }
      H.bottomRightCorner(2 * edges, 2 * edges).diagonal().setConstant(eps);
      J0.bottomRightCorner(2 * edges, 2 * edges).diagonal().setConstant(1.0 / std::sqrt(eps));
      lb.tail(2 * edges).setZero();
    }
    reserve_qp_recording(model, *this);
  } else {
    const int rows = model.config.hold_other_foot ? 18 : 12;
    J_task = Eigen::MatrixXd::Zero(rows, n);
    JJt = Eigen::MatrixXd::Zero(rows, rows);
    r_task = Eigen::VectorXd::Zero(rows);
    y_task = Eigen::VectorXd::Zero(rows);
    // Sized here by a factorisation of the right size, so that step()'s compute() reuses its
    // storage; not by assigning LDLT(rows), whose moved-from factor state is uninitialised.
    JJt_ldlt.compute(Eigen::MatrixXd::Identity(rows, rows));
  }
  bound_lo = Eigen::VectorXd::Zero(n);
  bound_hi = Eigen::VectorXd::Zero(n);
}

void reset(GeneratorData& data) {
  data.started = false;
  data.warm = false;
  data.warm_relaxed = false;
  data.cycle = 0;
}

void step(const GeneratorModel& model, GeneratorData& data, const GeneratorIn& in,
          GeneratorOut& out) {
  const int n = model.n;
  const GeneratorConfig& cfg = model.config;
  const auto phi = in.q.tail(n);
  if (!data.started) {
    data.phi_ref = phi;
    data.phi_dot_ref = in.v.tail(n);
    data.qd_filtered = in.v.tail(n);
    data.posture = phi;
    for (auto& f : data.previous_foot_force) f = Vector3::UnitZ();
    data.started = true;
  }
  out.fallback = false;
  out.relaxed = false;
  out.hand_equality_residual = 0.0;
  out.iterations = 0;
  out.active_constraints = 0;
  out.status = qp::QpStatus::kOptimal;

  const bool terms_ok = detail::compute_terms(model, data, in, out);
  // The angle eq. 4.14's window is taken around: where the joint will be when this reference
  // acts (the measured one when it acts at the next step).
  data.phi_window = phi;
  if (terms_ok && cfg.command_latency_s > 0.0) data.phi_window += cfg.command_latency_s * data.qd;
  if (terms_ok) {
    // The servo damps the velocity it measures, not the filtered one the terms use.
    ankle_torque_window(model, data.rbd, in.foot_wrench_sole, in.v.tail(n), data.tau_lo_Nm,
                        data.tau_hi_Nm);
  } else {
    data.tau_lo_Nm = model.tau_min_Nm;
    data.tau_hi_Nm = model.tau_max_Nm;
  }
  if (!terms_ok) {
    out.status = qp::QpStatus::kInvalidInput;
  } else if (is_qp(model)) {
    detail::assemble_qp(model, data, in);
    data.settings.warm_start = data.warm ? qp::WarmStart::kFromWorkingSet : qp::WarmStart::kCold;
    const qp::QpProblemView view = problem_view(data);
    out.status = data.solver.solve(view, data.settings, data.result);
    out.iterations = data.result.iterations;
    out.active_constraints = data.result.active_count;
    data.warm = cfg.warm_start && out.status == qp::QpStatus::kOptimal;
    if (record_this_cycle(cfg.dump, data.cycle)) (void)data.recorder.record(view, data.result);
    if (out.status == qp::QpStatus::kOptimal) {
      out.phi_ddot = data.result.x.head(n);
    } else if (cfg.relaxed_slack_weight > 0.0 && out.status != qp::QpStatus::kInvalidInput) {
      out.status = detail::solve_relaxed_qp(model, data);
      out.iterations += data.result_relaxed.iterations;
      if (out.status == qp::QpStatus::kOptimal) {
        out.relaxed = true;
        ++data.relaxed_count;
        out.phi_ddot = data.result_relaxed.x.head(n);
      }
    }
  } else {
    detail::solve_pd(model, data, out);
  }
  if (out.status != qp::QpStatus::kOptimal) {
    // No QP solution: brake the reference, phi_ddot = -k phi_dot_ref within eq. 4.16 (k = 0:
    // the hold phi_ddot = 0, which keeps phi_dot_ref and lets the reference drift on).
    out.fallback = true;
    ++data.fallback_count;
    detail::joint_bounds(model, data, data.phi_window, data.bound_lo, data.bound_hi);
    out.phi_ddot = (-cfg.fallback_damping_per_s * data.phi_dot_ref)
                       .cwiseMax(data.bound_lo)
                       .cwiseMin(data.bound_hi);
  }
  out.failures = data.fallback_count;
  out.relaxed_count = data.relaxed_count;
  if (terms_ok && is_qp(model)) {
    for (int r = 0; r < 8; ++r) {
      const double residual =
          data.A_eq.row(model.eq_hand + r).head(n).dot(out.phi_ddot) - data.b_eq[model.eq_hand + r];
      out.hand_equality_residual = std::max(out.hand_equality_residual, std::abs(residual));
    }
  }

  integrate_reference(model, data.phi_window, out.phi_ddot, data.tau_lo_Nm, data.tau_hi_Nm,
                      data.phi_ref, data.phi_dot_ref);
  out.phi_ref = data.phi_ref;
  out.phi_dot_ref = data.phi_dot_ref;

  if (terms_ok) {
    out.tau_n.noalias() = data.rbd.Hstar * out.phi_ddot;
    out.tau_n += data.tau_bias;
    out.tau_n.array() *= model.inv_tau_max.array();
    for (int h = 0; h < 2; ++h) {
      out.hand_acc_W[u(h)].noalias() = data.J_hand[u(h)] * out.phi_ddot;
      out.hand_acc_W[u(h)] += data.Jdot_hand_qd[u(h)];
      out.hand_acc_desired_W[u(h)] = data.p_ddot_d[u(h)];
    }
    for (int f = 0; f < 2; ++f) {
      out.foot_force_estimate_N[u(f)].noalias() = data.A_foot[u(f)] * out.phi_ddot;
      out.foot_force_estimate_N[u(f)] += data.b_foot[u(f)];
      data.previous_foot_force[u(f)] = out.foot_force_estimate_N[u(f)];
      out.cond_estimated_N[u(f)] =
          non_slip_margin_N(cfg.friction_mu, out.foot_force_estimate_N[u(f)]);
    }
  } else {
    out.tau_n.setZero();
  }
  for (int f = 0; f < 2; ++f) {
    out.cond_measured_N[u(f)] =
        non_slip_margin_N(cfg.friction_mu, in.foot_wrench_sole[u(f)].head<3>());
    centre_of_pressure(cfg, f, in.foot_wrench_sole[u(f)], out.cop_sole_m[u(f)],
                       out.cop_edge_margin_m[u(f)]);
  }
  ++data.cycle;
}

void reserve_qp_recording(const GeneratorModel& model, GeneratorData& data) {
  if (!is_qp(model) || model.config.dump.capacity <= 0) return;
  data.recorder.reserve(model.nx, model.m_eq, model.m_in, true,
                        static_cast<std::size_t>(model.config.dump.capacity));
}

std::size_t write_recorded_qps(const GeneratorModel& model, const GeneratorData& data,
                               const std::string& path, const std::string& comment) {
  data.recorder.write(path, std::string(generator_kind_name(model.config.kind)) + " " +
                                model.robot.name + ": " + comment);
  return data.recorder.size();
}

}  // namespace moth::control::humanoid
