#pragma once
// Configure-time waiting for frames. The SDO helper and the CiA 402 bring-up send a request
// and must wait for the answer; what "wait" means depends on what is behind the transport:
//  - SocketCAN (vcan, the real rig): block in poll() on the socket up to the deadline, on the
//    monotonic clock (SocketCanFramePump);
//  - in-process (emulated devices on the same InProcessBus): nothing answers unless the
//    emulated devices are stepped, so the pump services them and advances its own simulated
//    time. The in-process rig implements FramePump for its devices.
// Only configure-time code calls a pump; the cycle path never waits.
#include <cstdint>

#include "drivers/can/transport.h"

namespace moth::drivers::canopen {

class FramePump {
 public:
  virtual ~FramePump() = default;
  // The pump's time (ns): the monotonic clock, or the in-process rig's simulated time.
  virtual std::int64_t now_ns() = 0;
  // Returns when frames may be waiting on `transport` or when now_ns() reaches deadline_ns,
  // whichever comes first (returning early is allowed; callers loop). Never past the deadline.
  // Called with a deadline already past, it returns at once, after servicing (in-process: the
  // devices still answer what is queued).
  virtual void wait_for_frames(can::Transport& transport, std::int64_t deadline_ns) = 0;
};

// poll() on a SocketCanTransport's descriptor; CLOCK_MONOTONIC. wait_for_frames() throws
// std::invalid_argument for a transport that is not a SocketCanTransport.
class SocketCanFramePump final : public FramePump {
 public:
  std::int64_t now_ns() override;
  void wait_for_frames(can::Transport& transport, std::int64_t deadline_ns) override;
};

}  // namespace moth::drivers::canopen
