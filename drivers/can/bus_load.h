#pragma once
// The worst-case load of one CAN bus: every frame the bus carries per cycle, its worst-case
// time (bus_timing.h), and their sum as a share of the cycle. Configure-time only (strings and
// vectors); nothing here runs in the cycle.
#include <cstdint>
#include <string>
#include <vector>

#include "drivers/can/bus_timing.h"

namespace moth::drivers::can {

// One frame of a bus's cycle. per_cycle is how often it is sent per cycle on average: 1 for
// a PDO sent on every SYNC, 0.01 for a heartbeat every 100 ms at 1 kHz.
struct BudgetFrame {
  std::string name;  // e.g. "xy_table.x RPDO1 (controlword, target position)"
  std::uint32_t id = 0;
  std::size_t data_bytes = 0;
  bool extended_id = false;
  bool fd = false;
  bool bit_rate_switch = false;
  double per_cycle = 1.0;
};

struct BusBudget {
  std::string name;
  BitTiming timing;
  std::vector<BudgetFrame> frames;
};

struct FrameLoad {
  BudgetFrame frame;
  FrameCost cost;
  double busy_s_per_cycle = 0.0;  // cost.time_s * per_cycle
};

struct BusLoad {
  std::string name;
  BitTiming timing;
  std::vector<FrameLoad> frames;
  double frames_per_cycle = 0.0;  // sum of per_cycle
  double busy_s_per_cycle = 0.0;
  double load_percent = 0.0;  // busy time over the cycle period, in %
};

// rate_hz > 0. Throws std::invalid_argument for a frame the bus cannot carry (an FD frame on a
// classical bus, a length the format does not have).
[[nodiscard]] BusLoad compute_bus_load(const BusBudget& bus, double rate_hz);

}  // namespace moth::drivers::can
