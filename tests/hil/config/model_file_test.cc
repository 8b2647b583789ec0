// Standalone model files: the kind is told from the contents (or the folder), then checked.
#include "hil/config/model_file.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "model_test_util.h"

namespace moth::hil::config {
namespace {

using ::testing::ElementsAre;
using ::testing::EndsWith;

const std::string kConfig = std::string(MOTH_SOURCE_DIR) + "/config";

TEST(ModelFile, TheShippedFilesAreToldApartAndHaveNoError) {
  struct Row {
    const char* file;
    FileKind kind;
  };
  const Row rows[] = {{"payloads/payload-4500kg.yaml", FileKind::kPayload},
                      {"rig/tables.yaml", FileKind::kTables},
                      {"rig/slave-rig.yaml", FileKind::kSlaveRig},
                      {"rig/table-delay.yaml", FileKind::kTableDelay},
                      {"teleop/thesis-table-2.2.yaml", FileKind::kTeleop},
                      {"robots/hrp2.urdf", FileKind::kRobot},
                      {"scenarios/hils2.yaml", FileKind::kScenario}};
  for (const Row& row : rows) {
    const std::string path = kConfig + "/" + row.file;
    EXPECT_EQ(detect_file_kind(path), row.kind) << row.file;
    if (row.kind != FileKind::kRobot && row.kind != FileKind::kScenario) {
      EXPECT_TRUE(check_model_file(path, row.kind).empty()) << row.file;
    }
  }
}

TEST(ModelFile, AnUnknownFileIsToldByItsFolderOrNotAtAll) {
  EXPECT_EQ(detect_file_kind(test::write_file("unrelated.yaml", "colour: blue\n")),
            FileKind::kUnknown);
  std::filesystem::create_directories(test::temp_dir() + "/payloads");
  EXPECT_EQ(detect_file_kind(test::write_file("payloads/empty.yaml", "name: p\n")),
            FileKind::kPayload);
}

TEST(ModelFile, AStandalonePayloadIsCheckedWithThePayloadReader) {
  const std::string path =
      test::write_file("standalone-payload.yaml", "mass_kg: -1\ninertia_kgm2: [1, 1, 1]\n");
  ASSERT_EQ(detect_file_kind(path), FileKind::kPayload);
  EXPECT_THAT(check_model_file(path, FileKind::kPayload),
              ElementsAre(EndsWith(
                  "/standalone-payload.yaml:1:10: mass_kg: expected a positive number, got -1")));
}

}  // namespace
}  // namespace moth::hil::config
