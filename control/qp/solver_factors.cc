// QpSolver, part 1: the factors. Factorisation of H, row scaling, normalised rows, and the
// O(n²) updates of J and R when a row enters (Householder) or leaves (Givens) the active set.
#include <Eigen/Jacobi>
#include <algorithm>
#include <cmath>
#include <limits>

#include "control/qp/dense_factor.h"
#include "control/qp/solver.h"

namespace moth::control::qp {

// ---------------------------------------------------------------------------------------------
// Factorisation of H and row scaling.

QpStatus QpSolver::factorise(const QpProblemView& p, const QpSettings& s, double* regularisation) {
  const Eigen::Index n = n_;
  auto J0 = J0_.topLeftCorner(n, n);
  *regularisation = 0.0;
  switch (p.hessian_form) {
    case HessianForm::kInverseFactor:
      if (p.H_factor.rows() != n || p.H_factor.cols() != n || !p.H_factor.allFinite()) {
        return QpStatus::kInvalidInput;
      }
      J0 = p.H_factor;
      return QpStatus::kOptimal;
    case HessianForm::kCholeskyUpper: {
      if (p.H_factor.rows() != n || p.H_factor.cols() != n) return QpStatus::kInvalidInput;
      const double max_diag = p.H_factor.diagonal().cwiseAbs().maxCoeff();
      const double min_diag = p.H_factor.diagonal().cwiseAbs().minCoeff();
      if (!std::isfinite(max_diag)) return QpStatus::kInvalidInput;
      if (!(min_diag * min_diag > static_cast<double>(n) * 1e-16 * max_diag * max_diag)) {
        return QpStatus::kNumericallySingular;
      }
      inverse_of_upper(p.H_factor, J0);
      return QpStatus::kOptimal;
    }
    case HessianForm::kDense:
      break;
  }
  auto L = L_.topLeftCorner(n, n);
  const double max_diag = p.H.diagonal().maxCoeff();
  if (!std::isfinite(max_diag)) return QpStatus::kInvalidInput;
  if (!(max_diag > 0.0)) return QpStatus::kNonConvex;
  // A pivot below n·ε·max H_ii carries no correct digits: singular, not "positive definite".
  const double singular_pivot = static_cast<double>(n) * 1e-16 * max_diag;
  double delta = 0.0;
  for (int attempt = 0; attempt < 2; ++attempt) {
    L.triangularView<Eigen::Lower>() = p.H;
    if (delta > 0.0) L.diagonal().array() += delta;
    double min_pivot_sq = 0.0;
    const bool ok = cholesky_lower_in_place(L, &min_pivot_sq);
    if (ok && min_pivot_sq > singular_pivot) {
      inverse_transpose_of_lower(L, J0, w_.head(n));
      *regularisation = delta;
      return QpStatus::kOptimal;
    }
    // Only curvature at round-off level may be regularised away: a clearly negative pivot
    // (below −δ) means a non-convex problem, whatever the settings.
    const double allowed = s.regularisation * max_diag;
    if (attempt == 0 && allowed > 0.0 && min_pivot_sq > -allowed) {
      delta = allowed;
      continue;
    }
    return ok ? QpStatus::kNumericallySingular
              : (std::isfinite(min_pivot_sq) ? QpStatus::kNonConvex : QpStatus::kInvalidInput);
  }
  return QpStatus::kNonConvex;
}

void QpSolver::compute_scales(const QpProblemView& p) {
  // Normalised rows make the violations comparable and the dependency test scale-free.
  for (Eigen::Index i = 0; i < m_eq_; ++i) {
    const double norm = p.A_eq.row(i).norm();
    scale_eq_[i] = norm > 0.0 ? 1.0 / norm : 1.0;
  }
  for (Eigen::Index i = 0; i < m_in_; ++i) {
    const double norm = p.A.row(i).norm();
    scale_A_[i] = norm > 0.0 ? 1.0 / norm : 1.0;
  }
}

// ---------------------------------------------------------------------------------------------
// Constraint rows in normalised "≥" form: n = sign·scale·a, b = sign·scale·bound.

double QpSolver::rhs(const QpProblemView& p, std::int32_t index, std::int8_t side) const {
  const auto i = static_cast<Eigen::Index>(index);
  if (i < m_eq_) return scale_eq_[i] * p.b_eq[i];
  if (i < m_eq_ + m_in_) {
    const Eigen::Index r = i - m_eq_;
    return side < 0 ? scale_A_[r] * p.lb_A[r] : -scale_A_[r] * p.ub_A[r];
  }
  const Eigen::Index j = i - m_eq_ - m_in_;
  return side < 0 ? p.lb[j] : -p.ub[j];
}

double QpSolver::normal_dot_x(const QpProblemView& p, std::int32_t index, std::int8_t side) const {
  const auto i = static_cast<Eigen::Index>(index);
  const double sign = side > 0 ? -1.0 : 1.0;
  if (i < m_eq_) return scale_eq_[i] * p.A_eq.row(i).dot(x_.head(n_));
  if (i < m_eq_ + m_in_) {
    const Eigen::Index r = i - m_eq_;
    return sign * scale_A_[r] * p.A.row(r).dot(x_.head(n_));
  }
  return sign * x_[i - m_eq_ - m_in_];
}

double QpSolver::project_normal(const QpProblemView& p, std::int32_t index, std::int8_t side) {
  const auto i = static_cast<Eigen::Index>(index);
  const Eigen::Index n = n_;
  auto J = J_.topLeftCorner(n, n);
  auto d = d_.head(n);
  const double sign = side > 0 ? -1.0 : 1.0;
  if (i < m_eq_ + m_in_) {
    auto a = c_.head(n);  // c_ doubles as the contiguous copy of the row
    if (i < m_eq_) {
      a = scale_eq_[i] * p.A_eq.row(i).transpose();
    } else {
      a = (sign * scale_A_[i - m_eq_]) * p.A.row(i - m_eq_).transpose();
    }
    d.noalias() = J.transpose() * a;
  } else {
    d = sign * J.row(i - m_eq_ - m_in_).transpose();  // Jᵀ(±e_j): O(n), the point of bounds
  }
  return rhs(p, index, side);
}

double QpSolver::null_space_step(const QpSettings& s, bool* dependent) {
  const Eigen::Index n = n_;
  const Eigen::Index free = n - q_;
  const double d_norm = d_.head(n).norm();
  const double d2_norm = free > 0 ? d_.segment(q_, free).norm() : 0.0;
  // sin(angle between n and span(N)) in the H⁻¹ metric; below tolerance the row is taken to be
  // a combination of the active ones (near-dependent rows never enter R).
  *dependent = !(d2_norm > s.dependency_tolerance * d_norm);
  if (!*dependent) {
    z_.head(n).noalias() = J_.block(0, q_, n, free) * d_.segment(q_, free);
  }
  return d2_norm;
}

void QpSolver::append_active(std::int32_t index, std::int8_t side, double lambda, double d2_norm) {
  // One Householder reflection P on J2 maps d2 to σe1, so Jᵀn becomes [d1; σ; 0]:
  //   J2 ← J2 − β (J2 v) vᵀ, v = d2 − σe1, and J2 v = z − σ J(:,q) costs O(n) given z.
  const Eigen::Index n = n_;
  const Eigen::Index q = q_;
  const Eigen::Index free = n - q;
  auto d2 = d_.segment(q, free);
  const double sigma = d2[0] > 0.0 ? -d2_norm : d2_norm;
  const double beta = 1.0 / (sigma * (sigma - d2[0]));
  d2[0] -= sigma;  // d2 is now v
  auto w = w_.head(n);
  w = beta * (z_.head(n) - sigma * J_.col(q).head(n));
  J_.block(0, q, n, free).noalias() -= w * d2.transpose();
  R_.col(q).head(q) = d_.head(q);
  R_(q, q) = sigma;
  active_[static_cast<std::size_t>(q)] = Active{index, side};
  lambda_[q] = lambda;
  ++q_;
  if (side != 0) state_[static_cast<std::size_t>(index - m_eq_)] = side;
}

void QpSolver::drop_active(int k) {
  // Deleting column k of R leaves it upper Hessenberg from k on; Givens rotations of rows
  // (j, j+1) restore it, and the same rotations on J's columns keep Jᵀ N = [R; 0].
  const Eigen::Index n = n_;
  const int q = q_;
  const Active gone = active_[static_cast<std::size_t>(k)];
  if (gone.side != 0) state_[static_cast<std::size_t>(gone.index - m_eq_)] = 0;
  for (int j = k; j < q - 1; ++j) {
    R_.col(j).head(j + 2) = R_.col(j + 1).head(j + 2);
    active_[static_cast<std::size_t>(j)] = active_[static_cast<std::size_t>(j + 1)];
    lambda_[j] = lambda_[j + 1];
  }
  for (int j = k; j < q - 1; ++j) {
    Eigen::JacobiRotation<double> G;
    double r_jj = 0.0;
    G.makeGivens(R_(j, j), R_(j + 1, j), &r_jj);
    R_(j, j) = r_jj;
    R_(j + 1, j) = 0.0;
    const Eigen::Index rest = q - 2 - j;  // columns j+1 .. q-2
    if (rest > 0) R_.block(j, j + 1, 2, rest).applyOnTheLeft(0, 1, G.adjoint());
    J_.topLeftCorner(n, n).applyOnTheRight(j, j + 1, G);
  }
  R_.col(q - 1).head(q).setZero();
  --q_;
}

// ---------------------------------------------------------------------------------------------

void QpSolver::solve_active_system(const QpProblemView& p) {
  // In y = J⁻¹x the problem is min ½|y|² + (Jᵀg)ᵀy s.t. [Rᵀ 0] y = b_A, so
  //   y1 = R⁻ᵀ b_A, y2 = −J2ᵀ g, x = J y, and R λ = y1 + J1ᵀ g.
  const Eigen::Index n = n_;
  const Eigen::Index q = q_;
  auto J = J_.topLeftCorner(n, n);
  auto c = c_.head(n);
  c.noalias() = J.transpose() * p.g;
  auto y = w_.head(n);
  for (Eigen::Index k = 0; k < q; ++k) {
    const Active& a = active_[static_cast<std::size_t>(k)];
    y[k] = rhs(p, a.index, a.side);
  }
  if (q > 0) {
    const auto Rq = R_.topLeftCorner(q, q).triangularView<Eigen::Upper>();
    Rq.transpose().solveInPlace(y.head(q));
    lambda_.head(q) = y.head(q) + c.head(q);
    Rq.solveInPlace(lambda_.head(q));
  }
  y.tail(n - q) = -c.tail(n - q);
  x_.head(n).noalias() = J * y;
}

}  // namespace moth::control::qp
