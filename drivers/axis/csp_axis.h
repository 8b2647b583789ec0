#pragma once
// One CiA 402 drive in cyclic synchronous position mode (0x6060 = 8) as a moth axis: SI units
// (m or rad) on the moth side, counts on the bus.
//
// Per cycle k (the timing of drivers/README.md, "The cycle on the bus"): after SYNC k the
// received frames go to on_frame() (TPDO1: statusword + position actual answering SYNC k-1;
// EMCY; heartbeat), update() checks them, then command() encodes the target for RPDO1
// (controlword + target position), latched by the drive at SYNC k+1. A target outside the
// limits or a step faster than the speed limit is refused (nothing to send) with the reason;
// a drive reporting Fault, losing Operation enabled, a following error beyond the limit for N
// cycles, N missing TPDOs, a late heartbeat or an EMCY fault the axis. No allocation, no
// blocking, time passed in.
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "drivers/can/can_frame.h"
#include "drivers/canopen/cia402.h"
#include "drivers/canopen/cia402_bringup.h"
#include "drivers/canopen/emcy.h"
#include "drivers/canopen/heartbeat.h"
#include "drivers/canopen/pdo.h"
#include "drivers/canopen/sdo_blocking.h"
#include "drivers/canopen/sdo_client.h"
#include "rt/core/status.h"

namespace moth::drivers {

struct CspAxisModel {
  std::string name = "axis";  // in fault texts: "axis x", "axis hexa3"
  std::string unit = "m";     // "m" (linear) or "rad" (rotary): what positions are in
  std::uint8_t node_id = 1;
  double counts_per_unit = 1e6;         // counts per metre or per radian; negative flips the sense
  std::int32_t zero_offset_counts = 0;  // counts at position 0
  double position_min = -0.1;           // command limits, in unit
  double position_max = 0.1;
  double max_step_per_cycle = 1e-3;   // |target_k - target_k-1| (unit per cycle): the speed limit
  double max_following_error = 1e-3;  // |reference - actual| (unit)
  int following_error_cycles = 3;     // consecutive cycles beyond the limit before a fault
  int max_missing_tpdo_cycles = 3;    // consecutive cycles without TPDO before a fault
  // Cycles from sending a target to reading the answer that follows it (out in k, latched at
  // SYNC k+1, answered in k+2): the actual is compared with the target sent this many cycles
  // earlier.
  int answer_delay_cycles = 2;
  std::uint16_t heartbeat_producer_ms = 100;  // written to 0x1017
  std::uint32_t heartbeat_timeout_ms = 250;   // the consumer's limit
  std::uint32_t cycle_period_us = 1000;       // written to 0x60C2 (interpolation period)
};

// Configure-time check; throws std::invalid_argument "axis x: max_step_per_cycle: expected ...".
void validate(const CspAxisModel& model);

// What the first fault of an axis was (a stable kind for the run's summary; the text says more).
enum class AxisFault : std::uint8_t {
  kNone,
  kEmcy,                  // an EMCY with a non-zero code (emcy().last() has code and register)
  kHeartbeatLost,         // no heartbeat within the consumer time
  kNodeState,             // boot-up during the run, or the node left NMT Operational
  kMissingTpdo,           // max_missing_tpdo_cycles cycles without TPDO1
  kDriveFault,            // the statusword shows CiA 402 Fault (or Fault reaction active)
  kLeftOperationEnabled,  // the drive left Operation enabled without a fault
  kFollowingError,
  kCommandRefused,  // a target outside the limits or too fast; not sent
};

struct AxisFeedback {
  double position = 0.0;  // actual, in the model's unit (the last one received if not fresh)
  std::int32_t position_counts = 0;
  std::uint16_t statusword = 0;
  canopen::cia402::State state = canopen::cia402::State::kUnknown;
  bool fresh = false;            // a TPDO came for this cycle
  double following_error = 0.0;  // reference - actual (unit), 0 when not fresh
};

class CspAxis {
 public:
  explicit CspAxis(const CspAxisModel& model);  // validates

  [[nodiscard]] const CspAxisModel& model() const { return model_; }
  [[nodiscard]] std::uint8_t node_id() const { return model_.node_id; }
  [[nodiscard]] const canopen::PdoMapping& rpdo() const { return rpdo_; }
  [[nodiscard]] const canopen::PdoMapping& tpdo() const { return tpdo_; }
  // What moth sets by SDO, in order (drivers/README.md lists it).
  [[nodiscard]] std::vector<canopen::SdoWrite> configuration_writes() const;
  [[nodiscard]] canopen::SdoClient& sdo_client() { return sdo_; }

