#include "control/qp/structured_hessian.h"

#include <cmath>
#include <limits>

#include "control/qp/dense_factor.h"

namespace moth::control::qp {

void StructuredHessianFactor::reserve(Eigen::Index n, Eigen::Index k) {
  S_.setZero(n + k, n);
  work_.setZero(n);
}

bool StructuredHessianFactor::compute(const Eigen::Ref<const Eigen::MatrixXd>& M,
                                      const Eigen::Ref<const Eigen::VectorXd>& d,
                                      const Eigen::Ref<const Eigen::MatrixXd>& C,
                                      Eigen::Ref<Eigen::MatrixXd> J0) {
  const Eigen::Index n = M.rows();
  const Eigen::Index k = C.rows();
  if (n != S_.cols() || n + k > S_.rows() || C.cols() != n) return false;
  const Eigen::Index rows = n + k;
  auto S = S_.topRows(rows);
  S.topRows(n).noalias() = d.asDiagonal() * M;
  S.bottomRows(k) = C;
  // Unblocked Householder QR (the sizes are small): column j's reflector P = I − β v vᵀ with
  // v = x − α e1, α = −sign(x0)|x|, applied to the columns on its right; R is left on top.
  double max_diag = 0.0, min_diag = std::numeric_limits<double>::infinity();
  for (Eigen::Index j = 0; j < n; ++j) {
    auto x = S.col(j).tail(rows - j);
    const double norm = x.norm();
    const double alpha = x[0] > 0.0 ? -norm : norm;
    if (norm > 0.0 && j + 1 < n) {
      x[0] -= alpha;  // x is now v
      const double vtv = x.squaredNorm();
      auto right = S.block(j, j + 1, rows - j, n - j - 1);
      auto w = work_.head(n - j - 1);
      w.noalias() = x.transpose() * right;
      right.noalias() -= (2.0 / vtv) * x * w;
    }
    S(j, j) = alpha;
    max_diag = std::max(max_diag, std::abs(alpha));
    min_diag = std::min(min_diag, std::abs(alpha));
  }
  if (!(min_diag > 1e-15 * max_diag)) return false;
  inverse_of_upper(S.topRows(n), J0);
  return true;
}

}  // namespace moth::control::qp
