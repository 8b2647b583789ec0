// Humanoids in the push/pull world: standing on their servos (eq. 4.13) with the whole weight
// on the feet, welded hands that read the load they carry, and the foot/wrist sensor senses.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "plant/ode/push_pull_world.h"
#include "rt/core/alloc_guard.h"
#include "tests/plant/ode/push_pull_support.h"

namespace moth::plant::ode {
namespace {

constexpr double kG = 9.81;

PushPullWorldModel one_robot(const std::string& urdf, Stepper stepper) {
  PushPullWorldModel m;
  m.with_object = false;
  m.stepper.kind = stepper;
  m.robots = {testing::standing_robot(urdf, 0.3, -0.2, 0.4)};
  return m;
}

class Standing : public ::testing::TestWithParam<const char*> {};

TEST_P(Standing, FeetCarryTheWeightWithNoTangentialForce) {
  PushPullWorld world(one_robot(GetParam(), Stepper::kQuick));
  const double weight = world.total_weight_N();
  const RobotData& d = world.robot_data(0);
  // Soles start on the floor, flat, where the pose asked.
  for (const FootData* foot : {&d.left_foot, &d.right_foot}) {
    EXPECT_NEAR(foot->sole.p_W.z(), 0.0, 1e-9);
    EXPECT_NEAR((foot->sole.quat_W * Eigen::Vector3d::UnitZ()).z(), 1.0, 1e-9);
  }
  const Eigen::Vector3d left0 = d.left_foot.sole.p_W, right0 = d.right_foot.sole.p_W;
  const Eigen::VectorXd q0 = d.q_rad;
  for (int k = 0; k < 2000; ++k) world.step(1e-3);
  // Averaged over the last 0.2 s and at the last step.
  Eigen::Vector3d mean_force = Eigen::Vector3d::Zero();
  for (int k = 0; k < 200; ++k) {
    world.step(1e-3);
    mean_force += (d.left_foot.wrench_W.force_N + d.right_foot.wrench_W.force_N) / 200.0;
  }
  const Eigen::Vector3d last = d.left_foot.wrench_W.force_N + d.right_foot.wrench_W.force_N;
  std::cout << GetParam() << " standing 2.2 s: weight " << weight << " N, foot force sum "
            << last.transpose() << " N (mean " << mean_force.transpose() << "), left/right z "
            << d.left_foot.wrench_sole.force_N.z() << " / " << d.right_foot.wrench_sole.force_N.z()
            << " N, sole drift " << (d.left_foot.sole.p_W - left0).norm() << " / "
            << (d.right_foot.sole.p_W - right0).norm() << " m, max |q - q0| "
            << (d.q_rad - q0).cwiseAbs().maxCoeff() << " rad, contacts " << d.left_foot.contacts
            << "+" << d.right_foot.contacts << "\n";
  EXPECT_NEAR(last.z(), weight, 0.01 * weight);
  EXPECT_NEAR(mean_force.z(), weight, 0.002 * weight);
  EXPECT_LT(last.head<2>().norm(), 0.005 * weight);
  // In the sole frame too (soles flat: z is up), and each foot takes a share.
  EXPECT_NEAR(d.left_foot.wrench_sole.force_N.z() + d.right_foot.wrench_sole.force_N.z(), weight,
              0.01 * weight);
  EXPECT_GT(d.left_foot.wrench_sole.force_N.z(), 0.3 * weight);
  EXPECT_GT(d.right_foot.wrench_sole.force_N.z(), 0.3 * weight);
  EXPECT_LT((d.left_foot.sole.p_W - left0).norm(), 1e-3);
  EXPECT_LT((d.right_foot.sole.p_W - right0).norm(), 1e-3);
  EXPECT_EQ(d.other_floor_contacts, 0);
  EXPECT_EQ(d.left_foot.sliding_contacts + d.right_foot.sliding_contacts, 0);
}

INSTANTIATE_TEST_SUITE_P(Robots, Standing, ::testing::Values("hrp2.urdf", "hrp2a.urdf"));

TEST(Servo, TorqueFollowsEq413AndClampsAtEffort) {
  PushPullWorld world(one_robot("hrp2.urdf", Stepper::kQuick));
  const JointServo& servo = world.servo(0);
  const control::rbd::Model& model = world.rbd_model(0);
  const int knee = control::rbd::joint_index(model, "r_knee");
  EXPECT_DOUBLE_EQ(servo.tau_max_Nm(knee), 300.0);  // URDF effort
  const auto n = static_cast<Eigen::Index>(model.njoints);
  Eigen::VectorXd ref = Eigen::VectorXd::Zero(n), phi = Eigen::VectorXd::Zero(n),
                  rate = Eigen::VectorXd::Zero(n), tau(n);
  ref(knee) = 0.01;
  servo_torques(servo, ref, phi, rate, tau);
  EXPECT_DOUBLE_EQ(tau(knee), servo.gain_Nm_per_rad(knee) * 0.01);
  ref(knee) = -1.0;
  servo_torques(servo, ref, phi, rate, tau);
  EXPECT_DOUBLE_EQ(tau(knee), -300.0);
  EXPECT_EQ(tau.cwiseAbs().maxCoeff(), 300.0);
}

TEST(Servo, GroupGainsTakeTheLongestPrefix) {
  const control::rbd::Model model = control::rbd::load_urdf_file(testing::robot_path("hrp2.urdf"));
  ServoModel s;
  s.default_gain_Nm_per_rad = 100.0;
  s.groups = {{"r_", 200.0, 0.0}, {"r_knee", 300.0, 0.0}};
  const JointServo servo = make_joint_servo(model, s);
  EXPECT_EQ(servo.gain_Nm_per_rad(control::rbd::joint_index(model, "r_knee")), 300.0);
  EXPECT_EQ(servo.gain_Nm_per_rad(control::rbd::joint_index(model, "r_hip_roll")), 200.0);
  EXPECT_EQ(servo.gain_Nm_per_rad(control::rbd::joint_index(model, "l_knee")), 100.0);
  s.groups = {{"x_knee", 1.0, 0.0}};
  EXPECT_THROW(make_joint_servo(model, s), std::invalid_argument);
}

// A 4 kg box hanging from the right hand (welded at start, off the floor): the wrist reads the
// object's weight pulling the hand down, and the feet carry robot + object.
TEST(Grasp, WeldFeedbackEqualsTheLoadItCarries) {
  PushPullWorldModel m;
  m.stepper.kind = Stepper::kQuick;
  RobotPlacementModel r = testing::standing_robot("hrp2.urdf", 0.0, 0.0, 0.0);
  const Eigen::Vector3d hand = testing::hand_in_world(r, "r_hand");
  m.object.size_m = Eigen::Vector3d(0.1, 0.1, 0.1);
  m.object.mass_kg = 4.0;
  m.object.x_m = hand.x();
  m.object.y_m = hand.y();
  m.object_lift_m = hand.z() - 0.05 - 0.05;  // box centre 5 cm below the hand point
  m.object.handles = {HandleModel{"top", Eigen::Vector3d(0.0, 0.0, 0.05)}};
  r.grasps = {GraspModel{"r_hand", "top", 0.0}};
  r.servo = testing::hrp2_servo(3.0);  // the hanging box is a lightly damped pendulum
  m.robots = {r};
  PushPullWorld world(m);
  const GraspData& g = world.robot_data(0).grasps[0];
  EXPECT_TRUE(g.welded);
  EXPECT_LT(g.hand_to_handle_at_weld_m, 1e-9);
  for (int k = 0; k < 2000; ++k) world.step(1e-3);
  const RobotData& d = world.robot_data(0);
  const double load = 4.0 * kG;
  Wrench mean;  // over the last 0.5 s, in world axes
  double feet = 0.0;
  Eigen::Vector3d lever_moment = Eigen::Vector3d::Zero();  // (COM - hand point) x force
  for (int k = 0; k < 500; ++k) {
    world.step(1e-3);
    lever_moment += (world.object_data().pose.p_W - g.hand.p_W).cross(-g.wrench_W.force_N) / 500.0;
    mean.force_N += g.wrench_W.force_N / 500.0;
    mean.moment_Nm += g.wrench_W.moment_Nm / 500.0;
    feet += (d.left_foot.wrench_W.force_N.z() + d.right_foot.wrench_W.force_N.z()) / 500.0;
  }
  std::cout << "hanging 4 kg: wrist force (world) " << g.wrench_W.force_N.transpose()
            << " N, moment " << g.wrench_W.moment_Nm.transpose() << " N m; hand axes "
            << g.wrench_hand.force_N.transpose() << " N; object contacts "
            << world.object_data().contacts << "\n";
  EXPECT_EQ(world.object_data().contacts, 0);
  std::cout << "  mean over 0.5 s: force " << mean.force_N.transpose() << " N, moment "
            << mean.moment_Nm.transpose() << " N m, feet " << feet << " N\n";
  // 2 %: the box still sways a little on the servoed arm.
  EXPECT_NEAR(mean.force_N.z(), -load, 0.02 * load);
  EXPECT_LT(mean.force_N.head<2>().norm(), 0.02 * load);
  // The moment about the hand point is that of the load at the box's COM (the wrist sags, so
  // the COM is a few mm off the vertical through the hand): moment on the hand =
  // (p_COM - p_hand) x (force of the hand on the box) = (p_COM - p_hand) x (-f).
  EXPECT_NEAR((mean.moment_Nm + lever_moment).norm(), 0.0, 0.01)
      << "lever " << -lever_moment.transpose();
  // Hand axes: the same vector rotated into the hand frame.
  EXPECT_NEAR((g.hand.quat_W * g.wrench_hand.force_N - g.wrench_W.force_N).norm(), 0.0, 1e-9);
  EXPECT_NEAR(feet, world.total_weight_N(), 0.01 * world.total_weight_N());
}

}  // namespace
}  // namespace moth::plant::ode