  // Scaling.
  [[nodiscard]] std::int64_t to_counts(double position) const noexcept;
  [[nodiscard]] double to_position(std::int32_t counts) const noexcept;

  // --- cycle path ---
  // A received frame: this node's TPDO1, EMCY or heartbeat. True when it was one of them.
  bool on_frame(const can::CanFrame& frame, std::int64_t now_ns) noexcept;
  // Checks what arrived since the last update() and fills `out`. kFault latches (fault_reason).
  rt::Status update(std::int64_t now_ns, AxisFeedback& out) noexcept;
  // Encodes RPDO1 for `target` (unit) into `frame`. A target outside the limits, not finite,
  // or a step beyond max_step_per_cycle is refused: kFault, `frame` untouched, nothing to send.
  rt::Status command(double target, can::CanFrame& frame) noexcept;
  // The checks of command() without encoding or recording anything (a table checks every
  // axis before it commands any, so that no axis moves on a command another one refuses).
  rt::Status check_command(double target) noexcept;
  // The fault reaction: the last accepted target with controlword "disable operation"
  // (Operation enabled -> Switched on; the drive stops as its 0x605C option code says) or with
  // "enable operation" to hold it.
  [[nodiscard]] can::CanFrame disable_frame() const noexcept;
  [[nodiscard]] can::CanFrame hold_frame() const noexcept;

  [[nodiscard]] bool faulted() const noexcept { return faulted_; }
  // The first fault (latched): what the run's summary names.
  [[nodiscard]] const rt::FaultText& fault_reason() const noexcept { return reason_; }
  [[nodiscard]] AxisFault fault_kind() const noexcept { return fault_kind_; }
  // The latest fault or refused command (a later refusal after the first fault).
  [[nodiscard]] const rt::FaultText& last_fault() const noexcept { return last_reason_; }
  [[nodiscard]] double last_target() const noexcept { return last_target_; }
  [[nodiscard]] std::uint64_t missing_tpdo_total() const noexcept { return missing_total_; }
  [[nodiscard]] const canopen::EmcyConsumer& emcy() const noexcept { return emcy_; }
  [[nodiscard]] canopen::HeartbeatConsumer& heartbeat() noexcept { return heartbeat_; }

  // --- configure time (drivers/axis/axis_configure.h drives these) ---
  void start_bringup(std::int64_t now_ns, const canopen::cia402::BringupOptions& options);
  // One bring-up cycle: the RPDO to send (controlword from the bring-up, target = actual).
  canopen::cia402::BringupStep bringup_step(std::int64_t now_ns, can::CanFrame& frame) noexcept;
  [[nodiscard]] const canopen::cia402::Bringup& bringup() const { return bringup_; }
  // The run starts: the target history is the actual position, the heartbeat is armed.
  void arm(std::int64_t now_ns) noexcept;
  [[nodiscard]] std::optional<std::int32_t> actual_counts() const noexcept;
  // A TPDO came since the last bring-up step (or update()): the answer to the last SYNC.
  [[nodiscard]] bool tpdo_fresh() const noexcept { return tpdo_fresh_; }

 private:
  rt::Status fault(rt::Status status, AxisFault kind) noexcept;
  can::CanFrame rpdo_frame(std::uint16_t controlword, std::int32_t target_counts) const noexcept;

  CspAxisModel model_;
  canopen::PdoMapping rpdo_;
  canopen::PdoMapping tpdo_;
  canopen::SdoClient sdo_;
  canopen::HeartbeatConsumer heartbeat_;
  canopen::EmcyConsumer emcy_;
  canopen::cia402::Bringup bringup_;

  // The latest TPDO.
  bool tpdo_fresh_ = false;
  bool have_tpdo_ = false;
  std::uint16_t statusword_ = 0;
  std::int32_t actual_counts_ = 0;
  int missing_cycles_ = 0;
  std::uint64_t missing_total_ = 0;
  int following_cycles_ = 0;

  static constexpr std::size_t kHistory = 8;
  std::array<double, kHistory> sent_{};  // targets sent, by cycle
  std::uint64_t sent_count_ = 0;
  double last_target_ = 0.0;
  std::int32_t last_target_counts_ = 0;
  bool armed_ = false;

  bool faulted_ = false;
  AxisFault fault_kind_ = AxisFault::kNone;
  rt::FaultText reason_;
  rt::FaultText last_reason_;
};

}  // namespace moth::drivers
