// The X-Y + HEXA table servo: response delay (transport + low-order lag), split, limit faults.
#include "plant/rig/table_servo.h"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <numbers>
#include <stdexcept>
#include <string>

#include "rt/core/alloc_guard.h"

namespace moth::plant {
namespace {

using control::Pose6;

constexpr double kDt = 0.001;

ServoResponseModel pure_delay(double delay_s) {
  ServoResponseModel r;
  r.transport_delay_s = delay_s;
  return r;
}

ServoResponseModel first_order(double delay_s, double tc_s) {
  ServoResponseModel r;
  r.transport_delay_s = delay_s;
  r.dynamics = ServoResponseModel::Dynamics::kFirstOrder;
  r.time_constant_s = tc_s;
  return r;
}

ServoResponseModel second_order(double delay_s, double fn_hz, double zeta) {
  ServoResponseModel r;
  r.transport_delay_s = delay_s;
  r.dynamics = ServoResponseModel::Dynamics::kSecondOrder;
  r.natural_frequency_hz = fn_hz;
  r.damping_ratio = zeta;
  return r;
}

TEST(ServoAxis, WholeSampleTransportDelayShiftsExactly) {
  ServoAxis axis;
  axis.configure(pure_delay(0.003), kDt);  // 3 periods, not 2.9999...
  double u[200];
  for (int k = 0; k < 200; ++k) u[k] = std::sin(0.37 * k) + 0.1 * k;
  for (int k = 0; k < 200; ++k) {
    axis.step(u[k]);
    const double expected = k >= 3 ? u[k - 3] : 0.0;
    EXPECT_EQ(axis.position(), expected) << "k=" << k;
  }
}

TEST(ServoAxis, FractionalDelayIsExactForARamp) {
  ServoAxis axis;
  axis.configure(pure_delay(0.0025), kDt);
  const double slope = 0.02;  // m/s
  for (int k = 0; k < 50; ++k) {
    axis.step(slope * (k + 1) * kDt);
    if (k > 5) {
      EXPECT_NEAR(axis.position(), slope * ((k + 1) * kDt - 0.0025), 1e-15);
      EXPECT_NEAR(axis.velocity(), slope, 1e-12);
    }
  }
}

// A ramp through a delay plus lag settles to lagging by exactly effective_delay_s (the
// first-order-hold discretisation is exact for a ramp).
double ramp_lag_s(const ServoResponseModel& response) {
  ServoAxis axis;
  axis.configure(response, kDt);
  const double slope = 0.01;
  const int steps = 3000;
  for (int k = 0; k < steps; ++k) axis.step(slope * (k + 1) * kDt);
  return (slope * steps * kDt - axis.position()) / slope;
}

TEST(ServoAxis, RampLagsByTheEffectiveDelay) {
  const ServoResponseModel r1 = first_order(0.002, 0.0015);
  EXPECT_NEAR(effective_delay_s(r1), 0.0035, 1e-15);
  EXPECT_NEAR(ramp_lag_s(r1), 0.0035, 1e-10);
  const ServoResponseModel r2 = second_order(0.002, 40.0, 0.7);
  EXPECT_NEAR(effective_delay_s(r2), 0.002 + 1.4 / (2 * std::numbers::pi * 40.0), 1e-15);
  EXPECT_NEAR(ramp_lag_s(r2), effective_delay_s(r2), 1e-10);
}

// Steady-state response to a sine against G(jw) e^{-jwTd}. The first-order hold turns the
// sampled sine into chords (error <= (w*dt)^2/8 of the amplitude), and a fractional transport
// delay interpolates on those chords once more: bound (w*dt)^2/4 (6e-4 at 8 Hz).
void expect_frequency_response(const ServoResponseModel& response, std::complex<double> g,
                               double f_hz) {
  ServoAxis axis;
  axis.configure(response, kDt);
  const double w = 2 * std::numbers::pi * f_hz;
  const std::complex<double> h =
      g * std::exp(std::complex<double>(0, -w * response.transport_delay_s));
  double worst = 0.0;
  for (int k = 0; k < 4000; ++k) {
    const double t = (k + 1) * kDt;
    axis.step(std::sin(w * t));
    if (t > 2.0) {
      const double expected = std::abs(h) * std::sin(w * t + std::arg(h));
      worst = std::max(worst, std::abs(axis.position() - expected));
    }
  }
  EXPECT_LT(worst, (w * kDt) * (w * kDt) / 4.0 + 1e-9) << "f=" << f_hz;
}

TEST(ServoAxis, SineResponseMatchesTransferFunction) {
  for (const double f : {1.0, 3.0, 8.0}) {
    const double w = 2 * std::numbers::pi * f;
    const std::complex<double> s(0, w);
    expect_frequency_response(first_order(0.002, 0.001), 1.0 / (1.0 + s * 0.001), f);
    const double wn = 2 * std::numbers::pi * 40.0;
    expect_frequency_response(second_order(0.0013, 40.0, 0.7),
                              wn * wn / (s * s + 2 * 0.7 * wn * s + wn * wn), f);
  }
}

TableServoModel rig_model() {
  TableServoModel model;
  model.xy_response = second_order(0.002, 40.0, 0.7);
  model.hexa_response = first_order(0.002, 0.001);
  return model;
}

TEST(TableServo, SplitsTranslationToXyAndTheRestToHexa) {
  TableServoModel model;  // no delay: the split is visible at once
  TableServo servo;
  servo.configure(model, kDt);
  Pose6 pose;
  pose << 0.3, -0.2, 0.05, 0.1, -0.1, 0.2;
  servo.reset(pose);
  Pose6 command = pose;
  command(0) += 1e-4;
  command(5) -= 1e-4;
  ASSERT_EQ(servo.step(command), rt::Status::kOk) << servo.fault_reason();
  EXPECT_EQ(servo.xy_actual_m(), Eigen::Vector2d(command(0), command(1)));
  EXPECT_EQ(servo.hexa_actual().head<2>(), Eigen::Vector2d::Zero());
  EXPECT_EQ(servo.hexa_actual().tail<4>(), command.tail<4>());
  EXPECT_EQ(servo.actual_pose(), command);
  EXPECT_NEAR(servo.actual_velocity()(0), 1e-4 / kDt, 1e-9);
  EXPECT_NEAR(servo.actual_velocity()(5), -1e-4 / kDt, 1e-9);
}

TEST(TableServo, ReportsTheTruthTheCalibrationMustFind) {
  TableServo servo;
  servo.configure(rig_model(), kDt);
  EXPECT_NEAR(servo.xy_delay_s(), 0.002 + 1.4 / (2 * std::numbers::pi * 40.0), 1e-15);
  EXPECT_NEAR(servo.hexa_delay_s(), 0.003, 1e-15);
}

TEST(TableServo, WorkspaceLimitIsAFaultNotAClamp) {
  TableServo servo;
  servo.configure(rig_model(), kDt);
  Pose6 pose = Pose6::Zero();
  pose(0) = 0.99955;
  servo.reset(pose);
  Pose6 command = pose;
  int k = 0;
  rt::Status status = rt::Status::kOk;
  for (; k < 100 && status == rt::Status::kOk; ++k) {
    command(0) += 1e-4;  // 0.1 m/s, inside the speed limit; crosses 1 m at step 5
    status = servo.step(command);
  }
  ASSERT_EQ(status, rt::Status::kFault);
  EXPECT_EQ(k, 5);
  const std::string reason = servo.fault_reason();
  EXPECT_NE(reason.find("xy table axis x: commanded position 1.00005 m"), std::string::npos)
      << reason;
  EXPECT_NE(reason.find("outside the workspace [-1, 1] m"), std::string::npos) << reason;
  // Not clamped: the servo holds its last state, and stays faulted.
  const Pose6 held = servo.actual_pose();
  EXPECT_LT(held(0), 1.0);
  EXPECT_EQ(servo.step(pose), rt::Status::kFault);
  EXPECT_EQ(servo.actual_pose(), held);
  servo.reset(pose);
  EXPECT_FALSE(servo.faulted());
}

TEST(TableServo, HexaLimitsAreItsOwn) {
  TableServo servo;
  servo.configure(rig_model(), kDt);
  Pose6 pose = Pose6::Zero();
  pose(3) = 0.2599;  // roll near the HEXA's 0.26 rad limit
  servo.reset(pose);
  Pose6 command = pose;
  command(3) = 0.2601;
  ASSERT_EQ(servo.step(command), rt::Status::kFault);
  EXPECT_NE(std::string(servo.fault_reason()).find("hexa axis roll: commanded position 0.2601 rad"),
            std::string::npos)
      << servo.fault_reason();
}

TEST(TableServo, SpeedLimitIsAFault) {
  TableServo servo;
  servo.configure(rig_model(), kDt);
  Pose6 command = Pose6::Zero();
  command(2) = 0.001;  // 1 mm in 1 ms = 1 m/s on HEXA z (limit 0.2 m/s)
  ASSERT_EQ(servo.step(command), rt::Status::kFault);
  EXPECT_NE(std::string(servo.fault_reason()).find("hexa axis z: commanded speed 1 m/s exceeds"),
            std::string::npos)
      << servo.fault_reason();
}

TEST(TableServo, OvershootPastTheWorkspaceIsAFault) {
  // An underdamped XY response overshoots a command that sits just inside the limit.
  TableServoModel model = rig_model();
  model.xy_response = second_order(0.0, 20.0, 0.2);
  TableServo servo;
  servo.configure(model, kDt);
  Pose6 pose = Pose6::Zero();
  pose(1) = 0.95;
  servo.reset(pose);
  Pose6 command = pose;
  rt::Status status = rt::Status::kOk;
  for (int k = 0; k < 1000 && status == rt::Status::kOk; ++k) {
    command(1) = std::min(0.9999, command(1) + 4e-4);
    status = servo.step(command);
  }
  ASSERT_EQ(status, rt::Status::kFault);
  EXPECT_NE(std::string(servo.fault_reason()).find("xy table axis y: actual position"),
            std::string::npos)
      << servo.fault_reason();
}

std::string error_of(const TableServoModel& model) {
  try {
    TableServo servo;
    servo.configure(model, kDt);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(TableServo, RejectsBadModel) {
  TableServoModel model = rig_model();
  model.xy_response.transport_delay_s = -0.001;
  EXPECT_NE(error_of(model).find("xy_response.transport_delay_s: expected a non-negative number"),
            std::string::npos);
  model = rig_model();
  model.hexa_response.time_constant_s = 0.0;
  EXPECT_NE(error_of(model).find("hexa_response.time_constant_s: expected a positive"),
            std::string::npos);
  model = rig_model();
  model.xy_min_m(1) = 2.0;
  EXPECT_NE(error_of(model).find("xy limits[1]: expected min < max"), std::string::npos);
  model = rig_model();
  model.hexa_max_speed(4) = 0.0;
  EXPECT_NE(error_of(model).find("hexa limits[4] max speed"), std::string::npos);
}

TEST(TableServo, StepDoesNotAllocate) {
  TableServo servo;
  servo.configure(rig_model(), kDt);
  Pose6 command = Pose6::Zero();
  rt::AllocationCounter counter;
  for (int k = 0; k < 200; ++k) {
    command(0) = 0.01 * std::sin(0.01 * k);
    command(5) = 0.01 * std::cos(0.01 * k) - 0.01;
    if (servo.step(command) != rt::Status::kOk) break;
  }
  EXPECT_EQ(counter.count(), 0u);
  EXPECT_FALSE(servo.faulted()) << servo.fault_reason();
}

TEST(TableServo, FaultPathDoesNotAllocate) {
  // The error path runs on the RT cycle too (rt/README.md, "The cycle"), and exactly when timing
  // is worst: formatting the reason into the fixed fault text must not touch the heap either.
  TableServo servo;
  servo.configure(rig_model(), kDt);
  Pose6 command = Pose6::Zero();
  command(2) = 10.0;  // far outside the HEXA's z workspace
  rt::AllocationCounter counter;
  const rt::Status first = servo.step(command);
  const rt::Status latched = servo.step(Pose6::Zero());
  EXPECT_EQ(counter.count(), 0u);
  EXPECT_EQ(first, rt::Status::kFault);
  EXPECT_EQ(latched, rt::Status::kFault);
  EXPECT_NE(std::string(servo.fault_reason()).find("outside the workspace"), std::string::npos);
}

}  // namespace
}  // namespace moth::plant
