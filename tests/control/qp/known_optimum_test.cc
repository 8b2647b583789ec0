// The generator of control/qp builds each instance around a known optimum x* with a known
// active set (random_qp.h); the solver must find it.
#include <gtest/gtest.h>

#include "control/qp/random_qp.h"
#include "control/qp/solver.h"
#include "qp_test_util.h"

namespace moth::control::qp {
namespace {

TEST(QpKnownOptimum, SolverRecoversGeneratedOptimumColdAndWarm) {
  struct Case {
    int n, m_eq, m_in;
    double fraction, cond;
  };
  for (const Case c :
       {Case{36, 0, 48, 0.5, 1e2}, Case{60, 36, 40, 0.5, 1e2}, Case{10, 2, 15, 0.6, 1e4},
        Case{5, 0, 0, 0.5, 10.0}, Case{120, 10, 250, 0.3, 1e3}}) {
    RandomQpShape shape;
    shape.n = c.n;
    shape.m_eq = c.m_eq;
    shape.m_in = c.m_in;
    shape.active_fraction = c.fraction;
    shape.condition = c.cond;
    const RandomQpSequence seq(shape, 7);
    QpSolver cold, warm;
    cold.reserve(c.n, c.m_eq, c.m_in);
    warm.reserve(c.n, c.m_eq, c.m_in);
    QpResult rc, rw;
    rc.reserve(c.n, c.m_eq, c.m_in);
    rw.reserve(c.n, c.m_eq, c.m_in);
    QpSettings warm_settings;
    warm_settings.warm_start = WarmStart::kFromWorkingSet;
    QpInstance q;
    Eigen::VectorXd x_star;
    std::vector<std::int8_t> active_star;
    int total_cold = 0, total_warm = 0;
    for (int k = 0; k < 50; ++k) {
      seq.make(k, q, x_star, active_star);
      ASSERT_EQ(cold.solve(q.view(), QpSettings{}, rc), QpStatus::kOptimal) << c.n << " tick " << k;
      ASSERT_EQ(warm.solve(q.view(), warm_settings, rw), QpStatus::kOptimal)
          << c.n << " tick " << k;
      const double scale = 1.0 + x_star.lpNorm<Eigen::Infinity>();
      EXPECT_LT((rc.x - x_star).lpNorm<Eigen::Infinity>(), 1e-7 * scale * c.cond)
          << c.n << " tick " << k;
      EXPECT_LT((rw.x - x_star).lpNorm<Eigen::Infinity>(), 1e-7 * scale * c.cond)
          << c.n << " tick " << k;
      total_cold += rc.iterations;
      total_warm += rw.iterations;
    }
    std::printf("n=%d meq=%d min=%d: iterations cold %d warm %d (50 ticks)\n", c.n, c.m_eq, c.m_in,
                total_cold, total_warm);
  }
}

}  // namespace
}  // namespace moth::control::qp
