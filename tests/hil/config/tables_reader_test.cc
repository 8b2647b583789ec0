// The tables reader: validated where read, one mistake gives one error at its key.
#include "hil/config/tables_reader.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "model_test_util.h"

namespace moth::hil::config {
namespace {

using test::errors_of;
using ::testing::ElementsAre;
using ::testing::EndsWith;

std::vector<std::string> table_errors(const std::string& name, const std::string& text) {
  return errors_of(name, text, [](Map& root, Document& doc) { (void)read_tables(root, doc); });
}

TEST(TablesReader, TheShippedFileHasNoError) {
  Document doc = Document::load(std::string(MOTH_SOURCE_DIR) + "/config/rig/tables.yaml");
  Map root = doc.root();
  const plant::TableServoModel m = read_tables(root, doc);
  root.done();
  EXPECT_FALSE(doc.has_errors());
  EXPECT_EQ(m.hexa_response.dynamics, plant::ServoResponseModel::Dynamics::kFirstOrder);
  EXPECT_EQ(m.hexa_response.time_constant_s, 0.001);
}

// Once from the range of the key, not again from the model's validation.
TEST(TablesReader, ANegativeTransportDelayIsOneError) {
  EXPECT_THAT(
      table_errors("neg-delay.yaml", "xy_table:\n  response: {transport_delay_s: -0.001}\n"),
      ElementsAre(
          EndsWith("/neg-delay.yaml:2:33: xy_table.response.transport_delay_s: expected a number "
                   "in [0, 1], got -0.001")));
}

TEST(TablesReader, DynamicsWithoutItsParametersIsOneErrorAtTheDynamics) {
  EXPECT_THAT(
      table_errors("no-tau.yaml", "hexa_table:\n  response: {dynamics: first_order}\n"),
      ElementsAre(EndsWith("/no-tau.yaml:2:24: hexa_table.response.dynamics: first_order needs "
                           "time_constant_s (a positive number)")));
  EXPECT_THAT(
      table_errors("zero-tau.yaml",
                   "hexa_table:\n  response: {dynamics: first_order, time_constant_s: 0}\n"),
      ElementsAre(
          EndsWith("/zero-tau.yaml:2:54: hexa_table.response.time_constant_s: expected a positive "
                   "number, got 0")));
}

TEST(TablesReader, LimitsOutOfOrderAreOneErrorAtTheLimits) {
  EXPECT_THAT(table_errors("minmax.yaml", "xy_table: {min_m: [-1, 2], max_m: [1, 1]}\n"),
              ElementsAre(EndsWith(
                  "/minmax.yaml:1:35: xy_table.max_m: axis 1: expected min < max, got [2, 1]")));
  EXPECT_THAT(
      table_errors("home.yaml", "hexa_table:\n  min: [0.01, -0.1, -0.1, -0.2, -0.2, -0.2]\n"),
      ElementsAre(EndsWith("/home.yaml:2:8: hexa_table.min: axis 0: expected the home 0 inside "
                           "[0.01, 0.1]")));
  EXPECT_THAT(table_errors("speed.yaml", "xy_table: {max_speed_mps: [0.5, -0.5]}\n"),
              ElementsAre(EndsWith(
                  "/speed.yaml:1:33: xy_table.max_speed_mps[1]: expected a positive number, "
                  "got -0.5")));
}

}  // namespace
}  // namespace moth::hil::config
