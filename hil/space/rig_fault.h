#pragma once
// The first fault of a frame-based rig back-end, recorded on the cycle thread into fixed
// storage (no allocation, no log) and reported after the run as summary.json's "fault":
//   {"kind": "can_heartbeat_lost", "part": "tables", "device": "hexa_table.arm3", "node": 3,
//    "bus": "hexa-b", "detected_cycle": 2182, "detectable_cycle": 2181, "injected_cycle": 1998}
// Kinds (stable names, a contract for scripts):
//   can_heartbeat_lost  a node's heartbeat not seen within the consumer time (250 ms): it
//                       becomes detectable at last heartbeat + consumer time;
//   can_nmt_state       a node sent boot-up or left NMT Operational during the run;
//   can_emcy            an EMCY with a non-zero code ("emcy_code", "emcy_register");
//   can_missing_tpdo    an answer to a SYNC absent while the bus still answers (a drive's TPDO
//                       for 3 cycles; stepped over SocketCAN: not in within answer_timeout_s);
//   can_no_answer       nothing answers on a bus for 3 cycles (stepped over SocketCAN: nothing
//                       at all within answer_timeout_s): moth devsim killed, cable, power;
//   can_bus_off         the host's controller reports bus-off (an error frame, CAN_ERR_BUSOFF);
//   drive_fault         a drive's statusword shows CiA 402 Fault (or Fault reaction active);
//   drive_disabled      a drive left Operation enabled without a fault;
//   following_error, command_refused, ft_pair_mismatch (the F/T sample's two frames unpaired,
//   3 cycles), ft_stale, ft_overload, arm_fault, emulated_servo (the emulator's own limits).
// detected_cycle is the executive's cycle of the write() that found it; detectable_cycle the
// first cycle at which the evidence was on the host (-1 when it is detected_cycle itself);
// injected_cycle, in-process, the cycle whose emulator service fired an injected fault.
#include <cstdint>

namespace moth::hil {

struct RigFaultRecord {
  const char* kind = nullptr;  // null: none (static strings only)
  const char* part = "";       // "tables", "F/T sensor", "slave arm", "CAN"
  const char* device = "";     // the layout's device name, or ""
  int node = 0;                // CANopen node id, 0 when none
  int bus = -1;                // index into the layout's buses, -1 when none
  std::int64_t detected_cycle = -1;
  std::int64_t detectable_cycle = -1;
  bool has_emcy = false;
  std::uint16_t emcy_code = 0;
  std::uint8_t emcy_register = 0;
};

}  // namespace moth::hil
