// The slave-arm profile's frames byte for byte (worked out independently with Python's struct,
// little-endian int24/int32), the round trip within half a resolution step, saturation, and
// profile validation.
#include "drivers/slave_arm/arm_profile.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

namespace moth::drivers::slave_arm {
namespace {

TEST(ArmProfile, CommandFrameMatchesTheDocumentedLayout) {
  ArmProfile profile;
  profile.node_id = 5;
  ArmCommand command;
  command.control = kControlEnable | kControlFaultReset;
  command.velocity_W = {0.1, -1e-7, 0.0123456, 0.0, -0.25, 0.5};
  can::CanFrame frame;
  EXPECT_EQ(encode_command(profile, command, frame), 0);
  EXPECT_EQ(frame.id, 0x205u);
  EXPECT_TRUE(frame.fd);
  EXPECT_TRUE(frame.bit_rate_switch);
  ASSERT_EQ(frame.len, 20);
  const std::uint8_t want[20] = {0x81, 0x00, 0x40, 0x42, 0x0F, 0xFF, 0xFF, 0xFF, 0x40, 0xE2,
                                 0x01, 0x00, 0x00, 0x00, 0x70, 0x2F, 0xFC, 0x20, 0xA1, 0x07};
  for (int b = 0; b < 20; ++b) EXPECT_EQ(frame.data[b], want[b]) << "byte " << b;
  ArmCommand back;
  ASSERT_EQ(decode_command(profile, frame, back), ArmDecode::kOk);
  EXPECT_EQ(back.control, 0x0081);
  EXPECT_NEAR(back.velocity_W[0], 0.1, 1e-15);
  EXPECT_NEAR(back.velocity_W[1], -1e-7, 1e-18);
  EXPECT_NEAR(back.velocity_W[4], -0.25, 1e-15);
}

TEST(ArmProfile, StateFrameMatchesTheDocumentedLayout) {
  ArmProfile profile;
  profile.node_id = 5;
  ArmState state;
  state.sync_counter = 17;
  state.status = kStatusEnabled | kStatusSpeedTrip;
  state.pose_W = {1.5, -0.25, 0.0, 0.001, 0.0, -3.14159265};
  state.velocity_W = {0.02, -3e-7, 0.0, 0.0, 0.001, -1.0};
  can::CanFrame frame;
  EXPECT_EQ(encode_state(profile, state, frame), 0);
  EXPECT_EQ(frame.id, 0x185u);
  EXPECT_TRUE(frame.fd);
  ASSERT_EQ(frame.len, 48);
  const std::uint8_t want[48] = {0x11, 0x00, 0x05, 0x00, 0x80, 0xD1, 0xF0, 0x08, 0xC0, 0x87,
                                 0x82, 0xFE, 0x00, 0x00, 0x00, 0x00, 0xA0, 0x86, 0x01, 0x00,
                                 0x00, 0x00, 0x00, 0x00, 0x5F, 0x4F, 0x46, 0xED, 0x40, 0x0D,
                                 0x03, 0xFD, 0xFF, 0xFF, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00,
                                 0xE8, 0x03, 0x00, 0xC0, 0xBD, 0xF0, 0x00, 0x00};
  for (int b = 0; b < 48; ++b) EXPECT_EQ(frame.data[b], want[b]) << "byte " << b;
  ArmState back;
  ASSERT_EQ(decode_state(profile, frame, back), ArmDecode::kOk);
  EXPECT_EQ(back.sync_counter, 17);
  EXPECT_EQ(back.status, 0x0005);
  EXPECT_NEAR(back.pose_W[5], -3.14159265, 1e-15);
  EXPECT_NEAR(back.velocity_W[5], -1.0, 1e-15);
}

TEST(ArmProfile, RoundTripIsWithinHalfAResolutionStep) {
  const ArmProfile profile;
  const double pose_step[6] = {1e-8, 1e-8, 1e-8, 1e-8, 1e-8, 1e-8};
  const double velocity_step[6] = {1e-7, 1e-7, 1e-7, 1e-6, 1e-6, 1e-6};
  double worst_pose = 0.0, worst_velocity = 0.0, worst_command = 0.0;  // in steps
  for (int k = 0; k < 2000; ++k) {
    const double s = std::sin(0.713 * k), c = std::cos(1.37 * k);
    ArmState state;
    state.sync_counter = static_cast<std::uint8_t>(1 + k % 240);
    state.pose_W = {2.0 * s, -1.3 * c, 0.4 * s * c, 3.14 * c, 1.5 * s, -3.14159 * s};
    state.velocity_W = {0.8 * s, -0.25 * c, 0.1 * s * c, 8.0 * c, -1.0 * s, 0.5 * c};
    can::CanFrame frame;
    ASSERT_EQ(encode_state(profile, state, frame), 0);
    ArmState back;
    ASSERT_EQ(decode_state(profile, frame, back), ArmDecode::kOk);
    ASSERT_EQ(back.sync_counter, state.sync_counter);
    ArmCommand command;
    command.velocity_W = state.velocity_W;
    ASSERT_EQ(encode_command(profile, command, frame), 0);
    ArmCommand command_back;
    ASSERT_EQ(decode_command(profile, frame, command_back), ArmDecode::kOk);
    for (int i = 0; i < 6; ++i) {
      worst_pose = std::max(worst_pose, std::abs(back.pose_W[i] - state.pose_W[i]) / pose_step[i]);
      worst_velocity = std::max(
          worst_velocity, std::abs(back.velocity_W[i] - state.velocity_W[i]) / velocity_step[i]);
      worst_command =
          std::max(worst_command,
                   std::abs(command_back.velocity_W[i] - state.velocity_W[i]) / velocity_step[i]);
    }
  }
  EXPECT_LE(worst_pose, 0.5 + 1e-6);
  EXPECT_LE(worst_velocity, 0.5 + 1e-6);
  EXPECT_LE(worst_command, 0.5 + 1e-6);
  EXPECT_GT(worst_pose, 0.4) << "the test exercises the rounding";
}

TEST(ArmProfile, SaturatesAndSaysWhich) {
  const ArmProfile profile;
  ArmCommand command;
  command.velocity_W = {1.0, 0.0, -0.9, 0.0, 0.0, 9.0};  // int24 at 1e-7 m/s: +-0.839 m/s
  can::CanFrame frame;
  EXPECT_EQ(encode_command(profile, command, frame), 0b100101);
  ArmCommand back;
  ASSERT_EQ(decode_command(profile, frame, back), ArmDecode::kOk);
  EXPECT_NEAR(back.velocity_W[0], 0.8388607, 1e-12);
  EXPECT_NEAR(back.velocity_W[2], -0.8388608, 1e-12);
  EXPECT_NEAR(back.velocity_W[5], 8.388607, 1e-12);
  ArmState state;
  state.pose_W = {30.0, 0, 0, 0, 0, 0};
  state.velocity_W = {0, 0, 0, 0, -10.0, 0};
  EXPECT_EQ(encode_state(profile, state, frame), (1u << 0) | (1u << 10));
}

TEST(ArmProfile, RefusesWrongFrames) {
  const ArmProfile profile;
  can::CanFrame frame;
  (void)encode_command(profile, ArmCommand{}, frame);
  ArmState state;
  EXPECT_EQ(decode_state(profile, frame, state), ArmDecode::kWrongId);
  frame.len = 16;
  ArmCommand command;
  EXPECT_EQ(decode_command(profile, frame, command), ArmDecode::kWrongFormat);
  frame.len = 20;
  frame.fd = false;
  EXPECT_EQ(decode_command(profile, frame, command), ArmDecode::kWrongFormat);
}

std::string error_of(const ArmProfile& profile) {
  try {
    validate(profile);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(ArmProfile, ValidationNamesTheField) {
  ArmProfile profile;
  profile.node_id = 0;
  EXPECT_EQ(error_of(profile), "slave arm profile node_id: expected 1..127, got 0");
  profile = ArmProfile{};
  profile.angle_resolution_rad = 1e-9;  // int32: +-2.1 rad, less than pi
  EXPECT_EQ(error_of(profile),
            "slave arm profile angle_resolution_rad: expected at least 1.463e-09 rad (an int32 "
            "count must cover +-pi), got 1e-09 rad");
  profile = ArmProfile{};
  profile.position_resolution_m = -1.0;
  EXPECT_NE(error_of(profile).find("position_resolution_m: expected a positive number"),
            std::string::npos);
  EXPECT_EQ(error_of(ArmProfile{}), "");
}

}  // namespace
}  // namespace moth::drivers::slave_arm
