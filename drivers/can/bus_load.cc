#include "drivers/can/bus_load.h"

#include <stdexcept>

namespace moth::drivers::can {

BusLoad compute_bus_load(const BusBudget& bus, double rate_hz) {
  if (!(rate_hz > 0.0)) throw std::invalid_argument("bus load: the cycle rate must be positive");
  BusLoad load;
  load.name = bus.name;
  load.timing = bus.timing;
  for (const BudgetFrame& f : bus.frames) {
    if (f.fd && bus.timing.data_bps == 0 && f.bit_rate_switch) {
      throw std::invalid_argument("bus '" + bus.name + "': frame '" + f.name +
                                  "' switches bit rate but the bus has no data bit rate");
    }
    FrameLoad fl;
    fl.frame = f;
    fl.cost =
        worst_case_frame_cost(f.data_bytes, f.extended_id, f.fd, f.bit_rate_switch, bus.timing);
    fl.busy_s_per_cycle = fl.cost.time_s * f.per_cycle;
    load.frames_per_cycle += f.per_cycle;
    load.busy_s_per_cycle += fl.busy_s_per_cycle;
    load.frames.push_back(fl);
  }
  load.load_percent = 100.0 * load.busy_s_per_cycle * rate_hz;
  return load;
}

}  // namespace moth::drivers::can
