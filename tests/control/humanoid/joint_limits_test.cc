// Eq. 4.14-4.16: phi_ddot = 0 is feasible whenever the robot is inside its limits, the bounds
// never cross, and the integrated reference stays in the torque window.
#include "control/humanoid/joint_limits.h"

#include <gtest/gtest.h>

#include <random>

#include "humanoid_test_util.h"

namespace moth::control::humanoid::testing {
namespace {

class JointLimits : public ::testing::TestWithParam<const char*> {};

TEST_P(JointLimits, ZeroAccelerationFeasibleInsideLimits) {
  const GeneratorModel m = make_model(GetParam(), config_of(GeneratorKind::kQp));
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  Eigen::VectorXd phi(m.n), phi_dot(m.n), lb(m.n), ub(m.n);
  for (int trial = 0; trial < 2000; ++trial) {
    for (int j = 0; j < m.n; ++j) {
      // Endpoints included: a joint at its limit or at full speed is still inside.
      phi[j] = m.position_min[j] + unit(rng) * (m.position_max[j] - m.position_min[j]);
      if (trial % 10 == 0) phi[j] = (j % 2 == 0) ? m.position_max[j] : m.position_min[j];
      phi_dot[j] = (2.0 * unit(rng) - 1.0) * m.velocity_max[j];
      if (trial % 10 == 1) phi_dot[j] = m.velocity_max[j];
    }
    joint_acceleration_bounds(m, phi, phi_dot, lb, ub);
    for (int j = 0; j < m.n; ++j) {
      ASSERT_LE(lb[j], 0.0) << "joint " << m.robot.joint_name[j] << " trial " << trial;
      ASSERT_GE(ub[j], 0.0) << "joint " << m.robot.joint_name[j] << " trial " << trial;
    }
  }
}

TEST_P(JointLimits, BoundsOrderedOutsideLimitsAndPointBack) {
  const GeneratorModel m = make_model(GetParam(), config_of(GeneratorKind::kQp));
  Eigen::VectorXd phi(m.n), phi_dot = Eigen::VectorXd::Zero(m.n), lb(m.n), ub(m.n);
  // 0.5 rad beyond the upper limit at rest: both sides demand a negative acceleration.
  phi = m.position_max.array() + 0.5;
  joint_acceleration_bounds(m, phi, phi_dot, lb, ub);
  for (int j = 0; j < m.n; ++j) {
    EXPECT_LE(lb[j], ub[j]);
    EXPECT_LT(ub[j], 0.0) << m.robot.joint_name[j];
  }
  // Far too fast upward in the middle of the range: the upper side brakes.
  phi = 0.5 * (m.position_min + m.position_max);
  phi_dot = 3.0 * m.velocity_max;
  joint_acceleration_bounds(m, phi, phi_dot, lb, ub);
  for (int j = 0; j < m.n; ++j) {
    EXPECT_LE(lb[j], ub[j]);
    EXPECT_LT(lb[j], 0.0);
    EXPECT_LT(ub[j], 0.0) << m.robot.joint_name[j];
  }
}

TEST_P(JointLimits, ReferenceStaysInTorqueWindow) {
  const GeneratorModel m = make_model(GetParam(), config_of(GeneratorKind::kQp));
  const Eigen::VectorXd phi = 0.5 * (m.position_min + m.position_max);
  Eigen::VectorXd ref = phi, ref_dot = Eigen::VectorXd::Zero(m.n);
  const Eigen::VectorXd push = Eigen::VectorXd::Constant(m.n, 1e4);  // rad/s^2, absurd
  for (int k = 0; k < 100; ++k) integrate_reference(m, phi, push, ref, ref_dot);
  for (int j = 0; j < m.n; ++j) {
    const double window = m.tau_max_Nm[j] / m.servo_gain[j];
    const double hi = std::min(phi[j] + window, m.position_max[j]);
    EXPECT_NEAR(ref[j], hi, 1e-12) << m.robot.joint_name[j];
    // eq. 4.13 with this reference: |tau| <= tau_max.
    EXPECT_LE(m.servo_gain[j] * (ref[j] - phi[j]), m.tau_max_Nm[j] * (1.0 + 1e-12));
    EXPECT_NEAR(ref_dot[j], 0.0, 1e-9);  // no wind-up once clamped
  }
}

// A narrower torque window (the ankles', sole_support.h) is the window eq. 4.14 enforces: pushed
// either way, the reference stops where P (phi_ref - phi) meets it, and eq. 4.16's bounds
// then leave no room past it.
TEST_P(JointLimits, NarrowedTorqueWindowIsEnforced) {
  const GeneratorModel m = make_model(GetParam(), config_of(GeneratorKind::kQp));
  const Eigen::VectorXd phi = 0.5 * (m.position_min + m.position_max);
  const Eigen::VectorXd lo = -0.1 * m.tau_max_Nm, hi = 0.3 * m.tau_max_Nm;
  for (const double sign : {1.0, -1.0}) {
    Eigen::VectorXd ref = phi, ref_dot = Eigen::VectorXd::Zero(m.n), lb(m.n), ub(m.n);
    const Eigen::VectorXd push = Eigen::VectorXd::Constant(m.n, sign * 1e4);
    for (int k = 0; k < 100; ++k) integrate_reference(m, phi, push, lo, hi, ref, ref_dot);
    reference_acceleration_bounds(m, phi, ref, ref_dot, lo, hi, lb, ub);
    for (int j = 0; j < m.n; ++j) {
      const double tau = m.servo_gain[j] * (ref[j] - phi[j]);
      EXPECT_NEAR(tau, sign > 0 ? hi[j] : lo[j], 1e-9 * m.tau_max_Nm[j]) << m.robot.joint_name[j];
      EXPECT_LE(sign > 0 ? ub[j] : -lb[j], 1e-6) << m.robot.joint_name[j];
    }
  }
}

// A window that does not hold 0 (an ankle asked for torque one way only) next to a structural
// limit: the window and the range do not meet, and the reference goes to the limit the window
// points at, not to the full effort the other way.
TEST_P(JointLimits, OneSidedWindowAtALimitStopsAtTheLimit) {
  const GeneratorModel m = make_model(GetParam(), config_of(GeneratorKind::kQp));
  const Eigen::VectorXd reach = m.tau_max_Nm.cwiseQuotient(m.servo_gain);
  for (const double sign : {1.0, -1.0}) {
    // 10 % of the effort window from the limit, the window asking for 50 % toward it and more.
    const Eigen::VectorXd phi = sign > 0 ? Eigen::VectorXd(m.position_max - 0.1 * reach)
                                         : Eigen::VectorXd(m.position_min + 0.1 * reach);
    const Eigen::VectorXd lo =
        sign > 0 ? Eigen::VectorXd(0.5 * m.tau_max_Nm) : Eigen::VectorXd(-m.tau_max_Nm);
    const Eigen::VectorXd hi =
        sign > 0 ? Eigen::VectorXd(m.tau_max_Nm) : Eigen::VectorXd(-0.5 * m.tau_max_Nm);
    Eigen::VectorXd ref = phi, ref_dot = Eigen::VectorXd::Zero(m.n);
    integrate_reference(m, phi, Eigen::VectorXd::Zero(m.n), lo, hi, ref, ref_dot);
    for (int j = 0; j < m.n; ++j) {
      EXPECT_EQ(ref[j], sign > 0 ? m.position_max[j] : m.position_min[j]) << m.robot.joint_name[j];
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Robots, JointLimits, ::testing::Values("hrp2", "hrp2a"));

}  // namespace
}  // namespace moth::control::humanoid::testing
