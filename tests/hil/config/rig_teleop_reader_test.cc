// The slave rig, teleop, operator and compensation readers: one mistake gives one error.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "hil/config/compensation_reader.h"
#include "hil/config/slave_rig_reader.h"
#include "hil/config/table_delay_file.h"
#include "hil/config/teleop_reader.h"
#include "model_test_util.h"

namespace moth::hil::config {
namespace {

using test::errors_of;
using ::testing::ElementsAre;
using ::testing::EndsWith;
using ::testing::MatchesRegex;

std::vector<std::string> rig_errors(const std::string& name, const std::string& text) {
  return errors_of(name, text, [](Map& root, Document& doc) { (void)read_slave_rig(root, doc); });
}

std::vector<std::string> teleop_errors(const std::string& name, const std::string& text) {
  return errors_of(name, text,
                   [](Map& root, Document& doc) { (void)read_teleop(root, doc, 0.001); });
}

std::vector<std::string> compensation_errors(const std::string& name, const std::string& text) {
  return errors_of(name, text,
                   [](Map& root, Document& doc) { (void)read_compensation(root, doc); });
}

TEST(SlaveRigReader, BadValuesAreOneErrorEach) {
  EXPECT_THAT(rig_errors("tau.yaml", "slave_arm: {time_constant_s: -0.01}\n"),
              ElementsAre(EndsWith(
                  "/tau.yaml:1:30: slave_arm.time_constant_s: expected a non-negative number, "
                  "got -0.01")));
  EXPECT_THAT(rig_errors("range.yaml", "ft_sensor: {range: [660, 660, -1, 60, 60, 60]}\n"),
              ElementsAre(EndsWith(
                  "/range.yaml:1:31: ft_sensor.range[2]: expected a positive number, got -1")));
  EXPECT_THAT(
      rig_errors("grip.yaml", "grip: {stiffness: [1, 2, 3, 4, 5]}\n"),
      ElementsAre(EndsWith("/grip.yaml:1:19: grip.stiffness: expected a list of 6 numbers (each a "
                           "non-negative number), got 5 items")));
}

TEST(TeleopReader, TheShippedGainsFileHasNoError) {
  EXPECT_TRUE(teleop_errors("gains.yaml", "file: " + std::string(MOTH_SOURCE_DIR) +
                                              "/config/teleop/thesis-table-2.2.yaml\ndelay_s: 5\n")
                  .empty());
}

TEST(TeleopReader, ANegativeGainIsOneError) {
  EXPECT_THAT(teleop_errors("damping.yaml", "damping: [0.3, -1, 0, 0, 0, 0]\n"),
              ElementsAre(EndsWith(
                  "/damping.yaml:1:16: damping[1]: expected a non-negative number, got -1")));
}

TEST(TeleopReader, ADelayIsWholePeriodsAndWithinTheLineLimit) {
  EXPECT_THAT(teleop_errors("frac.yaml", "force_feedback: true\ndelay_s: 5.0004\n"),
              ElementsAre(EndsWith(
                  "/frac.yaml:2:10: delay_s: expected a whole number of periods of 0.001 s (the "
                  "delay line is exact to the sample and does not round), got 5.0004")));
  EXPECT_THAT(
      teleop_errors("neg.yaml", "delay_s: -5\n"),
      ElementsAre(EndsWith("/neg.yaml:1:10: delay_s: expected a number in [0, 120], got -5")));
}

std::vector<std::string> operator_errors(const std::string& name, const std::string& text) {
  return errors_of(name, text, [](Map& root, Document&) { (void)read_operator(root); });
}

TEST(OperatorReader, BadBreakpointsAreOneErrorEach) {
  EXPECT_THAT(
      operator_errors("back.yaml", "master_force_N: [[0, 0], [2, 1], [1, 1]]\n"),
      ElementsAre(EndsWith("/back.yaml:1:34: master_force_N[2]: time 1 s is before the previous "
                           "breakpoint's 2 s (times must not decrease)")));
  // A bad number is not also blamed for the order of the times.
  EXPECT_THAT(
      operator_errors("nan.yaml", "master_force_N: [[0, 0], [x, 1], [1, 1]]\n"),
      ElementsAre(EndsWith("/nan.yaml:1:27: master_force_N[1][0]: expected a number, got 'x'")));
  EXPECT_THAT(
      operator_errors("none.yaml", "other: 1\n"),
      ElementsAre(
          EndsWith("/none.yaml:1:1: (top level): missing required key 'master_force_N' (a list)"),
          EndsWith("/none.yaml:1:1: other: unknown key 'other' (expected one of "
                   "'master_force_N')")));
}

TEST(CompensationReader, AMissingDelayFileIsOneErrorAtDelayFrom) {
  const auto errors =
      compensation_errors("nofile.yaml", "mode: predict\ndelay_from: ../nowhere/delay.yaml\n");
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_THAT(
      errors[0],
      MatchesRegex(".*/nofile\\.yaml:2:13: delay_from: cannot open '.*/nowhere/delay\\.yaml' "
                   "\\(no such file\\)"));
}

TEST(CompensationReader, ABadDelayFileIsReportedInThatFile) {
  test::write_file("bad-delay.yaml", "xy_delay_s: 2\nhexa_delay_s: 0.003\n");
  EXPECT_THAT(
      compensation_errors("uses-bad-delay.yaml", "mode: predict\ndelay_from: bad-delay.yaml\n"),
      ElementsAre(
          EndsWith("/bad-delay.yaml:1:13: xy_delay_s: expected a number in [0, 1], got 2")));
}

TEST(CompensationReader, DelayGivenTwiceOrNotAtAllIsOneError) {
  test::write_file("good-delay.yaml", "xy_delay_s: 0.007\nhexa_delay_s: 0.003\n");
  EXPECT_THAT(compensation_errors("both.yaml",
                                  "mode: predict\ndelay_from: good-delay.yaml\ndelay_s: 0.007\n"),
              ElementsAre(EndsWith(
                  "/both.yaml:2:13: delay_from: give either delay_s or delay_from, not both")));
  EXPECT_THAT(compensation_errors("neither.yaml", "mode: predict\n"),
              ElementsAre(EndsWith(
                  "/neither.yaml:1:1: (top level): missing required key 'delay_s' (mode predict "
                  "needs the delay: delay_s (seconds) or delay_from (a file written by the "
                  "table-delay calibration))")));
}

}  // namespace
}  // namespace moth::hil::config
