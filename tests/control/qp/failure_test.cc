// Failure reports: each status is produced by the situation it names, the caller gets the
// previous solution, and the failure is counted. Also the caller-supplied factorisations.
#include <gtest/gtest.h>

#include <limits>

#include "control/qp/solver.h"
#include "control/qp/structured_hessian.h"
#include "problem_families.h"

namespace moth::control::qp {
namespace {

struct Fixture {
  explicit Fixture(int n, int m_eq, int m_in) {
    solver.reserve(n, m_eq, m_in);
    result.reserve(n, m_eq, m_in);
  }
  QpSolver solver;
  QpResult result;
};

TEST(QpFailure, IndefiniteHessianIsNonConvexAndThePreviousSolutionIsReturned) {
  test::Rng rng(1);
  Fixture f(10, 0, 5);
  test::FamilyProblem good = test::feasible_problem(rng, 10, 0, 5, true, 10.0);
  ASSERT_EQ(f.solver.solve(good.q.view(), QpSettings{}, f.result), QpStatus::kOptimal);
  const Eigen::VectorXd previous = f.result.x;
  QpInstance bad = good.q;
  bad.H(3, 3) = -1.0;  // a clearly negative pivot: regularisation must not hide it
  QpSettings s;
  s.regularisation = 1e-8;
  EXPECT_EQ(f.solver.solve(bad.view(), s, f.result), QpStatus::kNonConvex);
  EXPECT_EQ(f.result.status, QpStatus::kNonConvex);
  EXPECT_EQ(f.result.x, previous);
  EXPECT_EQ(f.solver.failure_count(), 1u);
}

TEST(QpFailure, RoundOffNegativeCurvatureIsRegularisedOnlyWhenAllowedAndReported) {
  // H = v vᵀ-deficient: one eigenvalue −1e-13·max diag, i.e. round-off of a singular H.
  test::Rng rng(2);
  const int n = 8;
  QpInstance q;
  q.resize(n, 0, 0, true);
  Eigen::MatrixXd Q =
      Eigen::HouseholderQR<Eigen::MatrixXd>(test::gaussian(rng, n, n)).householderQ();
  Eigen::VectorXd eig = Eigen::VectorXd::LinSpaced(n, 1.0, 4.0);
  eig[0] = -1e-13;
  q.H = Q * eig.asDiagonal() * Q.transpose();
  q.H = 0.5 * (q.H + q.H.transpose()).eval();
  q.g = test::gaussian(rng, n, 1);
  q.lb.setConstant(-1.0);
  q.ub.setConstant(1.0);
  Fixture f(n, 0, 0);
  const QpStatus off = f.solver.solve(q.view(), QpSettings{}, f.result);
  EXPECT_TRUE(off == QpStatus::kNonConvex || off == QpStatus::kNumericallySingular)
      << to_string(off);
  QpSettings s;
  s.regularisation = 1e-9;
  ASSERT_EQ(f.solver.solve(q.view(), s, f.result), QpStatus::kOptimal);
  EXPECT_DOUBLE_EQ(f.result.regularisation, 1e-9 * q.H.diagonal().maxCoeff());
  // The bounds keep the (regularised) problem well posed: every x_j within [-1, 1].
  EXPECT_LE(f.result.x.cwiseAbs().maxCoeff(), 1.0 + 1e-12);
}

TEST(QpFailure, IterationLimitIsReportedWithThePreviousSolution) {
  test::Rng rng(3);
  Fixture f(30, 0, 60);
  const test::FamilyProblem p = test::feasible_problem(rng, 30, 0, 60, true, 10.0);
  QpSettings s;
  s.max_iterations = 2;
  EXPECT_EQ(f.solver.solve(p.q.view(), s, f.result), QpStatus::kIterationLimit);
  EXPECT_EQ(f.result.x, Eigen::VectorXd::Zero(30));  // no previous solution yet: zero
  EXPECT_EQ(f.result.iterations, 2);
  EXPECT_EQ(f.solver.failure_count(), 1u);
  ASSERT_EQ(f.solver.solve(p.q.view(), QpSettings{}, f.result), QpStatus::kOptimal);
  EXPECT_GT(f.result.iterations, 2);
}

TEST(QpFailure, InfeasibleAfterSuccessKeepsThePreviousSolutionAndCounts) {
  test::Rng rng(4);
  Fixture f(12, 2, 8);
  const test::FamilyProblem ok = test::feasible_problem(rng, 12, 2, 8, true, 10.0);
  ASSERT_EQ(f.solver.solve(ok.q.view(), QpSettings{}, f.result), QpStatus::kOptimal);
  const Eigen::VectorXd previous = f.result.x;
  const test::FamilyProblem bad = test::infeasible_problem(rng, 12, 2, 8, true);
  EXPECT_EQ(f.solver.solve(bad.q.view(), QpSettings{}, f.result), QpStatus::kInfeasible);
  EXPECT_EQ(f.result.x, previous);
  EXPECT_GT(f.result.certificate_size, 0);
  EXPECT_EQ(f.solver.failure_count(), 1u);
  EXPECT_EQ(f.solver.solve_count(), 2u);
}

TEST(QpFailure, InvalidInputsAreRejected) {
  test::Rng rng(5);
  Fixture f(6, 1, 3);
  const test::FamilyProblem p = test::feasible_problem(rng, 6, 1, 3, true, 10.0);
  QpInstance nan_g = p.q;
  nan_g.g[2] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(f.solver.solve(nan_g.view(), QpSettings{}, f.result), QpStatus::kInvalidInput);
  QpInstance crossed = p.q;
  crossed.lb[1] = 2.0;
  crossed.ub[1] = 1.0;
  EXPECT_EQ(f.solver.solve(crossed.view(), QpSettings{}, f.result), QpStatus::kInvalidInput);
  QpInstance too_big;
  too_big.resize(7, 1, 3, true);
  too_big.H.setIdentity();
  EXPECT_EQ(f.solver.solve(too_big.view(), QpSettings{}, f.result), QpStatus::kInvalidInput);
  EXPECT_EQ(f.solver.failure_count(), 3u);
}

TEST(QpFailure, RedundantEqualitiesAreDroppedAndCounted) {
  test::Rng rng(6);
  const int n = 10;
  test::FamilyProblem p = test::feasible_problem(rng, n, 4, 6, true, 10.0);
  QpInstance& q = p.q;
  q.A_eq.row(2) = 2.0 * q.A_eq.row(0);  // redundant: consistent right-hand side
  q.b_eq[2] = 2.0 * q.b_eq[0];
  q.A_eq.row(3) = q.A_eq.row(0) - 3.0 * q.A_eq.row(1);
  q.b_eq[3] = q.b_eq[0] - 3.0 * q.b_eq[1];
  Fixture f(n, 4, 6);
  ASSERT_EQ(f.solver.solve(q.view(), QpSettings{}, f.result), QpStatus::kOptimal);
  EXPECT_EQ(f.result.redundant_equalities, 2);
  EXPECT_LT((q.A_eq * f.result.x - q.b_eq).lpNorm<Eigen::Infinity>(), 1e-10);
}

TEST(QpFailure, CallerSuppliedFactorisationsGiveTheSameSolution) {
  test::Rng rng(7);
  const int n = 24;
  const test::FamilyProblem p = test::feasible_problem(rng, n, 3, 30, true, 1e3);
  Fixture dense(n, 3, 30), chol(n, 3, 30), inv(n, 3, 30);
  ASSERT_EQ(dense.solver.solve(p.q.view(), QpSettings{}, dense.result), QpStatus::kOptimal);
  const Eigen::MatrixXd R = p.q.H.llt().matrixU();
  const QpProblemView pr(p.q.H, p.q.g, p.q.A_eq, p.q.b_eq, p.q.A, p.q.lb_A, p.q.ub_A, p.q.lb,
                         p.q.ub, HessianForm::kCholeskyUpper, R);
  ASSERT_EQ(chol.solver.solve(pr, QpSettings{}, chol.result), QpStatus::kOptimal);
  // Any J0 with J0 J0ᵀ = H⁻¹ works, not only a triangular one: use R⁻¹ times a rotation.
  const Eigen::MatrixXd Qr =
      Eigen::HouseholderQR<Eigen::MatrixXd>(test::gaussian(rng, n, n)).householderQ();
  const Eigen::MatrixXd J0 = R.inverse() * Qr;
  const QpProblemView pj(p.q.H, p.q.g, p.q.A_eq, p.q.b_eq, p.q.A, p.q.lb_A, p.q.ub_A, p.q.lb,
                         p.q.ub, HessianForm::kInverseFactor, J0);
  ASSERT_EQ(inv.solver.solve(pj, QpSettings{}, inv.result), QpStatus::kOptimal);
  const double tol = 1e-10 * (1.0 + dense.result.x.lpNorm<Eigen::Infinity>());
  EXPECT_LT((chol.result.x - dense.result.x).lpNorm<Eigen::Infinity>(), tol);
  EXPECT_LT((inv.result.x - dense.result.x).lpNorm<Eigen::Infinity>(), tol);
}

}  // namespace
}  // namespace moth::control::qp
