// Kind `combined`: the shipped space HIL + two-robot file runs both parts in one executive, each
// part's metrics equal to its own file's over the same stepped run (the parts share nothing but
// the cycle), and a bad combination is refused with the file and key.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "hil/catalog/catalog.h"
#include "hil/config/reader.h"
#include "hil/scenario/runner.h"
#include "tests/common/scenario_load_error.h"
#include "tests/common/temp_file.h"

namespace moth::hil {
namespace {

using ::testing::HasSubstr;

const std::string kScenarios = std::string(MOTH_SOURCE_DIR) + "/config/scenarios/";

std::string write_temp(const std::string& name, const std::string& text) {
  return moth::test::write_temp_file("moth-combined-scenario-test", name, text);
}

std::string load_error(const std::string& path) { return moth::test::scenario_load_error(path); }

// Metrics that depend on the machine's speed, not on the run.
bool is_timing(const std::string& key) {
  return key.find("_us_") != std::string::npos || key.rfind("qp_solve_us", 0) == 0 ||
         key == "real_time_factor";
}

TEST(CombinedScenario, RunsEveryPartWithTheMetricsOfItsOwnFile) {
  constexpr double kDuration_s = 0.2;
  Scenario combined = load_scenario(kScenarios + "space-hil-and-push-pull.yaml");
  EXPECT_EQ(combined.kind, "combined");
  const RunOutcome both = run_stepped(combined, kDuration_s);
  ASSERT_EQ(both.result.state, rt::State::kStopped) << both.result.fault;
  EXPECT_EQ(both.result.rt_allocations, 0u);
  // Every task of both parts was timed, the ODE plant counted as a hardware stand-in.
  ASSERT_EQ(both.task_time.size(), combined.tasks.size());
  EXPECT_EQ(both.control_time.count, both.task_time.front().second.count);

  std::size_t compared = 0;
  for (const char* part : {"hils2.yaml", "push-pull-2robots-qp.yaml"}) {
    Scenario alone = load_scenario(kScenarios + part);
    const RunOutcome one = run_stepped(alone, kDuration_s);
    ASSERT_EQ(one.result.state, rt::State::kStopped) << part << ": " << one.result.fault;
    for (const auto& [key, value] : one.metrics.entries()) {
      if (is_timing(key)) continue;
      ASSERT_TRUE(both.metrics.has(key)) << part << ": " << key;
      EXPECT_EQ(both.metrics.at(key), value) << part << ": " << key;
      ++compared;
    }
    // Row by row while running; the safe stops may last different numbers of cycles (the
    // combined run's lasts until every part is at rest).
    const auto running = static_cast<std::ptrdiff_t>(std::llround(kDuration_s / 1e-3));
    for (const std::string& signal : one.signal_names) {
      if (signal.find("_us") != std::string::npos) continue;
      const std::vector<double> a = both.column(signal), b = one.column(signal);
      ASSERT_GE(a.size(), static_cast<std::size_t>(running));
      ASSERT_GE(b.size(), static_cast<std::size_t>(running));
      EXPECT_TRUE(std::equal(a.begin(), a.begin() + running, b.begin())) << part << ": " << signal;
    }
  }
  EXPECT_GE(compared, 20u);
}

TEST(CombinedScenario, RefusesTwoPartsWithTheSameTaskNames) {
  const std::string path =
      write_temp("same-tasks.yaml", "kind: combined\nduration_s: 1\nparts: [" + kScenarios +
                                        "demo.yaml, " + kScenarios + "push-1robot.yaml]\n");
  const std::string error = load_error(path);
  EXPECT_THAT(error, HasSubstr("same-tasks.yaml"));
  EXPECT_THAT(error, HasSubstr("task 'plant' is already in an earlier part"));
}

// push-pull-2robots-qp.yaml runs its plant concurrently; a combination that does not would run
// it otherwise than its own file, so it is refused at the part's executive key. A part whose
// tasks cannot step concurrently (the demo) may disagree: nothing changes for it.
TEST(CombinedScenario, RefusesAPartWhosePlantWouldStepOtherwise) {
  const std::string error =
      load_error(write_temp("sequential.yaml", "kind: combined\nduration_s: 1\nparts: [" +
                                                   kScenarios + "push-pull-2robots-qp.yaml]\n"));
  EXPECT_THAT(error, HasSubstr("push-pull-2robots-qp.yaml"));
  EXPECT_THAT(error,
              HasSubstr("expected the combined file's concurrent_hardware, false, got true"));
  EXPECT_NO_THROW(
      load_scenario(write_temp("demo-concurrent.yaml",
                               "kind: combined\nduration_s: 1\nexecutive: {concurrent_hardware: "
                               "true}\nparts: [" +
                                   kScenarios + "demo.yaml]\n")));
}

TEST(CombinedScenario, RefusesAnotherPeriodANestedCombinationAndAMissingFile) {
  const std::string slow =
      write_temp("slow.yaml", "kind: demo\nduration_s: 1\nexecutive: {period_s: 0.002}\n");
  const std::string period_error = load_error(
      write_temp("period.yaml", "kind: combined\nduration_s: 1\nparts: [" + slow + "]\n"));
  EXPECT_THAT(period_error, HasSubstr("slow.yaml"));
  EXPECT_THAT(period_error, HasSubstr("expected the combined file's period, 1.000000 ms"));

  const std::string inner = write_temp(
      "inner.yaml", "kind: combined\nduration_s: 1\nparts: [" + kScenarios + "demo.yaml]\n");
  EXPECT_THAT(load_error(write_temp("outer.yaml",
                                    "kind: combined\nduration_s: 1\nparts: [" + inner + "]\n")),
              HasSubstr("a part cannot itself be combined"));

  const std::string missing = load_error(
      write_temp("missing.yaml", "kind: combined\nduration_s: 1\nparts: [no-such-part.yaml]\n"));
  EXPECT_THAT(missing, HasSubstr("missing.yaml"));
  EXPECT_THAT(missing, HasSubstr("no-such-part.yaml"));

  EXPECT_THAT(load_error(write_temp("empty.yaml", "kind: combined\nduration_s: 1\nparts: []\n")),
              HasSubstr("expected at least one scenario file"));
  EXPECT_THAT(
      load_error(write_temp("blank.yaml", "kind: combined\nduration_s: 1\nparts: [\"\"]\n")),
      HasSubstr("blank.yaml:3:9: parts[0]: expected a scenario file, got an empty name"));
}

}  // namespace
}  // namespace moth::hil
