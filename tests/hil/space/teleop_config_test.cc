// Bad input to a space_hil scenario gets a clear error: file, key, what was expected.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "hil/config/reader.h"
#include "hil/config/teleop_reader.h"
#include "teleop_test_util.h"

namespace moth::hil {
namespace {

using teleop_test::scenario_copy;
using ::testing::AllOf;
using ::testing::HasSubstr;

std::string load_error(const std::string& path) {
  try {
    (void)load_scenario(path);
  } catch (const config::ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(SpaceHilConfig, TheShippedScenariosLoad) {
  for (const char* name : {"hils-validity.yaml", "ff-on.yaml", "ff-off.yaml", "hils1.yaml",
                           "hils1-3000kg.yaml", "hils1-6000kg.yaml", "hils2.yaml"}) {
    SCOPED_TRACE(name);
    Scenario s = load_scenario(teleop_test::shipped(name));
    EXPECT_EQ(s.kind, "space_hil");
    EXPECT_EQ(s.tasks.size(), 9u);
  }
}

TEST(SpaceHilConfig, TheGainsFileIsTable2_2WithKvAsTheCouplingGain) {
  // As a scenario reads it: a `teleop:` mapping that names the file.
  config::Document wrapper = config::Document::parse(
      "teleop: {file: " + teleop_test::kConfig + "/teleop/thesis-table-2.2.yaml}\n",
      "wrapper.yaml");
  config::Map w = wrapper.root();
  config::Map t = w.map("teleop");
  const config::TeleopConfig c = config::read_teleop(t, wrapper, 0.001);
  t.done();
  w.done();
  ASSERT_FALSE(wrapper.has_errors()) << wrapper.errors().front();
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(c.slave_law.force_feedback_gain(i), 1.0 / 1400.0, 1e-18);  // K_s
    EXPECT_EQ(c.slave_law.coupling_gain(i), 80.0 / 1000.0);                // K_c = K_v
    EXPECT_EQ(c.slave_law.damping(i), 0.3);                                // D
    EXPECT_EQ(c.contact.stiffness(i), 746000.0);                           // K_t
    EXPECT_EQ(c.contact.damping(i), 1000.0);                               // D_t
    EXPECT_EQ(c.virtual_arm.damping(i), 0.3);
  }
  for (int i = 3; i < 6; ++i) {
    EXPECT_EQ(c.slave_law.force_feedback_gain(i), 0.0);
    EXPECT_EQ(c.slave_law.coupling_gain(i), 0.0);
  }
  EXPECT_TRUE(c.slave_law.force_feedback);
}

TEST(SpaceHilConfig, ANegativeDelayIsAClearError) {
  const std::string path =
      scenario_copy("hils2.yaml", "negative-delay.yaml", {{"delay_s: 5.0", "delay_s: -5.0"}});
  EXPECT_THAT(load_error(path),
              AllOf(HasSubstr("negative-delay.yaml:"), HasSubstr("teleop.delay_s"),
                    HasSubstr("expected a number in [0, 120]"), HasSubstr("-5")));
}

TEST(SpaceHilConfig, ADelayThatIsNotWholePeriodsIsAClearError) {
  const std::string path =
      scenario_copy("hils2.yaml", "fractional-delay.yaml", {{"delay_s: 5.0", "delay_s: 5.0004"}});
  EXPECT_THAT(load_error(path),
              AllOf(HasSubstr("teleop.delay_s"), HasSubstr("whole number of periods")));
}

TEST(SpaceHilConfig, OperatorTimesMustNotDecrease) {
  const std::string path =
      scenario_copy("hils2.yaml", "operator-backwards.yaml", {{"- [10.0, 2.8]", "- [6.0, 2.8]"}});
  EXPECT_THAT(load_error(path),
              AllOf(HasSubstr("operator.master_force_N[5]"), HasSubstr("must not decrease")));
}

TEST(SpaceHilConfig, BadRigAndGainValuesNameTheirKey) {
  std::string path =
      scenario_copy("hils1.yaml", "bad-rig.yaml",
                    {{"slave_rig: {file: " + teleop_test::kConfig + "/rig/slave-rig.yaml}",
                      "slave_rig: {file: " + teleop_test::kConfig +
                          "/rig/slave-rig.yaml, slave_arm: {time_constant_s: -0.01}}"}});
  EXPECT_THAT(load_error(path), AllOf(HasSubstr("slave_rig.slave_arm.time_constant_s"),
                                      HasSubstr("expected a non-negative number")));
  path = scenario_copy(
      "hils1.yaml", "bad-gain.yaml",
      {{"force_feedback: true", "force_feedback: true, damping: [0.3, -1, 0, 0, 0, 0]"}});
  EXPECT_THAT(load_error(path), HasSubstr("teleop.damping[1]"));
  path = scenario_copy("hils1.yaml", "unknown-key.yaml",
                       {{"force_feedback: true", "force_feedbak: true"}});
  EXPECT_THAT(load_error(path), HasSubstr("force_feedbak"));
}

TEST(SpaceHilConfig, ANonPositivePayloadMassIsAClearError) {
  const std::string path =
      scenario_copy("hils2.yaml", "bad-mass.yaml",
                    {{"payload: {file: " + teleop_test::kConfig + "/payloads/payload-4500kg.yaml}",
                      "payload: {file: " + teleop_test::kConfig +
                          "/payloads/payload-4500kg.yaml, mass_kg: -4500}"}});
  EXPECT_THAT(load_error(path), AllOf(HasSubstr("payload.mass_kg"), HasSubstr("positive")));
}

}  // namespace
}  // namespace moth::hil
