// Bad input to a space_hil scenario gets a clear error: file, key, what was expected.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "hil/config/reader.h"
#include "hil/config/teleop_reader.h"
#include "teleop_test_util.h"
#include "tests/common/scenario_load_error.h"

namespace moth::hil {
namespace {

using teleop_test::scenario_copy;
using ::testing::AllOf;
using ::testing::ElementsAre;
using ::testing::EndsWith;
using ::testing::HasSubstr;
using ::testing::MatchesRegex;

std::string load_error(const std::string& path) { return moth::test::scenario_load_error(path); }

TEST(SpaceHilConfig, TheShippedScenariosLoad) {
  for (const char* name : {"hils-validity.yaml", "ff-on.yaml", "ff-off.yaml", "hils1.yaml",
                           "hils1-3000kg.yaml", "hils1-6000kg.yaml", "hils2.yaml"}) {
    SCOPED_TRACE(name);
    Scenario s = load_scenario(teleop_test::shipped(name));
    EXPECT_EQ(s.kind, "space_hil");
    EXPECT_EQ(s.tasks.size(), 8u);  // the rig interface is one task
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

// Every error of loading `path` (none: empty).
std::vector<std::string> load_errors(const std::string& path) {
  try {
    (void)load_scenario(path);
  } catch (const config::ConfigError& e) {
    return e.messages();
  }
  return {};
}

const std::string kPayloadKey =
    "payload: {file: " + teleop_test::kConfig + "/payloads/payload-4500kg.yaml}";

TEST(SpaceHilConfig, AZeroPeriodIsOneErrorThatDoesNotBlameTheDelay) {
  const std::string path =
      scenario_copy("hils2.yaml", "zero-period.yaml", {{"period_s: 0.001", "period_s: 0"}});
  EXPECT_THAT(load_errors(path),
              ElementsAre(EndsWith(
                  "/zero-period.yaml:15:13: executive.period_s: expected a number in [1e-05, 1], "
                  "got 0")));
}

// The case: yaml-cpp ran the first value (40 s) and check-config said ok.
TEST(SpaceHilConfig, ADuplicateDurationIsOneErrorNamingBothLines) {
  const std::string path =
      scenario_copy("hils2.yaml", "dup-duration.yaml",
                    {{"duration_s: 40\n", "duration_s: 40\nduration_s: 0.5\n"}});
  EXPECT_THAT(load_errors(path),
              ElementsAre(EndsWith(
                  "/dup-duration.yaml:14:1: duration_s: duplicate key 'duration_s' (first given at "
                  "line 13; YAML keys must be unique)")));
}

TEST(SpaceHilConfig, AnInvalidMassIsOneErrorNotAlsoAMissingKey) {
  for (const char* mass : {"-4500", "0", ".nan", "heavy"}) {
    SCOPED_TRACE(mass);
    const std::string path =
        scenario_copy("hils2.yaml", "mass.yaml",
                      {{kPayloadKey, "payload: {mass_kg: " + std::string(mass) +
                                         ", inertia_kgm2: [67.22, 68.42, 68.46]}"}});
    const std::string got = std::string(mass) == ".nan" || std::string(mass) == "heavy"
                                ? "'" + std::string(mass) + "'"
                                : std::string(mass);
    EXPECT_THAT(load_errors(path),
                ElementsAre(EndsWith(
                    "/mass.yaml:17:20: payload.mass_kg: expected a positive number, got " + got)));
  }
}

TEST(SpaceHilConfig, AMissingReferencedFileIsOneErrorAtTheKeyThatNamesIt) {
  std::string path = scenario_copy("hils2.yaml", "missing-payload.yaml",
                                   {{"payload-4500kg.yaml", "payload-nonexistent.yaml"}});
  std::vector<std::string> errors = load_errors(path);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_THAT(errors[0],
              MatchesRegex(".*/missing-payload\\.yaml:17:17: payload\\.file: cannot open "
                           "'.*/payloads/payload-nonexistent\\.yaml' \\(no such file\\)"));
  path = scenario_copy("hils2.yaml", "missing-delay.yaml",
                       {{"rig/table-delay.yaml", "rig/no-table-delay.yaml"}});
  errors = load_errors(path);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_THAT(errors[0],
              MatchesRegex(".*/missing-delay\\.yaml:19:43: compensation\\.delay_from: cannot open "
                           "'.*/rig/no-table-delay\\.yaml' \\(no such file\\)"));
}

// read_layered threw at a referenced file's first error: the scenario's own errors were lost.
TEST(SpaceHilConfig, ErrorsInAReferencedFileAndInTheScenarioAreAllReported) {
  const std::string bad_gains = space_test::write_temp(
      "bad-gains.yaml", "force_scale: [10, 10, 10, 10, 10, 10]\ndamping: [0.3, -1, 0, 0, 0, 0]\n");
  const std::string path =
      scenario_copy("hils2.yaml", "two-files-bad.yaml",
                    {{teleop_test::kConfig + "/teleop/thesis-table-2.2.yaml", bad_gains},
                     {"- [4.0, 2.7]", "- [4.0, x]"}});
  EXPECT_THAT(
      load_errors(path),
      ElementsAre(
          EndsWith("/bad-gains.yaml:2:16: damping[1]: expected a non-negative number, got -1"),
          EndsWith("/two-files-bad.yaml:29:13: operator.master_force_N[3][1]: expected a number, "
                   "got 'x'")));
}

TEST(SpaceHilConfig, AMissingMappingIsOneError) {
  const std::string path =
      scenario_copy("hils2.yaml", "no-payload.yaml", {{kPayloadKey + "\n", ""}});
  EXPECT_THAT(
      load_errors(path),
      ElementsAre(EndsWith(
          "/no-payload.yaml:10:1: (top level): missing required key 'payload' (a mapping)")));
}

TEST(SpaceHilConfig, ABadMomentumWindowIsOneError) {
  const std::string path =
      scenario_copy("hils-validity.yaml", "bad-window.yaml",
                    {{"momentum_window_s: [1.0, 40.0]", "momentum_window_s: [x, 40.0]"}});
  const std::vector<std::string> errors = load_errors(path);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_THAT(errors[0],
              MatchesRegex(".*/bad-window\\.yaml:28:23: metrics\\.momentum_window_s\\[0\\]: "
                           "expected a non-negative number, got 'x'"));
}

}  // namespace
}  // namespace moth::hil
