#include "control/delay/delay_line.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>
#include <stdexcept>

#include "rt/core/alloc_guard.h"

namespace moth::control {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;

struct Sample {  // the shape of an uplink sample: fixed-size Eigen members
  Eigen::Matrix<double, 6, 1> force_N{Eigen::Matrix<double, 6, 1>::Zero()};
  double stamp{-1.0};
};

TEST(DelayLine, DelaysByExactlyNSamples) {
  // 5 s at 1 kHz (HILS 2): what comes out at cycle k is what went in at k - 5000, and the
  // initial fill before that. Exact equality: samples are copied, never interpolated.
  DelayLine<Sample> line;
  Sample initial;
  initial.stamp = -7.0;
  line.configure(5.0, 0.001, initial);
  ASSERT_EQ(line.delay_samples(), 5000u);
  for (int k = 0; k < 12000; ++k) {
    Sample in;
    in.stamp = k;
    in.force_N.setConstant(0.5 * k);
    const Sample& out = line.push(in);
    if (k < 5000) {
      ASSERT_EQ(out.stamp, -7.0) << "cycle " << k;
      ASSERT_FALSE(line.filled());
    } else {
      ASSERT_EQ(out.stamp, k - 5000) << "cycle " << k;
      ASSERT_EQ(out.force_N(3), 0.5 * (k - 5000));
      ASSERT_TRUE(line.filled());
    }
  }
}

TEST(DelayLine, ZeroDelayPassesEachSampleThroughInTheSameCycle) {
  DelayLine<Sample> line;
  line.configure(0.0, 0.001, Sample{});
  EXPECT_EQ(line.delay_samples(), 0u);
  for (int k = 0; k < 10; ++k) {
    Sample in;
    in.stamp = k;
    EXPECT_EQ(line.push(in).stamp, k);
  }
}

TEST(DelayLine, OneSampleDelay) {
  DelayLine<double> line;
  line.configure(0.002, 0.002, 42.0);
  EXPECT_EQ(line.push(1.0), 42.0);
  EXPECT_EQ(line.push(2.0), 1.0);
  EXPECT_EQ(line.push(3.0), 2.0);
}

TEST(DelayLine, TenSecondsAndMoreAreSupported) {
  DelayLine<double> line;
  line.configure(10.0, 0.001, 0.0);
  EXPECT_EQ(line.delay_samples(), 10000u);
  line.configure(60.0, 0.001, 0.0);
  EXPECT_EQ(line.delay_samples(), 60000u);
}

TEST(DelayLine, NegativeDelayIsAClearError) {
  DelayLine<double> line;
  try {
    line.configure(-0.5, 0.001, 0.0, "teleop.delay_s");
    FAIL() << "a negative delay was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), AllOf(HasSubstr("teleop.delay_s"), HasSubstr(">= 0"), HasSubstr("-0.5")));
  }
}

TEST(DelayLine, ADelayThatIsNotAWholeNumberOfPeriodsIsRefusedNotRounded) {
  DelayLine<double> line;
  EXPECT_THROW(line.configure(0.0015, 0.001, 0.0), std::invalid_argument);
  try {
    (void)delay_samples(0.0015, 0.001, "uplink");
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), AllOf(HasSubstr("uplink"), HasSubstr("whole number of periods")));
  }
  // Decimal delays that are whole in periods pass despite binary rounding (5.0 / 0.001).
  EXPECT_EQ(delay_samples(5.0, 0.001), 5000u);
  EXPECT_EQ(delay_samples(0.3, 0.001), 300u);
}

TEST(DelayLine, OtherBadInputIsRefused) {
  EXPECT_THROW((void)delay_samples(std::nan(""), 0.001), std::invalid_argument);
  EXPECT_THROW((void)delay_samples(kMaxDelay_s + 1.0, 0.001), std::invalid_argument);
  EXPECT_THROW((void)delay_samples(1.0, 0.0), std::invalid_argument);
  EXPECT_THROW((void)delay_samples(1.0, -0.001), std::invalid_argument);
}

TEST(DelayLine, PushAndResetDoNotAllocate) {
  DelayLine<Sample> line;
  line.configure(5.0, 0.001, Sample{});
  Sample in;
  double sum = 0.0;
  rt::AllocationCounter counter;
  for (int k = 0; k < 20000; ++k) {
    in.stamp = k;
    sum += line.push(in).stamp;
  }
  line.reset(Sample{});
  EXPECT_EQ(counter.count(), 0u);
  EXPECT_GT(sum, 0.0);
}

}  // namespace
}  // namespace moth::control
