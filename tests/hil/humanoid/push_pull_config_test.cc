// The push_pull kind's configuration: the shipped files load, and a mistake is reported with
// file, line, key and what was expected (exit code 2 in `moth run`, through ConfigError).
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

#include "control/rbd/urdf_loader.h"
#include "hil/humanoid/sole_rectangle.h"
#include "humanoid_test_util.h"
#include "tests/common/scenario_load_error.h"
#include "tests/common/temp_file.h"

namespace moth::hil {
namespace {

using humanoid_test::scenario_copy;
using humanoid_test::shipped;
using ::testing::HasSubstr;

std::string error_of(const std::string& path) { return moth::test::scenario_load_error(path); }

TEST(PushPullConfig, ShippedScenariosLoad) {
  for (const char* name :
       {"push-pull-2robots-qp.yaml", "push-pull-2robots-pd.yaml", "push-pull-2robots-qp-nojt.yaml",
        "push-1robot.yaml", "pull-1robot.yaml"}) {
    const Scenario s = load_scenario(shipped(name));
    EXPECT_EQ(s.kind, "push_pull") << name;
    // generators, plant, metrics
    const std::size_t robots = std::string(name).find("2robots") != std::string::npos ? 2u : 1u;
    EXPECT_EQ(s.tasks.size(), robots + 2) << name;
    EXPECT_EQ(std::string(s.tasks[robots]->name()), "plant") << name;
  }
}

TEST(PushPullConfig, UnknownGeneratorKindNamesTheChoices) {
  const std::string e = error_of(scenario_copy("push-1robot.yaml", "bad-kind.yaml",
                                               {{"      kind: qp\n", "      kind: qpx\n"}}));
  EXPECT_THAT(e, HasSubstr("bad-kind.yaml:"));
  EXPECT_THAT(e, HasSubstr("robots[0].generator.kind"));
  EXPECT_THAT(
      e, HasSubstr(
             "expected one of 'qp', 'qp_no_joint_torque', 'qp_friction_cone' or 'pd', got 'qpx'"));
}

TEST(PushPullConfig, UnknownKeyAndBadNumberAreReportedTogether) {
  const std::string e = error_of(
      scenario_copy("push-1robot.yaml", "bad-keys.yaml",
                    {{"mass_kg: 25}", "mass_kg: -25, colour: red}"},
                     {"      foot_virtual_mass_kg: 1000\n", "      foot_virtual_mas_kg: 1000\n"}}));
  EXPECT_THAT(e, HasSubstr("object.mass_kg: expected a positive number"));
  EXPECT_THAT(e, HasSubstr("object.colour"));
  EXPECT_THAT(e, HasSubstr("robots[0].generator.foot_virtual_mas_kg"));
}

TEST(PushPullConfig, MissingRobotFileIsReportedAtItsKey) {
  const std::string e = error_of(scenario_copy("push-1robot.yaml", "bad-urdf.yaml",
                                               {{"robots/hrp2.urdf", "robots/hrp3.urdf"}}));
  EXPECT_THAT(e, HasSubstr("robots[0].urdf: expected a loadable robot file"));
  EXPECT_THAT(e, HasSubstr("hrp3.urdf"));
}

TEST(PushPullConfig, TwoRobotsWithOneRoleAreRefused) {
  const std::string e = error_of(scenario_copy("push-pull-2robots-qp.yaml", "two-push.yaml",
                                               {{"  - name: pull\n", "  - name: push\n"}}));
  EXPECT_THAT(e, HasSubstr("expected robots named push and pull"));
}

TEST(PushPullConfig, ServoGroupMatchingNoJointIsRefused) {
  // A typo would otherwise leave the default gain on the elbows silently.
  const std::string e = error_of(
      scenario_copy("push-1robot.yaml", "typo-group.yaml", {{"{joint: elbow,", "{joint: elbw,"}}));
  EXPECT_THAT(e, HasSubstr("typo-group.yaml:"));
  EXPECT_THAT(e, HasSubstr("robots[0]: cannot place the robot"));
  EXPECT_THAT(e, HasSubstr("elbw"));
}

// The soles' rectangles come from the robot file's <collision> boxes whose bottom face is the
// sole plane: hrp2.urdf's 0.24 x 0.14 m boxes, 0.015 m forward and 0.015 m outward of the ankle.
TEST(PushPullConfig, SoleRectangleFromTheRobotFile) {
  const std::string urdf = humanoid_test::kConfig + "/robots/hrp2.urdf";
  const control::rbd::Model model = control::rbd::load_urdf_file(urdf);
  const control::humanoid::SoleRectangle r = sole_rectangle(model, urdf, "r_sole");
  EXPECT_NEAR(r.x_min_m, -0.105, 1e-12);
  EXPECT_NEAR(r.x_max_m, 0.135, 1e-12);
  EXPECT_NEAR(r.y_min_m, -0.085, 1e-12);
  EXPECT_NEAR(r.y_max_m, 0.055, 1e-12);
  const control::humanoid::SoleRectangle l = sole_rectangle(model, urdf, "l_sole");
  EXPECT_NEAR(l.y_min_m, -0.055, 1e-12);
  EXPECT_NEAR(l.y_max_m, 0.085, 1e-12);
  try {
    (void)sole_rectangle(model, urdf, "r_hand");
    FAIL() << "a frame with no sole box under it";
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), HasSubstr("hrp2.urdf: frame 'r_hand'"));
    EXPECT_THAT(e.what(), HasSubstr("support rectangle is unknown"));
  }
}

TEST(PushPullConfig, AnkleWindowMistakesAreReportedAtTheirKey) {
  const std::string wide = error_of(
      scenario_copy("push-1robot.yaml", "ankle-wide.yaml",
                    {{"    generator:\n", "    generator:\n      ankle_cop_margin_m: 0.5\n"}}));
  EXPECT_THAT(wide, HasSubstr("robots[0].generator.ankle_cop_margin_m"));
  // In range, but the 0.14 m wide sole has no room left inside 2 x 0.08 m.
  const std::string too_wide = error_of(
      scenario_copy("push-1robot.yaml", "ankle-too-wide.yaml",
                    {{"    generator:\n", "    generator:\n      ankle_cop_margin_m: 0.08\n"}}));
  EXPECT_THAT(too_wide, HasSubstr("robots[0].generator.ankle_cop_margin_m: expected less than half "
                                  "the sole's narrowest side"));
  // A robot file whose sole boxes float above the sole frame: no rectangle, no window.
  std::ifstream in(humanoid_test::kConfig + "/robots/hrp2.urdf");
  std::stringstream text;
  text << in.rdbuf();
  std::string urdf = text.str();
  for (std::size_t at = urdf.find("-0.095\" rpy"); at != std::string::npos;
       at = urdf.find("-0.095\" rpy", at)) {
    urdf.replace(at, 6, "-0.050");
  }
  const std::string path = moth::test::write_temp_file(
      "moth-humanoid-config-test-" + std::to_string(::getpid()), "raised.urdf", urdf);
  const std::string raised = error_of(
      scenario_copy("push-1robot.yaml", "ankle-raised.yaml",
                    {{humanoid_test::kConfig + "/robots/hrp2.urdf", path},
                     {"    generator:\n", "    generator:\n      ankle_cop_margin_m: 0.02\n"}}));
  EXPECT_THAT(raised, HasSubstr("robots[0].generator.ankle_cop_margin_m: "));
  EXPECT_THAT(raised, HasSubstr("support rectangle is unknown"));
}

}  // namespace
}  // namespace moth::hil
