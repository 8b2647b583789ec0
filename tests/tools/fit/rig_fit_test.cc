// moth fit's engine on a short fit (fit_test_util.h): the inline rig is the file's rig, a fit
// repeats exactly (whatever the number of jobs), lowers its residual, and writes a rig file that
// reads back as the rig it fitted.
#include "tools/fit/rig_fit.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "fit_test_util.h"
#include "hil/config/reader.h"
#include "hil/config/slave_rig_reader.h"
#include "tools/fit/rig_parameters.h"

namespace moth::tools::fit {
namespace {

plant::SlaveRigModel read_back(const std::string& path) {
  auto doc = hil::config::Document::load(path);
  auto root = doc.root();
  plant::SlaveRigModel m = hil::config::read_slave_rig(root, doc);
  root.done();
  doc.throw_if_errors();
  return m;
}

TEST(RigFit, TheFilesOwnValuesInlineGiveTheFilesRun) {
  const RigFit fit(read_fit_config(test::short_fit("same.yaml")), 1);
  const double file_k = read_back(test::kConfig + "/rig/slave-rig.yaml").grip.stiffness(0);
  const Evaluation today = fit.evaluate_today();
  const Evaluation inline_rig = fit.evaluate({file_k});
  ASSERT_TRUE(today.failure.empty()) << today.failure;
  ASSERT_EQ(today.metrics.at("fit-hils1").size(), inline_rig.metrics.at("fit-hils1").size());
  for (const auto& [key, v] : today.metrics.at("fit-hils1")) {
    EXPECT_EQ(inline_rig.metrics.at("fit-hils1").at(key), v) << key;  // bit for bit
  }
  // And a softer grip follows less well: the error grows (f / k with the same pull).
  const Evaluation soft = fit.evaluate({file_k / 4});
  EXPECT_GT(soft.figure_values[0], 2.0 * today.figure_values[0]);
}

TEST(RigFit, AFitRepeatsExactlyLowersTheResidualAndWritesItsRig) {
  const FitConfig config = read_fit_config(test::short_fit("repeat.yaml"));
  std::vector<std::size_t> counts;
  const FitResult one = RigFit(config, 1).run(
      [&](std::size_t k, const Evaluation&, const Evaluation&) { counts.push_back(k); });
  const FitResult two = RigFit(config, 2).run(nullptr);
  EXPECT_EQ(counts.size(), one.search.evaluations);
  EXPECT_EQ(one.search.evaluations, 12u);
  ASSERT_EQ(one.fitted.parameters.size(), 1u);
  EXPECT_EQ(one.fitted.parameters, two.fitted.parameters);
  EXPECT_EQ(one.fitted.residual, two.fitted.residual);
  EXPECT_LT(one.fitted.residual, 0.5 * one.start.residual);
  EXPECT_TRUE(one.fitted.relation_holds[0]);

  // The rig file: every value as fitted, the rest as the base, and the table in its header.
  const RigFit fit(config, 1);
  const plant::SlaveRigModel rig = fit.fitted_rig(one.fitted.parameters);
  const std::vector<std::string> lines = fit_report_lines(config, one, /*with_today=*/false);
  write_slave_rig_file(config.output, rig, "slave-rig", lines);
  const plant::SlaveRigModel back = read_back(config.output);
  const plant::SlaveRigModel base = read_back(test::kConfig + "/rig/slave-rig.yaml");
  for (int i = 0; i < 3; ++i) EXPECT_EQ(back.grip.stiffness(i), one.fitted.parameters[0]);
  for (int i = 3; i < 6; ++i) EXPECT_EQ(back.grip.stiffness(i), base.grip.stiffness(i));
  EXPECT_EQ(back.grip.damping, base.grip.damping);
  EXPECT_EQ(back.arm.time_constant_s, base.arm.time_constant_s);
  EXPECT_EQ(back.ft.noise_std, base.ft.noise_std);
  EXPECT_EQ(back.ft.seed, base.ft.seed);
  std::ifstream in(config.output);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_THAT(text, ::testing::HasSubstr("# Fitted by `moth fit"));
  EXPECT_THAT(text, ::testing::HasSubstr("# Figures: thesis | fitted (diff) | residual term"));
  EXPECT_THAT(text, ::testing::HasSubstr("#   error: 0.001 | "));
}

TEST(RigFit, AMetricNoScenarioReportsStopsTheFitBeforeTheSearch) {
  const std::string path = test::short_fit("typo.yaml");
  std::string text;
  {
    std::ifstream in(path);
    text.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  test::replace_all(text, "value: fit-hils1:max_position_error_m",
                    "value: fit-hils1:max_postion_error_m");
  const FitConfig config = read_fit_config(test::write_file("typo.yaml", text));
  try {
    (void)RigFit(config, 1).run(nullptr);
    FAIL() << "expected a ConfigError";
  } catch (const hil::config::ConfigError& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr(
                              "scenario 'fit-hils1' reports no metric 'max_postion_error_m'"));
  }
}

}  // namespace
}  // namespace moth::tools::fit
