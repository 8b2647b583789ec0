#include "plant/rig/slave_arm.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "rt/core/alloc_guard.h"

namespace moth::plant {
namespace {

using control::Vector6;
using ::testing::HasSubstr;

constexpr double kDt = 0.001;

TEST(SlaveArm, WithoutLagTheVelocityIsTheCommand) {
  // The appendix's approximation v = v_c (T = 0): after n periods x = v_c n dt exactly.
  SlaveArmModel model;
  model.time_constant_s = 0.0;
  SlaveArm arm;
  arm.configure(model, kDt);
  const Vector6 v_c = (Vector6() << 0.01, -0.02, 0.005, 0.0, 0.0, 0.0).finished();
  for (int k = 0; k < 1000; ++k) ASSERT_EQ(arm.step(v_c), rt::Status::kOk);
  EXPECT_EQ(arm.velocity(), v_c);
  EXPECT_NEAR(arm.pose()(0), 0.01, 1e-15);
  EXPECT_NEAR(arm.pose()(1), -0.02, 1e-15);
}

TEST(SlaveArm, FirstOrderLagIsExactAtTheSamples) {
  // T dv/dt + v = v_c from rest: v(t) = v_c (1 - e^{-t/T}), x(t) = v_c (t - T (1 - e^{-t/T})).
  // The discretisation is exact for a held command, so only rounding separates them.
  SlaveArmModel model;
  model.time_constant_s = 0.02;
  SlaveArm arm;
  arm.configure(model, kDt);
  Vector6 v_c = Vector6::Zero();
  v_c(0) = 0.01;
  for (int k = 1; k <= 100; ++k) {
    ASSERT_EQ(arm.step(v_c), rt::Status::kOk);
    const double t = k * kDt;
    ASSERT_NEAR(arm.velocity()(0), 0.01 * (1.0 - std::exp(-t / 0.02)), 1e-15);
    ASSERT_NEAR(arm.pose()(0), 0.01 * (t - 0.02 * (1.0 - std::exp(-t / 0.02))), 1e-15);
  }
}

TEST(SlaveArm, TurnsAboutTheCommandedWorldAxis) {
  SlaveArmModel model;
  model.time_constant_s = 0.0;
  SlaveArm arm;
  arm.configure(model, kDt);
  Vector6 v_c = Vector6::Zero();
  v_c(5) = 0.5;  // 0.5 rad/s about world z for 1 s: yaw 0.5 rad
  for (int k = 0; k < 1000; ++k) ASSERT_EQ(arm.step(v_c), rt::Status::kOk);
  EXPECT_NEAR(arm.pose()(5), 0.5, 1e-12);
  EXPECT_NEAR(arm.pose()(3), 0.0, 1e-12);
  EXPECT_NEAR(arm.pose()(4), 0.0, 1e-12);
}

TEST(SlaveArm, ACommandAboveTheSpeedLimitIsAFaultNotAClamp) {
  SlaveArm arm;
  arm.configure(SlaveArmModel{}, kDt);
  Vector6 v_c = Vector6::Zero();
  v_c(1) = -0.3;  // limit 0.25 m/s
  ASSERT_EQ(arm.step(v_c), rt::Status::kFault);
  EXPECT_THAT(arm.fault_reason(), HasSubstr("commanded y speed -0.3 m/s exceeds the limit 0.25"));
  EXPECT_EQ(arm.pose(), Vector6::Zero());  // nothing moved
  v_c.setZero();
  EXPECT_EQ(arm.step(v_c), rt::Status::kFault);  // stays faulted until reset
  arm.reset(Vector6::Zero());
  EXPECT_EQ(arm.step(v_c), rt::Status::kOk);
}

TEST(SlaveArm, BadModelIsAClearError) {
  SlaveArmModel model;
  model.time_constant_s = -0.01;
  SlaveArm arm;
  try {
    arm.configure(model, kDt);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), HasSubstr("time_constant_s"));
  }
  model = SlaveArmModel{};
  model.max_speed(4) = 0.0;
  EXPECT_THROW(arm.configure(model, kDt), std::invalid_argument);
}

TEST(SlaveArm, StepDoesNotAllocate) {
  SlaveArm arm;
  arm.configure(SlaveArmModel{}, kDt);
  Vector6 v_c = (Vector6() << 0.01, 0.0, 0.0, 0.01, 0.02, 0.03).finished();
  rt::AllocationCounter counter;
  for (int k = 0; k < 1000; ++k) (void)arm.step(v_c);
  EXPECT_EQ(counter.count(), 0u);
}

}  // namespace
}  // namespace moth::plant
