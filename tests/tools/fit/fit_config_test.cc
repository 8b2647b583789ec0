// The fit file's reader: what it reads, and each mistake named with file:line and key.
#include "tools/fit/fit_config.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "fit_test_util.h"
#include "hil/config/reader.h"

namespace moth::tools::fit {
namespace {

using ::testing::HasSubstr;

std::vector<std::string> errors_of(const std::string& path) {
  try {
    (void)read_fit_config(path);
  } catch (const hil::config::ConfigError& e) {
    return e.messages();
  }
  return {};
}

std::string joined(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& m : v) s += m + "\n";
  return s;
}

TEST(FitConfig, TheShippedFitReads) {
  const FitConfig c = read_fit_config(test::kConfig + "/fits/ch2-slave-rig.yaml");
  EXPECT_EQ(c.name, "ch2-slave-rig");
  ASSERT_EQ(c.scenarios.size(), 5u);
  EXPECT_EQ(c.scenarios[1].key, "ff-off");
  EXPECT_EQ(c.parameters.size(), 3u);
  EXPECT_EQ(c.parameters[0].key, "grip.stiffness");
  EXPECT_EQ(c.parameters[0].axes, (std::vector<int>{0, 1, 2}));
  EXPECT_TRUE(c.parameters[0].log_scale);
  EXPECT_EQ(c.figures.size(), 8u);
  EXPECT_EQ(c.relations.size(), 5u);
  EXPECT_TRUE(c.relations[1].right_is_number);
  EXPECT_EQ(c.relations[4].op, RelationOp::kWithin);
  EXPECT_DOUBLE_EQ(c.relations[4].tolerance, 0.01);
  EXPECT_EQ(c.output, test::kConfig + "/rig/slave-rig.yaml");
}

TEST(FitConfig, MistakesAreNamedWithTheirPlace) {
  const std::string scenario = test::short_hils1();
  const std::string path = test::write_file(
      "bad-fit.yaml",
      "name: bad\nbase: " + test::kConfig +
          "/rig/slave-rig.yaml\noutput: /tmp/x.yaml\n"
          "scenarios: [" +
          scenario + ", " + scenario +
          "]\n"
          "parameters:\n"
          "  - {name: a, key: grip.stifness, min: 1, max: 2, start: 1.5}\n"
          "  - {name: b, key: slave_arm.time_constant_s, min: 0.1, max: 0.05, start: 0.2}\n"
          "figures:\n"
          "  - {name: f, value: hils9:max_force_N, thesis: 0}\n"
          "  - {name: g, value: max_force_N, thesis: 1, wieght: 2}\n"
          "relations:\n"
          "  - {name: r, left: fit-hils1:max_force_N, op: \"<\", right_value: 1}\n");
  const std::string all = joined(errors_of(path));
  EXPECT_THAT(all, HasSubstr("bad-fit.yaml:4:"));
  EXPECT_THAT(all, HasSubstr("a second scenario named 'fit-hils1'"));
  EXPECT_THAT(all, HasSubstr("bad-fit.yaml:6:"));
  EXPECT_THAT(all, HasSubstr("parameters[0].key: expected one of grip.stiffness"));
  EXPECT_THAT(all, HasSubstr("got 'grip.stifness'"));
  EXPECT_THAT(all, HasSubstr("parameters[1].max: expected max > min"));
  EXPECT_THAT(all, HasSubstr("'hils9' is not one of the fit's scenarios (fit-hils1)"));
  EXPECT_THAT(all, HasSubstr("thesis: expected a non-zero figure"));
  EXPECT_THAT(all, HasSubstr("expected SCENARIO:METRIC"));
  EXPECT_THAT(all, HasSubstr("wieght"));
  EXPECT_THAT(all, HasSubstr("op: expected one of"));
}

TEST(FitConfig, AMissingFileIsAClearError) {
  const std::string all = joined(errors_of("/nonexistent/fit.yaml"));
  EXPECT_THAT(all, HasSubstr("/nonexistent/fit.yaml: cannot open the file"));
}

}  // namespace
}  // namespace moth::tools::fit
