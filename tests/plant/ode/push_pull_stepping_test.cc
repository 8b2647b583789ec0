// The two-robot world (HRP-2A pushing, HRP-2 pulling, a 200 kg box, four welds, foot
// contacts) on the chosen stepper against the dWorldStep reference and against smaller steps,
// on world-level quantities: the box's displacement under a known push, the foot reactions at
// rest, the weld forces, and Coulomb's law on the sliding box. Speed is in
// tools/bench/ode_world_bench.cc, not here.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <iostream>
#include <string>

#include "plant/ode/push_pull_world.h"
#include "rt/core/alloc_guard.h"
#include "tests/plant/ode/push_pull_support.h"

namespace moth::plant::ode {
namespace {

struct Outcome {
  double feet_z_at_rest_N = 0.0;       // both robots' feet, after settling
  double weight_on_feet_N = 0.0;       // robots' weight + what the welds carry (expected value)
  double object_floor_z_N = 0.0;       // floor on the box at rest
  double push_weld_x_N = 0.0;          // pushing robot's two welds, x force, under the push
  double object_displacement_m = 0.0;  // along x after the push
  double max_tilt_rad = 0.0;
  double sliding_friction_ratio = 0.0;  // mean |F_t| / F_n on the box while all 4 corners slide
};

// Settle 0.5 s, then push the box along +x with 1800 N (0.92 of its weight) for 1 s, low on
// its back, and measure. Times in steps of dt.
Outcome run(Stepper kind, int iterations, double dt, double sor_w = 1.3) {
  PushPullWorldModel m = testing::two_robot_model(200.0);
  m.stepper.kind = kind;
  m.stepper.quick_iterations = iterations;
  m.stepper.quick_sor_w = sor_w;
  PushPullWorld world(m);
  const int settle = static_cast<int>(std::lround(0.5 / dt));
  const int push = static_cast<int>(std::lround(1.0 / dt));
  Outcome out;
  for (int k = 0; k < settle; ++k) world.step(dt);
  const RobotData& a = world.robot_data(0);
  const RobotData& b = world.robot_data(1);
  for (const RobotData* d : {&a, &b}) {
    out.feet_z_at_rest_N += d->left_foot.wrench_W.force_N.z() + d->right_foot.wrench_W.force_N.z();
    for (const GraspData& g : d->grasps) out.weight_on_feet_N -= g.wrench_W.force_N.z();
  }
  out.weight_on_feet_N += world.total_weight_N() - 200.0 * m.gravity_mps2;
  out.object_floor_z_N = world.object_data().floor_W.force_N.z();
  const Eigen::Vector3d start = world.object_data().pose.p_W;
  world.set_object_external_force(Eigen::Vector3d(1800.0, 0.0, 0.0),
                                  Eigen::Vector3d(-0.3, 0.0, -0.3));
  int sliding_steps = 0;
  for (int k = 0; k < push; ++k) {
    world.step(dt);
    const ObjectData& o = world.object_data();
    out.max_tilt_rad = std::max(out.max_tilt_rad, o.tilt_rad);
    if (o.sliding_contacts == o.contacts && o.contacts > 0) {
      out.sliding_friction_ratio += o.floor_W.force_N.head<2>().norm() / o.floor_W.force_N.z();
      ++sliding_steps;
    }
  }
  if (sliding_steps > 0) out.sliding_friction_ratio /= sliding_steps;
  for (const GraspData& g : a.grasps) out.push_weld_x_N += g.wrench_W.force_N.x();
  out.object_displacement_m = world.object_data().pose.p_W.x() - start.x();
  return out;
}

void print(const char* name, const Outcome& o) {
  std::cout << name << ": feet at rest " << o.feet_z_at_rest_N << " N (robots + weld load "
            << o.weight_on_feet_N << " N), box on floor " << o.object_floor_z_N
            << " N, push-robot welds x " << o.push_weld_x_N << " N, box moved "
            << o.object_displacement_m << " m, max tilt " << o.max_tilt_rad
            << " rad, sliding |F_t|/F_n " << o.sliding_friction_ratio << "\n";
}

TEST(PushPullStepping, AtRestLikeDWorldStepSlidingOnCoulombConvergingInDtAndIterations) {
  const Outcome exact = run(Stepper::kExact, 1, 1e-3);
  const Outcome exact_half = run(Stepper::kExact, 1, 5e-4);
  const Outcome quick = run(Stepper::kQuick, 50, 1e-3);
  const Outcome quick_half = run(Stepper::kQuick, 50, 5e-4);
  print("dWorldStep 1 ms", exact);
  print("dWorldStep 0.5 ms", exact_half);
  print("QuickStep 50 it. 1 ms", quick);
  print("QuickStep 50 it. 0.5 ms", quick_half);
  for (const Outcome* o : {&exact, &exact_half, &quick, &quick_half}) {
    // Vertical balance at rest: the feet carry the robots and whatever the welds hold up.
    EXPECT_NEAR(o->feet_z_at_rest_N, o->weight_on_feet_N, 0.01 * o->weight_on_feet_N);
  }
  // At rest QuickStep and dWorldStep agree on the support forces (measured: 0.5 % feet, 0.4 %
  // box; at 0.5 ms 0.1 % and 0.01 %).
  EXPECT_NEAR(quick.feet_z_at_rest_N, exact.feet_z_at_rest_N, 0.01 * exact.feet_z_at_rest_N);
  EXPECT_NEAR(quick.object_floor_z_N, exact.object_floor_z_N, 0.01 * exact.object_floor_z_N);
  EXPECT_NEAR(quick_half.feet_z_at_rest_N, exact.feet_z_at_rest_N, 0.002 * exact.feet_z_at_rest_N);
  // dWorldStep converges as the step halves: displacement 0.446 / 0.442 m (0.9 %), push-robot
  // welds 137 / 128 N (7 %), tilt 6.8e-7 rad both.
  EXPECT_NEAR(exact_half.object_displacement_m, exact.object_displacement_m,
              0.02 * exact.object_displacement_m);
  EXPECT_NEAR(exact_half.push_weld_x_N, exact.push_weld_x_N, 0.1 * exact.push_weld_x_N);
  // Under the push the box slides (mu_k = 0.6) and drags both robots. QuickStep keeps the
  // sliding box on Coulomb's law, |F_t| / F_n = mu_k; dWorldStep does not (0.65-0.79 while
  // the normal forces shift between the corners), so it moves the box half as far. Measured:
  // displacement 0.90 m (QuickStep 50 it.), 0.86 m (50 it. at 0.5 ms, 200 it. at 1 ms),
  // 0.85 m (400 it.) against 0.45 m (dWorldStep).
  EXPECT_NEAR(quick.sliding_friction_ratio, 0.6, 0.005);
  EXPECT_NEAR(quick_half.sliding_friction_ratio, 0.6, 0.005);
  EXPECT_GT(exact.sliding_friction_ratio, 0.62);
  const Outcome quick_200 = run(Stepper::kQuick, 200, 1e-3);
  print("QuickStep 200 it. 1 ms", quick_200);
  EXPECT_NEAR(quick_200.sliding_friction_ratio, 0.6, 0.005);
  EXPECT_NEAR(quick_half.object_displacement_m, quick.object_displacement_m,
              0.06 * quick.object_displacement_m);
  EXPECT_NEAR(quick_200.object_displacement_m, quick.object_displacement_m,
              0.06 * quick.object_displacement_m);
  EXPECT_GT(quick.object_displacement_m, 1.5 * exact.object_displacement_m);
}

}  // namespace
}  // namespace moth::plant::ode
