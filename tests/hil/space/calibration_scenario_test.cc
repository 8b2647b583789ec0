// table-delay-calibration.yaml: the identified delay against the plant's true delay.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include "hil/catalog/catalog.h"
#include "hil/config/table_delay_file.h"
#include "hil/scenario/run_stepped.h"
#include "space_test_util.h"

namespace moth::hil {
namespace {

using config::read_table_delay_file;
using config::TableDelayRecord;

using space_test::kConfig;

TEST(TableCalibrationScenario, IdentifiesEachTablesDelayWithinFivePercent) {
  const std::string out_file = space_test::temp_dir() + "/table-delay.yaml";
  std::remove(out_file.c_str());
  const std::string path = space_test::scenario_copy(
      "table-delay-calibration.yaml", "calibration.yaml",
      {{"write_delay_to: " + kConfig + "/rig/table-delay.yaml", "write_delay_to: " + out_file}});
  Scenario scenario = load_scenario(path);
  EXPECT_EQ(scenario.kind, "table_calibration");
  const RunOutcome out = run_stepped(scenario);
  ASSERT_EQ(out.result.state, rt::State::kStopped) << out.result.fault;
  EXPECT_EQ(out.result.rt_allocations, 0u);

  const double xy = out.metrics.at("identified_delay_s");
  const double xy_true = out.metrics.at("true_delay_s");
  const double hexa = out.metrics.at("identified_hexa_delay_s");
  const double hexa_true = out.metrics.at("true_hexa_delay_s");
  std::printf("X-Y table: identified %.6f s, true %.6f s (%+.3f %%)\n", xy, xy_true,
              out.metrics.at("delay_error_percent"));
  std::printf("HEXA:      identified %.6f s, true %.6f s (%+.3f %%)\n", hexa, hexa_true,
              out.metrics.at("hexa_delay_error_percent"));
  // The truth of config/rig/tables.yaml: 2 ms + 2*0.7/(2 pi 40 Hz), and 2 ms + 1 ms.
  EXPECT_NEAR(xy_true, 0.002 + 1.4 / (2 * std::numbers::pi * 40.0), 1e-12);
  EXPECT_NEAR(hexa_true, 0.003, 1e-12);
  // The criterion is 5 %. With 1 um noise against a 2 mm chirp the fit's bias is far
  // smaller (the unit tests of the fit show < 0.1 %); 1 % here would catch a regression.
  EXPECT_NEAR(xy, xy_true, 0.05 * xy_true);
  EXPECT_NEAR(hexa, hexa_true, 0.05 * hexa_true);
  EXPECT_NEAR(xy, xy_true, 0.01 * xy_true);
  EXPECT_NEAR(hexa, hexa_true, 0.01 * hexa_true);
  // Regression guards on the README's figures (7.5722 ms, 3.0004 ms): the fit's error against
  // the truth is the figure that matters, so guard it to 0.005 percentage points.
  EXPECT_NEAR(out.metrics.at("delay_error_percent"), 100 * (0.0075722 - xy_true) / xy_true, 0.005);
  EXPECT_NEAR(out.metrics.at("hexa_delay_error_percent"), 100 * (0.0030004 - 0.003) / 0.003, 0.005);

  // Written where the HIL scenarios read it, with the same numbers.
  const TableDelayRecord record = read_table_delay_file(out_file);
  EXPECT_NEAR(record.xy_delay_s, xy, 1e-9 * xy);
  EXPECT_NEAR(record.hexa_delay_s, hexa, 1e-9 * hexa);
  EXPECT_GT(record.xy_fit_percent, 95.0);

  // The log has the command and the actual pose of the tables.
  const std::vector<double> cmd = out.column("table_cmd_x_m");
  const std::vector<double> act = out.column("table_x_m");
  ASSERT_EQ(cmd.size(), act.size());
  double peak = 0.0;
  for (double c : cmd) peak = std::max(peak, std::abs(c));
  EXPECT_NEAR(peak, 0.002, 1e-4);
}

TEST(TableCalibrationScenario, ShippedDelayFileMatchesTheCalibration) {
  // config/rig/table-delay.yaml is the committed output of the calibration run; if the tables
  // or the fit change, it must be regenerated (moth run table-delay-calibration.yaml).
  const TableDelayRecord shipped = read_table_delay_file(kConfig + "/rig/table-delay.yaml");
  EXPECT_NEAR(shipped.xy_delay_s, 0.002 + 1.4 / (2 * std::numbers::pi * 40.0), 0.01 * 0.00757);
  EXPECT_NEAR(shipped.hexa_delay_s, 0.003, 0.01 * 0.003);
}

TEST(TableCalibrationScenario, TooShortARunForTheSweepsIsAConfigError) {
  const std::string path =
      space_test::scenario_copy("table-delay-calibration.yaml", "calibration-short.yaml",
                                {{"duration_s: 43", "duration_s: 10"}});
  try {
    (void)load_scenario(path);
    FAIL() << "expected a config error";
  } catch (const config::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("duration_s: expected at least 43"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace moth::hil
