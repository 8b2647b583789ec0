// Warm start: a problem re-solved from its own active set takes 0–1 iterations and gives the
// same solution; the fast paths (H fixed, constraints fixed) agree with the full path; a wrong
// caller-given working set still leads to the optimum.
#include <gtest/gtest.h>

#include "control/qp/random_qp.h"
#include "control/qp/solver.h"
#include "problem_families.h"

namespace moth::control::qp {
namespace {

// Same problem, same final active set: x = J1 R⁻ᵀ b − J2 J2ᵀ g computed from factors built in
// a different order, so the two answers differ by round-off times √κ(H) only.
double same_tol(double cond, const Eigen::VectorXd& x) {
  return 1e-13 * std::sqrt(cond) * (1.0 + x.lpNorm<Eigen::Infinity>()) * 100.0;
}

TEST(QpWarmStart, ResolvingFromItsOwnActiveSetTakesAtMostOneIteration) {
  test::Rng rng(5);
  QpSolver solver, fresh;
  solver.reserve(80, 20, 150);
  fresh.reserve(80, 20, 150);
  QpResult cold, warm, given;
  cold.reserve(80, 20, 150);
  warm.reserve(80, 20, 150);
  given.reserve(80, 20, 150);
  QpSettings warm_settings;
  warm_settings.warm_start = WarmStart::kFromWorkingSet;
  int checked = 0, zero = 0;
  for (int k = 0; k < 300; ++k) {
    const int n = test::uniform_int(rng, 5, 80);
    const int m_in = test::uniform_int(rng, 0, 150);
    const int m_eq = test::uniform_int(rng, 0, std::min(20, n / 3));
    const bool degenerate = k % 3 == 0;
    const test::FamilyProblem f =
        degenerate ? test::degenerate_problem(rng, n, std::max(2, m_eq), m_in, true)
                   : test::feasible_problem(rng, n, m_eq, m_in, k % 2 == 0, 1e3);
    const QpProblemView p = f.q.view();
    ASSERT_EQ(solver.solve(p, QpSettings{}, cold), QpStatus::kOptimal) << k;
    ASSERT_EQ(solver.solve(p, warm_settings, warm), QpStatus::kOptimal) << k;
    EXPECT_LE(warm.iterations, 1) << k;
    EXPECT_LT((warm.x - cold.x).lpNorm<Eigen::Infinity>(), same_tol(f.cond, cold.x)) << k;
    EXPECT_NEAR(warm.objective, cold.objective, 1e-12 * (1.0 + std::abs(cold.objective))) << k;
    // The same through a caller-given working set on a solver that never saw the problem.
    fresh.set_working_set(cold.active);
    ASSERT_EQ(fresh.solve(p, warm_settings, given), QpStatus::kOptimal) << k;
    EXPECT_LE(given.iterations, 1) << k;
    EXPECT_LT((given.x - cold.x).lpNorm<Eigen::Infinity>(), same_tol(f.cond, cold.x)) << k;
    ++checked;
    zero += warm.iterations == 0;
  }
  std::printf("%d re-solves, %d with 0 iterations\n", checked, zero);
}

TEST(QpWarmStart, FixedHessianAndConstraintFastPathsMatchTheFullPath) {
  RandomQpShape shape;
  shape.n = 36;
  shape.m_in = 48;
  shape.fixed_hessian = true;
  shape.fixed_constraints = true;
  const RandomQpSequence seq(shape, 11);
  QpSolver fast, full;
  fast.reserve(36, 0, 48);
  full.reserve(36, 0, 48);
  QpResult rf, rr;
  rf.reserve(36, 0, 48);
  rr.reserve(36, 0, 48);
  QpInstance q;
  Eigen::VectorXd x_star;
  std::vector<std::int8_t> active_star;
  for (int k = 0; k < 200; ++k) {
    seq.make(k, q, x_star, active_star);
    QpSettings s;
    s.warm_start = WarmStart::kFromWorkingSet;
    s.hessian_unchanged = k > 0;
    s.constraints_unchanged = k > 0 && k % 2 == 0;  // alternate: J0 reuse only / full reuse
    ASSERT_EQ(fast.solve(q.view(), s, rf), QpStatus::kOptimal) << k;
    ASSERT_EQ(full.solve(q.view(), QpSettings{}, rr), QpStatus::kOptimal) << k;
    EXPECT_LT((rf.x - rr.x).lpNorm<Eigen::Infinity>(), 1e-10) << k;
    EXPECT_LT((rf.x - x_star).lpNorm<Eigen::Infinity>(), 1e-9) << k;
  }
}

TEST(QpWarmStart, WarmSequenceMatchesColdAndNeedsFewerIterations) {
  RandomQpShape shape;
  shape.n = 60;
  shape.m_eq = 36;
  shape.m_in = 40;
  shape.bounds = false;
  const RandomQpSequence seq(shape, 12);
  QpSolver warm_solver, cold_solver;
  warm_solver.reserve(60, 36, 40);
  cold_solver.reserve(60, 36, 40);
  QpResult rw, rc;
  rw.reserve(60, 36, 40);
  rc.reserve(60, 36, 40);
  QpSettings ws;
  ws.warm_start = WarmStart::kFromWorkingSet;
  QpInstance q;
  Eigen::VectorXd x_star;
  std::vector<std::int8_t> active_star;
  long warm_iterations = 0, cold_iterations = 0;
  for (int k = 0; k < 200; ++k) {
    seq.make(k, q, x_star, active_star);
    ASSERT_EQ(warm_solver.solve(q.view(), ws, rw), QpStatus::kOptimal) << k;
    ASSERT_EQ(cold_solver.solve(q.view(), QpSettings{}, rc), QpStatus::kOptimal) << k;
    EXPECT_LT((rw.x - rc.x).lpNorm<Eigen::Infinity>(), 1e-9) << k;
    warm_iterations += rw.iterations;
    cold_iterations += rc.iterations;
  }
  // A slowly varying loop changes its active set rarely: most warm solves need no step.
  EXPECT_LT(warm_iterations * 5, cold_iterations);
}

TEST(QpWarmStart, WrongGivenWorkingSetStillReachesTheOptimum) {
  test::Rng rng(9);
  QpSolver solver, reference;
  solver.reserve(40, 5, 80);
  reference.reserve(40, 5, 80);
  QpResult r, ref;
  r.reserve(40, 5, 80);
  ref.reserve(40, 5, 80);
  QpSettings ws;
  ws.warm_start = WarmStart::kFromWorkingSet;
  for (int k = 0; k < 100; ++k) {
    const test::FamilyProblem f = test::feasible_problem(rng, 40, 5, 80, true, 1e2);
    std::vector<std::int8_t> junk(120);
    for (auto& a : junk) a = static_cast<std::int8_t>(test::uniform_int(rng, -1, 1));
    solver.set_working_set(junk);
    ASSERT_EQ(solver.solve(f.q.view(), ws, r), QpStatus::kOptimal) << k;
    ASSERT_EQ(reference.solve(f.q.view(), QpSettings{}, ref), QpStatus::kOptimal) << k;
    EXPECT_LT((r.x - ref.x).lpNorm<Eigen::Infinity>(),
              1e-9 * (1.0 + ref.x.lpNorm<Eigen::Infinity>()))
        << k;
  }
}

}  // namespace
}  // namespace moth::control::qp
