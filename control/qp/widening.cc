#include "control/qp/widening.h"

#include <algorithm>
#include <cmath>

#include "control/qp/solver.h"

namespace moth::control::qp {
namespace {

bool kept(const std::vector<bool>& mask, Eigen::Index i) {
  return mask.empty() || mask[static_cast<std::size_t>(i)];
}

}  // namespace

WideningReport bound_widening(const QpInstance& p, const ConstraintMask& mask,
                              const QpSettings& settings) {
  WideningReport report;
  const Eigen::Index n = p.n();
  if (p.lb.size() != n || p.ub.size() != n) return report;
  const auto mask_fits = [](const std::vector<bool>& m, Eigen::Index size) {
    return m.empty() || static_cast<Eigen::Index>(m.size()) == size;
  };
  if (!mask_fits(mask.eq_kept, p.m_eq()) || !mask_fits(mask.row_kept, p.m_in()) ||
      !mask_fits(mask.bound_kept, n) || p.lb.hasNaN() || p.ub.hasNaN() || p.A.cols() != n ||
      p.A_eq.cols() != n) {
    return report;
  }
  Eigen::Index m_eq = 0, m_in = 0;
  for (Eigen::Index i = 0; i < p.m_eq(); ++i) m_eq += kept(mask.eq_kept, i) ? 1 : 0;
  for (Eigen::Index r = 0; r < p.m_in(); ++r) m_in += kept(mask.row_kept, r) ? 1 : 0;
  for (Eigen::Index j = 0; j < n; ++j) {
    if (!kept(mask.bound_kept, j)) continue;
    m_in += (std::isfinite(p.lb[j]) ? 1 : 0) + (std::isfinite(p.ub[j]) ? 1 : 0);
  }

  // Variables z = (x, t).
  const Eigen::Index nz = n + 1;
  constexpr double kEps = 1e-9;
  Eigen::MatrixXd H = Eigen::MatrixXd::Zero(nz, nz);
  H.diagonal().head(n).setConstant(kEps);
  H(n, n) = 1.0;
  const Eigen::VectorXd g = Eigen::VectorXd::Zero(nz);
  Eigen::MatrixXd A_eq = Eigen::MatrixXd::Zero(m_eq, nz);
  Eigen::VectorXd b_eq(m_eq);
  for (Eigen::Index i = 0, k = 0; i < p.m_eq(); ++i) {
    if (!kept(mask.eq_kept, i)) continue;
    A_eq.row(k).head(n) = p.A_eq.row(i);
    b_eq[k++] = p.b_eq[i];
  }
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(m_in, nz);
  Eigen::VectorXd lb_A = Eigen::VectorXd::Constant(m_in, -kInf);
  Eigen::VectorXd ub_A = Eigen::VectorXd::Constant(m_in, kInf);
  Eigen::Index k = 0;
  for (Eigen::Index r = 0; r < p.m_in(); ++r) {
    if (!kept(mask.row_kept, r)) continue;
    A.row(k).head(n) = p.A.row(r);
    lb_A[k] = p.lb_A[r];
    ub_A[k++] = p.ub_A[r];
  }
  for (Eigen::Index j = 0; j < n; ++j) {
    if (!kept(mask.bound_kept, j)) continue;
    if (std::isfinite(p.lb[j])) {  // x_j + t >= lb_j
      A(k, j) = 1.0;
      A(k, n) = 1.0;
      lb_A[k++] = p.lb[j];
    }
    if (std::isfinite(p.ub[j])) {  // x_j - t <= ub_j
      A(k, j) = 1.0;
      A(k, n) = -1.0;
      ub_A[k++] = p.ub[j];
    }
  }
  Eigen::VectorXd lb = Eigen::VectorXd::Constant(nz, -kInf);
  const Eigen::VectorXd ub = Eigen::VectorXd::Constant(nz, kInf);
  lb[n] = 0.0;

  QpSolver solver;
  solver.reserve(nz, m_eq, m_in);
  QpResult result;
  result.reserve(nz, m_eq, m_in);
  QpSettings s = settings;
  s.warm_start = WarmStart::kCold;
  s.hessian_unchanged = false;
  s.constraints_unchanged = false;
  // Feasible as it is (t = 0 admits a point): exactly 0, not the eps term's over-estimate.
  Eigen::VectorXd lb_t0 = lb, ub_t0 = ub;
  ub_t0[n] = 0.0;
  if (solver.solve(QpProblemView(H, g, A_eq, b_eq, A, lb_A, ub_A, lb_t0, ub_t0), s, result) ==
      QpStatus::kOptimal) {
    report.status = QpStatus::kOptimal;
    return report;
  }
  report.status = solver.solve(QpProblemView(H, g, A_eq, b_eq, A, lb_A, ub_A, lb, ub), s, result);
  if (report.status == QpStatus::kOptimal) {
    if (std::isfinite(result.x[n])) {
      report.widening = std::max(0.0, result.x[n]);
    } else {
      report.status = QpStatus::kNumericallySingular;
    }
  }
  return report;
}

}  // namespace moth::control::qp
