#pragma once
// Allocation-free dense factor kernels shared by the solver and the structured-Hessian helper.
#include <Eigen/Core>

namespace moth::control::qp {

// In-place Cholesky of the lower triangle of `L` (the strict upper triangle is ignored and left
// as is). Returns false if a pivot is not positive (or not finite). *min_pivot_sq receives the
// smallest L_ii² (a lower bound on curvature used for the singularity test).
[[nodiscard]] bool cholesky_lower_in_place(Eigen::Ref<Eigen::MatrixXd> L, double* min_pivot_sq);

// X = L⁻ᵀ for lower-triangular L (X is upper triangular; its strict lower part is zeroed).
// n³/6 multiply-adds. `work` needs L.rows() entries.
void inverse_transpose_of_lower(const Eigen::Ref<const Eigen::MatrixXd>& L,
                                Eigen::Ref<Eigen::MatrixXd> X, Eigen::Ref<Eigen::VectorXd> work);

// X = U⁻¹ for upper-triangular U (X upper triangular; strict lower part zeroed).
void inverse_of_upper(const Eigen::Ref<const Eigen::MatrixXd>& U, Eigen::Ref<Eigen::MatrixXd> X);

}  // namespace moth::control::qp
