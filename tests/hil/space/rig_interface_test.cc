// The rig interface against a back-end double (fake_rig_backend.h): the safe stop's ramps and the
// F/T sensor-to-world rotation are the interface's work, whatever back-end is behind it.
#include "hil/space/rig_interface.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "fake_rig_backend.h"
#include "rt/core/alloc_guard.h"
#include "rt/core/signal_log.h"

namespace moth::hil {
namespace {

using control::Pose6;
using control::PoseRate6;
using control::Twist6;
using control::Wrench6;
using rig_test::FakeRigBackend;

constexpr double kDt = 0.001;

// The rig interface with the slave arm on its own channels, configured and started at home.
struct Rig {
  explicit Rig(bool arm, int delay_cycles = 0)
      : backend(arm, delay_cycles),
        task(backend, tables, Pose6::Zero(),
             SlaveArmPorts{&arm_command, &arm_pose, &arm_velocity, &wrench_W}) {
    rt::TaskSetup setup{signals, kDt};
    task.configure(setup);
    EXPECT_EQ(task.start(time), rt::Status::kOk);
  }
  // One running cycle: the tables commanded `rate` further, the arm `arm_velocity_command`.
  void run(const PoseRate6& rate, const Twist6& arm_velocity_command) {
    tables.command_pose_in_rig += rate * kDt;
    tables.command_rate_in_rig = rate;
    arm_command = arm_velocity_command;
    ASSERT_EQ(task.step(time), rt::Status::kOk);
  }
  double signal(const char* name) const {
    const int i = signals.index_of(name);
    EXPECT_GE(i, 0) << name;
    return i >= 0 ? signals.value(static_cast<std::size_t>(i)) : std::nan("");
  }
  FakeRigBackend backend;
  TableChannel tables;
  Twist6 arm_command{Twist6::Zero()};
  Pose6 arm_pose{Pose6::Zero()};
  Twist6 arm_velocity{Twist6::Zero()};
  Wrench6 wrench_W{Wrench6::Zero()};
  rt::SignalRegistry signals;
  rt::CycleTime time{0, 0.0, kDt};
  RigInterfaceTask task;
};

// What the stop wrote to the back-end, cycle by cycle, until it said done (at most `limit`).
struct StopTrace {
  std::vector<Pose6> table_command;
  std::vector<Twist6> arm_command;
  std::size_t done_after{};  // stopping cycles until the first kDone
  std::uint64_t allocations{};
};

StopTrace stop(Rig& rig, std::size_t limit) {
  StopTrace trace;
  trace.table_command.reserve(limit);
  trace.arm_command.reserve(limit);
  const rt::AllocationCounter counter;
  for (std::size_t k = 1; k <= limit; ++k) {
    const rt::StopProgress progress = rig.task.stopping_step(rig.time);
    trace.table_command.push_back(rig.backend.last_command.table_pose_in_rig);
    trace.arm_command.push_back(rig.backend.last_command.arm_velocity_W_mps);
    if (progress == rt::StopProgress::kDone) {
      trace.done_after = k;
      break;
    }
  }
  trace.allocations = counter.count();
  return trace;
}

TEST(RigInterface, SafeStopRampsTheTablesAndTheArmToRestWithinTheRampAndHolds) {
  Rig rig(/*arm=*/true);
  const PoseRate6 v0 = (PoseRate6() << 0.01, -0.005, 0.002, 0.0, 0.0, 0.02).finished();
  const Twist6 arm_v0 = (Twist6() << 0.01, 0.0, -0.004, 0.0, 0.0, 0.0).finished();
  const rt::AllocationCounter running;
  for (int k = 0; k < 100; ++k) rig.run(v0, arm_v0);
  EXPECT_EQ(running.count(), 0u);  // the cycle never allocates
  const Pose6 at_stop = rig.backend.last_command.table_pose_in_rig;

  const std::size_t ramp_cycles = static_cast<std::size_t>(std::lround(kSafeStopRamp_s / kDt));
  const StopTrace trace = stop(rig, 2 * ramp_cycles);
  EXPECT_EQ(trace.allocations, 0u);
  // Done once the ramp is over and the measured rates are zero: the ideal double is at rest
  // one cycle after the last ramped command (the rounding of the ramp's clock may add one).
  ASSERT_GE(trace.done_after, ramp_cycles);
  ASSERT_LE(trace.done_after, ramp_cycles + 2);

  // Tables: the command rate falls linearly from v0 to 0, never faster than v0 / T_ramp (the
  // deceleration limit the ramp promises), and the command never jumps.
  Pose6 previous = at_stop;
  PoseRate6 previous_rate = v0;
  for (std::size_t k = 0; k < trace.table_command.size(); ++k) {
    const PoseRate6 rate = (trace.table_command[k] - previous) / kDt;
    for (int i = 0; i < 6; ++i) {
      const double deceleration = std::abs(rate(i) - previous_rate(i)) / kDt;
      EXPECT_LE(deceleration, std::abs(v0(i)) / kSafeStopRamp_s * (1 + 1e-6) + 1e-9)
          << "axis " << i << " cycle " << k;
      EXPECT_LE(std::abs(rate(i)), std::abs(v0(i)) * (1 + 1e-12)) << "axis " << i;
    }
    previous = trace.table_command[k];
    previous_rate = rate;
  }
  EXPECT_LT(previous_rate.norm(), 1e-12);
  // The travel of a linear ramp from v0 to 0 over T_ramp: v0 T_ramp / 2 (2.5 mm for 0.01 m/s).
  const Pose6 travel = trace.table_command.back() - at_stop;
  for (int i = 0; i < 6; ++i) {
    EXPECT_NEAR(travel(i), 0.5 * v0(i) * kSafeStopRamp_s, 1e-12 + 1e-3 * std::abs(v0(i)) * kDt)
        << "axis " << i;
  }
  // Arm: its velocity command steps down by arm_v0 dt / T_ramp per cycle and ends at exactly 0.
  Twist6 previous_arm = arm_v0;
  for (const Twist6& v : trace.arm_command) {
    EXPECT_LE((v - previous_arm).norm(), arm_v0.norm() * kDt / kSafeStopRamp_s * (1 + 1e-9));
    previous_arm = v;
  }
  EXPECT_EQ(trace.arm_command.back(), Twist6::Zero());
  EXPECT_EQ(rig.arm_velocity, Twist6::Zero());  // what the interface publishes: at rest
  EXPECT_EQ(rig.tables.actual_rate_in_rig, PoseRate6::Zero());

  // Held: further stopping cycles (the executive calls them until every task is done) keep
  // the pose and a zero arm command.
  for (int k = 0; k < 20; ++k) {
    EXPECT_EQ(rig.task.stopping_step(rig.time), rt::StopProgress::kDone);
    EXPECT_EQ(rig.backend.last_command.table_pose_in_rig, trace.table_command.back());
    EXPECT_EQ(rig.backend.last_command.arm_velocity_W_mps, Twist6::Zero());
  }
  // The slave law's own command is not overridden: the stop keeps its ramp to itself.
  EXPECT_EQ(rig.arm_command, arm_v0);
}

TEST(RigInterface, SafeStopWaitsForLaggingTablesToComeToRest) {
  // Tables 5 cycles behind their command: the ramp ends first, the stop only when they are at
  // rest, never earlier.
  Rig rig(/*arm=*/false, /*delay_cycles=*/5);
  const PoseRate6 v0 = (PoseRate6() << 0.02, 0.0, 0.0, 0.0, 0.0, 0.0).finished();
  for (int k = 0; k < 50; ++k) rig.run(v0, Twist6::Zero());
  const std::size_t ramp_cycles = static_cast<std::size_t>(std::lround(kSafeStopRamp_s / kDt));
  const StopTrace trace = stop(rig, 2 * ramp_cycles);
  ASSERT_GE(trace.done_after, ramp_cycles + 5);
  ASSERT_LE(trace.done_after, ramp_cycles + 7);
  EXPECT_EQ(rig.tables.actual_pose_in_rig, trace.table_command.back());
}

TEST(RigInterface, APartWhoseDrivesAreOffIsLeftAloneAndTheOtherStillRamps) {
  Rig rig(/*arm=*/true);
  const PoseRate6 v0 = (PoseRate6() << 0.01, 0.0, 0.0, 0.0, 0.0, 0.0).finished();
  const Twist6 arm_v0 = (Twist6() << 0.01, 0.0, 0.0, 0.0, 0.0, 0.0).finished();
  for (int k = 0; k < 20; ++k) rig.run(v0, arm_v0);
  const Pose6 held = rig.backend.last_command.table_pose_in_rig;
  rig.backend.tables_off = true;  // e.g. a drive tripped on a following error
  const std::size_t ramp_cycles = static_cast<std::size_t>(std::lround(kSafeStopRamp_s / kDt));
  const StopTrace trace = stop(rig, 2 * ramp_cycles);
  // No command moves the tables (a ramp from nowhere would be a jump when they come back)...
  for (const Pose6& p : trace.table_command) EXPECT_EQ(p, held);
  // ...and the arm is still brought to rest along its ramp.
  ASSERT_GE(trace.done_after, ramp_cycles);
  // Half-way (cycle ramp_cycles / 2 ends at T_ramp / 2): half the speed.
  EXPECT_NEAR(trace.arm_command[ramp_cycles / 2 - 1](0), 0.5 * arm_v0(0), 1e-12);
  EXPECT_EQ(trace.arm_command.back(), Twist6::Zero());
}

// R_WS for rpy = [roll pitch yaw] (the tables' convention: yaw about z, then pitch about y,
// then roll about x, all fixed axes), written out.
Eigen::Matrix3d rotation_of_rpy(double r, double p, double y) {
  const double cr = std::cos(r), sr = std::sin(r), cp = std::cos(p), sp = std::sin(p),
               cy = std::cos(y), sy = std::sin(y);
  Eigen::Matrix3d R;
  R << cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr,  //
      sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr,   //
      -sp, cp * sr, cp * cr;
  return R;
}

TEST(RigInterface, TheFtWrenchIsTurnedFromTheSensorFrameIntoTheWorldWithTheReportedOrientation) {
  Rig rig(/*arm=*/true);
  // The tables report a 90 deg yaw (whatever they were commanded: the command stays at home),
  // so the sensor's x is the world's y and its y the world's -x.
  const Pose6 yawed = (Pose6() << 0.1, 0.2, 0.0, 0.0, 0.0, std::numbers::pi / 2).finished();
  rig.backend.reported_table_pose = &yawed;
  rig.backend.wrench_S_N << 3.0, -1.0, 2.0, 0.5, 0.25, -0.1;
  rig.run(PoseRate6::Zero(), Twist6::Zero());
  const Wrench6 expected = (Wrench6() << 1.0, 3.0, 2.0, -0.25, 0.5, -0.1).finished();
  for (int i = 0; i < 6; ++i) EXPECT_NEAR(rig.wrench_W(i), expected(i), 1e-12) << "axis " << i;

  // A general orientation, against the rotation written out.
  const Pose6 tilted = (Pose6() << 0.0, 0.0, 0.05, 0.2, -0.15, 0.4).finished();
  rig.backend.reported_table_pose = &tilted;
  rig.run(PoseRate6::Zero(), Twist6::Zero());
  const Eigen::Matrix3d R = rotation_of_rpy(0.2, -0.15, 0.4);
  const Eigen::Vector3d f = R * rig.backend.wrench_S_N.head<3>();
  const Eigen::Vector3d t = R * rig.backend.wrench_S_N.tail<3>();
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(rig.wrench_W(i), f(i), 1e-12) << "force " << i;
    EXPECT_NEAR(rig.wrench_W(3 + i), t(i), 1e-12) << "torque " << i;
  }
  // The published tables' pose is the reported one, and the logged f_s is the world wrench.
  EXPECT_EQ(rig.tables.actual_pose_in_rig, tilted);
  EXPECT_EQ(rig.signal("f_s_x_N"), rig.wrench_W(0));
  EXPECT_EQ(rig.signal("f_s_tz_Nm"), rig.wrench_W(5));
  EXPECT_EQ(rig.signal("table_yaw_rad"), 0.4);
}

TEST(RigInterface, LogsTheRigSignalsInTheirOrderAndNoTruthWithoutGroundTruth) {
  Rig rig(/*arm=*/true);
  const std::vector<std::string> expected = {"table_cmd_x_m",
                                             "table_x_m",
                                             "table_cmd_y_m",
                                             "table_y_m",
                                             "table_cmd_z_m",
                                             "table_z_m",
                                             "table_cmd_roll_rad",
                                             "table_roll_rad",
                                             "table_cmd_pitch_rad",
                                             "table_pitch_rad",
                                             "table_cmd_yaw_rad",
                                             "table_yaw_rad",
                                             "x_s_x_m",
                                             "x_s_y_m",
                                             "x_s_z_m",
                                             "x_s_roll_rad",
                                             "x_s_pitch_rad",
                                             "x_s_yaw_rad",
                                             "v_s_x_mps",
                                             "v_s_y_mps",
                                             "v_s_z_mps",
                                             "f_s_x_N",
                                             "f_s_y_N",
                                             "f_s_z_N",
                                             "f_s_tx_Nm",
                                             "f_s_ty_Nm",
                                             "f_s_tz_Nm"};
  EXPECT_EQ(rig.signals.names(), expected);  // the fake has no ground truth: no f_s_true_x_N
}

}  // namespace
}  // namespace moth::hil
