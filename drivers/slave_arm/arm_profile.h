#pragma once
// The slave arm's CAN profile: a small CANopen-FD-style profile (not CiA 402) for an arm that
// takes a Cartesian velocity command and reports its end effector (drivers/README.md, "Slave
// arm"). Node id n; both PDOs are CAN FD frames with bit-rate switch, transmission type 1
// (every SYNC); integers little-endian, two's complement.
//
//   command RPDO, COB-ID 0x200 + n, 20 bytes (host -> arm), latched at the next SYNC:
//     0..1   control word u16: bit 0 enable, bit 7 fault reset
//     2..19  v_x v_y v_z (int24, linear_velocity_resolution_mps),
//            w_x w_y w_z (int24, angular_velocity_resolution_radps), world frame
//   state TPDO, COB-ID 0x180 + n, 48 bytes (arm -> host), sent after each SYNC:
//     0      the SYNC counter this state answers (1..240)
//     1      reserved (0)
//     2..3   status word u16: bit 0 enabled, bit 1 fault, bit 2 speed-limit trip,
//            bit 3 no command received since the previous SYNC (the last one was held)
//     4..15  x y z (int32, position_resolution_m), world frame
//     16..27 roll pitch yaw (int32, angle_resolution_rad), R = Rz(yaw) Ry(pitch) Rx(roll)
//     28..45 v_x v_y v_z w_x w_y w_z (int24, as in the command)
//     46..47 reserved (0)
// Why CAN FD: the classical frames this content needs (>= 6 at 16 bits a value) would take
// over 75 % of a 1 Mbit/s bus at 1 kHz, beyond the 60 % budget (drivers/README.md).
#include <array>
#include <cstdint>

#include "drivers/can/can_frame.h"

namespace moth::drivers::slave_arm {

using Vector6 = std::array<double, 6>;  // [x y z; roll pitch yaw] or [v; w], by field name

inline constexpr std::uint8_t kCommandBytes = 20;
inline constexpr std::uint8_t kStateBytes = 48;

// Control word bits (command RPDO).
inline constexpr std::uint16_t kControlEnable = 0x0001;
inline constexpr std::uint16_t kControlFaultReset = 0x0080;
// Status word bits (state TPDO).
inline constexpr std::uint16_t kStatusEnabled = 0x0001;
inline constexpr std::uint16_t kStatusFault = 0x0002;
inline constexpr std::uint16_t kStatusSpeedTrip = 0x0004;
inline constexpr std::uint16_t kStatusCommandMissed = 0x0008;

struct ArmProfile {
  std::uint8_t node_id = 1;  // 1..127
  bool bit_rate_switch = true;
  // One count of each field. The defaults' ranges: +-0.839 m/s, +-8.39 rad/s (int24),
  // +-21.5 m, +-21.5 rad (int32).
  double linear_velocity_resolution_mps = 1e-7;
  double angular_velocity_resolution_radps = 1e-6;
  double position_resolution_m = 1e-8;
  double angle_resolution_rad = 1e-8;
};

// Throws std::invalid_argument naming the field: node id outside 1..127, a resolution not
// positive and finite, or an angle resolution whose int32 range does not hold +-pi.
void validate(const ArmProfile& profile);

[[nodiscard]] constexpr std::uint32_t command_id(const ArmProfile& p) { return 0x200u + p.node_id; }
[[nodiscard]] constexpr std::uint32_t state_id(const ArmProfile& p) { return 0x180u + p.node_id; }

struct ArmCommand {
  Vector6 velocity_W{};  // [m/s; rad/s]
  std::uint16_t control = 0;
};

struct ArmState {
  std::uint8_t sync_counter = 0;
  std::uint16_t status = 0;
  Vector6 pose_W{};      // [m; rad]
  Vector6 velocity_W{};  // [m/s; rad/s]
};

// Encoders round to the nearest count and saturate at the field's limits; they return the
// saturated fields as a bit mask (command: bit i velocity i; state: bits 0..5 pose, 6..11
// velocity). A saturated velocity command still exceeds any speed limit below the range, so
// the arm trips instead of moving at a clipped speed.
[[nodiscard]] std::uint8_t encode_command(const ArmProfile& profile, const ArmCommand& command,
                                          can::CanFrame& frame) noexcept;
[[nodiscard]] std::uint16_t encode_state(const ArmProfile& profile, const ArmState& state,
                                         can::CanFrame& frame) noexcept;

enum class ArmDecode : std::uint8_t { kOk, kWrongId, kWrongFormat };
// Values are counts times the resolution (the quantised values). `out` untouched unless kOk.
[[nodiscard]] ArmDecode decode_command(const ArmProfile& profile, const can::CanFrame& frame,
                                       ArmCommand& out) noexcept;
[[nodiscard]] ArmDecode decode_state(const ArmProfile& profile, const can::CanFrame& frame,
                                     ArmState& out) noexcept;

}  // namespace moth::drivers::slave_arm
