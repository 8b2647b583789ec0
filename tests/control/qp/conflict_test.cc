// find_conflict: an irreducible infeasible subset of an infeasible QP's constraints. A small QP
// with a known conflict among irrelevant rows; a feasible one; and every instance recorded
// infeasible in the shipped scenario dumps (tests/data/, `moth qp dump`), where the subset must be
// infeasible on its own and feasible with any one member dropped (irreducible).
#include "control/qp/conflict.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "control/qp/solver.h"

namespace moth::control::qp {
namespace {

// x0 + x1 = 0, x1 >= 1 (row 0), x0 >= 0.5 (bound 0): no x. Row 1 (x2 <= 5), bound 2 (x2 >= -3)
// and bound 0's upper side (x0 <= 10) have nothing to do with it.
QpInstance small_conflict() {
  QpInstance p;
  p.resize(3, 1, 2, true);
  p.H.setIdentity();
  p.A_eq << 1, 1, 0;
  p.b_eq << 0;
  p.A << 0, 1, 0, 0, 0, 1;
  p.lb_A << 1, -kInf;
  p.ub_A << kInf, 5;
  p.lb << 0.5, -kInf, -3;
  p.ub << 10, kInf, kInf;
  return p;
}

TEST(QpConflict, FindsTheThreeConstraintsThatCannotHoldTogether) {
  const ConflictReport r = find_conflict(small_conflict());
  ASSERT_EQ(r.status, ConflictStatus::kFound);
  const std::vector<ConstraintSide> expected = {{0, 0}, {1, -1}, {3, -1}};  // eq 0, row 0, bound 0
  EXPECT_EQ(r.members, expected);
  std::vector<std::string> names;
  for (const auto& m : r.members) names.push_back(describe(m, 1, 2));
  EXPECT_EQ(names, (std::vector<std::string>{"eq 0", "row 0 lower", "bound 0 lower"}));
}

TEST(QpConflict, AFeasibleProblemHasNone) {
  QpInstance p = small_conflict();
  p.lb[0] = -kInf;  // x0 = -x1 <= -1 is now allowed
  const ConflictReport r = find_conflict(p);
  EXPECT_EQ(r.status, ConflictStatus::kFeasible);
  EXPECT_TRUE(r.members.empty());
}

// The problem keeping only `members` (H = I, g = 0), solved cold.
QpStatus solve_only(const QpInstance& p, const std::vector<ConstraintSide>& members) {
  const int m_eq = static_cast<int>(p.m_eq());
  const int m_in = static_cast<int>(p.m_in());
  int eq_rows = 0;
  for (const auto& m : members) eq_rows += m.index < m_eq;
  QpInstance q;
  q.resize(p.n(), eq_rows, p.m_in(), p.lb.size() != 0);
  q.H.setIdentity();
  q.A = p.A;
  int row = 0;
  for (const auto& m : members) {
    if (m.index < m_eq) {
      q.A_eq.row(row) = p.A_eq.row(m.index);
      q.b_eq[row++] = p.b_eq[m.index];
    } else if (m.index < m_eq + m_in) {
      const int r = m.index - m_eq;
      if (m.side < 0) q.lb_A[r] = p.lb_A[r];
      if (m.side > 0) q.ub_A[r] = p.ub_A[r];
    } else {
      const int j = m.index - m_eq - m_in;
      if (m.side < 0) q.lb[j] = p.lb[j];
      if (m.side > 0) q.ub[j] = p.ub[j];
    }
  }
  QpSolver solver;
  solver.reserve(q.n(), q.m_eq(), q.m_in());
  QpResult result;
  result.reserve(q.n(), q.m_eq(), q.m_in());
  return solver.solve(q.view(), QpSettings{}, result);
}

class QpConflictOnDumps : public ::testing::TestWithParam<const char*> {};

TEST_P(QpConflictOnDumps, RecordedInfeasibleHumanoidQpsGiveIrreducibleConflicts) {
  const auto instances = read_dump(std::string(MOTH_SOURCE_DIR) + "/tests/data/" + GetParam());
  int checked = 0;
  for (const QpInstance& inst : instances) {
    if (inst.status != QpStatus::kInfeasible) continue;
    const ConflictReport r = find_conflict(inst);
    ASSERT_EQ(r.status, ConflictStatus::kFound);
    ASSERT_FALSE(r.members.empty());
    EXPECT_EQ(solve_only(inst, r.members), QpStatus::kInfeasible);
    for (std::size_t k = 0; k < r.members.size(); ++k) {
      std::vector<ConstraintSide> without = r.members;
      without.erase(without.begin() + static_cast<std::ptrdiff_t>(k));
      EXPECT_EQ(solve_only(inst, without), QpStatus::kOptimal)
          << describe(r.members[k], static_cast<int>(inst.m_eq()), static_cast<int>(inst.m_in()));
    }
    ++checked;
  }
  EXPECT_GT(checked, 0);  // each shipped dump holds infeasible instances (generator cycles 500+)
}

INSTANTIATE_TEST_SUITE_P(ShippedScenarioDumps, QpConflictOnDumps,
                         ::testing::Values("push-1robot-push.qpd", "pull-1robot-pull.qpd",
                                           "push-pull-2robots-qp-push.qpd",
                                           "push-pull-2robots-qp-pull.qpd",
                                           "push-pull-2robots-qp-nojt-push.qpd",
                                           "push-pull-2robots-qp-nojt-pull.qpd"));

}  // namespace
}  // namespace moth::control::qp
