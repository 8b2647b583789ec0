// The structured inverse factor of H = (D M)ᵀ(D M) + CᵀC (structured_hessian.h).
#include "control/qp/structured_hessian.h"

#include <gtest/gtest.h>

#include "control/qp/solver.h"
#include "qp_test_util.h"

namespace moth::control::qp {
namespace {

struct Humanoidish {
  Eigen::MatrixXd M;  // SPD "mass matrix"
  Eigen::VectorXd d;  // D = diag(d) (torque normalisation 1/τ_max times √w1)
  Eigen::MatrixXd C;  // task rows
  Eigen::MatrixXd H;  // formed Hessian
};

Humanoidish make(test::Rng& rng, int n, int k, double cond_M) {
  Humanoidish h;
  h.M = test::random_spd(rng, n, cond_M, 0.1);
  h.d = Eigen::VectorXd::NullaryExpr(n, [&] { return 1.0 / test::uniform(rng, 10.0, 300.0); });
  h.C = 0.1 * test::gaussian(rng, k, n);
  const Eigen::MatrixXd DM = h.d.asDiagonal() * h.M;
  h.H = DM.transpose() * DM + h.C.transpose() * h.C;
  h.H = 0.5 * (h.H + h.H.transpose()).eval();
  return h;
}

TEST(QpStructuredHessian, InverseFactorInvertsTheFormedHessian) {
  test::Rng rng(1);
  for (int k : {0, 2, 4, 12}) {
    const Humanoidish h = make(rng, 30, k, 1e3);
    StructuredHessianFactor factor;
    factor.reserve(30, k);
    Eigen::MatrixXd J0(30, 30);
    ASSERT_TRUE(factor.compute(h.M, h.d, h.C, J0));
    // J0ᵀ H J0 = I; the error of J0 relative to its size is O(ε·κ(D M)) (no squaring).
    const Eigen::MatrixXd I = J0.transpose() * h.H * J0;
    EXPECT_LT((I - Eigen::MatrixXd::Identity(30, 30)).lpNorm<Eigen::Infinity>(), 1e-9) << "k=" << k;
  }
}

TEST(QpStructuredHessian,
     SolverWithStructuredFactorMatchesDenseAndStaysAccurateWhenHIsNearlySingular) {
  test::Rng rng(2);
  const int n = 30, m_in = 20, k = 4;
  for (double cond_M : {1e2, 1e7}) {
    const Humanoidish h = make(rng, n, k, cond_M);
    QpInstance q;
    q.resize(n, 0, m_in, true);
    q.H = h.H;
    q.g = test::gaussian(rng, n, 1);
    q.A = test::gaussian(rng, m_in, n);
    q.lb_A.setConstant(-0.01);
    q.ub_A.setConstant(0.01);
    q.lb.setConstant(-0.1);
    q.ub.setConstant(0.1);
    StructuredHessianFactor factor;
    factor.reserve(n, k);
    Eigen::MatrixXd J0(n, n);
    ASSERT_TRUE(factor.compute(h.M, h.d, h.C, J0));
    const QpProblemView structured(q.H, q.g, q.A_eq, q.b_eq, q.A, q.lb_A, q.ub_A, q.lb, q.ub,
                                   HessianForm::kInverseFactor, J0);
    QpSolver solver;
    solver.reserve(n, 0, m_in);
    QpResult r;
    r.reserve(n, 0, m_in);
    ASSERT_EQ(solver.solve(structured, QpSettings{}, r), QpStatus::kOptimal) << cond_M;
    const Eigen::VectorXd x_structured = r.x;
    const double stationarity = r.stationarity;
    // cond(H) = cond(D M)² ≈ 1e4 or ≥ 1e14 (with the spread of d): at 1e14 the formed H has
    // ~2 correct digits left while R = qr(S) keeps ~8. Both paths are printed for the record;
    // in the well-conditioned case they must agree.
    const QpStatus dense = solver.solve(q.view(), QpSettings{}, r);
    std::printf("cond(M)=%.0e: structured stationarity %.2e; dense path %s, stationarity %.2e\n",
                cond_M, stationarity, to_string(dense), r.stationarity);
    if (cond_M < 1e3) {
      ASSERT_EQ(dense, QpStatus::kOptimal);
      EXPECT_LT((r.x - x_structured).lpNorm<Eigen::Infinity>(), 1e-9);
    }
  }
}

}  // namespace
}  // namespace moth::control::qp
