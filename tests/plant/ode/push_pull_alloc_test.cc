// What the push/pull world's step allocates after configure. moth's own code (servos, contact
// set-up, sensor readings) allocates nothing; ODE's collision (dCollide into a caller array),
// joint group (dJointGroupEmpty keeps its arena) and step arena (sized by the first steps)
// are measured here too, so an allocation anywhere in a step fails the test.
#include <gtest/gtest.h>

#include <iostream>

#include "plant/ode/push_pull_world.h"
#include "rt/core/alloc_guard.h"
#include "tests/plant/ode/push_pull_support.h"

namespace moth::plant::ode {
namespace {

void expect_no_allocation_in_step(Stepper kind) {
  ASSERT_TRUE(rt::allocation_hook_installed());
  PushPullWorldModel m = testing::two_robot_model(200.0);
  m.stepper.kind = kind;
  PushPullWorld world(m);
  // The first steps size ODE's step arena and the contact group's arena.
  std::uint64_t first = 0;
  {
    rt::AllocationCounter counter;
    for (int k = 0; k < 20; ++k) world.step(1e-3);
    first = counter.count();
  }
  world.set_object_external_force(Eigen::Vector3d(1800.0, 0.0, 0.0),
                                  Eigen::Vector3d(-0.3, 0.0, -0.3));
  Eigen::VectorXd ref = world.robot_data(0).q_rad;
  rt::AllocationCounter counter;
  for (int k = 0; k < 300; ++k) {  // the box and the robots start to slide: contacts change
    ref(0) += 1e-5;
    world.set_joint_reference(0, ref);
    world.step(1e-3);
  }
  std::cout << (kind == Stepper::kExact ? "dWorldStep" : "QuickStep")
            << ": allocations in the first 20 steps " << first << ", in the next 300 "
            << counter.count() << "\n";
  EXPECT_EQ(counter.count(), 0u);
}

TEST(PushPullAllocation, QuickStepWorldDoesNotAllocateAfterTheFirstSteps) {
  expect_no_allocation_in_step(Stepper::kQuick);
}

TEST(PushPullAllocation, ExactStepWorldDoesNotAllocateAfterTheFirstSteps) {
  expect_no_allocation_in_step(Stepper::kExact);
}

}  // namespace
}  // namespace moth::plant::ode
