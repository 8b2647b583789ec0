#include "control/teleop/slave_arm_law.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <numbers>
#include <stdexcept>

#include "rt/core/alloc_guard.h"
#include "table_2_2.h"

namespace moth::control {
namespace {

using ::testing::HasSubstr;
using testing::table_2_2_slave_law;
using testing::xyz;

constexpr double kTight = 1e-15;  // sums of a few products of O(1e-2) numbers: rounding only

TEST(SlaveArmLaw, ReferenceVelocityIsKsGfm) {
  // Eq. 2.1 with Table 2.2's K_s = 1/1400 and G = 10: 1.4 N asks for 0.01 m/s.
  const SlaveArmLawModel model = table_2_2_slave_law();
  const Vector6 f_m = (Vector6() << 1.4, -2.8, 0.0, 0.5, 0.5, 0.5).finished();
  const Vector6 v = reference_velocity(model, f_m);
  EXPECT_NEAR(v(0), 0.01, kTight);
  EXPECT_NEAR(v(1), -0.02, kTight);
  EXPECT_EQ(v(2), 0.0);
  EXPECT_EQ(v.tail<3>(), Eigen::Vector3d::Zero());  // rotational K_s = 0
}

TEST(SlaveArmLaw, CommandIsTheSumOfTheFourTermsOfEq2_3) {
  const SlaveArmLawModel model = table_2_2_slave_law();
  SlaveArmLawData data;
  reset(data);
  data.previous_velocity_W_mps[0] = xyz(0.004);  // v_s(t - dt)
  data.previous_velocity_W_mps[1] = xyz(0.003);  // v_s(t - 2dt)
  SlaveArmLawIn in;
  in.master_force_delayed_W_N = xyz(1.4);
  in.virtual_pose_delayed_W = xyz(0.105);
  in.slave_pose_W = xyz(0.100);
  in.slave_velocity_W_mps = xyz(0.005);
  in.measured_wrench_W_N = xyz(7.0);
  SlaveArmLawOut out;
  slave_velocity_command(model, data, in, out);
  // 0.01 - 7/1400 + 0.08 * 0.005 - 0.3 * 0.001 = 0.01 - 0.005 + 0.0004 - 0.0003
  EXPECT_NEAR(out.reference_velocity_mps(0), 0.01, kTight);
  EXPECT_NEAR(out.feedback_mps(0), -0.005, kTight);
  EXPECT_NEAR(out.coupling_mps(0), 0.0004, kTight);
  EXPECT_NEAR(out.damping_mps(0), -0.0003, kTight);
  EXPECT_NEAR(out.velocity_command_mps(0), 0.0051, kTight);
  EXPECT_NEAR(out.velocity_command_mps(2), 0.0051, kTight);
  EXPECT_EQ(out.velocity_command_mps.tail<3>(), Eigen::Vector3d::Zero());
  // The measured velocity moved into the history: next cycle's v_s(t - dt).
  EXPECT_EQ(data.previous_velocity_W_mps[0](0), 0.005);
  EXPECT_EQ(data.previous_velocity_W_mps[1](0), 0.004);
}

TEST(SlaveArmLaw, WithoutForceFeedbackOnlyTheKsFsTermIsDropped) {
  SlaveArmLawModel model = table_2_2_slave_law();
  model.force_feedback = false;
  SlaveArmLawData data;
  reset(data);
  SlaveArmLawIn in;
  in.master_force_delayed_W_N = xyz(1.4);
  in.measured_wrench_W_N = xyz(20.0);
  SlaveArmLawOut out;
  slave_velocity_command(model, data, in, out);
  EXPECT_EQ(out.feedback_mps, Vector6::Zero());
  EXPECT_NEAR(out.velocity_command_mps(0), 0.01, kTight);  // the reference keeps its K_s G scale
}

TEST(SlaveArmLaw, CouplingMapsTheOrientationErrorThroughBAndWrapsAngles) {
  SlaveArmLawModel model;
  model.coupling_gain = Vector6::Constant(2.0);
  SlaveArmLawData data;
  reset(data);
  SlaveArmLawIn in;
  // Yaw of the slave 3.1 rad, of the virtual arm -3.1 rad: 0.083 rad apart the short way.
  in.slave_pose_W << 0, 0, 0, 0.0, 0.4, 3.1;
  in.virtual_pose_delayed_W << 0, 0, 0, 0.0, 0.4, -3.1;
  SlaveArmLawOut out;
  slave_velocity_command(model, data, in, out);
  const double dyaw = 2.0 * std::numbers::pi - 6.2;
  // B's rotational block at the slave's orientation, column yaw: (0, 0, 1).
  EXPECT_NEAR(out.coupling_mps(5), 2.0 * dyaw, 1e-12);
  EXPECT_NEAR(out.coupling_mps(3), 0.0, 1e-12);
  // A roll error goes through T's first column: (cy cp, sy cp, -sp).
  in.virtual_pose_delayed_W << 0, 0, 0, 0.01, 0.4, 3.1;
  slave_velocity_command(model, data, in, out);
  EXPECT_NEAR(out.coupling_mps(3), 2.0 * 0.01 * std::cos(3.1) * std::cos(0.4), 1e-12);
  EXPECT_NEAR(out.coupling_mps(5), -2.0 * 0.01 * std::sin(0.4), 1e-12);
}

TEST(SlaveArmLaw, NegativeGainIsAClearError) {
  SlaveArmLawModel model = table_2_2_slave_law();
  model.damping(1) = -0.3;
  try {
    validate(model);
    FAIL() << "negative damping accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), HasSubstr("damping (D)[1]"));
  }
  EXPECT_NO_THROW(validate(table_2_2_slave_law()));
}

TEST(SlaveArmLaw, StepDoesNotAllocate) {
  const SlaveArmLawModel model = table_2_2_slave_law();
  SlaveArmLawData data;
  SlaveArmLawIn in;
  SlaveArmLawOut out;
  in.slave_pose_W << 0, 0, 0, 0.1, 0.2, 0.3;
  rt::AllocationCounter counter;
  for (int k = 0; k < 1000; ++k) {
    in.measured_wrench_W_N(0) = 0.01 * k;
    slave_velocity_command(model, data, in, out);
  }
  EXPECT_EQ(counter.count(), 0u);
  EXPECT_TRUE(out.velocity_command_mps.allFinite());
}

}  // namespace
}  // namespace moth::control
