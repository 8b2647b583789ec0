// The frame-based simulated back-end: the rig's drivers over in-process CAN buses to the
// emulated rig (plant/devices/rig_emulator.h), against plant/rig stepped directly (the `direct`
// back-end) with the frames' 2 cycles as its transport delay. The tables must agree to the
// encoders' quantisation, the arm and the F/T sensor to their profiles' steps two cycles later,
// and nothing may allocate per cycle.
#include "hil/space/frame_rig_backend.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

#include "hil/config/rig_layout_reader.h"
#include "hil/space/simulated_rig_backend.h"
#include "rt/core/alloc_guard.h"

namespace moth::hil {
namespace {

constexpr double kDt = 0.001;

plant::TableServoModel tables(double transport_delay_s) {
  plant::TableServoModel m;
  m.xy_response.transport_delay_s = transport_delay_s;
  m.xy_response.dynamics = plant::ServoResponseModel::Dynamics::kSecondOrder;
  m.xy_response.natural_frequency_hz = 40;
  m.xy_response.damping_ratio = 0.7;
  m.hexa_response.transport_delay_s = transport_delay_s;
  m.hexa_response.dynamics = plant::ServoResponseModel::Dynamics::kFirstOrder;
  m.hexa_response.time_constant_s = 0.001;
  return m;
}

plant::SlaveRigModel slave_rig() {
  plant::SlaveRigModel m;
  m.ft.noise_std.setZero();  // compare the physics, not two noise draws
  m.ft.resolution.setZero();
  m.ft.range << 660, 660, 1980, 60, 60, 60;  // within the F/T layout's int16 full scale
  return m;
}

// The tables move; the arm follows with the same rate, so the grip carries a few newtons.
RigCommand command_at(int k) {
  const double t = k * kDt, w = 2.0 * std::numbers::pi * 1.5;
  control::Vector6 amplitude;
  amplitude << 0.002, -0.001, 0.0005, 0.001, -0.002, 0.003;
  RigCommand c;
  c.table_pose_in_rig = amplitude * std::sin(w * t);
  c.table_rate_in_rig = amplitude * w * std::cos(w * t);
  c.arm_velocity_W_mps = c.table_rate_in_rig;
  return c;
}

// A scenario without `rig: {file: ...}` gets default_space_rig_layout(): it must be the shipped
// rig file's layout exactly, bus by bus and node by node, or the two descriptions have drifted.
TEST(FrameRigBackend, TheDefaultLayoutIsTheShippedRigFiles) {
  config::Document doc =
      config::Document::load(std::string(MOTH_SOURCE_DIR) + "/config/rig/space-rig.yaml");
  config::Map root = doc.root();
  const drivers::rig::RigLayout file = config::read_rig_file(root).layout;
  root.done();
  doc.throw_if_errors();
  const drivers::rig::RigLayout code = default_space_rig_layout();
  EXPECT_EQ(code.name, file.name);
  EXPECT_EQ(code.rate_hz, file.rate_hz);
  EXPECT_EQ(code.budget_percent, file.budget_percent);
  EXPECT_EQ(code.heartbeat_period_s, file.heartbeat_period_s);
  ASSERT_EQ(code.buses.size(), file.buses.size());
  for (std::size_t b = 0; b < code.buses.size(); ++b) {
    EXPECT_EQ(code.buses[b].name, file.buses[b].name) << b;
    EXPECT_EQ(code.buses[b].timing.nominal_bps, file.buses[b].timing.nominal_bps) << b;
    EXPECT_EQ(code.buses[b].timing.data_bps, file.buses[b].timing.data_bps) << b;
  }
  ASSERT_EQ(code.nodes.size(), file.nodes.size());
  for (std::size_t n = 0; n < code.nodes.size(); ++n) {
    const drivers::rig::NodeSpec &a = code.nodes[n], &b = file.nodes[n];
    EXPECT_EQ(a.device, b.device) << n;
    EXPECT_EQ(a.kind, b.kind) << a.device;
    EXPECT_EQ(a.bus, b.bus) << a.device;
    EXPECT_EQ(a.node_id, b.node_id) << a.device;
    EXPECT_EQ(a.command_id, b.command_id) << a.device;
    EXPECT_EQ(a.sample_ids[0], b.sample_ids[0]) << a.device;
    EXPECT_EQ(a.sample_ids[1], b.sample_ids[1]) << a.device;
  }
}

TEST(FrameRigBackend, TablesBehindFramesMatchTheServoWithTwoCyclesOfTransportDelay) {
  FrameRigModel frame_model;
  frame_model.tables = tables(0.0);
  frame_model.slave_rig = slave_rig();
  frame_model.layout = default_space_rig_layout();
  RigParts parts;
  parts.slave_arm = true;
  FrameRigBackend frames(frame_model, parts);
  SimulatedRigBackend direct({tables(0.002), slave_rig()}, parts);
  RigBackendSetup setup;
  setup.period_s = kDt;
  frames.configure(setup);
  direct.configure(setup);
  ASSERT_NE(frames.ground_truth(), nullptr);
  EXPECT_NEAR(frames.ground_truth()->xy_delay_s, 0.002 + 1.4 / (2 * std::numbers::pi * 40), 1e-12);
  EXPECT_NEAR(frames.ground_truth()->hexa_delay_s, 0.003, 1e-12);

  RigCommand first = command_at(0);
  ASSERT_EQ(frames.start(first), rt::Status::kOk) << frames.fault_reason();
  ASSERT_EQ(direct.start(first), rt::Status::kOk);
  constexpr int kCycles = 1500;
  double worst_xy = 0, worst_hexa = 0, worst_arm = 0;
  std::vector<RigMeasurement> direct_history(kCycles + 1);
  rt::AllocationCounter counter;
  for (int k = 1; k <= kCycles; ++k) {
    const RigCommand c = command_at(k);
    ASSERT_EQ(frames.write(c), rt::Status::kOk) << "cycle " << k << ": " << frames.fault_reason();
    // The emulated arm steps at SYNC k with the command of cycle k-1 (latched there); the
    // direct back-end's arm steps in write(): give it that command.
    RigCommand late = c;
    late.arm_velocity_W_mps =
        k > 1 ? command_at(k - 1).arm_velocity_W_mps : control::Twist6::Zero();
    ASSERT_EQ(direct.write(late), rt::Status::kOk) << direct.fault_reason();
    RigMeasurement f, d;
    frames.read(f);
    direct.read(d);
    direct_history[static_cast<std::size_t>(k)] = d;
    if (k < 3) continue;
    worst_xy = std::max(
        worst_xy,
        (f.table_pose_in_rig.head<2>() - d.table_pose_in_rig.head<2>()).cwiseAbs().maxCoeff());
    worst_hexa = std::max(
        worst_hexa,
        (f.table_pose_in_rig.tail<4>() - d.table_pose_in_rig.tail<4>()).cwiseAbs().maxCoeff());
    // The arm's state read in cycle k answers SYNC k-1: the physics of k-1 periods.
    const RigMeasurement& d1 = direct_history[static_cast<std::size_t>(k - 1)];
    worst_arm = std::max(worst_arm, (f.arm_pose_W - d1.arm_pose_W).cwiseAbs().maxCoeff());
  }
  EXPECT_EQ(counter.count(), 0u) << "no allocation per cycle";
  std::printf("frames vs direct over %d cycles: X-Y %.3g m, HEXA %.3g m/rad, arm %.3g m/rad\n",
              kCycles, worst_xy, worst_hexa, worst_arm);
  // Half a count of 0.1 um, plus the HEXA's x-y from FK of quantised cranks (the measured x is
  // the X-Y table's plus the HEXA's own).
  EXPECT_LE(worst_xy, 5e-7);
  EXPECT_LE(worst_hexa, 1e-6);  // a 23-bit crank encoder through the kinematics
  EXPECT_LE(worst_arm, 5e-8);   // the profile's 1e-8 m pose step and its 1e-7 m/s velocity step
  EXPECT_FALSE(frames.health().tables_off);
  EXPECT_FALSE(frames.health().arm_off);
}

TEST(FrameRigBackend, ATransportDelayInTheEmulatedServoIsRefused) {
  FrameRigModel model;
  model.tables = tables(0.002);
  FrameRigBackend frames(model, RigParts{});
  RigBackendSetup setup;
  try {
    frames.configure(setup);
    FAIL() << "configure accepted a transport delay that the frames already make";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("transport_delay_s must be 0"), std::string::npos)
        << e.what();
  }
}

TEST(FrameRigBackend, ACommandBeyondTheSpeedLimitTakesTheTablesOffBeforeAnyFrame) {
  FrameRigModel model;
  model.tables = tables(0.0);
  FrameRigBackend frames(model, RigParts{});
  RigBackendSetup setup;
  frames.configure(setup);
  ASSERT_EQ(frames.start(RigCommand{}), rt::Status::kOk);
  RigCommand jump;
  jump.table_pose_in_rig(0) = 0.01;  // 10 m/s for one cycle
  EXPECT_EQ(frames.write(jump), rt::Status::kFault);
  EXPECT_TRUE(frames.health().tables_off);
  EXPECT_NE(std::string(frames.fault_reason()).find("speed limit"), std::string::npos)
      << frames.fault_reason();
  for (int k = 0; k < 10; ++k) (void)frames.write(jump);
  RigMeasurement m;
  frames.read(m);
  EXPECT_NEAR(m.table_pose_in_rig(0), 0.0, 1e-9) << "the drives held where they were";
}

TEST(FrameRigBackend, AnEmcyFromADriveFaultsWithinThreeCyclesAndTheTablesStillTakeTheRamp) {
  // The drive that sent the EMCY does its own fault reaction; the others must still take the
  // safe stop's ramp (a hold would be a velocity step), so the tables are not "off".
  FrameRigModel model;
  model.tables = tables(0.0);
  FrameRigBackend frames(model, RigParts{});
  RigBackendSetup setup;
  frames.configure(setup);
  ASSERT_EQ(frames.start(RigCommand{}), rt::Status::kOk);
  for (int k = 0; k < 20; ++k) ASSERT_EQ(frames.write(RigCommand{}), rt::Status::kOk);
  drivers::canopen::EmcyMessage emcy;
  emcy.error_code = 0x2310;  // current, device output side
  emcy.error_register = 0x03;
  frames.emulator()->node(2).raise_emcy(emcy);  // HEXA crank 1
  int cycles = 0;
  rt::Status status = rt::Status::kOk;
  while (status == rt::Status::kOk && cycles < 10) {
    status = frames.write(RigCommand{});
    ++cycles;
  }
  EXPECT_LE(cycles, 3);
  EXPECT_EQ(status, rt::Status::kFault);
  EXPECT_FALSE(frames.health().tables_off);
  EXPECT_NE(std::string(frames.fault_reason()).find("0x2310"), std::string::npos)
      << frames.fault_reason();
  const RigFaultRecord& record = frames.fault_record();
  ASSERT_NE(record.kind, nullptr);
  EXPECT_STREQ(record.kind, "can_emcy");
  EXPECT_EQ(record.node, 1);  // hexa_table.arm1 on hexa-a
  EXPECT_EQ(record.bus, 1);
  EXPECT_EQ(record.emcy_code, 0x2310);
  EXPECT_EQ(record.emcy_register, 0x03);
}

}  // namespace
}  // namespace moth::hil