namespace moth::plant::ode {
namespace {

std::string configure_error(const PushPullWorldModel& m) {
  try {
    PushPullWorld world(m);
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

TEST(PushPullConfigure, BadInputIsRefusedNamingWhat) {
  PushPullWorldModel m = testing::two_robot_model(200.0);
  m.robots[0].grasps[0].hand_frame = "r_hnad";
  EXPECT_NE(configure_error(m).find("no hand frame 'r_hnad'"), std::string::npos)
      << configure_error(m);
  m = testing::two_robot_model(200.0);
  m.robots[1].grasps[1].handle = "nowhere";
  EXPECT_NE(configure_error(m).find("no handle 'nowhere'"), std::string::npos);
  m = testing::two_robot_model(200.0);
  // One knee bent more than the other: both soles cannot be flat on the floor.
  m.robots[0].q0_rad(control::rbd::joint_index(control::rbd::load_urdf_file(m.robots[0].urdf_path),
                                               "l_knee")) += 0.2;
  const std::string tilted = configure_error(m);
  EXPECT_NE(tilted.find("'l_sole' is tilted"), std::string::npos) << tilted;
  m = testing::two_robot_model(200.0);
  m.robots[0].q0_rad.resize(3);
  EXPECT_NE(configure_error(m).find("expected 32"), std::string::npos) << configure_error(m);
}

}  // namespace
}  // namespace moth::plant::ode
