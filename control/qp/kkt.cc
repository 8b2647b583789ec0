#include "control/qp/kkt.h"

#include <algorithm>
#include <cmath>

namespace moth::control::qp {

namespace {

// One two-sided constraint value v = aᵀx with multiplier λ (sign convention of problem.h).
void accumulate(double v, double lo, double hi, double lambda, double row_norm, KktResiduals* out) {
  const double k = row_norm > 0.0 ? 1.0 / row_norm : 1.0;
  if (v < lo) {
    out->primal = std::max(out->primal, lo - v);
    out->primal_relative = std::max(out->primal_relative, k * (lo - v) / (1.0 + k * std::abs(lo)));
  }
  if (v > hi) {
    out->primal = std::max(out->primal, v - hi);
    out->primal_relative = std::max(out->primal_relative, k * (v - hi) / (1.0 + k * std::abs(hi)));
  }
  if (lambda > 0.0) {
    out->dual = std::max(out->dual, std::isfinite(lo) ? 0.0 : lambda);
    if (std::isfinite(lo)) {
      out->complementarity = std::max(out->complementarity, lambda * std::abs(v - lo));
    }
  } else if (lambda < 0.0) {
    out->dual = std::max(out->dual, std::isfinite(hi) ? 0.0 : -lambda);
    if (std::isfinite(hi)) {
      out->complementarity = std::max(out->complementarity, -lambda * std::abs(hi - v));
    }
  }
}

}  // namespace

KktResiduals kkt_residuals(const QpProblemView& p, const Eigen::Ref<const Eigen::VectorXd>& x,
                           const Eigen::Ref<const Eigen::VectorXd>& lambda_eq,
                           const Eigen::Ref<const Eigen::VectorXd>& lambda_A,
                           const Eigen::Ref<const Eigen::VectorXd>& lambda_x,
                           Eigen::Ref<Eigen::VectorXd> work_n, Eigen::Ref<Eigen::VectorXd> work_n2,
                           Eigen::Ref<Eigen::VectorXd> work_m) {
  KktResiduals out;
  const Eigen::Index n = p.n();
  auto grad = work_n.head(n);
  auto term = work_n2.head(n);
  grad.noalias() = p.H.selfadjointView<Eigen::Lower>() * x;
  out.objective = 0.5 * x.dot(grad) + p.g.dot(x);
  double scale = std::max({1.0, grad.lpNorm<Eigen::Infinity>(), p.g.lpNorm<Eigen::Infinity>()});
  grad += p.g;
  if (p.m_eq() > 0) {
    term.noalias() = p.A_eq.transpose() * lambda_eq;
    scale = std::max(scale, term.lpNorm<Eigen::Infinity>());
    grad -= term;
    auto v = work_m.head(p.m_eq());
    v.noalias() = p.A_eq * x;
    for (Eigen::Index i = 0; i < p.m_eq(); ++i) {
      const double err = std::abs(v[i] - p.b_eq[i]);
      const double norm = p.A_eq.row(i).norm();
      const double k = norm > 0.0 ? 1.0 / norm : 1.0;
      out.primal = std::max(out.primal, err);
      out.primal_relative =
          std::max(out.primal_relative, k * err / (1.0 + k * std::abs(p.b_eq[i])));
    }
  }
  if (p.m_in() > 0) {
    term.noalias() = p.A.transpose() * lambda_A;
    scale = std::max(scale, term.lpNorm<Eigen::Infinity>());
    grad -= term;
    auto v = work_m.head(p.m_in());
    v.noalias() = p.A * x;
    for (Eigen::Index i = 0; i < p.m_in(); ++i) {
      accumulate(v[i], p.lb_A[i], p.ub_A[i], lambda_A[i], p.A.row(i).norm(), &out);
    }
  }
  if (p.has_bounds()) {
    scale = std::max(scale, lambda_x.lpNorm<Eigen::Infinity>());
    grad -= lambda_x;
    for (Eigen::Index j = 0; j < n; ++j) accumulate(x[j], p.lb[j], p.ub[j], lambda_x[j], 1.0, &out);
  }
  out.stationarity = grad.lpNorm<Eigen::Infinity>();
  out.stationarity_scale = scale;
  return out;
}

}  // namespace moth::control::qp
