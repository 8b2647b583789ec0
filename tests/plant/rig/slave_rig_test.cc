// The slave side of the rig as a whole: arm, grip coupling and F/T sensor, with the grip where
// a table servo (stepped first, as in a scenario) puts it.
#include "plant/rig/slave_rig.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "plant/rig/table_servo.h"
#include "rt/core/alloc_guard.h"

namespace moth::plant {
namespace {

using control::Vector6;
using ::testing::HasSubstr;

constexpr double kDt = 0.001;

SlaveRigModel ideal_rig() {
  SlaveRigModel m;
  m.arm.time_constant_s = 0.0;
  return m;  // sensor without bias, noise or quantisation
}

TEST(SlaveRig, AtRestTheReadingIsTheBias) {
  SlaveRigModel m = ideal_rig();
  m.ft.bias << 0.1, 0.2, 0.3, 0.01, 0.02, 0.03;
  SlaveRig rig;
  rig.configure(m, kDt);
  EXPECT_EQ(rig.ft_reading_S(), m.ft.bias);
  ASSERT_EQ(rig.step(Vector6::Zero(), Vector6::Zero(), Vector6::Zero()), rt::Status::kOk);
  EXPECT_EQ(rig.ft_reading_S(), m.ft.bias);
}

TEST(SlaveRig, AHeldGripMeasuresTheArmsPullThroughTheStiffness) {
  SlaveRig rig;
  rig.configure(ideal_rig(), kDt);
  Vector6 v_c = Vector6::Zero();
  v_c(0) = 0.01;
  for (int k = 0; k < 100; ++k) {
    ASSERT_EQ(rig.step(v_c, Vector6::Zero(), Vector6::Zero()), rt::Status::kOk);
  }
  // 1 mm of deflection at 5e4 N/m, and the arm still moving at 0.01 m/s through 300 Ns/m.
  EXPECT_NEAR(rig.ft_reading_S()(0), 5e4 * 0.001 + 300.0 * 0.01, 1e-9);
  EXPECT_NEAR(rig.true_wrench_W()(0), rig.ft_reading_S()(0), 1e-12);
}

TEST(SlaveRig, TablesThatLagTheMotionByTdLoadTheSensorWithKTimesVTimesTd) {
  // The tables follow the hand exactly but Td late: in a steady ramp at v the grip is v Td
  // behind the hand and moves at the same speed, so f = K_ft v Td (the force that delay-time
  // compensation removes). 5e4 * 0.01 * 0.005 = 2.5 N; the ramp is reproduced exactly by the
  // linear-interpolating transport delay, so only rounding remains.
  TableServoModel tm;
  tm.xy_response.transport_delay_s = 0.005;
  tm.hexa_response.transport_delay_s = 0.005;
  TableServo tables;
  tables.configure(tm, kDt);
  SlaveRig rig;
  rig.configure(ideal_rig(), kDt);
  Vector6 v_c = Vector6::Zero();
  v_c(0) = 0.01;
  for (int k = 0; k < 200; ++k) {
    Vector6 next = rig.arm().pose();
    next(0) += 0.01 * kDt;  // where the hand is at the end of this period
    ASSERT_EQ(tables.step(next), rt::Status::kOk);
    ASSERT_EQ(rig.step(v_c, tables.actual_pose(), tables.actual_velocity()), rt::Status::kOk);
  }
  EXPECT_NEAR(rig.ft_reading_S()(0), 2.5, 1e-9);
}

TEST(SlaveRig, TheReadingIsInTheSensorFrameThatTurnsWithTheGrip) {
  SlaveRig rig;
  rig.configure(ideal_rig(), kDt);
  Vector6 pose = Vector6::Zero();
  pose(5) = 0.2;  // grip (and hand) yawed by 0.2 rad
  rig.reset(pose);
  Vector6 v_c = Vector6::Zero();
  v_c(0) = 0.01;  // the hand pulls along world x
  for (int k = 0; k < 100; ++k) ASSERT_EQ(rig.step(v_c, pose, Vector6::Zero()), rt::Status::kOk);
  const double fx_W = rig.true_wrench_W()(0);
  EXPECT_GT(fx_W, 40.0);
  // f_S = Rz(0.2)^T f_W.
  EXPECT_NEAR(rig.ft_reading_S()(0), std::cos(0.2) * fx_W, 1e-9);
  EXPECT_NEAR(rig.ft_reading_S()(1), -std::sin(0.2) * fx_W, 1e-9);
}

TEST(SlaveRig, APartsFaultIsReportedWithItsReason) {
  SlaveRig rig;
  rig.configure(ideal_rig(), kDt);
  Vector6 v_c = Vector6::Zero();
  v_c(0) = 1.0;
  ASSERT_EQ(rig.step(v_c, Vector6::Zero(), Vector6::Zero()), rt::Status::kFault);
  EXPECT_THAT(rig.fault_reason(), HasSubstr("slave arm"));
  SlaveRigModel m = ideal_rig();
  m.ft.range.setConstant(5.0);
  rig.configure(m, kDt);
  v_c(0) = 0.01;
  rt::Status s = rt::Status::kOk;
  for (int k = 0; k < 100 && s == rt::Status::kOk; ++k) {
    s = rig.step(v_c, Vector6::Zero(), Vector6::Zero());
  }
  EXPECT_EQ(s, rt::Status::kFault);
  EXPECT_THAT(rig.fault_reason(), HasSubstr("F/T sensor overload: Fx"));
}

TEST(SlaveRig, StepDoesNotAllocate) {
  SlaveRigModel m = ideal_rig();
  m.ft.noise_std.setConstant(0.01);
  m.ft.resolution.setConstant(0.001);
  SlaveRig rig;
  rig.configure(m, kDt);
  Vector6 v_c = Vector6::Zero();
  v_c(0) = 0.01;
  Vector6 grip = Vector6::Zero();
  Vector6 rate = Vector6::Zero();
  rate(0) = 0.01;
  rt::AllocationCounter counter;
  for (int k = 0; k < 1000; ++k) {
    grip(0) += 0.01 * kDt;
    (void)rig.step(v_c, grip, rate);
  }
  EXPECT_EQ(counter.count(), 0u);
}

}  // namespace
}  // namespace moth::plant
