// The F/T sensor's measurement and the grip coupling it measures.
#include "plant/rig/ft_sensor.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "plant/rig/grip_coupling.h"
#include "rt/core/alloc_guard.h"

namespace moth::plant {
namespace {

using control::Vector6;
using ::testing::HasSubstr;

TEST(GripCoupling, IsKftTimesDeflectionPlusDftTimesRelativeVelocity) {
  GripCouplingModel model;  // 5e4 N/m, 300 Ns/m; 100 Nm/rad, 5 Nms/rad
  Vector6 hand_v = Vector6::Zero();
  hand_v(0) = 0.01;
  Vector6 grip_pose = Vector6::Zero();
  grip_pose(0) = 0.0998;  // the table is 0.2 mm behind the hand
  Vector6 grip_rate = Vector6::Zero();
  grip_rate(0) = 0.009;
  const Vector6 f = grip_wrench_W(model, Eigen::Vector3d(0.1, 0.0, 0.0),
                                  Eigen::Quaterniond::Identity(), hand_v, grip_pose, grip_rate);
  EXPECT_NEAR(f(0), 5e4 * 0.0002 + 300.0 * 0.001, 1e-9);  // 10 N + 0.3 N, pulling the grip
  EXPECT_NEAR(f.tail<5>().norm(), 0.0, 1e-12);
}

TEST(GripCoupling, RotationalPartUsesTheExactRotationDifference) {
  GripCouplingModel model;
  // Hand yawed 0.2 rad, grip at yaw 0.05 rad turning at 0.1 rad/s (rpy rate = omega_z here).
  const Eigen::Quaterniond hand(Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitZ()));
  Vector6 grip_pose = Vector6::Zero();
  grip_pose(5) = 0.05;
  Vector6 grip_rate = Vector6::Zero();
  grip_rate(5) = 0.1;
  const Vector6 f =
      grip_wrench_W(model, Eigen::Vector3d::Zero(), hand, Vector6::Zero(), grip_pose, grip_rate);
  EXPECT_NEAR(f(5), 100.0 * 0.15 - 5.0 * 0.1, 1e-12);
  EXPECT_NEAR(f.head<5>().norm(), 0.0, 1e-12);
}

FtSensorModel realistic() {
  FtSensorModel m;
  m.bias << 0.10, -0.06, 0.08, 0.004, -0.003, 0.002;
  m.noise_std << 0.03, 0.03, 0.03, 0.0015, 0.0015, 0.0015;
  m.resolution << 0.025, 0.025, 0.025, 0.00125, 0.00125, 0.00125;
  m.range << 660, 660, 1980, 60, 60, 60;
  m.seed = 7;
  return m;
}

TEST(FtSensor, ReadingsAreWholeCountsAroundTrueWrenchPlusBias) {
  // 40 000 samples: the mean's standard error is 0.03/200 = 1.5e-4 N; quantisation with noise
  // larger than a count is unbiased to far less (dithered). 5 standard errors as tolerance.
  // The standard deviation grows by the quantisation variance q^2/12 (Sheppard's correction).
  FtSensor sensor;
  sensor.configure(realistic());
  const Vector6 wrench = (Vector6() << 12.3, -4.0, 0.0, 0.5, 0.0, -0.25).finished();
  Vector6 sum = Vector6::Zero(), sum_sq = Vector6::Zero(), reading;
  const int n = 40000;
  for (int k = 0; k < n; ++k) {
    ASSERT_EQ(sensor.measure(wrench, reading), rt::Status::kOk);
    for (int i = 0; i < 6; ++i) {
      const double q = realistic().resolution(i);
      ASSERT_NEAR(reading(i) / q, std::round(reading(i) / q), 1e-6) << "axis " << i;
    }
    sum += reading;
    sum_sq += reading.cwiseProduct(reading);
  }
  const FtSensorModel m = realistic();
  for (int i = 0; i < 6; ++i) {
    const double mean = sum(i) / n;
    const double var = sum_sq(i) / n - mean * mean;
    const double expected_std =
        std::sqrt(m.noise_std(i) * m.noise_std(i) + m.resolution(i) * m.resolution(i) / 12.0);
    EXPECT_NEAR(mean, wrench(i) + m.bias(i), 5.0 * m.noise_std(i) / std::sqrt(n)) << "axis " << i;
    // The sample std of n Gaussian samples has relative standard error 1/sqrt(2n) = 0.35 %.
    EXPECT_NEAR(std::sqrt(var), expected_std, 0.02 * expected_std) << "axis " << i;
  }
}

TEST(FtSensor, TheSameSeedGivesTheSameReadingsAndAnotherSeedOthers) {
  FtSensor a, b, c;
  FtSensorModel m = realistic();
  a.configure(m);
  b.configure(m);
  m.seed = 8;
  c.configure(m);
  Vector6 ra, rb, rc;
  int differing = 0;
  for (int k = 0; k < 100; ++k) {
    const Vector6 w = Vector6::Constant(0.01 * k);
    ASSERT_EQ(a.measure(w, ra), rt::Status::kOk);
    ASSERT_EQ(b.measure(w, rb), rt::Status::kOk);
    ASSERT_EQ(c.measure(w, rc), rt::Status::kOk);
    ASSERT_EQ(ra, rb);
    differing += (ra != rc);
  }
  EXPECT_GT(differing, 90);
  a.reset();  // restarts the sequence
  ASSERT_EQ(a.measure(Vector6::Zero(), ra), rt::Status::kOk);
  ASSERT_EQ(b.measure(Vector6::Zero(), rb), rt::Status::kOk);  // b is 100 samples on
  FtSensor fresh;
  fresh.configure(realistic());
  Vector6 rf;
  ASSERT_EQ(fresh.measure(Vector6::Zero(), rf), rt::Status::kOk);
  EXPECT_EQ(ra, rf);
}

TEST(FtSensor, AnOverloadIsAFault) {
  FtSensor sensor;
  sensor.configure(realistic());
  Vector6 w = Vector6::Zero();
  w(2) = -2500.0;
  Vector6 reading = Vector6::Constant(-1.0);
  ASSERT_EQ(sensor.measure(w, reading), rt::Status::kFault);
  EXPECT_THAT(sensor.fault_reason(), HasSubstr("Fz = -2500 N exceeds the range +-1980 N"));
  EXPECT_EQ(reading, Vector6::Constant(-1.0));
}

TEST(FtSensor, BadModelIsAClearError) {
  FtSensorModel m = realistic();
  m.noise_std(3) = -0.1;
  FtSensor sensor;
  try {
    sensor.configure(m);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), HasSubstr("noise_std[3]"));
  }
}

TEST(FtSensor, MeasureDoesNotAllocate) {
  FtSensor sensor;
  sensor.configure(realistic());
  Vector6 reading;
  rt::AllocationCounter counter;
  for (int k = 0; k < 1000; ++k) (void)sensor.measure(Vector6::Constant(1.0), reading);
  EXPECT_EQ(counter.count(), 0u);
}

}  // namespace
}  // namespace moth::plant
