// The push_pull kind's configuration: the shipped files load, and a mistake is reported with
// file, line, key and what was expected (exit code 2 in `moth run`, through ConfigError).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>

#include "humanoid_test_util.h"
#include "tests/common/scenario_load_error.h"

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

}  // namespace
}  // namespace moth::hil
