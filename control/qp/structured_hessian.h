#pragma once
// Inverse factor of the humanoid QP's Hessian without forming it (README.md, "Structured
// Hessians"). The thesis objective (eq. 4.3/4.6) is w1·|N τ|² + w2·|B_O J φ̈ − …|² with
// τ = H*φ̈ + …, i.e.
//   H = (D M)ᵀ(D M) + CᵀC,   M = H* (SPD mass matrix), D = √w1·N (diagonal), C = √w2·B_O·J (k×n).
// QpSolver only needs some J0 with J0 J0ᵀ = H⁻¹ (HessianForm::kInverseFactor). H = SᵀS with
// the stacked S = [D M; C] ((n+k)×n), so a Householder QR S = Q R gives H = RᵀR and J0 = R⁻¹:
// the least-squares route instead of the normal equations. It never forms SᵀS, whose condition
// number is the square of cond(S): the factor keeps the digits that forming H would lose.
// Cost: 2/3·n³ (QR) + 1/6·n³ (triangular inverse) multiply-adds, the same as forming H
// (1/2·n³) plus Cholesky and inverse (1/3·n³) — the structure buys accuracy, not time, while
// H* is dense (README.md, "Structured Hessians").
#include <Eigen/Core>

namespace moth::control::qp {

class StructuredHessianFactor {
 public:
  // Not RT: sizes the scratch for n variables and up to k task rows.
  void reserve(Eigen::Index n, Eigen::Index k);

  // RT: J0 (n×n, upper triangular) with J0 J0ᵀ = ((D M)ᵀ(D M) + CᵀC)⁻¹, D = diag(d). C may
  // have 0 rows. M is read whole (not only a triangle). Returns false if the stacked factor is
  // rank deficient to working precision (J0 is then unspecified).
  [[nodiscard]] bool compute(const Eigen::Ref<const Eigen::MatrixXd>& M,
                             const Eigen::Ref<const Eigen::VectorXd>& d,
                             const Eigen::Ref<const Eigen::MatrixXd>& C,
                             Eigen::Ref<Eigen::MatrixXd> J0);

 private:
  Eigen::MatrixXd S_;  // (n + k_max)×n: the stacked factor, overwritten by R
  Eigen::RowVectorXd work_;
};

}  // namespace moth::control::qp
