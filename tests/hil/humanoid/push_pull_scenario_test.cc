// The push_pull kind in the executive (stepped, and once under the real-time clock): every
// shipped scenario runs, allocates nothing on the cycle thread, logs the signals the thesis'
// figures plot, and reports the metric names. Runs are short (0.3 s of simulated time):
// the thesis' claims are in push_pull_thesis_test.cc.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "humanoid_test_util.h"
#include "rt/core/state_machine.h"

namespace moth::hil {
namespace {

using humanoid_test::run_file;
using humanoid_test::shipped;

void expect_clean(const RunOutcome& run) {
  EXPECT_EQ(run.result.state, rt::State::kStopped) << run.result.fault;
  EXPECT_TRUE(run.result.allocation_guard_active);
  EXPECT_EQ(run.result.rt_allocations, 0u);
}

const char* const kCommonMetrics[] = {
    "object_transported_m", "object_max_tilt_rad", "max_abs_norm_torque", "qp_solve_us_p50",
    "qp_solve_us_p99",      "qp_failures",         "real_time_factor"};

TEST(PushPullScenario, TwoRobotsRunWithoutAllocatingAndReportTheMetrics) {
  for (const char* name : {"push-pull-2robots-qp.yaml", "push-pull-2robots-pd.yaml",
                           "push-pull-2robots-qp-nojt.yaml"}) {
    const RunOutcome run = run_file(shipped(name), 0.3);
    humanoid_test::print_metrics(name, run);
    expect_clean(run);
    EXPECT_EQ(run.result.cycles, 301u) << name;
    for (const char* m : kCommonMetrics) EXPECT_TRUE(run.metrics.has(m)) << name << ": " << m;
    for (const char* m : {"pull_foot_slip_m", "push_foot_slip_m", "min_cond_push_N",
                          "min_cond_pull_N", "avg_norm_torque_push", "avg_norm_torque_pull",
                          "min_cop_edge_margin_push_m", "sole_edge_time_pull_s"}) {
      EXPECT_TRUE(run.metrics.has(m)) << name << ": " << m;
    }
    // Two 30-DOF robots: q, q_dot, tau, phi_ref, tau_n (5 x 30 each), the wrenches, poses, Cond.
    EXPECT_GE(run.signal_names.size(), 400u) << name;
    // The reference clamp of eq. 4.14 bounds the servo demand P (phi_ref - phi) by tau_max.
    EXPECT_LE(run.metrics.at("max_abs_norm_torque"), 1.0 + 1e-9) << name;
    // The logged normalised torques (Figs. 4.17-4.24) are that demand, joint by joint: their
    // largest magnitude over the run is the metric's.
    for (const char* role : {"push", "pull"}) {
      double largest = 0.0;
      for (const std::string& signal : run.signal_names) {
        if (signal.rfind(std::string(role) + "_tau_norm_", 0) != 0) continue;
        for (double v : run.column(signal)) largest = std::max(largest, std::abs(v));
      }
      EXPECT_GT(largest, 0.0) << name << ": " << role;
      EXPECT_NEAR(largest, run.metrics.at(std::string("max_abs_norm_torque_") + role), 1e-12)
          << name << ": " << role;
    }
    EXPECT_GT(run.metrics.at("real_time_factor"), 0.0);
  }
}

// The first second of push-1robot (stepped, deterministic), where the hands load up
// (control/humanoid/README.md, "Feasibility"): before the feasibility work the QP failed in 380
// of 1001 cycles, the feet slipped 4.6 cm and Cond reached -0.02 N; after it 51 cycles ended in
// the braking fallback, 100 in the relaxed QP, the feet slipped 1.1 cm, Cond stayed above 24 N;
// with the file's 10 mm/s slip threshold (the feet no longer creep inside the cone) 28 and 98
// cycles, 4.7 mm of slip, Cond above 68 N.
TEST(PushPullScenario, PushOneRobotFirstSecondRarelyFallsBack) {
  const RunOutcome run = run_file(shipped("push-1robot.yaml"), 1.0);
  humanoid_test::print_metrics("push-1robot", run);
  expect_clean(run);
  const double cycles = static_cast<double>(run.result.cycles);
  EXPECT_LT(run.metrics.at("qp_failures"), 0.1 * cycles);
  EXPECT_LT(run.metrics.at("qp_failures") + run.metrics.at("qp_relaxed"), 0.2 * cycles);
  EXPECT_GT(run.metrics.at("min_cond_push_N"), 0.0);
  EXPECT_LT(run.metrics.at("push_foot_slip_m"), 0.01);
}

// The one-robot files as shipped stand on the edge of their soles within 0.2 s: the hands' push
// (pull) tips the robot back (forward) and the servo's ankle torque rolls each foot onto its heel
// (toe); the soles' origins then move, which the slip metric reads. With the ankles' window
// (`ankle_cop_margin_m`, control/humanoid/README.md "Soles") the centre of pressure stays inside
// and the soles stay put. Measured over 0.75 s, stepped: shipped push / pull at the edge 0.61 /
// 0.63 s, slip 1.5 / 2.0 mm; with a 2 cm margin 0 s, smallest margin 17 / 17 mm, slip 0.04 mm.
// First, the foot's statics the window is built on, on the plant: the servo's ankle torque is
// -M_y + h f_x (pitch) and -M_x - h f_y (roll) of the measured sole wrench, h = 0.105 m.
TEST(PushPullScenario, AnkleWindowKeepsTheSolesFlat) {
  for (const char* name : {"push-1robot.yaml", "pull-1robot.yaml"}) {
    const std::string role = std::string(name).substr(0, 4);
    const RunOutcome shipped_run = run_file(shipped(name), 0.75);
    const RunOutcome window_run =
        run_file(humanoid_test::scenario_copy(
                     name, role + "-ankle-window.yaml",
                     {{"    generator:\n", "    generator:\n      ankle_cop_margin_m: 0.02\n"}}),
                 0.75);
    humanoid_test::print_metrics(name, shipped_run);
    humanoid_test::print_metrics("with the ankles' window", window_run);
    expect_clean(window_run);
    const auto column = [&](const char* s) { return shipped_run.column(role + "_" + s); };
    const auto tau = column("tau_r_ankle_pitch_Nm"), tau_roll = column("tau_r_ankle_roll_Nm");
    const auto fx = column("f_r_foot_x_N"), fy = column("f_r_foot_y_N"),
               fz = column("f_r_foot_z_N");
    const auto mx = column("m_r_foot_x_Nm"), my = column("m_r_foot_y_Nm");
    for (std::size_t i = 0; i < tau.size(); ++i) {
      if (fz[i] < 50.0) continue;
      ASSERT_NEAR(tau[i], -my[i] + 0.105 * fx[i], 2.0) << name << " row " << i;
      ASSERT_NEAR(tau_roll[i], -mx[i] - 0.105 * fy[i], 2.0) << name << " row " << i;
    }
    const auto m = [](const RunOutcome& run, const std::string& key) {
      return run.metrics.at(key);
    };
    EXPECT_GT(m(shipped_run, "sole_edge_time_" + role + "_s"), 0.4) << name;
    EXPECT_GT(m(shipped_run, role + "_foot_slip_m"), 1e-3) << name;
    EXPECT_EQ(m(window_run, "sole_edge_time_" + role + "_s"), 0.0) << name;
    EXPECT_GT(m(window_run, "min_cop_edge_margin_" + role + "_m"), 0.01) << name;
    EXPECT_LT(m(window_run, role + "_foot_slip_m"), 1e-4) << name;
    EXPECT_GT(m(window_run, "min_cond_" + role + "_N"), 0.0) << name;
  }
}

TEST(PushPullScenario, SignalsCoverTheThesisFigures) {
  const RunOutcome run = run_file(shipped("push-pull-2robots-qp.yaml"), 0.05);
  const auto& names = run.signal_names;
  for (const char* s :
       {"push_q_r_knee_rad", "pull_qd_r_knee_radps", "push_tau_r_knee_Nm",
        "pull_phi_ref_r_knee_rad", "push_tau_n_r_elbow", "pull_tau_norm_r_elbow",
        "push_f_r_hand_x_N", "pull_m_l_hand_y_Nm", "pull_f_r_foot_z_N", "push_cond_r_foot_N",
        "pull_cond_est_l_foot_N", "push_p_r_sole_x_m", "object_x_m", "object_pitch_rad",
        "object_tilt_rad", "plant_us", "control_cycle_us", "push_cop_r_foot_x_m",
        "pull_cop_edge_margin_l_foot_m"}) {
    EXPECT_NE(std::find(names.begin(), names.end(), s), names.end()) << s;
  }
}

TEST(PushPullScenario, OneRobotRunsAndStandsOnItsWeightAtTheStart) {
  for (const char* name : {"push-1robot.yaml", "pull-1robot.yaml"}) {
    Scenario scenario = load_scenario(shipped(name));
    RunOptions options;
    options.clock = rt::ClockKind::kStepped;
    options.duration_s = 0.3;
    options.keep_rows = true;
    const RunOutcome run = run_scenario(scenario, options);
    expect_clean(run);
    const std::string role = std::string(name).substr(0, 4);
    EXPECT_TRUE(run.metrics.has(role + "_foot_slip_m")) << name;
    EXPECT_FALSE(run.metrics.has(std::string(role == "push" ? "pull" : "push") + "_foot_slip_m"));
    // After the settling phase the feet carry the robot (HRP-2: 58.0 kg) less what the welded
    // hands hang on the box: the first cycle's sole forces are 480-600 N in sum.
    const double fz =
        run.column(role + "_f_r_foot_z_N").front() + run.column(role + "_f_l_foot_z_N").front();
    EXPECT_GT(fz, 480.0) << name;
    EXPECT_LT(fz, 600.0) << name;
    EXPECT_GT(run.metrics.at("min_cond_" + role + "_N"), 0.0) << name;  // 0.3 s: still standing
  }
}

TEST(PushPullScenario, SteppedRunsAreIdentical) {
  const auto once = [] {
    Scenario scenario = load_scenario(shipped("push-1robot.yaml"));
    RunOptions options;
    options.clock = rt::ClockKind::kStepped;
    options.duration_s = 0.2;
    options.keep_rows = true;
    return run_scenario(scenario, options);
  };
  const RunOutcome a = once();
  const RunOutcome b = once();
  ASSERT_EQ(a.rows.size(), b.rows.size());
  for (const char* s :
       {"object_x_m", "push_q_r_knee_rad", "push_f_r_foot_z_N", "push_cond_r_foot_N"}) {
    EXPECT_EQ(a.column(s), b.column(s)) << s;
  }
}

TEST(PushPullScenario, RunsUnderTheRealTimeClock) {
  // 0.2 s at 1 kHz on the wall clock; overruns are possible on a loaded machine (skip policy),
  // so only the run's outcome is asserted, never its timing.
  const RunOutcome run = run_file(shipped("push-1robot.yaml"), 0.2, rt::ClockKind::kRealtime);
  expect_clean(run);
  EXPECT_GT(run.result.cycles, 0u);
  EXPECT_TRUE(run.metrics.has("real_time_factor"));
}

}  // namespace
}  // namespace moth::hil
