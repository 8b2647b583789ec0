#pragma once
// NMT (CiA 301 §7.2.8): the master's node-control commands on COB-ID 0x000 and the slave's
// state machine (Initialisation -> Pre-operational -> Operational / Stopped), whose state the
// heartbeat carries. The boot-up message is a heartbeat with state 0 on 0x700 + node id.
#include <cstdint>
#include <optional>

#include "drivers/can/can_frame.h"

namespace moth::drivers::canopen {

enum class NmtCommand : std::uint8_t {
  kStart = 0x01,
  kStop = 0x02,
  kEnterPreOperational = 0x80,
  kResetNode = 0x81,
  kResetCommunication = 0x82,
};

// The states as the heartbeat encodes them.
enum class NmtState : std::uint8_t {
  kBootUp = 0x00,  // Initialisation finished (the boot-up message)
  kStopped = 0x04,
  kOperational = 0x05,
  kPreOperational = 0x7F,
};

const char* to_string(NmtState state);
const char* to_string(NmtCommand command);
std::optional<NmtState> nmt_state_from_byte(std::uint8_t byte);

// Master: the command frame for one node (1..127) or for all nodes (node_id 0).
can::CanFrame make_nmt_command(NmtCommand command, std::uint8_t node_id);

// Device side. After construction (power on) the node is in Initialisation; boot() finishes it:
// the node enters Pre-operational and the caller sends boot_up_frame(). A reset command puts
// the node back into Initialisation and asks for a new boot-up (reset_requested()).
class NmtSlave {
 public:
  explicit NmtSlave(std::uint8_t node_id);

  // Handles an NMT frame (COB-ID 0). Returns true when it was addressed to this node and valid.
  bool on_frame(const can::CanFrame& frame);

  // Initialisation -> Pre-operational; the boot-up frame to send.
  can::CanFrame boot();
  [[nodiscard]] can::CanFrame boot_up_frame() const;

  [[nodiscard]] NmtState state() const { return state_; }
  [[nodiscard]] bool initialising() const { return initialising_; }
  // A reset command arrived: the owner resets what it must (application objects for
  // kResetNode, communication objects for both) and calls boot().
  [[nodiscard]] std::optional<NmtCommand> take_reset_request();
  [[nodiscard]] std::uint8_t node_id() const { return node_id_; }

 private:
  std::uint8_t node_id_;
  NmtState state_ = NmtState::kBootUp;
  bool initialising_ = true;
  std::optional<NmtCommand> reset_request_;
};

}  // namespace moth::drivers::canopen
