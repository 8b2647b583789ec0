// The members the humanoid plant calls every cycle do not allocate.
#include <gtest/gtest.h>

#include "plant/ode/urdf_world.h"
#include "rt/core/alloc_guard.h"
#include "tests/plant/ode/test_support.h"

namespace moth::plant::ode {
namespace {

using testing::robot_urdf;

TEST(UrdfWorldAllocation, CycleMembersDoNotAllocateAfterTheFirstStep) {
  ASSERT_TRUE(rt::allocation_hook_installed());
  UrdfWorld world(robot_urdf("hrp2a.urdf"), UrdfWorldOptions{});
  Eigen::VectorXd q, qd, tau, unused;
  testing::random_joint_state(world, 0.5, 1.0, 31, q, qd);
  testing::random_joint_state(world, 1.0, 0.0, 32, tau, unused);
  Eigen::VectorXd q_out(q.size()), qd_out(q.size());
  Eigen::Vector3d p(0, 0, 1), v(0.1, 0, 0), w(0, 0.1, 0), p_com, v_com, lin, ang;
  Eigen::Quaterniond quat = Eigen::Quaterniond::Identity();
  world.set_state(p, quat, v, w, q, qd);
  world.step(1e-3);  // ODE sizes its step arena on the first step

  rt::AllocationCounter counter;
  for (int k = 0; k < 20; ++k) {
    world.set_joint_torques(tau);
    world.step(1e-3);
    world.joint_positions(q_out);
    world.joint_velocities(qd_out);
    world.base_state(p, quat, v, w);
    for (std::size_t i = 0; i < world.link_count(); ++i) world.link_state(i, p, quat, v, w);
    world.center_of_mass(p_com, v_com);
    world.momentum(lin, ang);
  }
  world.set_state(p, quat, v, w, q, qd);
  EXPECT_EQ(counter.count(), 0u);
}

}  // namespace
}  // namespace moth::plant::ode
