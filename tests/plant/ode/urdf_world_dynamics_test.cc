// Dynamics of the ODE world: free fall, momentum, signs of torques and forces, limits, weld.
#include <gtest/gtest.h>

#include <cmath>

#include "plant/ode/urdf_world.h"
#include "tests/plant/ode/test_support.h"

namespace moth::plant::ode {
namespace {

using testing::robot_urdf;
using testing::test_urdf;

constexpr double kDt = 1e-3;

TEST(UrdfWorldDynamics, FreeFallAcceleratesTheComAtMinusGAndKeepsTheJoints) {
  // No contacts and zero torques: every body falls at g, so the joints carry no load and do
  // not move. The COM velocity changes by exactly -g dt per step (the internal constraint
  // forces sum to zero), so the check is at rounding level: |v| ~ 1 m/s, 1e-16 relative,
  // divided by dt and accumulated over 300 steps -> well under 1e-9 m/s^2.
  for (const char* file : {"hrp2.urdf", "hrp2a.urdf"}) {
    UrdfWorld world(robot_urdf(file), UrdfWorldOptions{.gravity_mps2 = 9.81});
    Eigen::VectorXd q, qd;
    testing::random_joint_state(world, 0.6, 0.0, 3, q, qd);
    const Eigen::Quaterniond tilt(Eigen::AngleAxisd(0.4, Eigen::Vector3d(1, 1, 0).normalized()));
    world.set_state(Eigen::Vector3d(0, 0, 2), tilt, Eigen::Vector3d(0.3, -0.2, 0.5),
                    Eigen::Vector3d::Zero(), q, qd);
    Eigen::Vector3d p_com, v_com, v_prev;
    world.center_of_mass(p_com, v_prev);
    double worst_accel_error = 0.0;
    for (int k = 0; k < 300; ++k) {
      world.step(kDt);
      world.center_of_mass(p_com, v_com);
      const Eigen::Vector3d accel = (v_com - v_prev) / kDt;
      worst_accel_error =
          std::max(worst_accel_error, (accel - Eigen::Vector3d(0, 0, -9.81)).norm());
      v_prev = v_com;
    }
    EXPECT_LT(worst_accel_error, 1e-9) << file;
    // Joints and base orientation: no relative motion; ODE's rounding only.
    EXPECT_LT((world.joint_positions() - q).cwiseAbs().maxCoeff(), 1e-9) << file;
    EXPECT_LT(world.joint_velocities().cwiseAbs().maxCoeff(), 1e-9) << file;
    Eigen::Vector3d p, v, w;
    Eigen::Quaterniond quat;
    world.base_state(p, quat, v, w);
    EXPECT_LT(quat.angularDistance(tilt), 1e-9) << file;
    EXPECT_LT((v - Eigen::Vector3d(0.3, -0.2, 0.5 - 9.81 * 300 * kDt)).norm(), 1e-9) << file;
  }
}

TEST(UrdfWorldDynamics, InternalTorquesConserveMomentumInZeroGravity) {
  // Joint torques and constraint forces act in equal and opposite pairs, so linear momentum
  // is conserved exactly by ODE's step: rounding only, ~1e-16 of |p| per step. Angular
  // momentum is conserved by the equations but not by ODE's first-order step; its drift must
  // shrink in proportion to dt (a quarter of the step: about a quarter of the drift), which
  // tells integration error from a modelling error such as a torque applied to one body only.
  // Torques are +-0.01 N m on every joint: enough to spin the 0.15 kg finger to ~40 rad/s in
  // the 1 s run, small enough for a 1 ms step to resolve it.
  auto run = [](double dt, Eigen::Vector3d* dlin, Eigen::Vector3d* dang, double* lin_scale,
                double* ang_scale) {
    UrdfWorld world(robot_urdf("hrp2.urdf"), UrdfWorldOptions{.gravity_mps2 = 0.0});
    Eigen::VectorXd q, qd, tau, unused;
    testing::random_joint_state(world, 0.5, 1.0, 21, q, qd);
    testing::random_joint_state(world, 1.0, 0.0, 22, tau, unused);
    world.set_state(Eigen::Vector3d(0.1, 0.2, 1.0),
                    Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ())),
                    Eigen::Vector3d(0.2, -0.1, 0.3), Eigen::Vector3d(0.1, 0.2, -0.3), q, qd);
    world.set_joint_torques(0.01 * tau);
    Eigen::Vector3d lin0, ang0, lin, ang;
    world.momentum(lin0, ang0);
    const int steps = static_cast<int>(std::lround(1.0 / dt));
    for (int k = 0; k < steps; ++k) world.step(dt);
    world.momentum(lin, ang);
    *dlin = lin - lin0;
    *dang = ang - ang0;
    *lin_scale = lin0.norm();
    *ang_scale = ang0.norm();
  };
  Eigen::Vector3d dlin, dang, dlin_fine, dang_fine;
  double lin_scale = 0.0, ang_scale = 0.0;
  run(kDt, &dlin, &dang, &lin_scale, &ang_scale);
  EXPECT_LT(dlin.norm(), 1e-12 * lin_scale);
  EXPECT_LT(dang.norm(), 2e-5 * ang_scale);  // measured 7e-6 of |L| = 23 kg m^2/s
  run(kDt / 4, &dlin_fine, &dang_fine, &lin_scale, &ang_scale);
  EXPECT_LT(dlin_fine.norm(), 1e-12 * lin_scale);
  EXPECT_LT(dang_fine.norm(), 0.35 * dang.norm());  // first order: 0.25
}

