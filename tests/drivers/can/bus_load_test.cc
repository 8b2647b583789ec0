// The load of one bus from its frames: the sum of the worst-case times over the cycle.
#include "drivers/can/bus_load.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace moth::drivers::can {
namespace {

BudgetFrame frame(std::size_t bytes, double per_cycle) {
  BudgetFrame f;
  f.name = "f";
  f.data_bytes = bytes;
  f.per_cycle = per_cycle;
  return f;
}

TEST(BusLoad, TwoAxesAndASyncAtOneMegabitOneKilohertz) {
  // SYNC with counter 65 us, 2 x (RPDO 115 + TPDO 115) us, 2 heartbeats of 65 us every 100 ms.
  BusBudget bus{"xy", {1'000'000, 0}, {frame(1, 1.0)}};
  for (int axis = 0; axis < 2; ++axis) {
    bus.frames.push_back(frame(6, 1.0));
    bus.frames.push_back(frame(6, 1.0));
    bus.frames.push_back(frame(1, 0.01));
  }
  const BusLoad load = compute_bus_load(bus, 1000.0);
  EXPECT_NEAR(load.frames_per_cycle, 5.02, 1e-12);
  EXPECT_NEAR(load.busy_s_per_cycle, (65 + 4 * 115 + 2 * 0.65) * 1e-6, 1e-12);
  EXPECT_NEAR(load.load_percent, 52.63, 1e-9);
  // At 500 Hz the same frames take half the cycle's share.
  EXPECT_NEAR(compute_bus_load(bus, 500.0).load_percent, 26.315, 1e-9);
}

TEST(BusLoad, FdFramesUseTheDataRate) {
  BusBudget bus{"arm", {1'000'000, 5'000'000}, {}};
  BudgetFrame f = frame(64, 1.0);
  f.fd = true;
  f.bit_rate_switch = true;
  bus.frames.push_back(f);
  EXPECT_NEAR(compute_bus_load(bus, 1000.0).load_percent, 100.0 * (33e-6 + 680 / 5e6) * 1000.0,
              1e-9);
}

TEST(BusLoad, RefusesBitRateSwitchOnAClassicalBus) {
  BusBudget bus{"xy", {1'000'000, 0}, {}};
  BudgetFrame f = frame(8, 1.0);
  f.fd = true;
  f.bit_rate_switch = true;
  bus.frames.push_back(f);
  EXPECT_THROW((void)compute_bus_load(bus, 1000.0), std::invalid_argument);
  EXPECT_THROW((void)compute_bus_load(BusBudget{}, 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace moth::drivers::can
