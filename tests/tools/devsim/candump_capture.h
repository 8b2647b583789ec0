#pragma once
// A `candump -L` capture of a two-process run (moth devsim + moth run --can, stepped clock),
// decoded into frames per id per cycle and checked against the rig file's layout.
//
// Per bus, in the order candump read the frames: a SYNC (0x080) opens a cycle, which runs to the
// next SYNC. What the layout makes every bus carry (drivers/rig's budget_frames, the list
// `moth busload` prints), by id class:
//   - before the first SYNC, configure traffic only: NMT (0x000), SDO requests and answers
//     (0x600+n, 0x580+n) and boot-up / heartbeat (0x700+n) of the bus's CiA 402 nodes, the F/T
//     sensor's command;
//   - every cycle: the SYNC, its counter 1, 2, ... 240, 1, ... without a gap, the same on every
//     bus; each drive's RPDO1 and TPDO1 exactly once (the bring-up is lock-step on the drives);
//   - the run's cycles (the last `run_cycles` of them, one per log row): every per-cycle frame
//     of the budget exactly once, with the budget's length and format (FD, bit-rate switch),
//     and the arm's state carrying the cycle's SYNC counter;
//   - the bring-up's cycles (those before): no arm command (the host sends none), and the
//     answers the host does not await there, the F/T samples and the arm's states, once per
//     bring-up SYNC over the bring-up, each after its SYNC (the arm's by its counter), none
//     left for the run's first cycle;
//   - heartbeats of the bus's nodes in any cycle, in state operational (0x05), counted;
//   - nothing else: any other frame (EMCY, NMT or SDO after the first SYNC, an unknown id, an
//     error frame, a frame candump reports dropped) is an error.
// Test code (tests/tools/devsim), configure-time style: strings and vectors.
#include <array>
#include <cstddef>
#include <cstdint>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "drivers/rig/rig_layout.h"

namespace moth::test::candump {

struct Frame {
  std::uint32_t id = 0;
  bool extended = false;
  bool remote = false;
  bool error = false;
  bool fd = false;
  bool bit_rate_switch = false;
  std::uint8_t len = 0;
  std::array<std::uint8_t, 64> data{};
};

// One line of `candump -L`: "(1702740000.123456) vcan0 080#0B", FD "... 18A##1<data>", remote
// "... 123#R", error frames with the 8-digit id 2xxxxxxx. Returns false with `error` set for
// anything else (a DROPCOUNT line of candump -d included).
bool parse_line(std::string_view line, std::string& interface, Frame& frame, std::string& error);

// A capture file per bus, in the rig's bus order; false with `error` naming file:line.
bool read_capture(const std::string& path, std::vector<Frame>& frames, std::string& error);

struct BusReport {
  std::string name;
  std::size_t cycles = 0;  // SYNCs seen
  std::size_t bringup_cycles = 0;
  std::map<std::string, std::size_t> configure_frames;  // before the first SYNC, by class
  std::map<std::uint32_t, std::size_t> heartbeats;      // after the first SYNC, by id
  std::size_t frames = 0;
};

struct Report {
  std::vector<BusReport> buses;
  std::vector<std::string> errors;  // the first ones, each naming bus, cycle and id
  std::size_t error_count = 0;
};

// run_cycles: the run's back-end cycles (log.csv's rows).
Report check(const drivers::rig::RigLayout& rig, const std::vector<std::vector<Frame>>& buses,
             std::size_t run_cycles);

}  // namespace moth::test::candump
