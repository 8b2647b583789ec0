// cor-uncompensated.yaml / cor-compensated.yaml: the coefficient of restitution through the
// delayed tables against theory, and the compensation's effect.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "hil/catalog/catalog.h"
#include "hil/scenario/run_stepped.h"
#include "space_test_util.h"

namespace moth::hil {
namespace {

using space_test::kConfig;

struct CorResult {
  double cor{};
  double predicted{};
  double ideal{};
  double contacts{};
};

CorResult run_cor(const std::string& path) {
  Scenario scenario = load_scenario(path);
  EXPECT_EQ(scenario.kind, "cor_collision");
  const RunOutcome out = run_stepped(scenario);
  EXPECT_EQ(out.result.state, rt::State::kStopped) << out.result.fault;
  EXPECT_EQ(out.result.rt_allocations, 0u);
  CorResult r;
  r.cor = out.metrics.at("cor");
  r.predicted = out.metrics.at("cor_predicted");
  r.ideal = out.metrics.at("cor_ideal");
  r.contacts = out.metrics.at("contacts");
  // The contact lasts half a period of the 3 Hz spring (1/6 s), give or take the delay.
  EXPECT_NEAR(out.metrics.at("contact_time_s"), out.metrics.at("contact_time_theory_s"), 0.01);
  return r;
}

TEST(CorScenario, UncompensatedMatchesTheDelayTheory) {
  const CorResult r = run_cor(space_test::scenario_copy("cor-uncompensated.yaml", "cor-off.yaml"));
  std::printf("uncompensated: cor %.5f, predicted %.5f (%+.3f %%), ideal %.1f\n", r.cor,
              r.predicted, 100 * (r.cor - r.predicted) / r.predicted, r.ideal);
  EXPECT_EQ(r.contacts, 1.0);
  EXPECT_EQ(r.ideal, 1.0);
  // exp(pi*wn*tau/2) with tau = 7.57 ms, wn = 2 pi 3 Hz.
  EXPECT_NEAR(r.predicted,
              std::exp(std::numbers::pi * 2 * std::numbers::pi * 3.0 *
                       (0.002 + 1.4 / (2 * std::numbers::pi * 40)) / 2),
              1e-12);
  // Within 2 % of the theory (the formula is first order in wn*tau = 0.14; the neglected
  // terms and the second-order servo's extra phase give ~0.5 %).
  EXPECT_NEAR(r.cor, r.predicted, 0.02 * r.predicted);
  EXPECT_GT(r.cor, 1.2);  // the delay really injects energy
  // Regression guard on the README's figure (1.2500), 1 %.
  EXPECT_NEAR(r.cor, 1.2500, 0.01 * 1.2500);
}

TEST(CorScenario, CompensatedIsWithinOnePercentOfIdeal) {
  // The shipped file reads the committed config/rig/table-delay.yaml.
  const CorResult r = run_cor(space_test::scenario_copy("cor-compensated.yaml", "cor-on.yaml"));
  std::printf("compensated:   cor %.5f, ideal %.1f (%+.3f %%)\n", r.cor, r.ideal,
              100 * (r.cor - r.ideal));
  EXPECT_EQ(r.contacts, 1.0);
  EXPECT_NEAR(r.cor, r.ideal, 0.01 * r.ideal);
  // Regression guard on the README's figure (0.9993): its distance from 1 is the compensation's
  // residual, so guard that to 1 % of the README's 0.07 % plus its rounding (±0.00005).
  EXPECT_NEAR(r.cor, 0.9993, 0.01 * 0.9993);
  EXPECT_NEAR(1.0 - r.cor, 1.0 - 0.99931, 0.00005 + 0.01 * (1.0 - 0.99931));
}

TEST(CorScenario, DesignCheckThreeMillisecondsGives1093) {
  // The CoR check (control/dtc/README.md, "Table response delay and the CoR"): m = 300 kg, 3 Hz
  // contact, 3 ms delay -> exp(pi*wn*tau/2) = 1.093 (published 1.0928). The HEXA of
  // config/rig/tables.yaml has exactly 3 ms (2 ms transport + 1 ms lag): throw along z.
  const CorResult r = run_cor(
      space_test::scenario_copy("cor-uncompensated.yaml", "cor-z.yaml", {{"axis: x", "axis: z"}}));
  std::printf("3 ms (HEXA z): cor %.5f, predicted %.5f\n", r.cor, r.predicted);
  EXPECT_NEAR(r.predicted, 1.0929, 1e-4);
  EXPECT_NEAR(r.cor, 1.093, 0.002);
}

TEST(CorScenario, NoDelayMeansNoEnergyGained) {
  // Tables without delay or lag: the loop itself (semi-implicit Euler, force from the pose just
  // reached) restitutes to O((wn*dt)^2) = 4e-4. Frames always take two cycles, so this runs on
  // the frameless `direct` back-end.
  const CorResult r =
      run_cor(space_test::scenario_copy("cor-uncompensated.yaml", "cor-nodelay.yaml",
                                        {{"tables: {file: " + kConfig + "/rig/tables.yaml}",
                                          "rig: {backend: direct}\ntables: {file: " + kConfig +
                                              "/rig/tables.yaml, xy_table: {response: "
                                              "{transport_delay_s: 0, dynamics: none}}}"}}));
  std::printf("no delay: cor %.6f, predicted %.6f\n", r.cor, r.predicted);
  EXPECT_EQ(r.predicted, 1.0);
  EXPECT_NEAR(r.cor, 1.0, 1e-3);
}

TEST(CorScenario, CompensationWithTheRightDelayFixesOtherDelaysToo) {
  // A 12 ms pure delay, compensated with delay_s given as a number: the frames' 2 ms and a
  // drive with 10 ms of dead time of its own (direct back-end: the emulated rig's servo takes
  // no transport delay, so that the frames' latency never counts twice).
  const std::string tables = "tables: {file: " + kConfig + "/rig/tables.yaml}";
  const std::string slow = "rig: {backend: direct}\ntables: {file: " + kConfig +
                           "/rig/tables.yaml, xy_table: {response: {transport_delay_s: 0.012, "
                           "dynamics: none}}}";
  const CorResult off = run_cor(
      space_test::scenario_copy("cor-uncompensated.yaml", "cor-12ms-off.yaml", {{tables, slow}}));
  const CorResult on = run_cor(space_test::scenario_copy(
      "cor-uncompensated.yaml", "cor-12ms-on.yaml",
      {{tables, slow},
       {"compensation: {mode: \"off\"}", "compensation: {mode: predict, delay_s: 0.012}"}}));
  std::printf("12 ms: off %.5f (predicted %.5f), on %.5f\n", off.cor, off.predicted, on.cor);
  EXPECT_NEAR(off.cor, off.predicted, 0.02 * off.predicted);
  EXPECT_NEAR(on.cor, 1.0, 0.01);
}

}  // namespace
}  // namespace moth::hil
