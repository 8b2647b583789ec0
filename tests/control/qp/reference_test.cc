// A slow, independent reference: exhaustive active-set enumeration for n ≤ 8. For a strictly
// convex QP the optimum is the minimiser of the objective on the affine set of its active
// constraints, so the feasible equality-constrained minimiser of least objective over all
// side assignments is the optimum; if no assignment is feasible, neither is the problem.
// Each candidate is one KKT system solved by full-pivot LU (no code shared with the solver).
#include <gtest/gtest.h>

#include <Eigen/LU>

#include "control/qp/solver.h"
#include "qp_test_util.h"

namespace moth::control::qp {
namespace {

struct Reference {
  bool feasible{};
  double objective{};
  Eigen::VectorXd x;
};

Reference enumerate(const QpInstance& q) {
  const Eigen::Index n = q.n();
  // The candidate constraints: (normal, value) for each finite side of each row and bound.
  struct Side {
    Eigen::VectorXd a;
    double b;
    int owner;
  };
  std::vector<Side> sides;
  for (Eigen::Index i = 0; i < q.m_in(); ++i) {
    if (std::isfinite(q.lb_A[i]))
      sides.push_back({q.A.row(i).transpose(), q.lb_A[i], static_cast<int>(i)});
    if (std::isfinite(q.ub_A[i]))
      sides.push_back({q.A.row(i).transpose(), q.ub_A[i], static_cast<int>(i)});
  }
  for (Eigen::Index j = 0; j < q.lb.size(); ++j) {
    Eigen::VectorXd e = Eigen::VectorXd::Unit(n, j);
    if (std::isfinite(q.lb[j])) sides.push_back({e, q.lb[j], static_cast<int>(q.m_in() + j)});
    if (std::isfinite(q.ub[j])) sides.push_back({e, q.ub[j], static_cast<int>(q.m_in() + j)});
  }
  const std::size_t s = sides.size();
  Reference best;
  best.objective = kInf;
  for (std::uint64_t mask = 0; mask < (std::uint64_t{1} << s); ++mask) {
    // At most one side per constraint, at most n − m_eq active rows.
    int count = 0;
    bool clash = false;
    std::vector<int> owners;
    for (std::size_t k = 0; k < s; ++k) {
      if (mask >> k & 1U) {
        ++count;
        for (int o : owners) clash |= o == sides[k].owner;
        owners.push_back(sides[k].owner);
      }
    }
    if (clash || count + q.m_eq() > n) continue;
    const Eigen::Index m = q.m_eq() + count;
    Eigen::MatrixXd K = Eigen::MatrixXd::Zero(n + m, n + m);
    Eigen::VectorXd rhs(n + m);
    K.topLeftCorner(n, n) = q.H;
    rhs.head(n) = -q.g;
    Eigen::Index row = n;
    for (Eigen::Index i = 0; i < q.m_eq(); ++i, ++row) {
      K.block(row, 0, 1, n) = q.A_eq.row(i);
      rhs[row] = q.b_eq[i];
    }
    for (std::size_t k = 0; k < s; ++k) {
      if (!(mask >> k & 1U)) continue;
      K.block(row, 0, 1, n) = sides[k].a.transpose();
      rhs[row] = sides[k].b;
      ++row;
    }
    K.topRightCorner(n, m) = K.bottomLeftCorner(m, n).transpose();
    const Eigen::FullPivLU<Eigen::MatrixXd> lu(K);
    if (!lu.isInvertible()) continue;  // dependent rows: another assignment has this point
    const Eigen::VectorXd x = lu.solve(rhs).head(n);
    // Feasibility, relative to the row's scale.
    bool feasible = true;
    const Eigen::VectorXd ax = q.A * x;
    for (Eigen::Index i = 0; i < q.m_in() && feasible; ++i) {
      const double tol = 1e-9 * (1.0 + std::abs(ax[i]));
      feasible = ax[i] >= q.lb_A[i] - tol && ax[i] <= q.ub_A[i] + tol;
    }
    for (Eigen::Index j = 0; j < q.lb.size() && feasible; ++j) {
      const double tol = 1e-9 * (1.0 + std::abs(x[j]));
      feasible = x[j] >= q.lb[j] - tol && x[j] <= q.ub[j] + tol;
    }
    if (q.m_eq() > 0) {
      feasible = feasible && (q.A_eq * x - q.b_eq).lpNorm<Eigen::Infinity>() <=
                                 1e-9 * (1.0 + q.b_eq.lpNorm<Eigen::Infinity>());
    }
    if (!feasible) continue;
    const double f = 0.5 * x.dot(q.H * x) + q.g.dot(x);
    if (f < best.objective) {
      best.objective = f;
      best.x = x;
      best.feasible = true;
    }
  }
  return best;
}

TEST(QpReference, SolverMatchesExhaustiveEnumerationForSmallProblems) {
  test::Rng rng(77);
  QpSolver solver;
  solver.reserve(8, 2, 5);
  QpResult r;
  r.reserve(8, 2, 5);
  int optimal = 0, infeasible = 0;
  for (int k = 0; k < 1000; ++k) {
    const int n = test::uniform_int(rng, 1, 8);
    const int m_eq = test::uniform_int(rng, 0, std::min(2, n - 1));
    const int m_in = test::uniform_int(rng, 0, 5);
    QpInstance q;
    q.resize(n, m_eq, m_in, true);
    q.H = test::random_spd(rng, n, std::pow(10.0, test::uniform(rng, 0, 4)));
    q.g = 3.0 * test::gaussian(rng, n, 1);
    q.A_eq = test::gaussian(rng, m_eq, n);
    q.b_eq = test::gaussian(rng, m_eq, 1);
    q.A = test::gaussian(rng, m_in, n);
    for (int i = 0; i < m_in; ++i) {
      // Random intervals, sometimes one-sided; some problems come out infeasible.
      const double c = test::uniform(rng, -1, 1), w = test::uniform(rng, 0.0, 1.5);
      q.lb_A[i] = test::uniform(rng, 0, 1) < 0.25 ? -kInf : c - w;
      q.ub_A[i] = test::uniform(rng, 0, 1) < 0.25 ? kInf : c + w;
    }
    // Two finite bounds at most, so that the enumeration stays at ≤ 2^14 assignments.
    for (int b = 0; b < 2; ++b) {
      const int j = test::uniform_int(rng, 0, n - 1);
      q.lb[j] = test::uniform(rng, -1.5, 0.0);
      q.ub[j] = test::uniform(rng, 0.0, 1.5);
    }
    const Reference ref = enumerate(q);
    const QpStatus status = solver.solve(q.view(), QpSettings{}, r);
    if (!ref.feasible) {
      EXPECT_EQ(status, QpStatus::kInfeasible) << "problem " << k;
      ++infeasible;
      continue;
    }
    ASSERT_EQ(status, QpStatus::kOptimal) << "problem " << k;
    ++optimal;
    // The objective agrees to the reference's own accuracy: its LU solve of a KKT matrix with
    // cond ≤ ~1e8 leaves ~1e-8 relative; the solutions agree to that over the curvature.
    EXPECT_NEAR(r.objective, ref.objective, 1e-8 * (1.0 + std::abs(ref.objective)))
        << "problem " << k;
    EXPECT_LT((r.x.head(n) - ref.x).lpNorm<Eigen::Infinity>(),
              1e-6 * (1.0 + ref.x.lpNorm<Eigen::Infinity>()))
        << "problem " << k;
  }
  std::printf("enumeration reference: %d optimal, %d infeasible\n", optimal, infeasible);
  EXPECT_GT(optimal, 300);
  EXPECT_GT(infeasible, 30);
}

}  // namespace
}  // namespace moth::control::qp
