#pragma once
// Configure-time bring-up of CiA 402 CSP axes on one or more buses, before the run:
//   1. NMT reset communication to each node, and wait for its boot-up message;
//   2. the SDO writes of CspAxis::configuration_writes() (CSP mode, interpolation period,
//      heartbeat time, RPDO1/TPDO1 mapping and communication parameters);
//   3. NMT start;
//   4. cyclic bring-up to Operation enabled, in the run's cycle order: per cycle, SYNC on
//      every bus, the TPDOs received, each axis's RPDO (bring-up controlword, target = actual
//      position), then the rest of the period (lock-step: and until every TPDO is in);
//   5. arm the axes (target history = actual, heartbeat consumers armed).
// Blocks through a FramePump (SocketCAN poll, or the in-process rig stepping its emulated
// devices); throws std::runtime_error naming the node and what it was stuck in. The SYNC
// producers are the run's, so the counter runs on without a gap into the first cycle.
#include <cstdint>
#include <span>
#include <vector>

#include "drivers/axis/csp_axis.h"
#include "drivers/can/transport.h"
#include "drivers/canopen/frame_pump.h"
#include "drivers/canopen/sdo_blocking.h"
#include "drivers/canopen/sync.h"

namespace moth::drivers {

struct AxisBus {
  can::Transport* transport = nullptr;
  canopen::SyncProducer* sync = nullptr;
  std::vector<CspAxis*> axes;
  // Frames that are no axis's (another device on the bus), seen during configuration.
  canopen::FrameSink other;
};

struct AxisConfigureOptions {
  std::int64_t period_ns = 1'000'000;            // bring-up cycle (the run's cycle)
  std::int64_t boot_timeout_ns = 2'000'000'000;  // NMT reset -> boot-up message
  std::int64_t sdo_timeout_ns = 100'000'000;     // per SDO transfer
  canopen::cia402::BringupOptions bringup;       // per 402 state
  std::int64_t settle_cycles = 3;  // cycles in Operation enabled before the axes are armed
  // > 0: lock-step (stepped mode on SocketCAN): each bring-up cycle also waits, at most this
  // long, until every axis's TPDO answering its SYNC is in; a timeout fails the bring-up. The
  // bring-up then takes as many cycles as the drives' answers make it, whatever the load of the
  // machine, as in-process; else a late answer costs a cycle, and an emulated rig behind the
  // bus (moth devsim) steps its physics, its seeded noise with it, once more than in-process.
  std::int64_t answer_timeout_ns = 0;
};

// Runs steps 1-5. After it returns, the caller's first cycle sends the next SYNC.
void configure_axes(std::span<AxisBus> buses, canopen::FramePump& pump,
                    const AxisConfigureOptions& options = {});

}  // namespace moth::drivers
