#include "drivers/canopen/heartbeat.h"

#include <stdexcept>
#include <string>

#include "drivers/canopen/cob_id.h"

namespace moth::drivers::canopen {

namespace {
constexpr std::int64_t kNsPerMs = 1'000'000;
}

void HeartbeatProducer::start(std::uint16_t period_ms, std::int64_t now_ns) noexcept {
  period_ms_ = period_ms;
  next_ns_ = now_ns + period_ms * kNsPerMs;
}

std::optional<can::CanFrame> HeartbeatProducer::poll(std::int64_t now_ns, NmtState state) noexcept {
  if (period_ms_ == 0 || now_ns < next_ns_) return std::nullopt;
  next_ns_ += period_ms_ * kNsPerMs;
  if (next_ns_ <= now_ns) next_ns_ = now_ns + period_ms_ * kNsPerMs;  // skip, never burst
  can::CanFrame frame = make_frame(kHeartbeatBase + node_id_, 1);
  frame.data[0] = static_cast<std::uint8_t>(state);
  return frame;
}

HeartbeatConsumer::HeartbeatConsumer(std::uint8_t node_id, std::uint32_t timeout_ms)
    : node_id_(node_id), timeout_ns_(static_cast<std::int64_t>(timeout_ms) * kNsPerMs) {
  if (!is_valid_node_id(node_id)) {
    throw std::invalid_argument("heartbeat consumer: node id " + std::to_string(node_id) +
                                " outside 1..127");
  }
  if (timeout_ms == 0) {
    throw std::invalid_argument("heartbeat consumer of node " + std::to_string(node_id) +
                                ": timeout_ms must be > 0");
  }
}

bool HeartbeatConsumer::on_frame(const can::CanFrame& frame, std::int64_t now_ns) noexcept {
  if (frame.id != kHeartbeatBase + node_id_ || frame.extended || frame.remote || frame.len < 1) {
    return false;
  }
  const std::optional<NmtState> state = nmt_state_from_byte(frame.data[0]);
  last_ns_ = now_ns;
  last_state_ = state;
  if (state == NmtState::kBootUp) boot_up_seen_ = true;
  if (!armed_ || fault_ != HeartbeatFault::kNone) return true;
  if (state == NmtState::kBootUp) {
    fault_ = HeartbeatFault::kRebooted;
    reason_.set(
        "node %u: boot-up message during the run (the node rebooted and lost its "
        "configuration)",
        node_id_);
  } else if (state != NmtState::kOperational) {
    fault_ = HeartbeatFault::kLeftOperational;
    reason_.set("node %u: left operational (heartbeat reports %s, byte 0x%02X)", node_id_,
                state ? to_string(*state) : "an unknown state", frame.data[0]);
  }
  return true;
}

void HeartbeatConsumer::arm(std::int64_t now_ns) noexcept {
  armed_ = true;
  // The gap is measured from the last heartbeat seen, or from arming if none came yet.
  if (last_ns_ == 0 || last_ns_ < now_ns - timeout_ns_) last_ns_ = now_ns;
}

rt::Status HeartbeatConsumer::check(std::int64_t now_ns) noexcept {
  if (fault_ != HeartbeatFault::kNone) return rt::Status::kFault;
  if (!armed_) return rt::Status::kOk;
  if (now_ns - last_ns_ > timeout_ns_) {
    fault_ = HeartbeatFault::kTimeout;
    reason_.set("node %u: heartbeat lost (none for %.1f ms, timeout %.1f ms)", node_id_,
                static_cast<double>(now_ns - last_ns_) / 1e6,
                static_cast<double>(timeout_ns_) / 1e6);
    return rt::Status::kFault;
  }
  return rt::Status::kOk;
}

}  // namespace moth::drivers::canopen
