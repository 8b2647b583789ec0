#include "drivers/slave_arm/arm_profile.h"

#include <cmath>
#include <cstdio>
#include <numbers>
#include <stdexcept>
#include <string>

namespace moth::drivers::slave_arm {
namespace {
constexpr double kInt24Max = 8388607.0;
constexpr double kInt32Max = 2147483647.0;

// Rounds value / resolution into [-limit - 1, limit]; sets `saturated` when it had to clip.
std::int64_t quantise(double value, double resolution, double limit, bool& saturated) noexcept {
  const double scaled = std::round(value / resolution);
  if (!(scaled <= limit)) {  // NaN saturates high
    saturated = true;
    return static_cast<std::int64_t>(limit);
  }
  if (scaled < -limit - 1.0) {
    saturated = true;
    return static_cast<std::int64_t>(-limit - 1.0);
  }
  return static_cast<std::int64_t>(scaled);
}

void put_le(can::CanFrame& frame, int at, std::int64_t value, int bytes) noexcept {
  const auto raw = static_cast<std::uint64_t>(value);
  for (int b = 0; b < bytes; ++b) frame.data[at + b] = static_cast<std::uint8_t>(raw >> (8 * b));
}

std::int64_t get_le_signed(const can::CanFrame& frame, int at, int bytes) noexcept {
  std::uint64_t raw = 0;
  for (int b = 0; b < bytes; ++b) raw |= static_cast<std::uint64_t>(frame.data[at + b]) << (8 * b);
  const std::uint64_t sign = std::uint64_t{1} << (8 * bytes - 1);
  return static_cast<std::int64_t>(raw ^ sign) - static_cast<std::int64_t>(sign);
}

double velocity_resolution(const ArmProfile& p, int axis) noexcept {
  return axis < 3 ? p.linear_velocity_resolution_mps : p.angular_velocity_resolution_radps;
}
double pose_resolution(const ArmProfile& p, int axis) noexcept {
  return axis < 3 ? p.position_resolution_m : p.angle_resolution_rad;
}

void start_fd_frame(const ArmProfile& p, std::uint32_t id, std::uint8_t len,
                    can::CanFrame& frame) noexcept {
  frame = can::CanFrame{};
  frame.id = id;
  frame.len = len;
  frame.fd = true;
  frame.bit_rate_switch = p.bit_rate_switch;
}

bool is_frame(const can::CanFrame& frame, std::uint32_t id) noexcept {
  return frame.id == id && !frame.extended && !frame.remote && !frame.error;
}

void require_resolution(double value, const char* field) {
  if (!std::isfinite(value) || value <= 0.0) {
    throw std::invalid_argument(std::string("slave arm profile ") + field +
                                ": expected a positive number, got " + std::to_string(value));
  }
}
}  // namespace

void validate(const ArmProfile& profile) {
  if (profile.node_id < 1 || profile.node_id > 127) {
    throw std::invalid_argument("slave arm profile node_id: expected 1..127, got " +
                                std::to_string(profile.node_id));
  }
  require_resolution(profile.linear_velocity_resolution_mps, "linear_velocity_resolution_mps");
  require_resolution(profile.angular_velocity_resolution_radps,
                     "angular_velocity_resolution_radps");
  require_resolution(profile.position_resolution_m, "position_resolution_m");
  require_resolution(profile.angle_resolution_rad, "angle_resolution_rad");
  if (profile.angle_resolution_rad * kInt32Max < std::numbers::pi) {
    char text[160];
    std::snprintf(text, sizeof text,
                  "slave arm profile angle_resolution_rad: expected at least %.4g rad (an int32 "
                  "count must cover +-pi), got %.4g rad",
                  std::numbers::pi / kInt32Max, profile.angle_resolution_rad);
    throw std::invalid_argument(text);
  }
}

std::uint8_t encode_command(const ArmProfile& profile, const ArmCommand& command,
                            can::CanFrame& frame) noexcept {
  start_fd_frame(profile, command_id(profile), kCommandBytes, frame);
  put_le(frame, 0, command.control, 2);
  std::uint8_t saturated = 0;
  for (int i = 0; i < 6; ++i) {
    bool clipped = false;
    put_le(frame, 2 + 3 * i,
           quantise(command.velocity_W[i], velocity_resolution(profile, i), kInt24Max, clipped), 3);
    if (clipped) saturated |= static_cast<std::uint8_t>(1u << i);
  }
  return saturated;
}

std::uint16_t encode_state(const ArmProfile& profile, const ArmState& state,
                           can::CanFrame& frame) noexcept {
  start_fd_frame(profile, state_id(profile), kStateBytes, frame);
  frame.data[0] = state.sync_counter;
  put_le(frame, 2, state.status, 2);
  std::uint16_t saturated = 0;
  for (int i = 0; i < 6; ++i) {
    bool clipped = false;
    put_le(frame, 4 + 4 * i,
           quantise(state.pose_W[i], pose_resolution(profile, i), kInt32Max, clipped), 4);
    if (clipped) saturated |= static_cast<std::uint16_t>(1u << i);
    clipped = false;
    put_le(frame, 28 + 3 * i,
           quantise(state.velocity_W[i], velocity_resolution(profile, i), kInt24Max, clipped), 3);
    if (clipped) saturated |= static_cast<std::uint16_t>(1u << (6 + i));
  }
  return saturated;
}

ArmDecode decode_command(const ArmProfile& profile, const can::CanFrame& frame,
                         ArmCommand& out) noexcept {
  if (!is_frame(frame, command_id(profile))) return ArmDecode::kWrongId;
  if (!frame.fd || frame.len != kCommandBytes) return ArmDecode::kWrongFormat;
  out.control = static_cast<std::uint16_t>(frame.data[0] | (frame.data[1] << 8));
  for (int i = 0; i < 6; ++i)
    out.velocity_W[i] =
        static_cast<double>(get_le_signed(frame, 2 + 3 * i, 3)) * velocity_resolution(profile, i);
  return ArmDecode::kOk;
}

ArmDecode decode_state(const ArmProfile& profile, const can::CanFrame& frame,
                       ArmState& out) noexcept {
  if (!is_frame(frame, state_id(profile))) return ArmDecode::kWrongId;
  if (!frame.fd || frame.len != kStateBytes) return ArmDecode::kWrongFormat;
  out.sync_counter = frame.data[0];
  out.status = static_cast<std::uint16_t>(frame.data[2] | (frame.data[3] << 8));
  for (int i = 0; i < 6; ++i) {
    out.pose_W[i] =
        static_cast<double>(get_le_signed(frame, 4 + 4 * i, 4)) * pose_resolution(profile, i);
    out.velocity_W[i] =
        static_cast<double>(get_le_signed(frame, 28 + 3 * i, 3)) * velocity_resolution(profile, i);
  }
  return ArmDecode::kOk;
}

}  // namespace moth::drivers::slave_arm