TEST(UrdfWorldDynamics, MomentumMatchesASumOverTheOdeBodies) {
  // momentum() against an independent sum over dBodyGet* (each body once).
  UrdfWorld world(test_urdf("two_link.urdf"), UrdfWorldOptions{});
  world.set_state(Eigen::Vector3d(0, 0, 1), Eigen::Quaterniond::Identity(),
                  Eigen::Vector3d(0.5, 0, 0), Eigen::Vector3d(0, 0, 1.0), Eigen::Vector2d(0.3, 0.1),
                  Eigen::Vector2d(1.0, -0.5));
  Eigen::Vector3d lin, ang, sum = Eigen::Vector3d::Zero();
  world.momentum(lin, ang);
  double mass_sum = 0.0;
  for (std::size_t b : {0u, 1u, 2u}) {  // links base, arm, slider start the three bodies
    dMass mass;
    dBodyGetMass(world.body(b), &mass);
    const dReal* v = dBodyGetLinearVel(world.body(b));
    sum += mass.mass * Eigen::Vector3d(v[0], v[1], v[2]);
    mass_sum += mass.mass;
  }
  EXPECT_NEAR(mass_sum, 3.7, 1e-12);  // 2 + 1 + (0.5 + 0.2 merged)
  EXPECT_LT((lin - sum).norm(), 1e-12);
}

TEST(UrdfWorldDynamics, PositiveHingeTorqueTurnsTheJointPositive) {
  // Fixed base, vertical axis: q'' = tau / I with I = 0.19 kg m^2 about the axis (see the
  // URDF). ODE's semi-implicit Euler makes qd_n = n dt q'' and q_n = dt^2 q'' n (n + 1) / 2
  // exactly; constraint stabilisation perturbs this by ~1e-9 relative.
  UrdfWorld world(test_urdf("pendulum.urdf"), UrdfWorldOptions{.fixed_base = true});
  const Eigen::VectorXd tau = Eigen::VectorXd::Constant(1, 0.19);  // q'' = 1 rad/s^2
  world.set_joint_torques(tau);
  const int n = 400;  // q reaches 0.08 rad, inside the +-0.5 rad range (limits off anyway)
  for (int k = 0; k < n; ++k) world.step(kDt);
  EXPECT_NEAR(world.joint_velocities()(0), n * kDt, 1e-6 * n * kDt);
  EXPECT_NEAR(world.joint_positions()(0), kDt * kDt * n * (n + 1) / 2.0, 1e-6 * 0.08);
  // q > 0 about +z turns the arm's COM (on +x) towards +y.
  Eigen::Vector3d p, v, w;
  Eigen::Quaterniond quat;
  world.link_state(1, p, quat, v, w);
  EXPECT_GT((quat * Eigen::Vector3d::UnitX()).y(), 0.0);
  EXPECT_NEAR(w.z(), n * kDt, 1e-6);
}

