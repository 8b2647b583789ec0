#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "hil/catalog/catalog.h"
#include "hil/scenario/runner.h"
#include "tests/common/temp_file.h"

namespace moth::hil {
namespace {

using ::testing::HasSubstr;

std::string write_temp(const std::string& name, const std::string& text) {
  return moth::test::write_temp_file("moth-scenario-test", name, text);
}

const std::string kDemo = std::string(MOTH_SOURCE_DIR) + "/config/scenarios/demo.yaml";

TEST(DemoScenario, TracksItsReferenceAndStopsSafely) {
  Scenario s = load_scenario(kDemo);
  EXPECT_EQ(s.kind, "demo");
  RunOutcome out = run_stepped(s, 10.0);
  EXPECT_EQ(out.result.state, rt::State::kStopped);
  EXPECT_EQ(out.result.rt_allocations, 0u);
  // PD with velocity feed-forward on m = 2 kg, c = 0.5 N s/m: the error transfer function is
  // E(s) = (m s^2 + c s) / (m s^2 + kd s + kp); at w = pi rad/s, |E| = 19.80 / 400.5 = 0.04944,
  // so the steady error is a 4.94 mm sine, 3.50 mm rms. The start-up transient adds a little.
  EXPECT_NEAR(out.metrics.at("tracking_rms_m"), 3.50e-3, 0.1e-3);
  EXPECT_LT(std::abs(out.metrics.at("final_speed_mps")), 1e-3);  // the safe stop brought it to rest
  const auto x = out.column("x_m");
  ASSERT_EQ(x.size(), out.result.rows_logged);
}

TEST(DemoScenario, InjectedFaultEndsInFaultAfterASafeStop) {
  const std::string path = write_temp("fault.yaml", "kind: demo\nduration_s: 5\nfault_at_s: 1.0\n");
  Scenario s = load_scenario(path);
  RunOutcome out = run_stepped(s);
  EXPECT_EQ(out.result.state, rt::State::kFault);
  EXPECT_THAT(out.result.fault, HasSubstr("controller: injected fault"));
  EXPECT_GT(out.metrics.at("safe_stop_s"), 0.0);
  EXPECT_LT(std::abs(out.metrics.at("final_speed_mps")), 1e-3);
}

TEST(DemoScenario, WritesSummaryAndLog) {
  Scenario s = load_scenario(kDemo);
  RunOptions options;
  options.clock = rt::ClockKind::kStepped;
  options.duration_s = 0.5;
  options.out_dir = (std::filesystem::temp_directory_path() / "moth-scenario-test" / "out").string();
  (void)run_scenario(s, options);
  std::ifstream summary(options.out_dir + "/summary.json");
  std::stringstream text;
  text << summary.rdbuf();
  EXPECT_THAT(text.str(), HasSubstr("\"state\": \"stopped\""));
  EXPECT_THAT(text.str(), HasSubstr("\"metrics\": {"));
  EXPECT_THAT(text.str(), HasSubstr("\"tracking_rms_m\""));
  EXPECT_THAT(text.str(), HasSubstr("\"rows_lost\": 0,"));  // the total, a contract
  EXPECT_THAT(text.str(), HasSubstr("\"rows_lost_per_consumer\": {\"csv\": 0}"));
  std::ifstream log(options.out_dir + "/log.csv");
  std::string header;
  std::getline(log, header);
  EXPECT_EQ(header, "cycle,time_s,x_ref_m,v_ref_mps,force_N,x_m,v_mps,kinetic_energy_J");
  std::size_t lines = 0;
  for (std::string line; std::getline(log, line);) ++lines;
  EXPECT_GE(lines, 500u);
}

TEST(DemoScenario, TwoSteppedRunsGiveIdenticalLogs) {
  auto once = [] {
    Scenario s = load_scenario(kDemo);
    return run_stepped(s, 1.0).rows;
  };
  const auto a = once();
  const auto b = once();
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(a[i].cycle, b[i].cycle);
    ASSERT_EQ(a[i].values.size(), b[i].values.size());
    ASSERT_EQ(
        std::memcmp(a[i].values.data(), b[i].values.data(), a[i].values.size() * sizeof(double)), 0)
        << "row " << i;
  }
}

TEST(ScenarioLoader, UnknownKindListsTheKnownOnes) {
  const std::string path = write_temp("kind.yaml", "kind: dmeo\nduration_s: 1\n");
  try {
    (void)load_scenario(path);
    FAIL();
  } catch (const config::ConfigError& e) {
    EXPECT_THAT(e.what(), HasSubstr("kind.yaml:1:7: kind: expected one of 'demo'"));
  }
}

TEST(ScenarioLoader, TypoInANestedKeyIsAnError) {
  const std::string path =
      write_temp("typo.yaml", "kind: demo\nduration_s: 1\nexecutive:\n  period_s: 0.001\n  clok: stepped\n");
  try {
    (void)load_scenario(path);
    FAIL();
  } catch (const config::ConfigError& e) {
    EXPECT_THAT(e.what(), HasSubstr("typo.yaml:5:3: executive.clok: unknown key 'clok'"));
  }
}

}  // namespace
}  // namespace moth::hil
