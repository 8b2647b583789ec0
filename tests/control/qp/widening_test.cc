// bound_widening: how far an infeasible QP's bounds must widen before it admits a point. Small
// problems whose answer is known by hand, the masks, and the shipped scenario dumps (tests/data/,
// `moth qp dump`): every instance recorded infeasible needs a widening > 0, every optimal one 0,
// and with the widening applied the instance is feasible while slightly less is not.
#include "control/qp/widening.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "control/qp/solver.h"

namespace moth::control::qp {
namespace {

// x0 + x1 = 10 with -1 <= x <= 1: both at 5, so the bounds are 4 short. Row 0 (x2 >= 2) with
// x2 <= 1 adds a conflict of 1 on its own.
QpInstance short_by_four(bool with_row) {
  QpInstance p;
  p.resize(3, 1, 1, true);
  p.H.setIdentity();
  p.A_eq << 1, 1, 0;
  p.b_eq << 10;
  p.A << 0, 0, 1;
  p.lb_A << (with_row ? 2.0 : -kInf);
  p.ub_A << kInf;
  p.lb.setConstant(-1.0);
  p.ub.setConstant(1.0);
  return p;
}

TEST(QpWidening, IsTheDistanceTheBoundsAreShort) {
  const WideningReport r = bound_widening(short_by_four(false));
  ASSERT_EQ(r.status, QpStatus::kOptimal);
  EXPECT_NEAR(r.widening, 4.0, 1e-6);
  // The row's own conflict (x2 >= 2 against x2 <= 1) is smaller than the equality's.
  EXPECT_NEAR(bound_widening(short_by_four(true)).widening, 4.0, 1e-6);
}

TEST(QpWidening, MasksLeaveConstraintsOut) {
  ConstraintMask no_eq;
  no_eq.eq_kept = {false};
  const WideningReport without_eq = bound_widening(short_by_four(true), no_eq);
  ASSERT_EQ(without_eq.status, QpStatus::kOptimal);
  EXPECT_NEAR(without_eq.widening, 1.0, 1e-6);  // only the row's conflict is left
  no_eq.row_kept = {false};
  EXPECT_EQ(bound_widening(short_by_four(true), no_eq).widening, 0.0);
  // x0's bounds left out: x0 = 9 takes the equality, x1 = 1 fits.
  ConstraintMask free_x0;
  free_x0.bound_kept = {false, true, true};
  EXPECT_EQ(bound_widening(short_by_four(false), free_x0).widening, 0.0);  // feasible: exactly 0
}

TEST(QpWidening, ReportsWhatNoWideningCanHelp) {
  QpInstance p = short_by_four(false);
  p.resize(2, 2, 0, true);
  p.H.setIdentity();
  p.A_eq << 1, 1, 1, 1;  // x0 + x1 = 0 and = 1
  p.b_eq << 0, 1;
  p.lb.setConstant(-1.0);
  p.ub.setConstant(1.0);
  EXPECT_EQ(bound_widening(p).status, QpStatus::kInfeasible);
  QpInstance no_bounds;
  no_bounds.resize(2, 0, 0, false);
  no_bounds.H.setIdentity();
  EXPECT_EQ(bound_widening(no_bounds).status, QpStatus::kInvalidInput);
  ConstraintMask wrong_size;
  wrong_size.eq_kept = {true, true};  // the instance has one equality
  EXPECT_EQ(bound_widening(short_by_four(false), wrong_size).status, QpStatus::kInvalidInput);
}

// The instance with its bounds moved out by w: does the solver find a point?
bool feasible_widened(const QpInstance& p, double w) {
  QpInstance q = p;
  q.lb.array() -= w;
  q.ub.array() += w;
  QpSolver solver;
  solver.reserve(q.n(), q.m_eq(), q.m_in());
  QpResult result;
  result.reserve(q.n(), q.m_eq(), q.m_in());
  return solver.solve(q.view(), {}, result) == QpStatus::kOptimal;
}

class ScenarioWidening : public ::testing::TestWithParam<const char*> {};

TEST_P(ScenarioWidening, MatchesTheRecordedStatusAndIsTight) {
  const auto instances = read_dump(std::string(MOTH_SOURCE_DIR) + "/tests/data/" + GetParam());
  int infeasible = 0;
  for (std::size_t k = 0; k < instances.size(); ++k) {
    const QpInstance& p = instances[k];
    const WideningReport r = bound_widening(p);
    ASSERT_EQ(r.status, QpStatus::kOptimal) << "instance " << k;
    if (p.status == QpStatus::kOptimal) {
      EXPECT_EQ(r.widening, 0.0) << "instance " << k;
      continue;
    }
    ++infeasible;
    EXPECT_GT(r.widening, 1e-6) << "instance " << k;
    EXPECT_TRUE(feasible_widened(p, r.widening * (1 + 1e-6) + 1e-6)) << "instance " << k;
    EXPECT_FALSE(feasible_widened(p, r.widening * 0.999)) << "instance " << k;
  }
  EXPECT_GT(infeasible, 0);
}

INSTANTIATE_TEST_SUITE_P(Scenarios, ScenarioWidening,
                         ::testing::Values("push-1robot-push.qpd", "pull-1robot-pull.qpd",
                                           "push-pull-2robots-qp-push.qpd",
                                           "push-pull-2robots-qp-pull.qpd"),
                         [](const auto& param_info) {
                           std::string s = param_info.param;
                           s = s.substr(0, s.find('.'));
                           for (char& ch : s) ch = ch == '-' ? '_' : ch;
                           return s;
                         });

}  // namespace
}  // namespace moth::control::qp
