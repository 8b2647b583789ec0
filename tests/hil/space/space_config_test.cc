// The space rig's configuration: payload files, tables, compensation, errors that help.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "hil/catalog/catalog.h"
#include "hil/config/compensation_reader.h"
#include "hil/config/payload_reader.h"
#include "hil/config/table_delay_file.h"
#include "hil/config/tables_reader.h"
#include "space_test_util.h"

namespace moth::hil {
namespace {

using space_test::kConfig;
using ::testing::ElementsAre;
using ::testing::EndsWith;
using ::testing::HasSubstr;

control::PayloadModel payload_from(const std::string& text) {
  // One file per test: ctest runs the tests of this program in parallel processes.
  const std::string test = ::testing::UnitTest::GetInstance()->current_test_info()->name();
  const std::string path = space_test::write_temp("payload-holder-" + test + ".yaml", text);
  config::Document doc = config::Document::load(path);
  config::Map root = doc.root();
  config::Map map = root.map("payload");
  const control::PayloadModel model = config::read_payload(map, doc);
  map.done();
  root.done();
  doc.throw_if_errors();
  return model;
}

std::string error_of(const std::string& text) {
  try {
    (void)payload_from(text);
  } catch (const config::ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(SpaceConfig, ThesisPayloadFiles) {
  struct Row {
    const char* file;
    double mass_kg;
    double i[3];
  };
  // Thesis Tables 2.1 and 2.3; 6000 kg derived (I/m of Tables 2.1/2.3).
  const Row rows[] = {{"payload-500kg.yaml", 500, {7.47, 7.60, 7.61}},
                      {"payload-3000kg.yaml", 3000, {44.82, 45.61, 45.64}},
                      {"payload-4500kg.yaml", 4500, {67.22, 68.42, 68.46}},
                      {"payload-6000kg.yaml", 6000, {89.627, 91.227, 91.280}}};
  for (const Row& row : rows) {
    const control::PayloadModel m =
        payload_from("payload: {file: " + kConfig + "/payloads/" + row.file + "}\n");
    EXPECT_EQ(m.mass_kg, row.mass_kg) << row.file;
    for (int k = 0; k < 3; ++k) EXPECT_EQ(m.inertia_B_kgm2(k, k), row.i[k]) << row.file;
    EXPECT_EQ(m.inertia_B_kgm2(0, 1), 0.0);
  }
  // The derived 6000 kg inertia keeps the thesis' I/m to 1e-4.
  const control::PayloadModel m6 =
      payload_from("payload: {file: " + kConfig + "/payloads/payload-6000kg.yaml}\n");
  EXPECT_NEAR(m6.inertia_B_kgm2(0, 0) / 6000.0, 67.22 / 4500.0, 1e-7);
}

TEST(SpaceConfig, BadPayloadsAreReportedWithFileLineAndKey) {
  std::string e = error_of("payload:\n  mass_kg: -4500\n  inertia_kgm2: [1, 1, 1]\n");
  EXPECT_NE(e.find("payload-holder-BadPayloadsAreReportedWithFileLineAndKey.yaml:2:"),
            std::string::npos)
      << e;
  EXPECT_NE(e.find("payload.mass_kg: expected a positive number, got -4500"), std::string::npos)
      << e;
  e = error_of("payload:\n  mass_kg: 500\n  inertia_kgm2: [1, -2, 1]\n");
  EXPECT_NE(e.find("payload.inertia_kgm2"), std::string::npos) << e;
  EXPECT_NE(e.find("positive definite"), std::string::npos) << e;
  e = error_of("payload:\n  mass_kg: 500\n  inertia_kgm2: [1, 2]\n");
  EXPECT_NE(e.find("expected 3 numbers (the diagonal) or 9"), std::string::npos) << e;
  e = error_of("payload:\n  mass_kg: 500\n");
  EXPECT_NE(e.find("missing required key 'inertia_kgm2'"), std::string::npos) << e;
  e = error_of("payload:\n  mass_kg: 500\n  inertia_kgm2: [1, 1, 1]\n  mas_kg: 3\n");
  EXPECT_NE(e.find("mas_kg"), std::string::npos) << e;  // unknown key (typo)
}

std::string scenario_error(const std::string& name, const std::string& text) {
  try {
    (void)load_scenario(space_test::write_temp(name, text));
  } catch (const config::ConfigError& e) {
    return e.what();
  }
  return "";
}

const std::string kCorHead =
    "kind: cor_collision\nduration_s: 1\npayload: {mass_kg: 300, inertia_kgm2: [4, 4, 4]}\n"
    "contact: {axis: x, natural_frequency_hz: 3}\n";

TEST(SpaceConfig, NegativeDelayIsReported) {
  const std::string e = scenario_error(
      "neg-delay.yaml", kCorHead +
                            "tables: {xy_table: {response: {transport_delay_s: -0.001}}}\n"
                            "compensation: {mode: \"off\"}\n");
  EXPECT_NE(e.find("neg-delay.yaml:5:"), std::string::npos) << e;
  EXPECT_NE(e.find("tables.xy_table.response.transport_delay_s: expected a number in [0, 1]"),
            std::string::npos)
      << e;
  const std::string e2 = scenario_error(
      "neg-comp.yaml", kCorHead + "tables: {}\ncompensation: {mode: predict, delay_s: -0.003}\n");
  EXPECT_NE(e2.find("compensation.delay_s: expected a number in [0, 1]"), std::string::npos) << e2;
}

TEST(SpaceConfig, PredictWithoutADelayIsReported) {
  const std::string e =
      scenario_error("no-delay.yaml", kCorHead + "tables: {}\ncompensation: {mode: predict}\n");
  EXPECT_NE(e.find("mode predict needs the delay"), std::string::npos) << e;
}

TEST(SpaceConfig, CompensationReadsTheCalibrationFile) {
  const std::string delay_file = space_test::temp_dir() + "/delay-for-config-test.yaml";
  config::TableDelayRecord record;
  record.xy_delay_s = 0.0123;
  record.hexa_delay_s = 0.0031;
  record.identified_by = "test";
  config::write_table_delay_file(delay_file, record);
  const std::string path = space_test::write_temp(
      "comp.yaml", "compensation: {mode: predict, delay_from: " + delay_file + "}\n");
  config::Document doc = config::Document::load(path);
  config::Map root = doc.root();
  config::Map map = root.map("compensation");
  const control::DelayCompensationModel m = config::read_compensation(map, doc);
  map.done();
  root.done();
  doc.throw_if_errors();
  EXPECT_TRUE(m.enabled);
  EXPECT_EQ(m.delay_s, 0.0123);
  EXPECT_EQ(m.hexa_delay_s, 0.0031);
}

TEST(SpaceConfig, ShippedTablesFile) {
  const std::string path = space_test::write_temp(
      "tables-holder.yaml", "tables: {file: " + kConfig + "/rig/tables.yaml}\n");
  config::Document doc = config::Document::load(path);
  config::Map root = doc.root();
  config::Map map = root.map("tables");
  const plant::TableServoModel m = config::read_tables(map, doc);
  map.done();
  root.done();
  doc.throw_if_errors();
  EXPECT_EQ(m.xy_response.dynamics, plant::ServoResponseModel::Dynamics::kSecondOrder);
  // The servo models carry no transport delay: the CAN frames add their 2 ms (hil/space/README.md,
  // "Timing"), giving the rig's 7.57 ms and 3 ms.
  EXPECT_EQ(m.xy_response.transport_delay_s, 0.0);
  EXPECT_EQ(m.hexa_response.transport_delay_s, 0.0);
  EXPECT_NEAR(plant::effective_delay_s(m.xy_response) + 0.002, 0.00757042, 1e-8);
  EXPECT_NEAR(plant::effective_delay_s(m.hexa_response) + 0.002, 0.003, 1e-15);
  EXPECT_EQ(m.hexa_max(3), 0.26);
}

std::vector<std::string> scenario_errors(const std::string& name, const std::string& text) {
  try {
    (void)load_scenario(space_test::write_temp(name, text));
  } catch (const config::ConfigError& e) {
    return e.messages();
  }
  return {};
}

// Was two: the key's range, then the servo model's validation of the same value.
TEST(SpaceConfig, ANegativeTableDelayIsOneError) {
  const auto errors = scenario_errors(
      "neg-delay-count.yaml", kCorHead +
                                  "tables: {xy_table: {response: {transport_delay_s: -0.001}}}\n"
                                  "compensation: {mode: \"off\"}\n");
  EXPECT_THAT(errors, ElementsAre(EndsWith(
                          "/neg-delay-count.yaml:5:51: tables.xy_table.response.transport_delay_s: "
                          "expected a number in [0, 1], got -0.001")));
}

TEST(SpaceConfig, ABadPayloadInACorScenarioIsOneError) {
  const auto errors = scenario_errors(
      "cor-mass.yaml",
      "kind: cor_collision\nduration_s: 1\npayload: {mass_kg: 0, inertia_kgm2: [4, 4, 4]}\n"
      "contact: {axis: x, natural_frequency_hz: 3}\ntables: {}\n"
      "compensation: {mode: \"off\"}\n");
  EXPECT_THAT(errors,
              ElementsAre(EndsWith(
                  "/cor-mass.yaml:3:20: payload.mass_kg: expected a positive number, got 0")));
}

TEST(SpaceConfig, TheContactStiffnessGivenTwiceIsOneError) {
  const auto errors = scenario_errors(
      "cor-both.yaml",
      "kind: cor_collision\nduration_s: 1\npayload: {mass_kg: 300, inertia_kgm2: [4, 4, 4]}\n"
      "contact: {axis: x, natural_frequency_hz: 3, stiffness_N_per_m: 1000}\ntables: {}\n"
      "compensation: {mode: \"off\"}\n");
  EXPECT_THAT(errors, ElementsAre(EndsWith("/cor-both.yaml:4:64: contact.stiffness_N_per_m: give "
                                           "natural_frequency_hz or stiffness_N_per_m, not both")));
}

// A bad duration is not also "expected at least 43 s" (the check against the excitation).
TEST(SpaceConfig, ABadCalibrationDurationIsOneError) {
  const auto errors = scenario_errors(
      "calib-duration.yaml", "kind: table_calibration\nduration_s: -43\ntables: {file: " + kConfig +
                                 "/rig/tables.yaml}\n");
  EXPECT_THAT(errors, ElementsAre(EndsWith(
                          "/calib-duration.yaml:2:13: duration_s: expected a positive number, "
                          "got -43")));
  const auto short_run = scenario_errors(
      "calib-short.yaml",
      "kind: table_calibration\nduration_s: 10\ntables: {file: " + kConfig + "/rig/tables.yaml}\n");
  ASSERT_EQ(short_run.size(), 1u);
  EXPECT_THAT(short_run[0], HasSubstr("/calib-short.yaml:2:13: duration_s: expected at least 43"));
}

}  // namespace
}  // namespace moth::hil
