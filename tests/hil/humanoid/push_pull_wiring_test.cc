// The plant-to-generator wiring: the latched state, put through the generator's own rbd model,
// gives back the poses ODE reports (base frame convention, quaternion order, joint order), and
// the wrenches arrive unchanged in the generator's limb order.
#include <gtest/gtest.h>

#include "control/rbd/data.h"
#include "control/rbd/kinematics.h"
#include "control/rbd/urdf_loader.h"
#include "hil/humanoid/push_pull_tasks.h"
#include "humanoid_test_util.h"

namespace moth::hil {
namespace {

TEST(PushPullWiring, LatchedStateReproducesOdePoses) {
  config::Document doc =
      config::Document::load(humanoid_test::shipped("push-pull-2robots-qp.yaml"));
  config::Map root = doc.root();
  const PushPullScenarioModel model = read_push_pull(root, doc, 0.001);
  doc.throw_if_errors();
  plant::ode::PushPullWorld world(model.world);
  for (int k = 0; k < 200; ++k) world.step(0.001);  // settled, loaded by the welds
  for (std::size_t r = 0; r < 2; ++r) {
    const control::rbd::Model rbd = control::rbd::load_urdf_file(model.world.robots[r].urdf_path);
    const control::humanoid::GeneratorModel g =
        control::humanoid::make_generator_model(rbd, model.robots[r].generator);
    control::humanoid::GeneratorIn in(g);
    const plant::ode::RobotData& d = world.robot_data(r);
    latch_sensors(d, in);
    control::rbd::Data data(rbd);
    control::rbd::forward_kinematics(rbd, data, in.q);
    // Not to rounding: ODE's hinges hold their constraints to ERP/CFM under load, so the bodies'
    // poses and the joint angles disagree by ~1e-5 m at the soles, 1e-4 m at the hands (measured
    // 1.4e-5 and 1.05e-4 m; a wrong frame, quaternion order or joint order gives centimetres).
    const auto at = [&](const char* frame) {
      return data.oMf[static_cast<std::size_t>(control::rbd::frame_index(rbd, frame))];
    };
    EXPECT_LT((at("r_sole").p - d.right_foot.sole.p_W).norm(), 1e-4) << r;
    EXPECT_LT((at("l_sole").p - d.left_foot.sole.p_W).norm(), 1e-4) << r;
    EXPECT_LT((at("r_hand").p - d.grasps[0].hand.p_W).norm(), 5e-4) << r;
    EXPECT_LT((at("l_hand").p - d.grasps[1].hand.p_W).norm(), 5e-4) << r;
    EXPECT_LT((at("r_sole").R - d.right_foot.sole.quat_W.toRotationMatrix()).norm(), 1e-3) << r;
    // Limb order: [right, left] in both.
    EXPECT_EQ(in.foot_wrench_sole[control::humanoid::kRight].head<3>(),
              d.right_foot.wrench_sole.force_N);
    EXPECT_EQ(in.foot_wrench_sole[control::humanoid::kLeft].head<3>(),
              d.left_foot.wrench_sole.force_N);
    EXPECT_EQ(in.hand_wrench_W[control::humanoid::kRight].head<3>(), d.grasps[0].wrench_W.force_N);
    // Standing: the feet carry the robot (58 kg) less what hangs on the welds, > 75 %.
    const double fz = d.right_foot.wrench_sole.force_N.z() + d.left_foot.wrench_sole.force_N.z();
    EXPECT_GT(fz, 0.75 * rbd.mass_kg * 9.81) << r;
  }
}

}  // namespace
}  // namespace moth::hil
