// The rig a table delay belongs to: the calibration records it, the scenarios that read the
// file compare it with their own rig and warn (hil/space/rig_identity.h).
#include "hil/space/rig_identity.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdio>
#include <string>
#include <vector>

#include "hil/catalog/catalog.h"
#include "hil/config/table_delay_file.h"
#include "hil/scenario/run_stepped.h"
#include "hil/scenario/summary_json.h"
#include "space_test_util.h"

namespace moth::hil {
namespace {

using space_test::kConfig;
using ::testing::HasSubstr;

const std::string kShippedDelay =
    "compensation: {mode: predict, delay_from: " + kConfig + "/rig/table-delay.yaml}";

// The warnings of one key, for the assertions below.
std::vector<ScenarioWarning> mismatches(const Scenario& s) {
  std::vector<ScenarioWarning> out;
  for (const ScenarioWarning& w : s.warnings) {
    if (w.key == kDelayRecordRigMismatch) out.push_back(w);
  }
  return out;
}

TEST(RigIdentity, HashIsFnv1aOfTheText) {
  // FNV-1a 64 of "a" is af63dc4c8601ec8c (the algorithm's published test vector); the entries
  // follow the back-end, each after a newline.
  EXPECT_EQ(rig_hash(RigIdentity{"a", {}}), "af63dc4c8601ec8c");
  EXPECT_EQ(rig_hash(RigIdentity{"a", {"b"}}), rig_hash(RigIdentity{"a\nb", {}}));
  EXPECT_NE(rig_hash(RigIdentity{"a", {"b", "c"}}), rig_hash(RigIdentity{"a", {"c", "b"}}));
}

TEST(RigIdentity, TheShippedScenariosMatchTheShippedDelayFile) {
  // config/rig/table-delay.yaml was written by the calibration on the default rig, so every
  // shipped scenario that reads it runs without the warning.
  for (const char* name : {"hils1.yaml", "hils2.yaml", "ff-on.yaml", "cor-compensated.yaml"}) {
    const Scenario s = load_scenario(kConfig + "/scenarios/" + name);
    const std::vector<ScenarioWarning> warned = mismatches(s);
    EXPECT_TRUE(warned.empty()) << name << ": " << (warned.empty() ? "" : warned.front().message);
  }
  const config::TableDelayRecord shipped =
      config::read_table_delay_file(kConfig + "/rig/table-delay.yaml");
  EXPECT_EQ(shipped.rig_backend, "simulated");
  EXPECT_EQ(shipped.rig_hash.size(), 16u);
  ASSERT_FALSE(shipped.rig.empty());
  EXPECT_EQ(shipped.rig.front(), "period_s=0.001");
}

TEST(RigIdentity, CalibrationRecordsTheRigItRanOn) {
  const std::string out_file = space_test::temp_dir() + "/table-delay-identity.yaml";
  std::remove(out_file.c_str());
  Scenario calibration = load_scenario(space_test::scenario_copy(
      "table-delay-calibration.yaml", "calibration-identity.yaml",
      {{"write_delay_to: " + kConfig + "/rig/table-delay.yaml", "write_delay_to: " + out_file}}));
  const RunOutcome out = run_stepped(calibration);
  ASSERT_EQ(out.result.state, rt::State::kStopped) << out.result.fault;
  const config::TableDelayRecord written = config::read_table_delay_file(out_file);
  const config::TableDelayRecord shipped =
      config::read_table_delay_file(kConfig + "/rig/table-delay.yaml");
  // The same rig as the shipped file's, entry by entry.
  EXPECT_EQ(written.rig_hash, shipped.rig_hash);
  EXPECT_EQ(written.rig, shipped.rig);
  EXPECT_THAT(written.rig, ::testing::Contains("tables.xy_response.natural_frequency_hz=40"));
  EXPECT_THAT(written.rig, ::testing::Contains("latency_cycles=2"));
}

TEST(RigIdentity, SlowerTablesAreWarnedWithWhatChanged) {
  // A stale file with slower tables: the 1.09-instead-of-1 CoR case, now named.
  std::string tables = space_test::read_text(kConfig + "/rig/tables.yaml");
  space_test::replace_all(tables, "natural_frequency_hz: 40", "natural_frequency_hz: 20");
  const std::string tables_file = space_test::write_temp("tables-slow.yaml", tables);
  const Scenario s =
      load_scenario(space_test::scenario_copy("cor-compensated.yaml", "cor-slow-tables.yaml",
                                              {{"tables: {file: " + kConfig + "/rig/tables.yaml}",
                                                "tables: {file: " + tables_file + "}"}}));
  const std::vector<ScenarioWarning> warned = mismatches(s);
  ASSERT_EQ(warned.size(), 1u);
  const std::string& m = warned.front().message;
  EXPECT_THAT(m, HasSubstr("table-delay.yaml was identified on rig"));
  EXPECT_THAT(m, HasSubstr("the file's: tables.xy_response.natural_frequency_hz=40"));
  EXPECT_THAT(m, HasSubstr("this run's: tables.xy_response.natural_frequency_hz=20"));
  EXPECT_THAT(m, HasSubstr("run table-delay-calibration on this rig"));
  // ... and in summary.json, with its key.
  const std::string json = summary_json(s, s.executive, RunOutcome{});
  EXPECT_THAT(json, HasSubstr("\"warnings\": [\n    {\"key\": \"delay_record_rig_mismatch\""));
}

TEST(RigIdentity, AnotherBackEndOrAFileWithoutARecordIsWarned) {
  const Scenario direct = load_scenario(space_test::scenario_copy(
      "hils2.yaml", "hils2-direct-identity.yaml",
      {{"rig: {file: " + kConfig + "/rig/space-rig.yaml}", "rig: {backend: direct}"}}));
  const std::vector<ScenarioWarning> direct_warned = mismatches(direct);
  ASSERT_EQ(direct_warned.size(), 1u);
  EXPECT_THAT(direct_warned.front().message, HasSubstr("back-end simulated -> direct"));
  EXPECT_THAT(direct_warned.front().message, HasSubstr("this run's: latency_cycles=0"));

  // A file from before the record (no rig_backend, rig_hash, rig).
  const std::string old_file =
      space_test::write_temp("table-delay-old.yaml", "xy_delay_s: 0.0075\nhexa_delay_s: 0.003\n");
  const Scenario old = load_scenario(space_test::scenario_copy(
      "hils2.yaml", "hils2-old-delay.yaml",
      {{"delay_from: " + kConfig + "/rig/table-delay.yaml", "delay_from: " + old_file}}));
  const std::vector<ScenarioWarning> old_warned = mismatches(old);
  ASSERT_EQ(old_warned.size(), 1u);
  EXPECT_THAT(old_warned.front().message, HasSubstr("records no rig"));

  // Compensation off: the file's delay is not used, so nothing to warn about.
  const Scenario off = load_scenario(space_test::scenario_copy(
      "hils2.yaml", "hils2-direct-off.yaml",
      {{"rig: {file: " + kConfig + "/rig/space-rig.yaml}", "rig: {backend: direct}"},
       {"{mode: predict, delay_from", "{mode: off, delay_from"}}));
  EXPECT_TRUE(mismatches(off).empty());
}

TEST(RigIdentity, RecordSurvivesTheFileRoundTrip) {
  config::TableDelayRecord record;
  record.xy_delay_s = 0.0075;
  record.hexa_delay_s = 0.003;
  record.identified_by = "test";
  stamp_rig(RigIdentity{"simulated", {"period_s=0.001", "latency_cycles=2"}}, record);
  const std::string path = space_test::temp_dir() + "/table-delay-roundtrip.yaml";
  config::write_table_delay_file(path, record);
  const config::TableDelayRecord back = config::read_table_delay_file(path);
  EXPECT_EQ(back.rig_backend, "simulated");
  EXPECT_EQ(back.rig_hash, record.rig_hash);
  EXPECT_EQ(back.rig, record.rig);
}

}  // namespace
}  // namespace moth::hil
