// step() allocates nothing once GeneratorData is sized, for every generator kind, with QP
// recording on (the recorder copies into preallocated slots) and the ankles' window.
#include <gtest/gtest.h>

#include "humanoid_test_util.h"
#include "rt/core/alloc_guard.h"

namespace moth::control::humanoid::testing {
namespace {

class HumanoidAllocation : public ::testing::TestWithParam<GeneratorKind> {};

TEST_P(HumanoidAllocation, StepDoesNotAllocate) {
  ASSERT_TRUE(moth::rt::allocation_hook_installed());
  GeneratorConfig config = config_of(GetParam());
  config.dump = DumpSchedule{3, 4, 8};
  config.hand_ref_from_command = true;
  // The soles' centre of pressure and the ankles' window run every cycle too.
  config.sole_support_set = true;
  config.sole_support = {SoleRectangle{-0.1, 0.13, -0.08, 0.05},
                         SoleRectangle{-0.1, 0.13, -0.05, 0.08}};
  config.ankle_cop_window = true;
  const GeneratorModel model = make_model("hrp2a", config);
  GeneratorData data(model);
  GeneratorIn in(model);
  GeneratorOut out(model);
  standing_state(model, in);
  KinematicPlant plant(model);
  step(model, data, in, out);  // the first (cold) cycle
  plant.step(model, out, in);
  in.foot_wrench_sole[0] << 3.0, -2.0, 280.0, 0.0, 0.0, 0.0;
  moth::rt::AllocationCounter counter;
  for (int k = 0; k < 20; ++k) {
    step(model, data, in, out);
    plant.step(model, out, in);
  }
  EXPECT_EQ(counter.count(), 0u);
  EXPECT_EQ(out.status, qp::QpStatus::kOptimal);
  EXPECT_TRUE(out.phi_ref.allFinite());
}

INSTANTIATE_TEST_SUITE_P(Kinds, HumanoidAllocation,
                         ::testing::Values(GeneratorKind::kQp, GeneratorKind::kQpNoJointTorque,
                                           GeneratorKind::kQpFrictionCone, GeneratorKind::kPd),
                         [](const auto& param_info) {
                           std::string s = generator_kind_name(param_info.param);
                           for (char& c : s) c = c == '-' ? '_' : c;
                           return s;
                         });

}  // namespace
}  // namespace moth::control::humanoid::testing
