// The "must hold" table for the push/pull scenarios (thesis §3.3, §4.3), on the shipped
// files, stepped, 3 s of simulated time each. These rows do NOT hold yet (hil/humanoid/README.md,
// "Status against the thesis" gives the measured values), so this program is registered only
// with -DMOTH_HUMANOID_THESIS_TESTS=ON: it is the acceptance test to turn on once they do.
#include <gtest/gtest.h>

#include "humanoid_test_util.h"

namespace moth::hil {
namespace {

using humanoid_test::print_metrics;
using humanoid_test::run_file;
using humanoid_test::shipped;

constexpr double kSeconds = 3.0;

TEST(PushPullThesis, PushOneRobot) {
  const RunOutcome run = run_file(shipped("push-1robot.yaml"), kSeconds);
  print_metrics("push-1robot", run);
  EXPECT_GT(run.metrics.at("min_cond_push_N"), 0.0);
  EXPECT_LT(run.metrics.at("push_foot_slip_m"), 1e-3);
  const double travel = run.metrics.at("hand_travel_push_m");  // §3.3.2: about 0.39 m
  EXPECT_GT(travel, 0.39 / 1.5);
  EXPECT_LT(travel, 0.39 * 1.5);
}

TEST(PushPullThesis, PullOneRobot) {
  const RunOutcome run = run_file(shipped("pull-1robot.yaml"), kSeconds);
  print_metrics("pull-1robot", run);
  EXPECT_GT(run.metrics.at("min_cond_pull_N"), 0.0);
  EXPECT_LT(run.metrics.at("pull_foot_slip_m"), 1e-3);
  const double travel = run.metrics.at("hand_travel_pull_m");  // §3.3.3: about 0.20 m
  EXPECT_GT(travel, 0.20 / 1.5);
  EXPECT_LT(travel, 0.20 * 1.5);
}

TEST(PushPullThesis, TwoRobotsQpTransportsAndPdSlips) {
  const RunOutcome qp = run_file(shipped("push-pull-2robots-qp.yaml"), kSeconds);
  print_metrics("qp", qp);
  EXPECT_GT(qp.metrics.at("min_cond_push_N"), 0.0);
  EXPECT_GT(qp.metrics.at("min_cond_pull_N"), 0.0);
  EXPECT_LE(qp.metrics.at("pull_foot_slip_m"), 2e-3);
  EXPECT_GE(qp.metrics.at("object_transported_m"), 0.05);
  EXPECT_LE(qp.metrics.at("max_abs_norm_torque"), 1.0 + 1e-9);
  const RunOutcome pd = run_file(shipped("push-pull-2robots-pd.yaml"), kSeconds);
  print_metrics("pd", pd);
  EXPECT_GE(pd.metrics.at("pull_foot_slip_m"), 5.0 * qp.metrics.at("pull_foot_slip_m"));
  EXPECT_LT(pd.metrics.at("object_transported_m"), qp.metrics.at("object_transported_m"));
}

}  // namespace
}  // namespace moth::hil
