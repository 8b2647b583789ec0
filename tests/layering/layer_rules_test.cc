// The layer checker itself: each rule on single includes, and the fixture tree (fixture/), whose
// files break every rule once or more, must give exactly the expected file:line list.
#include "layer_rules.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace moth::layering {
namespace {

bool allowed(const char* file, const char* include, bool angle = false) {
  return !check_include(file, include, angle).has_value();
}

TEST(LayerRules, ALayerMayIncludeItselfAndTheLayersBelow) {
  EXPECT_TRUE(allowed("rt/core/executive.cc", "rt/core/task.h"));
  EXPECT_TRUE(allowed("drivers/can/bus.h", "rt/core/status.h"));
  EXPECT_TRUE(allowed("control/teleop/law.h", "control/qp/solver.h"));
  EXPECT_TRUE(allowed("hil/space/tasks.h", "plant/rig/slave_rig.h"));
  EXPECT_TRUE(allowed("hil/space/tasks.h", "control/teleop/slave_arm_law.h"));
  EXPECT_TRUE(allowed("tools/cli/main.cc", "hil/scenario/runner.h"));
}

TEST(LayerRules, NoLayerIncludesOneAboveIt) {
  EXPECT_FALSE(allowed("rt/core/task.h", "drivers/can/bus.h"));
  EXPECT_FALSE(allowed("drivers/can/bus.h", "control/math/pose6.h"));
  EXPECT_FALSE(allowed("control/dtc/delay_compensation.h", "plant/rig/table_servo.h"));
  EXPECT_FALSE(allowed("control/math/pose6.h", "plant/rig/table_servo.h", true));  // <...> too
  EXPECT_FALSE(allowed("plant/rig/slave_rig.h", "hil/space/rig_tasks.h"));
  EXPECT_FALSE(allowed("hil/space/rig_tasks.h", "tools/cli/run.h"));
  const auto rule = check_include("control/teleop/x.h", "plant/rig/y.h", false);
  ASSERT_TRUE(rule.has_value());
  EXPECT_EQ(*rule,
            "control must not include plant, a layer above it (layers: rt <- drivers <- control "
            "<- plant <- hil <- tools)");
}

TEST(LayerRules, PlantUsesControlsMathAndModelsOnly) {
  EXPECT_TRUE(allowed("plant/rig/slave_arm.cc", "control/math/pose6.h"));
  EXPECT_TRUE(allowed("plant/ode/world.cc", "control/rbd/urdf_loader.h"));
  for (const char* controller :
       {"control/teleop/slave_arm_law.h", "control/qp/solver.h", "control/dtc/delay_compensation.h",
        "control/delay/delay_line.h", "control/payload/payload_dynamics.h", "control/pose.h"}) {
    EXPECT_FALSE(allowed("plant/rig/x.cc", controller)) << controller;
  }
  // Nor through a model: what plant may use may not use a controller itself.
  EXPECT_FALSE(allowed("control/rbd/model.h", "control/qp/solver.h"));
  EXPECT_FALSE(allowed("control/math/pose6.h", "control/payload/payload_dynamics.h"));
  EXPECT_TRUE(allowed("control/rbd/spatial.h", "control/math/vector6.h"));
  EXPECT_TRUE(allowed("control/teleop/law.h", "control/rbd/model.h"));  // controllers may
}

TEST(LayerRules, RtUsesTheStandardLibraryOnly) {
  EXPECT_TRUE(allowed("rt/core/executive.cc", "vector", true));
  EXPECT_TRUE(allowed("rt/core/rt_setup.cc", "sys/mman.h", true));
  EXPECT_TRUE(allowed("rt/core/executive.cc", "local.h"));
  EXPECT_FALSE(allowed("rt/core/executive.cc", "Eigen/Core", true));
  EXPECT_FALSE(allowed("rt/core/config.cc", "yaml-cpp/yaml.h", true));
  EXPECT_TRUE(allowed("control/math/pose6.h", "Eigen/Core", true));  // only rt is restricted
}

TEST(LayerRules, FilesOutsideTheLayersAreNotChecked) {
  EXPECT_TRUE(allowed("tests/plant/rig/slave_arm_test.cc", "hil/space/rig_tasks.h"));
  EXPECT_TRUE(allowed("README.md", "plant/rig/x.h"));
}

TEST(LayerRules, FixtureTreeGivesEveryViolationWithItsLine) {
  const std::vector<Violation> found = check_tree(MOTH_LAYERING_FIXTURE_DIR);
  std::vector<std::string> where;
  for (const Violation& v : found) {
    where.push_back(v.file + ":" + std::to_string(v.line) + ": " + v.include);
  }
  const std::vector<std::string> expected = {
      "control/rbd/uses_qp.h:4: \"control/qp/solver.h\"",
      "control/teleop/uses_plant.h:5: \"plant/rig/slave_arm.h\"",
      "drivers/can/uses_hil.h:3: \"hil/space/rig_tasks.h\"",
      "plant/rig/uses_controller.cc:5: \"control/teleop/slave_arm_law.h\"",
      "plant/rig/uses_controller.cc:7: \"hil/space/rig_tasks.h\"",
      "rt/core/uses_above.h:3: <Eigen/Core>",
      "rt/core/uses_above.h:6: \"control/math/vector6.h\"",
  };
  EXPECT_EQ(where, expected);
  ASSERT_FALSE(found.empty());
  EXPECT_EQ(to_string(found[1]),
            "control/teleop/uses_plant.h:5: #include \"plant/rig/slave_arm.h\": control must not "
            "include plant, a layer above it (layers: rt <- drivers <- control <- plant <- hil <- "
            "tools)");
}

TEST(LayerRules, MothItselfIsClean) {
  // The same check as the `layering_check` test, here with the list in the failure message.
  std::string list;
  for (const Violation& v : check_tree(MOTH_SOURCE_DIR)) list += to_string(v) + "\n";
  EXPECT_EQ(list, "");
}

}  // namespace
}  // namespace moth::layering
