#include "drivers/canopen/nmt.h"

#include <stdexcept>
#include <string>

#include "drivers/canopen/cob_id.h"

namespace moth::drivers::canopen {

const char* to_string(NmtState state) {
  switch (state) {
    case NmtState::kBootUp:
      return "boot-up";
    case NmtState::kStopped:
      return "stopped";
    case NmtState::kOperational:
      return "operational";
    case NmtState::kPreOperational:
      return "pre-operational";
  }
  return "unknown";
}

const char* to_string(NmtCommand command) {
  switch (command) {
    case NmtCommand::kStart:
      return "start";
    case NmtCommand::kStop:
      return "stop";
    case NmtCommand::kEnterPreOperational:
      return "enter pre-operational";
    case NmtCommand::kResetNode:
      return "reset node";
    case NmtCommand::kResetCommunication:
      return "reset communication";
  }
  return "unknown";
}

std::optional<NmtState> nmt_state_from_byte(std::uint8_t byte) {
  switch (byte & 0x7F) {  // bit 7 is the node-guarding toggle bit, not part of the state
    case 0x00:
      return NmtState::kBootUp;
    case 0x04:
      return NmtState::kStopped;
    case 0x05:
      return NmtState::kOperational;
    case 0x7F:
      return NmtState::kPreOperational;
    default:
      return std::nullopt;
  }
}

can::CanFrame make_nmt_command(NmtCommand command, std::uint8_t node_id) {
  if (node_id > kMaxNodeId) {
    throw std::invalid_argument("NMT command: node id " + std::to_string(node_id) +
                                " outside 0..127");
  }
  can::CanFrame frame = make_frame(kNmtCobId, 2);
  frame.data[0] = static_cast<std::uint8_t>(command);
  frame.data[1] = node_id;
  return frame;
}

NmtSlave::NmtSlave(std::uint8_t node_id) : node_id_(node_id) {
  if (!is_valid_node_id(node_id)) {
    throw std::invalid_argument("NMT slave: node id " + std::to_string(node_id) +
                                " outside 1..127");
  }
}

bool NmtSlave::on_frame(const can::CanFrame& frame) {
  if (frame.id != kNmtCobId || frame.extended || frame.remote || frame.len != 2) return false;
  if (frame.data[1] != 0 && frame.data[1] != node_id_) return false;
  switch (static_cast<NmtCommand>(frame.data[0])) {
    case NmtCommand::kStart:
      if (initialising_) return false;
      state_ = NmtState::kOperational;
      return true;
    case NmtCommand::kStop:
      if (initialising_) return false;
      state_ = NmtState::kStopped;
      return true;
    case NmtCommand::kEnterPreOperational:
      if (initialising_) return false;
      state_ = NmtState::kPreOperational;
      return true;
    case NmtCommand::kResetNode:
    case NmtCommand::kResetCommunication:
      reset_request_ = static_cast<NmtCommand>(frame.data[0]);
      initialising_ = true;
      state_ = NmtState::kBootUp;
      return true;
  }
  return false;
}

can::CanFrame NmtSlave::boot() {
  initialising_ = false;
  state_ = NmtState::kPreOperational;
  return boot_up_frame();
}

can::CanFrame NmtSlave::boot_up_frame() const {
  can::CanFrame frame = make_frame(kHeartbeatBase + node_id_, 1);
  frame.data[0] = static_cast<std::uint8_t>(NmtState::kBootUp);
  return frame;
}

std::optional<NmtCommand> NmtSlave::take_reset_request() {
  const std::optional<NmtCommand> request = reset_request_;
  reset_request_.reset();
  return request;
}

}  // namespace moth::drivers::canopen
