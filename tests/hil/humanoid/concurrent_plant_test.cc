// The two-robot files run their ODE plant on the executive's hardware thread
// (executive.concurrent_hardware, rt/README.md "Concurrent hardware"). Short runs, labelled
// threaded so that TSan checks the hand-over between the plant and the generators: two stepped
// runs are identical signal for signal, nothing is allocated on either thread, and the plant
// steps on the generators' reference one cycle after the sequential loop would.
#include <gtest/gtest.h>

#include <string>

#include "humanoid_test_util.h"
#include "rt/core/state_machine.h"

namespace moth::hil {
namespace {

using humanoid_test::shipped;

RunOutcome run_two_robots(bool concurrent) {
  Scenario scenario = load_scenario(shipped("push-pull-2robots-qp.yaml"));
  EXPECT_TRUE(scenario.executive.concurrent_hardware);  // as shipped
  scenario.executive.concurrent_hardware = concurrent;
  RunOptions options;
  options.clock = rt::ClockKind::kStepped;
  options.duration_s = 0.1;
  options.keep_rows = true;
  return run_scenario(scenario, options);
}

const char* const kSignals[] = {"object_x_m", "push_q_r_knee_rad", "pull_f_r_foot_z_N",
                                "push_phi_ref_r_elbow_rad", "pull_cond_r_foot_N"};

TEST(ConcurrentPlant, SteppedRunsAreIdenticalAndAllocateNothing) {
  const RunOutcome a = run_two_robots(true);
  const RunOutcome b = run_two_robots(true);
  for (const RunOutcome* run : {&a, &b}) {
    EXPECT_EQ(run->result.state, rt::State::kStopped) << run->result.fault;
    EXPECT_TRUE(run->result.allocation_guard_active);
    EXPECT_EQ(run->result.rt_allocations, 0u);
    EXPECT_EQ(run->result.cycles, 101u);
  }
  ASSERT_EQ(a.rows.size(), b.rows.size());
  for (const char* s : kSignals) EXPECT_EQ(a.column(s), b.column(s)) << s;
}

TEST(ConcurrentPlant, ThePlantActsOnThePreviousCyclesReference) {
  const RunOutcome concurrent = run_two_robots(true);
  const RunOutcome sequential = run_two_robots(false);
  ASSERT_EQ(sequential.result.state, rt::State::kStopped) << sequential.result.fault;
  // The generators' first cycle reads the settled sensors in both runs, so its phi_ref is the
  // same; the sequential plant steps on it in cycle 0, the concurrent one in cycle 1. After
  // that the two loops see different states and part.
  int joints = 0;
  for (const std::string& signal : sequential.signal_names) {
    if (signal.find("_phi_ref_") == std::string::npos) continue;
    const auto seq = sequential.column(signal);
    const auto con = concurrent.column(signal);
    ASSERT_GT(seq.size(), 10u);
    EXPECT_EQ(con[1], seq[0]) << signal;
    ++joints;
  }
  EXPECT_EQ(joints, 32 + 30);  // HRP-2A pushes, HRP-2 pulls
}

}  // namespace
}  // namespace moth::hil
