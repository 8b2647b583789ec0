// The earth task's operator input (operator: {source: input}): f_m comes from the executive's
// input slot "operator", written by a thread outside the cycle, as the DDS operator will.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <thread>
#include <vector>

#include "hil/space/teleop_tasks.h"
#include "teleop_test_util.h"

namespace moth::hil {
namespace {

using space_test::read_text;
using space_test::replace_all;
using space_test::write_temp;

// hils2 with its scripted operator replaced by `operator_yaml`, a long duration (the test stops
// the run) and an RT set-up that needs no privileges.
std::string hils2_with_operator(const std::string& file, const std::string& operator_yaml) {
  std::string text = read_text(teleop_test::shipped("hils2.yaml"));
  replace_all(text, "../", teleop_test::kConfig + "/");
  text = text.substr(0, text.find("\noperator:\n") + 1) + operator_yaml + "\n";
  replace_all(text, "duration_s: 40", "duration_s: 600");
  replace_all(text, "  clock: stepped\n",
              "  clock: stepped\n  rt: {lock_memory: false, priority: 0, heap_reserve_MB: 0}\n");
  return write_temp(file, text);
}

// What the test's operator sends, in order: f_m x and y [N]; each is held for kHoldRows logged
// rows once the run has logged it (long enough for the virtual arm to answer).
constexpr std::array<std::array<double, 2>, 4> kForces{
    {{3.0, 0.5}, {1.5, 0.0}, {-2.0, -0.25}, {0.0, 0.0}}};
constexpr std::uint64_t kHoldRows = 300;

class OperatorInput : public ::testing::TestWithParam<rt::ClockKind> {};

TEST_P(OperatorInput, LoggedMasterForceFollowsTheWrittenValue) {
  const bool stepped = GetParam() == rt::ClockKind::kStepped;
  Scenario scenario = load_scenario(
      hils2_with_operator(stepped ? "operator-input-stepped.yaml" : "operator-input-realtime.yaml",
                          "operator: {source: input}"));
  std::atomic<bool> stop{false};
  RunOptions options;
  options.clock = GetParam();
  options.keep_rows = true;
  options.stop_flag = &stop;
  std::thread source;
  std::uint64_t sequences_seen = 0;
  options.before_run = [&](rt::Executive& exec) {
    auto writer = exec.inputs().writer<hil::OperatorInput>(kOperatorInput);
    rt::RowConsumer* probe = &exec.add_row_consumer("probe");
    const auto seq_col = static_cast<std::size_t>(exec.signals().index_of("operator_input_seq"));
    source = std::thread([&, probe, seq_col, writer = std::move(writer)]() mutable {
      std::uint64_t held = 0;
      std::uint64_t want = 0;
      auto watch = [&](const rt::RowView& row) {
        if (static_cast<std::uint64_t>(row.values[seq_col]) == want) ++held;
      };
      for (std::size_t k = 0; k < kForces.size(); ++k) {
        hil::OperatorInput in;
        in.master_force_N[0] = kForces[k][0];
        in.master_force_N[1] = kForces[k][1];
        writer.write(in);
        want = k + 1;
        held = 0;
        while (held < kHoldRows && !probe->closed()) {
          if (probe->drain(watch) == 0) std::this_thread::yield();
        }
        if (held >= kHoldRows) sequences_seen = want;
      }
      stop.store(true);
      while (!probe->closed()) {  // a stepped run waits for every consumer: keep draining
        probe->drain(watch);
        std::this_thread::yield();
      }
      probe->drain(watch);
    });
  };
  options.after_run = [&] { source.join(); };  // the probe and the writer die with the run
  const RunOutcome run = run_scenario(scenario, options);

  EXPECT_EQ(run.result.state, rt::State::kStopped) << run.result.fault;
  EXPECT_TRUE(run.result.allocation_guard_active);
  EXPECT_EQ(run.result.rt_allocations, 0u);
  EXPECT_EQ(run.result.rows_lost, 0u);
  EXPECT_EQ(sequences_seen, kForces.size());
  const auto f_x = run.column("f_m_x_N");
  const auto f_y = run.column("f_m_y_N");
  const auto f_z = run.column("f_m_z_N");
  const auto seq = run.column("operator_input_seq");
  const auto age = run.column("operator_input_age_s");
  const auto v_vir = run.column("v_vir_x_mps");
  ASSERT_EQ(seq.size(), run.rows.size());
  std::size_t mismatched = 0, went_back = 0, bad_age = 0;
  double v_max_pushing = 0.0;  // while f_m,x = +3 N
  std::vector<std::size_t> rows_per_value(kForces.size() + 1, 0);
  for (std::size_t i = 0; i < seq.size(); ++i) {
    const auto s = static_cast<std::size_t>(seq[i]);
    ASSERT_LE(s, kForces.size());
    // Exactly the value written with this sequence number (0: nothing yet, f_m = 0).
    const double want_x = s == 0 ? 0.0 : kForces[s - 1][0];
    const double want_y = s == 0 ? 0.0 : kForces[s - 1][1];
    if (f_x[i] != want_x || f_y[i] != want_y || f_z[i] != 0.0) ++mismatched;
    if (i > 0 && seq[i] < seq[i - 1]) ++went_back;
    if (s == 0 ? age[i] != -1.0 : age[i] < 0.0) ++bad_age;
    if (s == 1) v_max_pushing = std::max(v_max_pushing, v_vir[i]);
    ++rows_per_value[s];
  }
  EXPECT_EQ(mismatched, 0u);
  EXPECT_EQ(went_back, 0u);
  EXPECT_EQ(bad_age, 0u);
  for (std::size_t s = 1; s <= kForces.size(); ++s) EXPECT_GE(rows_per_value[s], kHoldRows) << s;
  // The virtual arm answers the pushed force (admittance: v_vir goes toward K_s G f_m > 0).
  EXPECT_GT(v_max_pushing, 0.0);
}

INSTANTIATE_TEST_SUITE_P(Clocks, OperatorInput,
                         ::testing::Values(rt::ClockKind::kStepped, rt::ClockKind::kRealtime),
                         [](const auto& test_info) {
                           return test_info.param == rt::ClockKind::kStepped ? "Stepped"
                                                                             : "Realtime";
                         });

TEST(OperatorInputConfig, InputSourceTakesNoScript) {
  const std::string path = hils2_with_operator(
      "operator-input-and-script.yaml", "operator:\n  source: input\n  master_force_N: [[0, 1]]");
  try {
    (void)load_scenario(path);
    FAIL() << "expected a ConfigError";
  } catch (const config::ConfigError& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("operator.master_force_N: unknown key"));
  }
}

TEST(OperatorInputConfig, UnknownSourceListsTheKnownOnes) {
  const std::string path =
      hils2_with_operator("operator-joystick.yaml", "operator: {source: joystick}");
  try {
    (void)load_scenario(path);
    FAIL() << "expected a ConfigError";
  } catch (const config::ConfigError& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("operator.source: expected one of"));
  }
}

}  // namespace
}  // namespace moth::hil
