// Friction of the push/pull world on a box alone: weight on the floor, the static/kinetic
// switch (thesis Tables 4.1-4.2: mu_s 0.8, mu_k 0.6) and friction that favours no axis.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "plant/ode/friction.h"
#include "plant/ode/push_pull_world.h"
#include "tests/plant/ode/push_pull_support.h"

namespace moth::plant::ode {
namespace {

constexpr double kG = 9.81;
// Pushes act 0.1 m above the floor on the 0.6 m x 0.6 m x 0.8 m box: at its centre it would tip
// over its front edge at 0.75 m g, before sliding at 0.8 m g; here tipping needs 3 m g.
const Eigen::Vector3d kLowPush(0.0, 0.0, -0.3);

TEST(PushPullFriction, ChoiceFollowsSlipSpeedAndLoadDirection) {
  const FrictionModel model;
  const Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
  const FrictionChoice slide =
      choose_friction(model, up, Eigen::Vector3d(0.0, -0.02, 0.5), Eigen::Vector3d(1.0, 0.0, 0.0));
  EXPECT_TRUE(slide.sliding);
  EXPECT_DOUBLE_EQ(slide.mu, 0.6);
  EXPECT_DOUBLE_EQ(slide.mu2, 0.0);
  EXPECT_NEAR(slide.fdir1_W.y(), -1.0, 1e-12);  // along the slip, normal part dropped
  const FrictionChoice stick =
      choose_friction(model, up, Eigen::Vector3d(5e-4, 0.0, 0.0), Eigen::Vector3d(3.0, 3.0, -50.0));
  EXPECT_FALSE(stick.sliding);
  EXPECT_DOUBLE_EQ(stick.mu, 0.8);
  EXPECT_DOUBLE_EQ(stick.mu2, 0.8);
  EXPECT_NEAR(stick.fdir1_W.x(), std::sqrt(0.5), 1e-12);  // along the last load
  EXPECT_NEAR(stick.fdir1_W.y(), std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(stick.fdir1_W.z(), 0.0, 1e-12);
  const FrictionChoice fresh =
      choose_friction(model, up, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
  EXPECT_NEAR(fresh.fdir1_W.dot(up), 0.0, 1e-12);
  EXPECT_NEAR(fresh.fdir1_W.norm(), 1.0, 1e-12);
}

TEST(PushPullFriction, BoxAtRestCarriesItsWeightOnTheFloor) {
  PushPullWorld world(testing::box_only_model(200.0));
  for (int k = 0; k < 500; ++k) world.step(1e-3);
  const ObjectData& o = world.object_data();
  std::cout << "box at rest: floor force " << o.floor_W.force_N.transpose() << " N, " << o.contacts
            << " contacts, z " << o.pose.p_W.z() << " m\n";
  EXPECT_NEAR(o.floor_W.force_N.z(), 200.0 * kG, 1e-3 * 200.0 * kG);
  EXPECT_LT(o.floor_W.force_N.head<2>().norm(), 1e-6 * 200.0 * kG);
  EXPECT_EQ(o.contacts, 4);
  EXPECT_LT(o.v_W.norm(), 1e-5);
}

// Pushes the resting box horizontally along `direction` low on its back with `fraction` m g for
// `push_s`, then releases it; returns the displacement along `direction` at the release and
// the velocity history's deceleration after it.
struct PushResult {
  double displacement_at_release_m = 0.0;
  double speed_at_release_mps = 0.0;
  double acceleration_during_push_mps2 = 0.0;
  double deceleration_after_release_mps2 = 0.0;
};

PushResult push_box(double fraction, const Eigen::Vector3d& direction, double push_s,
                    Stepper stepper = Stepper::kQuick) {
  PushPullWorldModel model = testing::box_only_model(200.0);
  model.stepper.kind = stepper;
  PushPullWorld world(model);
  const double dt = 1e-3;
  for (int k = 0; k < 200; ++k) world.step(dt);  // settle
  const Eigen::Vector3d start = world.object_data().pose.p_W;
  world.set_object_external_force(fraction * 200.0 * kG * direction, kLowPush);
  PushResult r;
  const int push_steps = static_cast<int>(std::lround(push_s / dt));
  double v_mid = 0.0;
  for (int k = 0; k < push_steps; ++k) {
    world.step(dt);
    if (k == push_steps / 2) v_mid = world.object_data().v_W.dot(direction);
  }
  r.speed_at_release_mps = world.object_data().v_W.dot(direction);
  r.displacement_at_release_m = (world.object_data().pose.p_W - start).dot(direction);
  r.acceleration_during_push_mps2 =
      (r.speed_at_release_mps - v_mid) / ((push_steps - 1 - push_steps / 2) * dt);
  world.set_object_external_force(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
  // Deceleration over 0.1 s after release (the box is still sliding then).
  for (int k = 0; k < 10; ++k) world.step(dt);
  const double v0 = world.object_data().v_W.dot(direction);
  for (int k = 0; k < 100; ++k) world.step(dt);
  const double v1 = world.object_data().v_W.dot(direction);
  r.deceleration_after_release_mps2 = (v0 - v1) / (100 * dt);
  return r;
}

TEST(PushPullFriction, StaticHoldsBelowMuStaticKineticSlidesAbove) {
  const Eigen::Vector3d x = Eigen::Vector3d::UnitX();
  const PushResult hold = push_box(0.7, x, 1.0);
  std::cout << "0.7 m g for 1 s: moved " << hold.displacement_at_release_m << " m\n";
  EXPECT_LT(std::abs(hold.displacement_at_release_m), 1e-5);

  const PushResult slide = push_box(0.9, x, 0.5);
  std::cout << "0.9 m g for 0.5 s: moved " << slide.displacement_at_release_m << " m, accel "
            << slide.acceleration_during_push_mps2 << " m/s^2 (expected " << 0.3 * kG
            << "), decel after release " << slide.deceleration_after_release_mps2
            << " m/s^2 (expected " << 0.6 * kG << ")\n";
  EXPECT_NEAR(slide.acceleration_during_push_mps2, 0.3 * kG, 0.02 * 0.3 * kG);
  EXPECT_NEAR(slide.deceleration_after_release_mps2, 0.6 * kG, 0.02 * 0.6 * kG);
}

// The push (in m g) at which the resting box starts to slide under a slowly rising push along
// `direction` (0.5 m g per second from 0.5 m g), detected when its speed first exceeds
// 1 cm/s. That is 0.8125 m g for mu_s = 0.8: once the push passes mu_s m g the box needs
// ~20 ms of static-limited creep to reach the 1 mm/s slip threshold, then slides on mu_k.
double breakaway_fraction(const Eigen::Vector3d& direction, Stepper stepper = Stepper::kQuick,
                          bool align = true) {
  PushPullWorldModel model = testing::box_only_model(200.0);
  model.stepper.kind = stepper;
  model.friction.align_with_load = align;
  PushPullWorld world(model);
  const double dt = 1e-3;
  for (int k = 0; k < 200; ++k) world.step(dt);
  for (int k = 1; k < 4000; ++k) {
    const double fraction = 0.5 + 0.5 * k * dt;
    world.set_object_external_force(fraction * 200.0 * kG * direction, kLowPush);
    world.step(dt);
    if (world.object_data().v_W.norm() > 1e-2) return fraction;
  }
  return -1.0;
}

Eigen::Vector3d heading(double angle_rad) {
  return Eigen::Vector3d(std::cos(angle_rad), std::sin(angle_rad), 0.0);
}

TEST(PushPullFriction, BreakawayForceIsTheSameInEveryDirection) {
  const double along_x = breakaway_fraction(heading(0.0));
  std::cout << "breakaway push / m g (aligned rows, QuickStep): 0 deg " << along_x;
  EXPECT_NEAR(along_x, 0.8125, 0.005);
  for (double deg : {30.0, 45.0, 60.0, 90.0, 135.0}) {
    const double at = breakaway_fraction(heading(deg * 3.14159265358979323846 / 180.0));
    std::cout << ", " << deg << " deg " << at;
    EXPECT_NEAR(at, along_x, 0.002) << deg << " deg";
  }
  const double exact_45 = breakaway_fraction(heading(0.785398163397448), Stepper::kExact);
  std::cout << "; dWorldStep 45 deg " << exact_45 << "\n";
  EXPECT_NEAR(exact_45, along_x, 0.002);
}

// What the alignment removes: ODE's pyramid on fixed axes holds sqrt(2) mu_s m g at 45 deg.
TEST(PushPullFriction, FixedAxisPyramidFavoursTheDiagonal) {
  const double along_x = breakaway_fraction(heading(0.0), Stepper::kQuick, false);
  const double diagonal = breakaway_fraction(heading(0.785398163397448), Stepper::kQuick, false);
  std::cout << "breakaway push / m g (fixed axes): 0 deg " << along_x << ", 45 deg " << diagonal
            << "\n";
  EXPECT_NEAR(along_x, 0.8125, 0.005);
  EXPECT_NEAR(diagonal, 0.8 * std::sqrt(2.0), 0.03);
}

}  // namespace
}  // namespace moth::plant::ode