TEST(UrdfWorldDynamics, PositiveSliderForceMovesTheJointAlongItsAxis) {
  // Axis -x of the joint frame, yawed +90 deg: world -y. 8 N on 4 kg: q'' = 2 m/s^2.
  UrdfWorld world(test_urdf("slider.urdf"), UrdfWorldOptions{.fixed_base = true});
  Eigen::Vector3d p0, p, v, w;
  Eigen::Quaterniond quat;
  world.link_state(1, p0, quat, v, w);
  world.set_joint_torques(Eigen::VectorXd::Constant(1, 8.0));
  const int n = 300;
  for (int k = 0; k < n; ++k) world.step(kDt);
  const double q_expected = kDt * kDt * 2.0 * n * (n + 1) / 2.0;
  EXPECT_NEAR(world.joint_positions()(0), q_expected, 1e-6 * q_expected);
  EXPECT_NEAR(world.joint_velocities()(0), 2.0 * n * kDt, 1e-6);
  world.link_state(1, p, quat, v, w);
  EXPECT_LT((p - p0 - Eigen::Vector3d(0, -q_expected, 0)).norm(), 1e-6 * q_expected);
}

TEST(UrdfWorldDynamics, SliderRateIsRelativeToTheParentWhenTheParentSpins) {
  // Free base spinning about z with the slider held at q = 0.2: the child's COM is carried
  // sideways by the spin, which must not read as slide rate.
  UrdfWorld world(test_urdf("two_link.urdf"), UrdfWorldOptions{.gravity_mps2 = 0.0});
  world.set_state(Eigen::Vector3d::Zero(), Eigen::Quaterniond::Identity(), Eigen::Vector3d::Zero(),
                  Eigen::Vector3d(0.3, -0.2, 2.0), Eigen::Vector2d(0.5, 0.2),
                  Eigen::Vector2d(0.0, 0.25));
  EXPECT_NEAR(world.joint_velocities()(1), 0.25, 1e-12);
}

TEST(UrdfWorldDynamics, JointLimitsStopTheJointWhenEnabled) {
  // 10x the torque of the sign test (q'' = 10 rad/s^2) would reach 1.25 rad in 0.5 s; the
  // stop holds it at +0.5 rad, up to ODE's soft-stop penetration, ~ q'' dt^2 / ERP = 5e-5 rad.
  const Eigen::VectorXd tau = Eigen::VectorXd::Constant(1, 1.9);
  UrdfWorld limited(test_urdf("pendulum.urdf"),
                    UrdfWorldOptions{.fixed_base = true, .enable_joint_limits = true});
  UrdfWorld free(test_urdf("pendulum.urdf"), UrdfWorldOptions{.fixed_base = true});
  limited.set_joint_torques(tau);
  free.set_joint_torques(tau);
  for (int k = 0; k < 500; ++k) {
    limited.step(kDt);
    free.step(kDt);
  }
  EXPECT_NEAR(limited.joint_positions()(0), 0.5, 1e-3);
  EXPECT_NEAR(limited.joint_velocities()(0), 0.0, 1e-3);
  EXPECT_GT(free.joint_positions()(0), 1.0);
}

TEST(UrdfWorldDynamics, FixedBaseHoldsTheRootWhileTheLimbsSag) {
  UrdfWorld world(robot_urdf("hrp2.urdf"), UrdfWorldOptions{.fixed_base = true});
  Eigen::VectorXd q, qd;
  testing::random_joint_state(world, 0.3, 0.0, 5, q, qd);
  const Eigen::Vector3d p_set(0.5, 0.1, 1.0);
  const Eigen::Quaterniond quat_set(Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitY()));
  world.set_state(p_set, quat_set, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), q, qd);
  for (int k = 0; k < 200; ++k) world.step(kDt);
  Eigen::Vector3d p, v, w;
  Eigen::Quaterniond quat;
  world.base_state(p, quat, v, w);
  // The weld is a stiff constraint (ERP 0.2): residual ~ g dt^2 = 1e-5 m at most.
  EXPECT_LT((p - p_set).norm(), 1e-4);
  EXPECT_LT(quat.angularDistance(quat_set), 1e-4);
  // Unpowered joints under gravity move.
  EXPECT_GT((world.joint_positions() - q).cwiseAbs().maxCoeff(), 1e-2);
}

}  // namespace
}  // namespace moth::plant::ode
