// After reserve(), nothing on the RT path allocates: solve (cold, warm, both fast paths, every
// failure path), the structured factor and the recorder.
#include <gtest/gtest.h>

#include "control/qp/instance.h"
#include "control/qp/random_qp.h"
#include "control/qp/solver.h"
#include "control/qp/structured_hessian.h"
#include "problem_families.h"
#include "rt/core/alloc_guard.h"

namespace moth::control::qp {
namespace {

TEST(QpAllocation, HookIsInstalled) { EXPECT_TRUE(rt::allocation_hook_installed()); }

TEST(QpAllocation, SolveAllocatesNothingOnAnyPath) {
  RandomQpShape shape;
  shape.n = 36;
  shape.m_eq = 4;
  shape.m_in = 48;
  const RandomQpSequence seq(shape, 3);
  std::vector<QpInstance> ticks(6);
  Eigen::VectorXd x_star;
  std::vector<std::int8_t> active_star;
  for (int k = 0; k < 6; ++k) seq.make(k, ticks[static_cast<std::size_t>(k)], x_star, active_star);
  test::Rng rng(1);
  const test::FamilyProblem infeasible = test::infeasible_problem(rng, 36, 4, 48, true);
  QpInstance nonconvex = ticks[0];
  nonconvex.H(0, 0) = -1.0;
  const Eigen::MatrixXd R = ticks[0].H.llt().matrixU();
  const QpProblemView chol(ticks[0].H, ticks[0].g, ticks[0].A_eq, ticks[0].b_eq, ticks[0].A,
                           ticks[0].lb_A, ticks[0].ub_A, ticks[0].lb, ticks[0].ub,
                           HessianForm::kCholeskyUpper, R);

  QpSolver solver;
  solver.reserve(36, 4, 48);
  QpResult r;
  r.reserve(36, 4, 48);
  QpSettings warm;
  warm.warm_start = WarmStart::kFromWorkingSet;
  QpSettings fast = warm;
  fast.hessian_unchanged = true;
  fast.constraints_unchanged = true;
  QpSettings capped;
  capped.max_iterations = 3;
  std::vector<QpStatus> statuses;
  statuses.reserve(16);

  rt::AllocationCounter counter;
  statuses.push_back(solver.solve(ticks[0].view(), QpSettings{}, r));  // cold
  statuses.push_back(solver.solve(ticks[1].view(), warm, r));          // warm, H changes
  statuses.push_back(solver.solve(ticks[1].view(), fast, r));          // both reused
  QpSettings h_only = warm;
  h_only.hessian_unchanged = true;
  statuses.push_back(solver.solve(ticks[1].view(), h_only, r));  // J0 reused
  statuses.push_back(solver.solve(chol, QpSettings{}, r));       // caller's Cholesky factor
  statuses.push_back(solver.solve(infeasible.q.view(), QpSettings{}, r));
  statuses.push_back(solver.solve(nonconvex.view(), QpSettings{}, r));
  statuses.push_back(solver.solve(ticks[2].view(), capped, r));
  statuses.push_back(solver.solve(ticks[3].view(), warm, r));
  const std::uint64_t allocations = counter.count();

  EXPECT_EQ(allocations, 0u);
  const std::vector<QpStatus> expected = {
      QpStatus::kOptimal,   QpStatus::kOptimal,        QpStatus::kOptimal,
      QpStatus::kOptimal,   QpStatus::kOptimal,        QpStatus::kInfeasible,
      QpStatus::kNonConvex, QpStatus::kIterationLimit, QpStatus::kOptimal};
  EXPECT_EQ(statuses, expected);
}

TEST(QpAllocation, StructuredFactorAndRecorderAllocateNothing) {
  test::Rng rng(2);
  const int n = 36, k = 4;
  const Eigen::MatrixXd M = test::random_spd(rng, n, 1e3);
  const Eigen::VectorXd d = Eigen::VectorXd::Constant(n, 0.01);
  const Eigen::MatrixXd C = test::gaussian(rng, k, n);
  Eigen::MatrixXd J0(n, n);
  StructuredHessianFactor factor;
  factor.reserve(n, k);
  const test::FamilyProblem p = test::feasible_problem(rng, n, 2, 10, true, 10.0);
  QpResult r;
  r.reserve(n, 2, 10);
  QpRecorder recorder;
  recorder.reserve(n, 2, 10, true, 4);
  rt::AllocationCounter counter;
  const bool ok = factor.compute(M, d, C, J0);
  const bool recorded = recorder.record(p.q.view(), r);
  EXPECT_EQ(counter.count(), 0u);
  EXPECT_TRUE(ok);
  EXPECT_TRUE(recorded);
}

}  // namespace
}  // namespace moth::control::qp
