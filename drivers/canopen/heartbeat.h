#pragma once
// Heartbeat (CiA 301 §7.2.8.3.2.2): the producer (device side) sends its NMT state on
// 0x700 + node every producer time (0x1017, ms; 0 disables it). The consumer (master side)
// watches one node: once armed, a heartbeat that does not come within the timeout is a fault,
// and so is a boot-up message (the node rebooted and lost its configuration) or a state other
// than operational. Time is passed in; nothing allocates.
#include <cstdint>
#include <optional>

#include "drivers/can/can_frame.h"
#include "drivers/canopen/nmt.h"
#include "rt/core/status.h"

namespace moth::drivers::canopen {

class HeartbeatProducer {
 public:
  explicit HeartbeatProducer(std::uint8_t node_id) : node_id_(node_id) {}

  // (Re)starts the period at now_ns: the first heartbeat goes out one period later.
  void start(std::uint16_t period_ms, std::int64_t now_ns) noexcept;
  // The heartbeat to send at now_ns, if one is due (at most one per call).
  std::optional<can::CanFrame> poll(std::int64_t now_ns, NmtState state) noexcept;
  [[nodiscard]] std::uint16_t period_ms() const noexcept { return period_ms_; }

 private:
  std::uint8_t node_id_;
  std::uint16_t period_ms_ = 0;
  std::int64_t next_ns_ = 0;
};

enum class HeartbeatFault : std::uint8_t { kNone, kTimeout, kRebooted, kLeftOperational };

class HeartbeatConsumer {
 public:
  // timeout_ms: the longest gap between heartbeats (CiA 301 0x1016 consumer time; > 0).
  HeartbeatConsumer(std::uint8_t node_id, std::uint32_t timeout_ms);

  // Takes a frame; true when it was this node's heartbeat.
  bool on_frame(const can::CanFrame& frame, std::int64_t now_ns) noexcept;
  // From now on the node must stay operational and keep its heartbeat (the run starts).
  void arm(std::int64_t now_ns) noexcept;
  void disarm() noexcept { armed_ = false; }
  // kFault (latched, with fault_reason()) once the heartbeat is late or the node misbehaved.
  rt::Status check(std::int64_t now_ns) noexcept;

  [[nodiscard]] HeartbeatFault fault() const noexcept { return fault_; }
  [[nodiscard]] const rt::FaultText& fault_reason() const noexcept { return reason_; }
  [[nodiscard]] std::optional<NmtState> last_state() const noexcept { return last_state_; }
  [[nodiscard]] bool boot_up_seen() const noexcept { return boot_up_seen_; }
  void clear_boot_up() noexcept { boot_up_seen_ = false; }
  [[nodiscard]] std::int64_t last_heartbeat_ns() const noexcept { return last_ns_; }

 private:
  std::uint8_t node_id_;
  std::int64_t timeout_ns_;
  bool armed_ = false;
  bool boot_up_seen_ = false;
  std::optional<NmtState> last_state_;
  std::int64_t last_ns_ = 0;
  HeartbeatFault fault_ = HeartbeatFault::kNone;
  rt::FaultText reason_;
};

}  // namespace moth::drivers::canopen
