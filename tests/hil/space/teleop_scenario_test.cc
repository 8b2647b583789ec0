// The thesis' §2.4-2.5 experiments as regression tests (kind space_hil, stepped mode), with the
// issue's tolerances. Each runs the shipped scenario file end to end: scripted operator, virtual
// arm and payload, delay line, slave-arm law, HIL payload, delay-time compensation, tables and
// rig plant, exactly as `moth run X.yaml --clock stepped` does.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>

#include "hil/space/safe_stop_ramp.h"
#include "rt/core/state_machine.h"
#include "teleop_test_util.h"

namespace moth::hil {
namespace {

using teleop_test::run_file;
using teleop_test::scenario_copy;
using teleop_test::shipped;

// A run that ended normally and never allocated on the cycle thread.
void expect_clean(const RunOutcome& run) {
  EXPECT_EQ(run.result.state, rt::State::kStopped) << run.result.fault;
  EXPECT_TRUE(run.result.fault.empty()) << run.result.fault;
  EXPECT_TRUE(run.result.allocation_guard_active);  // the count below means something
  EXPECT_EQ(run.result.rt_allocations, 0u);
}

// Regression guard on a figure the README's scenario table publishes: within 1 % of it. The
// criteria of the issues (the limits) are asserted beside it; this catches a drift that still
// meets them, so the README never goes stale silently. Stepped runs are deterministic, so the
// only spread is the README's rounding (figures are printed to 4-5 significant digits).
void expect_readme_figure(const RunOutcome& run, const char* metric, double readme_value) {
  EXPECT_NEAR(run.metrics.at(metric), readme_value, 0.01 * std::abs(readme_value))
      << metric << ": the README's scenario table says " << readme_value
      << "; re-measure and update it if the change is intended";
}

TEST(SpaceHil, HilsValidityImpulseEqualsTheRequiredMomentum) {
  // §2.4.1: 3000 kg from 0 to 0.01 m/s needs m dv = 30 Ns. The HIL payload integrates the
  // measured force, so over a window long enough for it to reach v_s,r the impulse must match
  // m dv; the tolerance is 1 %. The force loop is first order in the payload's speed,
  // tau = m K_s = 2.143 s, so the 2 % settling time is tau ln 50 = 8.38 s; the grip compliance
  // and the arm's 10 ms lag add a few tens of ms: 0.5 s tolerance.
  const RunOutcome run = run_file(shipped("hils-validity.yaml"));
  expect_clean(run);
  const double momentum = run.metrics.at("momentum_required_Ns");
  EXPECT_NEAR(momentum, 30.0, 1e-9);
  EXPECT_NEAR(run.metrics.at("impulse_measured_Ns"), momentum, 0.01 * momentum);
  EXPECT_NEAR(run.metrics.at("settle_time_s"), 3000.0 / 1400.0 * std::log(50.0), 0.5);
  // The payload's own momentum change is the impulse it was given (exact integrator).
  EXPECT_NEAR(run.metrics.at("payload_momentum_change_Ns"), run.metrics.at("impulse_measured_Ns"),
              1e-6);
  expect_readme_figure(run, "impulse_measured_Ns", 29.9915);
}

TEST(SpaceHil, ForceFeedbackLowersTheMaximumForceAndTheMse) {
  // §2.4.2: with force feedback max 18 N and MSE 5.41 N^2, without 23 N and 15.35 N^2; the
  // issue asks that both be lower with force feedback.
  const RunOutcome on = run_file(shipped("ff-on.yaml"));
  const RunOutcome off = run_file(shipped("ff-off.yaml"));
  expect_clean(on);
  expect_clean(off);
  EXPECT_LT(on.metrics.at("max_force_N"), off.metrics.at("max_force_N"));
  EXPECT_LT(on.metrics.at("force_mse_N2"), off.metrics.at("force_mse_N2"));
  // With feedback the force cannot much exceed what the admittance allows: v_s,r / K_s = 14 N
  // (a stiff grip reaches it; the fitted grip, 1.2e4 N/m, lets the payload take up speed before
  // the spring is wound up that far: about 9 N; noise adds < 0.2 N).
  EXPECT_LT(on.metrics.at("max_force_N"), 14.0 + 0.2);
  EXPECT_GT(on.metrics.at("max_force_N"), 0.5 * 14.0);
  expect_readme_figure(on, "max_force_N", 9.3127);
  expect_readme_figure(on, "force_mse_N2", 0.94645);
  expect_readme_figure(off, "max_force_N", 22.688);
  expect_readme_figure(off, "force_mse_N2", 15.504);
}

// HILS 2's position error as the README's table gives it: §2.5.5 says HILS 1's error was
// slightly lower than HILS 2's 0.002 m, so HILS 1 <= HILS 2 <= 2 mm is the thesis' own bound.
constexpr double kHils2ErrorReadme_m = 1.9229e-3;

void expect_hils1(const char* file, double readme_error_m) {
  // §2.5.2-2.5.3, no delay: the virtual arm follows the slave at least as well as it does
  // through HILS 2's 5 s delay, and so within 2 mm.
  // The mean force is reproduced: both arms give their payloads the same momentum, so the mean
  // of f_s - f_vir is the difference of final momenta over the run (< 0.05 N). The virtual arm's
  // model has no grip spring, so at the push and at the stop the slave's force lags the virtual
  // arm's: up to 11.5 N for ~0.1 s, 0.4 N on average over the next 2 s, gone after ~6 s; the
  // softer fitted grip (1.2e4 N/m) makes that transient longer. Between the transients
  // |f_s - f_vir| is the sensor's noise and counts, 0.03 N. Over the run: 0.22-0.23 N.
  SCOPED_TRACE(file);
  const RunOutcome run = run_file(shipped(file));
  expect_clean(run);
  EXPECT_LE(run.metrics.at("max_position_error_m"), kHils2ErrorReadme_m);
  EXPECT_LE(run.metrics.at("max_position_error_m"), 2e-3);
  EXPECT_LT(std::abs(run.metrics.at("mean_force_bias_N")), 0.05);
  EXPECT_LT(run.metrics.at("mean_force_error_N"), 0.3);
  expect_readme_figure(run, "max_position_error_m", readme_error_m);
}

TEST(SpaceHil, Hils1VirtualArmFollowsTheSlaveArm4500kg) { expect_hils1("hils1.yaml", 0.9420e-3); }
TEST(SpaceHil, Hils1VirtualArmFollowsTheSlaveArm3000kg) {
  expect_hils1("hils1-3000kg.yaml", 0.8841e-3);
}
TEST(SpaceHil, Hils1VirtualArmFollowsTheSlaveArm6000kg) {
  expect_hils1("hils1-6000kg.yaml", 1.0114e-3);
}

TEST(SpaceHil, Hils2PredictsTheSlaveThroughAFiveSecondDelay) {
  // §2.5.4-2.5.5: max force about 28 N (the scripted operator is shaped for it; 15 % band), and
  // after shifting by the delay the virtual arm is within 2 mm of the slave (the issue).
  const RunOutcome run = run_file(shipped("hils2.yaml"), /*keep_rows=*/true);
  expect_clean(run);
  EXPECT_LE(run.metrics.at("max_position_error_m"), 2e-3);
  EXPECT_NEAR(run.metrics.at("max_force_N"), 28.0, 0.15 * 28.0);
  expect_readme_figure(run, "max_force_N", 26.125);
  expect_readme_figure(run, "max_position_error_m", kHils2ErrorReadme_m);

  // The delay line is exact to the sample: the slave's reference starts 5000 cycles after the
  // operator's push, and the downlink shows the slave on earth 5000 cycles after it moved.
  const std::vector<double> f_m = run.column("f_m_x_N");
  const std::vector<double> v_r = run.column("v_s_r_x_mps");
  const std::vector<double> x_s = run.column("x_s_x_m");
  const std::vector<double> x_s_earth = run.column("x_s_on_earth_x_m");
  auto first_nonzero = [](const std::vector<double>& v) {
    for (std::size_t k = 0; k < v.size(); ++k) {
      if (v[k] != 0.0) return k;
    }
    return v.size();
  };
  const std::size_t push = first_nonzero(f_m);
  ASSERT_LT(push, f_m.size());
  EXPECT_EQ(first_nonzero(v_r), push + 5000);
  for (std::size_t k = 5001; k < x_s.size(); k += 997) {
    // The earth task logs the downlink of the previous cycle.
    ASSERT_EQ(x_s_earth[k], x_s[k - 5001]) << "cycle " << k;
  }
}

TEST(SpaceHil, Hils2SteppedRunsAreBitForBitIdentical) {
  // The README promises that stepped runs are reproducible bit for bit. hils2 has seeded F/T and
  // encoder noise, a 5 s delay line and the compensation, so it exercises every source of state:
  // two runs from the same file must write byte-identical log.csv files.
  std::string logs[2];
  for (int i = 0; i < 2; ++i) {
    const std::string dir = space_test::temp_dir() + "/hils2-bits-" + std::to_string(i);
    std::filesystem::remove_all(dir);
    Scenario scenario = load_scenario(shipped("hils2.yaml"));
    RunOptions options;
    options.clock = rt::ClockKind::kStepped;
    options.out_dir = dir;
    const RunOutcome run = run_scenario(scenario, options);
    expect_clean(run);
    logs[i] = space_test::read_text(dir + "/log.csv");
  }
  // 40 s at 1 kHz: one header plus one line per cycle, so an empty or truncated log fails too.
  ASSERT_GT(std::count(logs[0].begin(), logs[0].end(), '\n'), 40000);
  EXPECT_TRUE(logs[0] == logs[1]) << "the two stepped runs of hils2 wrote different log.csv";
}

TEST(SpaceHil, WithoutDelayCompensationTheStiffUnmitigatedLoopGainsEnergy) {
  // Why the tables' response delay must be compensated ([55]; control/dtc/README.md, "Table
  // response delay and the CoR"): a delay tau acts as a negative damping k*tau. Here the slave
  // holds the payload through a stiff grip, K_ft = 5e4 N/m with D_ft = 300 Ns/m (the rig before
  // the fit to the thesis; the fitted 1.2e4 N/m gives only 90 Ns/m), and the tables' 7.57 ms delay
  // acts as a negative damping K_ft tau = 378 Ns/m > D_ft. Uncompensated, the payload's
  // oscillation grows until the F/T sensor overloads; ff-off.yaml (compensated) runs clean.
  const std::string rig = "slave_rig: {file: " + teleop_test::kConfig + "/rig/slave-rig.yaml";
  const RunOutcome run = run_file(
      scenario_copy("ff-off.yaml", "ff-off-uncompensated.yaml",
                    {{"compensation: {mode: predict, delay_from: " + teleop_test::kConfig +
                          "/rig/table-delay.yaml}",
                      "compensation: {mode: off}"},
                     {rig + "}", rig + ", grip: {stiffness: [5.0e4, 5.0e4, 5.0e4, 100, 100, 100], "
                                       "damping: [300, 300, 300, 5, 5, 5]}}"}}));
  EXPECT_EQ(run.result.state, rt::State::kFault);
  EXPECT_THAT(run.result.fault, ::testing::HasSubstr("F/T sensor overload"));
  // The fault path and the safe stop after it stay on the RT rules too.
  EXPECT_TRUE(run.result.allocation_guard_active);
  EXPECT_EQ(run.result.rt_allocations, 0u);
}

TEST(SpaceHil, SafeStopInMotionRampsTheArmAndTablesToRest) {
  // hils1 cut at 6 s, while the 4500 kg payload is still being pulled at ~8.5 mm/s: the safe
  // stop must bring the arm and the tables to rest without a jump in their commands.
  const double stop_s = 6.0;
  const double dt_s = 0.001;
  const RunOutcome run = run_file(scenario_copy("hils1.yaml", "hils1-stop-in-motion.yaml",
                                                {{"duration_s: 30", "duration_s: 6"}}),
                                  /*keep_rows=*/true);
  expect_clean(run);  // also: the stop finished inside safe_stop_timeout_s
  const std::vector<double> v_s = run.column("v_s_x_mps");
  const std::vector<double> cmd = run.column("table_cmd_x_m");
  const std::vector<double> table = run.column("table_x_m");
  std::size_t first = 0;
  while (first < run.rows.size() && run.rows[first].time_s < stop_s - 1e-9) ++first;
  ASSERT_GT(first, 2u);
  const double v0 = std::abs(v_s[first - 1]);
  ASSERT_GT(v0, 5e-3);  // really in motion when the stop began
  // The ramp needs kSafeStopRamp_s; the servos' few-ms lags come after it.
  EXPECT_GE(run.rows.size() - first, static_cast<std::size_t>(kSafeStopRamp_s / dt_s));

  // Arm: the ramp's slope v0 dt / T_ramp per cycle (1.7e-5 m/s), plus the velocity lag catching
  // up with the last law command: its F/T-noise part K_s * 0.03 N = 2e-5 m/s enters at
  // 1 - exp(-dt/T_arm) = 9.5 % per cycle, ~2e-6 m/s. 3x the slope bounds both, and is 16x below
  // the ~0.1 v0 of a command dropped to zero at once.
  // Tables: the command's second difference is the ramp's v0 dt^2 / T_ramp (1.7e-8 m); a held
  // pose would give v0 dt (8.5e-6 m) in one cycle.
  double max_dv = 0.0;
  double max_d2x = 0.0;
  for (std::size_t k = first; k < run.rows.size(); ++k) {
    max_dv = std::max(max_dv, std::abs(v_s[k] - v_s[k - 1]));
    max_d2x = std::max(max_d2x, std::abs(cmd[k] - 2 * cmd[k - 1] + cmd[k - 2]));
  }
  EXPECT_LT(max_dv, 3.0 * v0 * dt_s / kSafeStopRamp_s);
  EXPECT_LT(max_d2x, 3.0 * v0 * dt_s * dt_s / kSafeStopRamp_s);
  // At rest at the end (the tasks' own "done" thresholds).
  const std::size_t last = run.rows.size() - 1;
  EXPECT_LT(std::abs(v_s[last]), 1e-6);
  EXPECT_LT(std::abs(table[last] - table[last - 1]) / dt_s, 1e-5);
}

}  // namespace
}  // namespace moth::hil
