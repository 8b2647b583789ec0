// The rig file's device parameters (hil/config/rig_layout_reader.h): the shipped file gives the
// drivers' defaults exactly, a changed parameter reaches the model, a bad one is named.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>

#include "hil/config/rig_layout_reader.h"
#include "model_test_util.h"

namespace moth::hil::config {
namespace {

using ::testing::HasSubstr;

const std::string kShippedRig = std::string(MOTH_SOURCE_DIR) + "/config/rig/space-rig.yaml";

RigFile read(const std::string& path) {
  Document doc = Document::load(path);
  Map root = doc.root();
  RigFile file = read_rig_file(root);
  root.done();
  doc.throw_if_errors();
  return file;
}

// A minimal rig with `xy`, `hexa` and `extra` spliced into the device entries.
std::string rig_text(const std::string& xy, const std::string& hexa, const std::string& extra) {
  std::string text =
      "buses: [{name: a, bitrate_bps: 1000000}, {name: b, bitrate_bps: 1000000, "
      "data_bitrate_bps: 5000000}]\n"
      "devices:\n"
      "  xy_table: {axes: [{name: x, bus: a, node_id: 1}, {name: y, bus: a, node_id: 2}]" +
      xy + "}\n" + "  hexa_table:\n    axes:\n";
  for (int i = 1; i <= 6; ++i) {
    text += "      - {name: arm" + std::to_string(i) +
            ", bus: a, node_id: " + std::to_string(i + 2) + "}\n";
  }
  return text + hexa + extra;
}

TEST(RigFileReader, TheShippedFileGivesTheDriversDefaultsExactly) {
  // The shipped rig writes every parameter out; each must be the default bit for bit, so that
  // the file is the rig's one description and the delay file's rig record still matches.
  const RigFile file = read(kShippedRig);
  const drivers::rig::RigDevices defaults;
  EXPECT_EQ(file.devices.xy_counts_per_m, defaults.xy_counts_per_m);
  EXPECT_EQ(file.devices.xy_max_following_error_m, defaults.xy_max_following_error_m);
  EXPECT_EQ(file.devices.hexa_counts_per_rad, defaults.hexa_counts_per_rad);
  EXPECT_EQ(file.devices.hexa_max_following_error_rad, defaults.hexa_max_following_error_rad);
  EXPECT_EQ(file.devices.hexa_max_step_rad, defaults.hexa_max_step_rad);
  for (int i = 0; i < drivers::kHexaArms; ++i) {
    const drivers::HexaArm& a = file.devices.hexa_geometry.arms[static_cast<std::size_t>(i)];
    const drivers::HexaArm& b = defaults.hexa_geometry.arms[static_cast<std::size_t>(i)];
    EXPECT_EQ(a.pivot_B_m, b.pivot_B_m) << "arm " << i;
    EXPECT_EQ(a.joint_P_m, b.joint_P_m) << "arm " << i;
    EXPECT_EQ(a.zero_dir_B, b.zero_dir_B) << "arm " << i;
    EXPECT_EQ(a.crank_length_m, b.crank_length_m);
    EXPECT_EQ(a.rod_length_m, b.rod_length_m);
    EXPECT_EQ(a.angle_max_rad, b.angle_max_rad);
  }
  EXPECT_EQ(file.devices.ft_layout.counts_per_N, 16.0);
  EXPECT_EQ(file.devices.ft_layout.counts_per_Nm, 500.0);
  EXPECT_EQ(file.devices.arm_profile.position_resolution_m,
            defaults.arm_profile.position_resolution_m);
  EXPECT_EQ(file.devices.arm_profile.angular_velocity_resolution_radps,
            defaults.arm_profile.angular_velocity_resolution_radps);
}

TEST(RigFileReader, ChangedParametersReachTheModel) {
  const std::string path = test::write_file(
      "rig-params.yaml",
      rig_text(", counts_per_m: 2.0e6, max_following_error_m: 0.005",
               "    counts_per_rad: 100000\n"
               "    geometry: {rod_length_m: 0.40, crank_limit_rad: 1.0}\n",
               "  ft_sensor: {bus: b, command_id: 0x010, sample_ids: [0x011, 0x012], "
               "counts_per_N: 10, counts_per_Nm: 400}\n"
               "  slave_arm: {bus: b, node_id: 20, position_resolution_m: 1.0e-7}\n"));
  const RigFile file = read(path);
  EXPECT_EQ(file.devices.xy_counts_per_m, 2.0e6);
  EXPECT_EQ(file.devices.xy_max_following_error_m, 0.005);
  EXPECT_EQ(file.devices.hexa_counts_per_rad, 100000.0);
  // The geometry is rebuilt from the changed parameters: every rod 0.40 m, travel +-1.0 rad.
  for (const drivers::HexaArm& a : file.devices.hexa_geometry.arms) {
    EXPECT_EQ(a.rod_length_m, 0.40);
    EXPECT_EQ(a.angle_max_rad, 1.0);
    EXPECT_EQ(a.angle_min_rad, -1.0);
  }
  EXPECT_EQ(file.devices.ft_layout.counts_per_N, 10.0);
  EXPECT_EQ(file.devices.ft_layout.counts_per_Nm, 400.0);
  EXPECT_EQ(file.devices.arm_profile.position_resolution_m, 1.0e-7);
  EXPECT_EQ(file.layout.nodes.size(), 10u);  // 2 + 6 axes, the sensor, the arm
}

TEST(RigFileReader, ABadParameterIsNamedWithItsPosition) {
  const auto errors = test::errors_of(
      "rig-bad-params.yaml",
      rig_text(", counts_per_m: -5", "    geometry: {rod_length_m: 0.01, crank_length_mm: 3}\n",
               "  slave_arm: {bus: b, node_id: 20, angle_resolution_rad: 1.0e-10}\n"),
      [](Map& root, Document&) { (void)read_rig_file(root); });
  const std::string all = ::testing::PrintToString(errors);
  EXPECT_THAT(all, HasSubstr("devices.xy_table.counts_per_m: expected a positive number, got -5"));
  EXPECT_THAT(all, HasSubstr("devices.hexa_table.geometry.crank_length_mm: unknown key"));
  // A rod too short to reach the platform: the mechanism is refused where it is described.
  EXPECT_THAT(all, HasSubstr("rig-bad-params.yaml:"));
  EXPECT_THAT(all, HasSubstr("not a working HEXA"));
  EXPECT_THAT(all, HasSubstr("devices.slave_arm: "));
  EXPECT_THAT(all, HasSubstr("angle_resolution"));
}

}  // namespace
}  // namespace moth::hil::config
