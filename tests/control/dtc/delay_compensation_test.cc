// Delay-time compensation: the table command is the payload pose predicted over the delay.
#include "control/dtc/delay_compensation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <deque>
#include <numbers>
#include <stdexcept>
#include <string>

#include "control/math/pose6.h"
#include "rt/core/alloc_guard.h"

namespace moth::control {
namespace {

PayloadModel payload_4500() {  // thesis Table 2.3
  PayloadModel model;
  model.mass_kg = 4500.0;
  model.inertia_B_kgm2 = Eigen::Vector3d(67.22, 68.42, 68.46).asDiagonal();
  return model;
}

TEST(DelayCompensation, OffCommandsTheCurrentPose) {
  const PayloadModel payload = payload_4500();
  PayloadState state;
  state.p_WB_m << 0.1, 0.2, 0.3;
  state.v_WB_W_mps << 0.01, 0.0, 0.0;
  state.quat_WB = quat_of_rpy(Eigen::Vector3d(0.01, 0.02, 0.03));
  DelayCompensationModel model;
  model.enabled = false;
  model.delay_s = 0.01;
  TableCommand out;
  table_command(model, payload, state, Wrench{}, out);
  EXPECT_LT((out.pose - pose6_of(state)).norm(), 1e-15);
  EXPECT_NEAR(out.velocity(0), 0.01, 1e-15);
}

TEST(DelayCompensation, PredictsFreeMotionAlongTheDelay) {
  // Constant velocity and a spin about z: the prediction is p + v*tau and yaw + w*tau.
  const PayloadModel payload = payload_4500();
  PayloadState state;
  state.p_WB_m << 0.1, 0.2, 0.3;
  state.v_WB_W_mps << 0.01, -0.02, 0.005;
  state.w_WB_B_radps << 0.0, 0.0, 0.05;
  DelayCompensationModel model;
  model.enabled = true;
  model.delay_s = 0.0075;  // not a whole number of prediction steps: the last one is shorter
  TableCommand out;
  table_command(model, payload, state, Wrench{}, out);
  EXPECT_LT((out.pose.head<3>() - (state.p_WB_m + 0.0075 * state.v_WB_W_mps)).norm(), 1e-15);
  EXPECT_NEAR(out.pose(5), 0.05 * 0.0075, 1e-15);
  EXPECT_NEAR(out.velocity(5), 0.05, 1e-12);
}

TEST(DelayCompensation, PredictsUnderTheHeldWrench) {
  // Semi-implicit Euler steps of h under a constant force: p + v*tau + a/2*tau*(tau + h).
  const PayloadModel payload = payload_4500();
  PayloadState state;
  state.v_WB_W_mps << 0.01, 0.0, 0.0;
  Wrench wrench;
  wrench.force_W_N << 45.0, -9.0, 0.0;
  DelayCompensationModel model;
  model.enabled = true;
  model.delay_s = 0.004;
  model.prediction_step_s = 0.001;
  TableCommand out;
  table_command(model, payload, state, wrench, out);
  const Eigen::Vector3d a = wrench.force_W_N / payload.mass_kg;
  const Eigen::Vector3d expected = 0.004 * state.v_WB_W_mps + 0.5 * a * 0.004 * 0.005;
  EXPECT_LT((out.pose.head<3>() - expected).norm(), 1e-16);
  EXPECT_LT((out.velocity.head<3>() - (state.v_WB_W_mps + a * 0.004)).norm(), 1e-15);
}

TEST(DelayCompensation, EachTableGetsItsOwnHorizon) {
  const PayloadModel payload = payload_4500();
  PayloadState state;
  state.v_WB_W_mps << 0.01, 0.02, 0.03;
  state.w_WB_B_radps << 0.1, 0.0, 0.0;
  DelayCompensationModel model;
  model.enabled = true;
  model.delay_s = 0.008;       // X-Y table
  model.hexa_delay_s = 0.003;  // HEXA
  TableCommand out;
  table_command(model, payload, state, Wrench{}, out);
  EXPECT_NEAR(out.pose(0), 0.01 * 0.008, 1e-15);
  EXPECT_NEAR(out.pose(1), 0.02 * 0.008, 1e-15);
  EXPECT_NEAR(out.pose(2), 0.03 * 0.003, 1e-15);  // z is the HEXA's
  EXPECT_NEAR(out.pose(3), 0.1 * 0.003, 1e-15);
}

// A 1-D payload against an undamped one-sided spring wall, the force measured from where a pure
// transport delay of n samples has put the table. Returns the CoR |v_out| / |v_in|.
double cor_through_delay(int delay_samples, bool compensate) {
  PayloadModel payload;
  payload.mass_kg = 300.0;  // the CoR check of control/dtc/README.md: 300 kg, 3 Hz contact
  payload.inertia_B_kgm2 = Eigen::Vector3d(2.0, 2.0, 2.0).asDiagonal();
  const double wn = 2 * std::numbers::pi * 3.0;
  const double k = payload.mass_kg * wn * wn;
  const double dt = 0.001;
  PayloadState state;
  state.p_WB_m.x() = -0.002;
  const double v_in = 0.05;
  state.v_WB_W_mps.x() = v_in;
  DelayCompensationModel model;
  model.enabled = compensate;
  model.delay_s = delay_samples * dt;
  std::deque<double> line(static_cast<std::size_t>(delay_samples) + 1, state.p_WB_m.x());
  double table_x = state.p_WB_m.x();
  bool touched = false;
  for (int i = 0; i < 5000; ++i) {
    Wrench wrench;
    wrench.force_W_N.x() = table_x > 0.0 ? -k * table_x : 0.0;
    touched = touched || table_x > 0.0;
    if (touched && table_x <= 0.0 && state.p_WB_m.x() < 0.0) break;
    step_payload(payload, state, wrench, dt);
    TableCommand out;
    table_command(model, payload, state, wrench, out);
    line.push_back(out.pose(0));
    line.pop_front();
    table_x = line.front();
  }
  return std::abs(state.v_WB_W_mps.x()) / v_in;
}

TEST(DelayCompensation, RemovesTheEnergyADelayInjects) {
  // Uncompensated: exp(pi*wn*tau/2) (first order in wn*tau; the neglected terms are ~(wn*tau)^2
  // of the exponent, below 0.5 % at 10 ms). Compensated: 1 within 1 % (the residual is third
  // order in tau plus the force change over the prediction).
  const double wn = 2 * std::numbers::pi * 3.0;
  for (const int n : {3, 10}) {
    const double tau = n * 0.001;
    const double predicted = std::exp(std::numbers::pi * wn * tau / 2);
    const double cor_off = cor_through_delay(n, false);
    const double cor_on = cor_through_delay(n, true);
    EXPECT_NEAR(cor_off, predicted, 0.005 * predicted) << "n=" << n;
    EXPECT_NEAR(cor_on, 1.0, 0.01) << "n=" << n;
  }
  EXPECT_NEAR(cor_through_delay(3, false), 1.093, 0.001);  // exp(pi*wn*tau/2) at 3 ms
  EXPECT_NEAR(cor_through_delay(0, false), 1.0, 1e-3);     // the loop itself adds no energy
}

std::string error_of(const DelayCompensationModel& model) {
  try {
    validate(model);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(DelayCompensation, RejectsNegativeDelay) {
  DelayCompensationModel model;
  model.enabled = true;
  model.delay_s = -0.001;
  EXPECT_NE(error_of(model).find("compensation.delay_s: expected a delay in [0, 1] s, got -0.001"),
            std::string::npos)
      << error_of(model);
  model.delay_s = 0.003;
  EXPECT_EQ(error_of(model), "");
  model.hexa_delay_s = std::nan("");
  EXPECT_NE(error_of(model).find("compensation.hexa_delay_s"), std::string::npos);
  model.hexa_delay_s = -1.0;  // "same as delay_s"
  model.prediction_step_s = 0.0;
  EXPECT_NE(error_of(model).find("prediction_step_s"), std::string::npos);
}

TEST(DelayCompensation, DoesNotAllocate) {
  const PayloadModel payload = payload_4500();
  PayloadState state;
  state.v_WB_W_mps << 0.01, 0.0, 0.0;
  state.w_WB_B_radps << 0.01, 0.02, 0.0;
  Wrench wrench;
  wrench.force_W_N << 10, 0, 0;
  DelayCompensationModel model;
  model.enabled = true;
  model.delay_s = 0.0076;
  model.hexa_delay_s = 0.003;
  TableCommand out;
  rt::AllocationCounter counter;
  for (int i = 0; i < 100; ++i) table_command(model, payload, state, wrench, out);
  EXPECT_EQ(counter.count(), 0u);
  EXPECT_TRUE(out.pose.allFinite());
}

}  // namespace
}  // namespace moth::control
