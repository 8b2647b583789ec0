// Error-frame decoding with the kernel's own constants, so the layout cannot drift.
#include <linux/can/error.h>

#include "drivers/can/transport.h"

namespace moth::drivers::can {

void decode_error_frame(const CanFrame& frame, TransportCounters& counters) noexcept {
  if (!frame.error) return;
  ++counters.error_frames;
  if ((frame.id & CAN_ERR_RESTARTED) != 0) {
    ++counters.restarts;
    counters.bus_state = BusState::kErrorActive;
  }
  if ((frame.id & CAN_ERR_CRTL) != 0 && frame.len > 1) {
    const std::uint8_t detail = frame.data[1];
    if ((detail & (CAN_ERR_CRTL_RX_OVERFLOW | CAN_ERR_CRTL_TX_OVERFLOW)) != 0) {
      ++counters.controller_overflows;
    }
    // The state bits: passive outranks warning; "active" is the way back from either.
    if ((detail & (CAN_ERR_CRTL_RX_PASSIVE | CAN_ERR_CRTL_TX_PASSIVE)) != 0) {
      ++counters.error_passive_events;
      if (counters.bus_state != BusState::kBusOff) counters.bus_state = BusState::kErrorPassive;
    } else if ((detail & (CAN_ERR_CRTL_RX_WARNING | CAN_ERR_CRTL_TX_WARNING)) != 0) {
      ++counters.error_warning_events;
      if (counters.bus_state != BusState::kBusOff) counters.bus_state = BusState::kErrorWarning;
    } else if ((detail & CAN_ERR_CRTL_ACTIVE) != 0 && counters.bus_state != BusState::kBusOff) {
      counters.bus_state = BusState::kErrorActive;
    }
  }
  if ((frame.id & CAN_ERR_BUSOFF) != 0) {
    ++counters.bus_off_events;
    counters.bus_state = BusState::kBusOff;
  }
}

CanFrame make_bus_off_error_frame() noexcept {
  CanFrame frame;
  frame.error = true;
  frame.id = CAN_ERR_BUSOFF;
  frame.len = CAN_ERR_DLC;
  return frame;
}

}  // namespace moth::drivers::can
