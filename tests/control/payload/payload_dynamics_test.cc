// Physics invariants of the 6-DOF payload (issue 3, "Tests: physics invariants").
#include "control/payload/payload_dynamics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <stdexcept>
#include <string>

#include "control/math/pose6.h"
#include "rt/core/alloc_guard.h"

namespace moth::control {
namespace {

PayloadModel asymmetric_body() {
  // A 3000 kg box-like body with well separated principal moments (I1 < I2 < I3), rotated so
  // the inertia tensor is full in B: the integrator must not rely on a diagonal tensor.
  PayloadModel model;
  model.mass_kg = 3000.0;
  const Eigen::Matrix3d principal = Eigen::Vector3d(400.0, 700.0, 1000.0).asDiagonal();
  const Eigen::Matrix3d R =
      Eigen::AngleAxisd(0.3, Eigen::Vector3d(1.0, 2.0, 3.0).normalized()).toRotationMatrix();
  model.inertia_B_kgm2 = R * principal * R.transpose();
  return model;
}

PayloadModel diagonal_body(double i1, double i2, double i3) {
  PayloadModel model;
  model.mass_kg = 500.0;
  model.inertia_B_kgm2 = Eigen::Vector3d(i1, i2, i3).asDiagonal();
  return model;
}

TEST(PayloadDynamics, ImpulseEqualsChangeOfMomentum) {
  // 3000 kg pulled by a varying force (a smoothed pull like Fig. 2.9 plus a lateral
  // component): the sum of F*dt must equal m*dv. The velocity update is exact for a force
  // held over the step (v += F/m*dt), so the only error is rounding (~1e-12 relative), far inside
  // the 0.5 %; we assert 1e-9 relative to show it is not luck.
  PayloadModel model = asymmetric_body();
  ASSERT_NO_THROW(validate(model));
  PayloadState state;
  const double dt_s = 0.001;
  Eigen::Vector3d impulse_Ns = Eigen::Vector3d::Zero();
  const Eigen::Vector3d p0 = linear_momentum_W_Ns(model, state);
  for (int k = 0; k < 9500; ++k) {
    const double t = k * dt_s;
    Wrench wrench;
    wrench.force_W_N << 12.0 * std::exp(-t / 2.0) * (1.0 - std::exp(-t / 0.1)),
        2.0 * std::sin(1.3 * t), -0.5;
    wrench.torque_W_Nm << 0.3, -0.2 * std::cos(t), 0.1;
    impulse_Ns += wrench.force_W_N * dt_s;
    step_payload(model, state, wrench, dt_s);
  }
  const Eigen::Vector3d dp = linear_momentum_W_Ns(model, state) - p0;
  EXPECT_GT(impulse_Ns.x(), 20.0);  // a real pull, not a trivial one
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(dp(i), impulse_Ns(i), 1e-9 * impulse_Ns.norm()) << "axis " << i;
  }
  // And the 0.5 % criterion of the issue, stated as such.
  EXPECT_LE((dp - impulse_Ns).norm(), 0.005 * impulse_Ns.norm());
}

TEST(PayloadDynamics, ConstantForceFollowsSemiImplicitEulerClosedForm) {
  // Semi-implicit Euler under a constant force: p_N = p_0 + v_0 T + a/2 * T (T + dt).
  PayloadModel model = diagonal_body(7.47, 7.60, 7.61);
  PayloadState state;
  state.v_WB_W_mps << 0.01, 0.0, 0.0;
  Wrench wrench;
  wrench.force_W_N << 5.0, -2.0, 1.0;
  const double dt_s = 0.001;
  for (int k = 0; k < 2000; ++k) step_payload(model, state, wrench, dt_s);
  const double t = 2.0;
  const Eigen::Vector3d expected =
      Eigen::Vector3d(0.01, 0, 0) * t + 0.5 * wrench.force_W_N / model.mass_kg * t * (t + dt_s);
  EXPECT_LT((state.p_WB_m - expected).norm(), 1e-12);
}

// Drift of energy and world angular momentum of a free asymmetric body over `duration_s`.
struct Drift {
  double energy_rel{};
  double momentum_rel{};
  double quat_norm_err{};
};

Drift free_rotation_drift(double dt_s, double duration_s) {
  const PayloadModel model = asymmetric_body();
  PayloadState state;
  state.w_WB_B_radps << 0.7, -1.1, 0.9;  // well off every principal axis, ~1.6 rad/s
  state.v_WB_W_mps << 0.01, 0.02, -0.01;
  const double e0 = kinetic_energy_J(model, state);
  const Eigen::Vector3d l0 = angular_momentum_W_Nms(model, state);
  Drift drift;
  const int steps = static_cast<int>(std::lround(duration_s / dt_s));
  for (int k = 0; k < steps; ++k) {
    step_payload(model, state, Wrench{}, dt_s);
    drift.quat_norm_err = std::max(drift.quat_norm_err, std::abs(state.quat_WB.norm() - 1.0));
    // The worst over the run: the error of RK4 at one instant oscillates with the motion.
    drift.energy_rel =
        std::max(drift.energy_rel, std::abs(kinetic_energy_J(model, state) - e0) / e0);
    drift.momentum_rel = std::max(drift.momentum_rel,
                                  (angular_momentum_W_Nms(model, state) - l0).norm() / l0.norm());
  }
  return drift;
}

TEST(PayloadDynamics, FreeMotionConservesEnergyAndAngularMomentumAtRtStep) {
  // RK4 at the RT step (1 ms, |w|*dt = 1.6e-3): the global error is ~ T*(|w|dt)^4*|w| ~ 1e-10
  // over 20 s; 1e-9 relative leaves an order of magnitude for rounding accumulation
  // (2e4 steps * 1e-16).
  const Drift drift = free_rotation_drift(0.001, 20.0);
  EXPECT_LT(drift.energy_rel, 1e-9);
  EXPECT_LT(drift.momentum_rel, 1e-9);
  // Renormalised every step: rounding only.
  EXPECT_LT(drift.quat_norm_err, 1e-15 * 4);
}

TEST(PayloadDynamics, FreeMotionDriftIsFourthOrder) {
  // Coarse steps so the truncation error dwarfs rounding; halving dt must divide the drift by
  // 2^4 = 16 for a fourth-order method. The ratio of the asymptotic constant is accepted within
  // [11, 23] (the higher-order terms still contribute at these steps).
  const Drift coarse = free_rotation_drift(0.04, 20.0);
  const Drift fine = free_rotation_drift(0.02, 20.0);
  std::printf("drift at 40 ms / 20 ms: energy %.3e / %.3e, |L| %.3e / %.3e\n", coarse.energy_rel,
              fine.energy_rel, coarse.momentum_rel, fine.momentum_rel);
  ASSERT_GT(fine.energy_rel, 1e-13);  // above rounding, so the ratio means something
  const double energy_ratio = coarse.energy_rel / fine.energy_rel;
  const double momentum_ratio = coarse.momentum_rel / fine.momentum_rel;
  EXPECT_GT(energy_ratio, 11.0);
  EXPECT_LT(energy_ratio, 23.0);
  EXPECT_GT(momentum_ratio, 11.0);
  EXPECT_LT(momentum_ratio, 23.0);
}

TEST(PayloadDynamics, AxisymmetricBodyFollowsEulerSolution) {
  // I1 = I2 = It, I3: w3 is constant and (w1, w2) rotates at Omega = (I3 - It)/It * w3 in the
  // body; the symmetry axis cones about L at the rate |L|/It at a fixed nutation angle
  // cos(theta) = I3*w3/|L|. Numbers for an oblate (I3 > It) cylinder-like payload.
  const double it = 68.42;
  const double i3 = 110.0;
  const PayloadModel model = diagonal_body(it, it, i3);
  PayloadState state;
  const double a = 0.4;
  const double w3 = 1.5;
  state.w_WB_B_radps << a, 0.0, w3;
  const Eigen::Vector3d l_W = angular_momentum_W_Nms(model, state);
  const double omega_body = (i3 - it) / it * w3;
  const double precession = l_W.norm() / it;
  const double cos_nutation = i3 * w3 / l_W.norm();

  const double dt_s = 0.001;
  // Track the cone angle swept by the symmetry axis about L.
  const Eigen::Vector3d lhat = l_W.normalized();
  const Eigen::Vector3d u = (Eigen::Vector3d::UnitZ() - lhat * lhat.z()).normalized();
  const Eigen::Vector3d v = lhat.cross(u);
  double swept_rad = 0.0;
  double last_angle = 0.0;
  double max_w_err = 0.0;
  double max_nutation_err = 0.0;
  const int steps = 10000;
  for (int k = 1; k <= steps; ++k) {
    step_payload(model, state, Wrench{}, dt_s);
    const double t = k * dt_s;
    const Eigen::Vector3d expected(a * std::cos(omega_body * t), a * std::sin(omega_body * t), w3);
    max_w_err = std::max(max_w_err, (state.w_WB_B_radps - expected).norm());
    const Eigen::Vector3d e3_W = state.quat_WB * Eigen::Vector3d::UnitZ();
    max_nutation_err = std::max(max_nutation_err, std::abs(e3_W.dot(lhat) - cos_nutation));
    const double angle = std::atan2(e3_W.dot(v), e3_W.dot(u));
    double d = angle - last_angle;
    if (d > std::numbers::pi) d -= 2 * std::numbers::pi;
    if (d < -std::numbers::pi) d += 2 * std::numbers::pi;
    swept_rad += d;
    last_angle = angle;
  }
  // RK4 at |w| dt ~ 1.5e-3 over 10 s: errors ~1e-11; 1e-9 is a safe bound.
  EXPECT_LT(max_w_err, 1e-9);
  EXPECT_LT(max_nutation_err, 1e-9);
  EXPECT_NEAR(swept_rad, precession * steps * dt_s, 1e-8);
}

// Jacobi amplitude am(u, k) by Newton on F(phi, k) = u (std::ellint_1 is F).
double jacobi_am(double u, double k) {
  double phi = u;  // a fine start for k < 0.9
  for (int i = 0; i < 50; ++i) {
    const double f = std::ellint_1(k, phi) - u;
    const double s = std::sin(phi);
    phi -= f * std::sqrt(1.0 - k * k * s * s);
    if (std::abs(f) < 1e-15) break;
  }
  return phi;
}

TEST(PayloadDynamics, AsymmetricBodyFollowsJacobiEllipticSolution) {
  // Landau & Lifshitz, Mechanics §37: for I1 < I2 < I3 and L^2 > 2*E*I2 (rotation about the
  // major axis), starting from w = (w10, 0, w30):
  //   w1 = w10 cn(tau), w2 = sqrt(I1 (I3-I1) / (I2 (I3-I2))) w10 sn(tau), w3 = w30 dn(tau),
  //   tau = lambda t, lambda = sqrt((I3-I2)(L^2-2EI1)/(I1 I2 I3)),
  //   k^2 = (I2-I1)(2EI3-L^2)/((I3-I2)(L^2-2EI1)); the period of w is 4K(k)/lambda.
  const double i1 = 400.0, i2 = 700.0, i3 = 1000.0;
  const PayloadModel model = diagonal_body(i1, i2, i3);
  PayloadState state;
  const double w10 = 0.8, w30 = 1.2;
  state.w_WB_B_radps << w10, 0.0, w30;
  const double e2 = i1 * w10 * w10 + i3 * w30 * w30;  // 2E
  const double l2 = i1 * i1 * w10 * w10 + i3 * i3 * w30 * w30;
  ASSERT_GT(l2, e2 * i2);
  const double lambda = std::sqrt((i3 - i2) * (l2 - e2 * i1) / (i1 * i2 * i3));
  const double k = std::sqrt((i2 - i1) * (e2 * i3 - l2) / ((i3 - i2) * (l2 - e2 * i1)));
  const double w2_amp = std::sqrt(i1 * (i3 - i1) / (i2 * (i3 - i2))) * w10;
  const double period_s = 4.0 * std::comp_ellint_1(k) / lambda;

  const double dt_s = 0.001;
  double max_err = 0.0;
  double last_w2 = 0.0;
  double first_up_crossing_after_start = -1.0;
  const int steps = static_cast<int>(2.2 * period_s / dt_s);
  for (int n = 1; n <= steps; ++n) {
    step_payload(model, state, Wrench{}, dt_s);
    const double t = n * dt_s;
    const double am = jacobi_am(lambda * t, k);
    const Eigen::Vector3d expected(w10 * std::cos(am), w2_amp * std::sin(am),
                                   w30 * std::sqrt(1.0 - k * k * std::sin(am) * std::sin(am)));
    max_err = std::max(max_err, (state.w_WB_B_radps - expected).norm());
    const double w2 = state.w_WB_B_radps.y();
    if (t > 0.5 * period_s && last_w2 < 0.0 && w2 >= 0.0 && first_up_crossing_after_start < 0) {
      // w2 crosses zero upwards once per period (at t = period, 2*period, ...).
      first_up_crossing_after_start = t - dt_s * w2 / (w2 - last_w2);
    }
    last_w2 = w2;
  }
  // RK4 at |w| dt ~ 1.4e-3: error ~1e-11 rad/s over two periods.
  EXPECT_LT(max_err, 1e-9);
  // The polhode period from the simulation (zero crossing, linearly interpolated: error
  // O(dt^2 * w2'') ~ 1e-7 s) against 4K(k)/lambda.
  EXPECT_NEAR(first_up_crossing_after_start, period_s, 1e-6);
  EXPECT_GT(k, 0.3);  // a genuinely elliptic (non-trivial) case
}

TEST(PayloadDynamics, QuaternionStaysNormalisedUnderTorque) {
  const PayloadModel model = asymmetric_body();
  PayloadState state;
  Wrench wrench;
  wrench.torque_W_Nm << 50.0, -30.0, 80.0;  // spins the body up to several rad/s
  double worst = 0.0;
  for (int k = 0; k < 20000; ++k) {
    step_payload(model, state, wrench, 0.001);
    worst = std::max(worst, std::abs(state.quat_WB.norm() - 1.0));
  }
  EXPECT_GT(state.w_WB_B_radps.norm(), 1.0);
  EXPECT_LT(worst, 4e-16);
}

TEST(PayloadDynamics, TorqueImpulseEqualsChangeOfAngularMomentum) {
  // dL_W/dt = tau_W exactly in the continuum; RK4's error at 1 ms is ~1e-10 relative.
  const PayloadModel model = asymmetric_body();
  PayloadState state;
  state.w_WB_B_radps << 0.2, 0.1, -0.3;
  const Eigen::Vector3d l0 = angular_momentum_W_Nms(model, state);
  Wrench wrench;
  wrench.torque_W_Nm << 20.0, -10.0, 5.0;
  const int steps = 5000;
  for (int k = 0; k < steps; ++k) step_payload(model, state, wrench, 0.001);
  const Eigen::Vector3d dl = angular_momentum_W_Nms(model, state) - l0;
  const Eigen::Vector3d expected = wrench.torque_W_Nm * (steps * 0.001);
  EXPECT_LT((dl - expected).norm(), 1e-8 * expected.norm());
}

TEST(PayloadDynamics, StepDoesNotAllocate) {
  const PayloadModel model = asymmetric_body();
  PayloadState state;
  state.w_WB_B_radps << 0.1, 0.2, 0.3;
  Wrench wrench;
  wrench.force_W_N << 1, 2, 3;
  wrench.torque_W_Nm << 3, 2, 1;
  rt::AllocationCounter counter;
  for (int k = 0; k < 100; ++k) step_payload(model, state, wrench, 0.001);
  double sink = kinetic_energy_J(model, state) + angular_momentum_W_Nms(model, state).norm() +
                linear_momentum_W_Ns(model, state).norm();
  EXPECT_EQ(counter.count(), 0u);
  EXPECT_TRUE(std::isfinite(sink));
}

TEST(PayloadDynamics, PoseAndTwistAreTheThesisXAndV) {
  // x = [p_WB; rpy(q_WB)], v = [v_WB_W; R_WB w_B] (control/math/pose6.h conventions).
  PayloadState state;
  state.p_WB_m << 1.0, -2.0, 0.5;
  state.quat_WB = quat_of_rpy(Eigen::Vector3d(0.8, -0.6, 2.0));
  state.v_WB_W_mps << 0.1, 0.2, 0.3;
  const Eigen::Vector3d omega_W(0.4, -0.7, 0.9);
  state.w_WB_B_radps = state.quat_WB.conjugate() * omega_W;
  rt::AllocationCounter counter;
  const Pose6 x = pose6_of(state);
  const Twist6 v = twist6_of(state);
  EXPECT_EQ(counter.count(), 0u);
  EXPECT_TRUE(x.head<3>() == state.p_WB_m);
  EXPECT_LT((x.tail<3>() - Eigen::Vector3d(0.8, -0.6, 2.0)).norm(), 1e-12);  // round trip
  EXPECT_TRUE(v.head<3>() == state.v_WB_W_mps);
  EXPECT_LT((v.tail<3>() - omega_W).norm(), 1e-14);  // two rotations of O(1): ~1e-16 each
}

std::string error_of(const PayloadModel& model) {
  try {
    validate(model);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(PayloadDynamics, RejectsBadMassAndInertia) {
  PayloadModel good = diagonal_body(7.47, 7.60, 7.61);
  EXPECT_EQ(error_of(good), "");

  PayloadModel m = good;
  m.mass_kg = 0.0;
  EXPECT_NE(error_of(m).find("mass_kg: expected a positive number, got 0"), std::string::npos);
  m.mass_kg = -4500.0;
  EXPECT_NE(error_of(m).find("got -4500"), std::string::npos);
  m.mass_kg = std::nan("");
  EXPECT_NE(error_of(m).find("mass_kg"), std::string::npos);

  PayloadModel i = good;
  i.inertia_B_kgm2(2, 2) = -1.0;
  EXPECT_NE(error_of(i).find("inertia_B_kgm2: expected a positive definite matrix"),
            std::string::npos);
  i = good;
  i.inertia_B_kgm2(0, 1) = 1.0;  // not symmetric
  EXPECT_NE(error_of(i).find("expected a symmetric matrix"), std::string::npos);
  i = good;
  i.inertia_B_kgm2 = Eigen::Vector3d(1.0, 1.0, 3.0).asDiagonal();  // 1 + 1 < 3
  EXPECT_NE(error_of(i).find("triangle inequality"), std::string::npos);
  i = good;
  i.inertia_B_kgm2.setZero();
  EXPECT_NE(error_of(i).find("positive definite"), std::string::npos);
}

}  // namespace
}  // namespace moth::control
