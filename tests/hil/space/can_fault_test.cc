// CAN faults end to end, in-process: hils1 (3 s) with a fault injected into the emulated rig at
// 2 s (`rig: {inject: [...]}`), while the slave arm pulls the payload along x. Each fault must
// be detected within 3 cycles of becoming detectable (heartbeat loss: the consumer time after
// the last heartbeat), be named in the run's fault record (summary.json "fault"), and end in
// the safe stop: the tables' command ramps down (no velocity step) and they come to rest, the
// arm's velocity goes to 0, the run ends in state fault (moth run's exit code 1).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <string>

#include "hil/space/safe_stop_ramp.h"
#include "teleop_test_util.h"

namespace moth::hil {
namespace {

using teleop_test::run_file;
using teleop_test::scenario_copy;

constexpr double kDt = 0.001;
constexpr double kInjectS = 2.0;

struct FaultRun {
  RunOutcome run;
  std::string kind;
  std::map<std::string, std::string> text;
  std::map<std::string, double> number;
};

FaultRun run_with(const std::string& name, const std::string& inject) {
  FaultRun out;
  out.run = run_file(scenario_copy("hils1.yaml", "can-fault-" + name + ".yaml",
                                   {{"duration_s: 30", "duration_s: 3"},
                                    {"rig: {file: " + space_test::kConfig + "/rig/space-rig.yaml}",
                                     "rig: {file: " + space_test::kConfig +
                                         "/rig/space-rig.yaml, inject: [" + inject + "]}"}}),
                     /*keep_rows=*/true);
  out.kind = out.run.metrics.fault_kind();
  for (const auto& f : out.run.metrics.fault_fields()) {
    if (f.is_number) {
      out.number[f.key] = f.number;
    } else {
      out.text[f.key] = f.text;
    }
  }
  return out;
}

// The safe stop after the fault: the tables' x command (the one moving) ramps, x and the arm
// come to rest. `tables_ramp`: false where the table's bus is dead and its drives hold.
void expect_safe_stop(const FaultRun& f, bool tables_ramp = true) {
  const RunOutcome& run = f.run;
  EXPECT_EQ(run.result.state, rt::State::kFault);
  // Detecting the fault, recording it and ramping down all happen in the cycle: none allocates.
  EXPECT_EQ(run.result.rt_allocations, 0u);
  const auto detected = static_cast<std::size_t>(f.number.at("detected_cycle"));
  // The executive latched exactly this cycle's fault (its text names the cycle).
  EXPECT_NE(run.result.fault.find("fault at cycle " + std::to_string(detected) + " "),
            std::string::npos)
      << run.result.fault;
  const std::vector<double> cmd = run.column("table_cmd_x_m");
  const std::vector<double> x = run.column("table_x_m");
  const std::vector<double> v_s = run.column("v_s_x_mps");
  ASSERT_GT(run.rows.size(), detected + 20);
  const double v0 = (cmd[detected] - cmd[detected - 1]) / kDt;
  ASSERT_GT(std::abs(v0), 2e-3) << "the tables were not moving when the fault came";
  // The stop finished (all tasks done) rather than timing out.
  EXPECT_LT(run.rows.size() - detected, static_cast<std::size_t>((kSafeStopRamp_s + 0.2) / kDt));
  double max_d2x_cmd = 0.0, max_accel = 0.0, max_dv = 0.0;
  constexpr std::size_t w = 20;  // cycles: the encoders' 0.1 um steps averaged out
  for (std::size_t k = detected + 1; k < run.rows.size(); ++k) {
    max_d2x_cmd = std::max(max_d2x_cmd, std::abs(cmd[k] - 2 * cmd[k - 1] + cmd[k - 2]));
    max_dv = std::max(max_dv, std::abs(v_s[k] - v_s[k - 1]));
    if (k + w < run.rows.size()) {
      max_accel =
          std::max(max_accel, std::abs(x[k + w] - 2 * x[k] + x[k - w]) / (w * kDt * w * kDt));
    }
  }
  const double ramp_accel = std::abs(v0) / kSafeStopRamp_s;
  if (tables_ramp) {
    EXPECT_LT(max_d2x_cmd, 3.0 * ramp_accel * kDt * kDt);  // a ramp, not a held pose
    EXPECT_LT(max_accel, 3.0 * ramp_accel);
  }
  EXPECT_LT(max_dv, 3.0 * std::abs(v_s[detected]) * kDt / kSafeStopRamp_s + 2e-5);
  const std::size_t last = run.rows.size() - 1;
  EXPECT_LT(std::abs(x[last] - x[last - 10]) / (10 * kDt), 1e-4);
  EXPECT_LT(std::abs(v_s[last]), 1e-5);
  ::testing::Test::RecordProperty("detected_cycle", std::to_string(detected));
}

// Detected within 3 cycles of the injection's first effect on the host (`detectable`), never
// before it.
void expect_detected_within_3(const FaultRun& f, double detectable) {
  const double detected = f.number.at("detected_cycle");
  EXPECT_GE(detected, detectable);
  EXPECT_LE(detected - detectable, 3.0) << "detected " << detected << ", detectable " << detectable;
}

TEST(CanFault, HeartbeatLossIsDetectedAfterTheConsumerTime) {
  const FaultRun f =
      run_with("heartbeat", "{kind: heartbeat_loss, at_s: 2.0, target: hexa_table.arm3}");
  ASSERT_EQ(f.kind, "can_heartbeat_lost") << f.run.result.fault;
  EXPECT_EQ(f.text.at("device"), "hexa_table.arm3");
  EXPECT_EQ(f.number.at("node"), 3);
  EXPECT_EQ(f.text.at("bus"), "hexa-b");
  // Heartbeats every 100 ms, consumer time 250 ms: the last one came within 100 ms before the
  // injection, so it becomes detectable 150..250 ms after it.
  const double injected = f.number.at("injected_cycle");
  const double detectable = f.number.at("detectable_cycle");
  EXPECT_GE(detectable - injected, 150.0);
  EXPECT_LE(detectable - injected, 251.0);
  expect_detected_within_3(f, detectable);
  expect_safe_stop(f);
}

TEST(CanFault, EmcyNamesTheCodeAndRegister) {
  const FaultRun f = run_with("emcy", "{kind: emcy, at_s: 2.0, target: xy_table.y}");
  ASSERT_EQ(f.kind, "can_emcy") << f.run.result.fault;
  EXPECT_EQ(f.text.at("device"), "xy_table.y");
  EXPECT_EQ(f.number.at("node"), 2);
  EXPECT_EQ(f.text.at("bus"), "xy");
  EXPECT_EQ(f.text.at("emcy_code"), "0x2310");
  EXPECT_EQ(f.text.at("emcy_register"), "0x03");
  EXPECT_NE(f.text.at("text").find("current, device output side"), std::string::npos);
  // Sent by the emulated drive in the injection cycle's service, drained in the next one.
  expect_detected_within_3(f, f.number.at("injected_cycle") + 1);
  expect_safe_stop(f);
}

TEST(CanFault, AMissingTpdoIsDetectedWithinThreeCycles) {
  const FaultRun f = run_with("tpdo", "{kind: missing_tpdo, at_s: 2.0, target: hexa_table.arm5}");
  ASSERT_EQ(f.kind, "can_missing_tpdo") << f.run.result.fault;
  EXPECT_EQ(f.number.at("node"), 5);
  EXPECT_EQ(f.text.at("bus"), "hexa-c");
  // The first answer missing is drained in the cycle after the injection.
  expect_detected_within_3(f, f.number.at("injected_cycle") + 1);
  expect_safe_stop(f);
}

TEST(CanFault, ADriveEnteringFaultIsDetectedFromItsStatusword) {
  const FaultRun f = run_with("drive", "{kind: drive_fault, at_s: 2.0, target: hexa_table.arm2}");
  ASSERT_EQ(f.kind, "drive_fault") << f.run.result.fault;
  EXPECT_EQ(f.number.at("node"), 2);
  EXPECT_EQ(f.text.at("bus"), "hexa-a");
  EXPECT_NE(f.text.at("text").find("statusword"), std::string::npos) << f.text.at("text");
  expect_detected_within_3(f, f.number.at("injected_cycle") + 1);
  expect_safe_stop(f);
}

TEST(CanFault, AnFtPairMismatchIsDetectedWithinThreeCycles) {
  const FaultRun f = run_with("ftpair", "{kind: ft_pair_mismatch, at_s: 2.0}");
  ASSERT_EQ(f.kind, "ft_pair_mismatch") << f.run.result.fault;
  EXPECT_EQ(f.text.at("bus"), "slave");
  expect_detected_within_3(f, f.number.at("injected_cycle") + 1);
  expect_safe_stop(f);
}

TEST(CanFault, BusOffTakesThatBusOffAndTheOtherTableStillRamps) {
  // Bus-off on hexa-a: cranks 1-2 cannot be commanded, so all six hold (a parallel mechanism
  // must not move on four); the X-Y table, on its own bus, takes the ramp.
  const FaultRun f = run_with("busoff", "{kind: bus_off, at_s: 2.0, target: hexa-a}");
  ASSERT_EQ(f.kind, "can_bus_off") << f.run.result.fault;
  EXPECT_EQ(f.text.at("bus"), "hexa-a");
  expect_detected_within_3(f, f.number.at("injected_cycle") + 1);
  expect_safe_stop(f);
}

TEST(CanFault, ABusThatStopsAnsweringIsNoAnswerAndItsTableHolds) {
  // Both X-Y drives silent: nothing answers on bus xy (what a killed moth devsim, a cable or a
  // power loss looks like). Its drives cannot be reached: they hold their last target (their
  // SYNC-loss reaction) and stop with the servo's own response; the arm still ramps.
  const FaultRun f = run_with("silent",
                              "{kind: missing_tpdo, at_s: 2.0, target: xy_table.x}, "
                              "{kind: missing_tpdo, at_s: 2.0, target: xy_table.y}");
  ASSERT_EQ(f.kind, "can_no_answer") << f.run.result.fault;
  EXPECT_EQ(f.text.at("bus"), "xy");
  expect_detected_within_3(f, f.number.at("injected_cycle") + 1);
  expect_safe_stop(f, /*tables_ramp=*/false);
}

TEST(CanFault, InjectionKeysAreValidated) {
  for (const auto& [inject, expected] : std::vector<std::pair<std::string, std::string>>{
           {"{kind: heartbeat, at_s: 1}", "kind"},
           {"{kind: emcy, at_s: 1, target: hexa_table.arm9}", "expected a drive of rig"},
           {"{kind: bus_off, at_s: 1, target: can9}", "expected a bus of rig"},
           {"{kind: emcy, at_s: -1}", "at_s"},
           {"{kind: emcy, at_s: 1, node: 3}", "node"}}) {
    const std::string path =
        scenario_copy("hils1.yaml", "can-fault-bad.yaml",
                      {{"rig: {file: " + space_test::kConfig + "/rig/space-rig.yaml}",
                        "rig: {file: " + space_test::kConfig + "/rig/space-rig.yaml, inject: [" +
                            inject + "]}"}});
    try {
      (void)load_scenario(path);
      ADD_FAILURE() << inject << ": accepted";
    } catch (const config::ConfigError& e) {
      std::string all;
      for (const auto& m : e.messages()) all += m + "\n";
      EXPECT_NE(all.find(expected), std::string::npos) << inject << ":\n" << all;
      EXPECT_NE(all.find("can-fault-bad.yaml:"), std::string::npos) << all;  // file:line
    }
  }
}

}  // namespace
}  // namespace moth::hil
