#include "drivers/axis/axis_configure.h"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "drivers/canopen/nmt.h"

namespace moth::drivers {

using canopen::cia402::BringupStatus;

namespace {

void dispatch(AxisBus& bus, const can::CanFrame& frame, std::int64_t now_ns) {
  for (CspAxis* axis : bus.axes) {
    if (axis->on_frame(frame, now_ns)) return;
  }
  if (bus.other) bus.other(frame);
}

void drain_bus(AxisBus& bus, canopen::FramePump& pump) {
  const std::int64_t now_ns = pump.now_ns();
  canopen::drain(*bus.transport, [&](const can::CanFrame& frame) { dispatch(bus, frame, now_ns); });
}

// Waits until `deadline_ns`, dispatching every frame that arrives, on every bus. The pump is
// asked at least once per bus even when the deadline has passed: an in-process rig services
// its devices there, and a cycle that ran late must still let them answer.
void wait_until(std::span<AxisBus> buses, canopen::FramePump& pump, std::int64_t deadline_ns) {
  for (std::size_t turn = 0;; ++turn) {
    for (AxisBus& bus : buses) drain_bus(bus, pump);
    if (turn >= buses.size() && pump.now_ns() >= deadline_ns) return;
    pump.wait_for_frames(*buses[turn % buses.size()].transport, deadline_ns);
  }
}

// Lock-step: waits until every axis has the TPDO answering this cycle's SYNC (in order on its
// bus, so the next TPDO after the SYNC is its answer), at most timeout_ns.
void await_tpdos(std::span<AxisBus> buses, canopen::FramePump& pump, std::int64_t timeout_ns) {
  const std::int64_t deadline_ns = pump.now_ns() + timeout_ns;
  for (;;) {
    AxisBus* bus_waited = nullptr;
    const CspAxis* waited = nullptr;
    for (AxisBus& bus : buses) {
      for (const CspAxis* axis : bus.axes) {
        if (waited == nullptr && !axis->tpdo_fresh()) {
          bus_waited = &bus;
          waited = axis;
        }
      }
    }
    if (waited == nullptr) return;
    if (pump.now_ns() >= deadline_ns) {
      throw std::runtime_error("CANopen configure: no TPDO from node " +
                               std::to_string(waited->node_id()) + " (axis " +
                               waited->model().name + ") answering the bring-up SYNC within " +
                               std::to_string(timeout_ns / 1'000'000) + " ms");
    }
    pump.wait_for_frames(*bus_waited->transport, deadline_ns);
    drain_bus(*bus_waited, pump);
  }
}

std::string node_list(const std::vector<const CspAxis*>& axes) {
  std::string text;
  for (const CspAxis* axis : axes) {
    if (!text.empty()) text += ", ";
    text += "node " + std::to_string(axis->node_id()) + " (axis " + axis->model().name + ")";
  }
  return text;
}

}  // namespace

void configure_axes(std::span<AxisBus> buses, canopen::FramePump& pump,
                    const AxisConfigureOptions& options) {
  for (const AxisBus& bus : buses) {
    if (bus.transport == nullptr || bus.sync == nullptr) {
      throw std::invalid_argument("configure_axes: a bus without transport or SYNC producer");
    }
  }
  // 1. Reset communication and wait for every boot-up. What is queued from before the reset
  // (an earlier boot-up) must not count as the answer.
  for (AxisBus& bus : buses) drain_bus(bus, pump);
  for (AxisBus& bus : buses) {
    for (CspAxis* axis : bus.axes) {
      axis->heartbeat().clear_boot_up();
      canopen::send_or_throw(
          *bus.transport,
          canopen::make_nmt_command(canopen::NmtCommand::kResetCommunication, axis->node_id()),
          "configure: NMT reset communication");
    }
  }
  const std::int64_t boot_deadline = pump.now_ns() + options.boot_timeout_ns;
  for (;;) {
    std::vector<const CspAxis*> waiting;
    for (AxisBus& bus : buses) {
      for (CspAxis* axis : bus.axes) {
        if (!axis->heartbeat().boot_up_seen()) waiting.push_back(axis);
      }
    }
    if (waiting.empty()) break;
    if (pump.now_ns() >= boot_deadline) {
      throw std::runtime_error("CANopen configure: no boot-up message within " +
                               std::to_string(options.boot_timeout_ns / 1'000'000) +
                               " ms of NMT reset communication from " + node_list(waiting));
    }
    wait_until(buses, pump, std::min(boot_deadline, pump.now_ns() + options.period_ns));
  }
  // 2. The SDO configuration, in pre-operational.
  for (AxisBus& bus : buses) {
    canopen::SdoLink link{*bus.transport, pump,
                          [&](const can::CanFrame& frame) { dispatch(bus, frame, pump.now_ns()); },
                          options.sdo_timeout_ns};
    for (CspAxis* axis : bus.axes) {
      canopen::sdo_download_all(link, axis->sdo_client(), axis->configuration_writes());
    }
  }
  // 3. Operational.
  for (AxisBus& bus : buses) {
    for (CspAxis* axis : bus.axes) {
      canopen::send_or_throw(
          *bus.transport, canopen::make_nmt_command(canopen::NmtCommand::kStart, axis->node_id()),
          "configure: NMT start");
    }
  }
  // 4. Cyclic CiA 402 bring-up.
  const std::int64_t start_ns = pump.now_ns();
  for (AxisBus& bus : buses) {
    for (CspAxis* axis : bus.axes) axis->start_bringup(start_ns, options.bringup);
  }
  std::int64_t deadline = start_ns;
  std::int64_t settled = 0;
  for (;;) {
    // The run's cycle order: SYNC, the answers to the last SYNC, the commands, then the rest
    // of the period (the devices answer this SYNC meanwhile).
    deadline += options.period_ns;
    for (AxisBus& bus : buses) {
      canopen::send_or_throw(*bus.transport, bus.sync->next_frame(), "configure: SYNC");
      drain_bus(bus, pump);
    }
    bool all_done = true;
    for (AxisBus& bus : buses) {
      for (CspAxis* axis : bus.axes) {
        can::CanFrame frame;
        const canopen::cia402::BringupStep step = axis->bringup_step(pump.now_ns(), frame);
        if (step.status == BringupStatus::kFailed) {
          throw std::runtime_error("CANopen configure: " +
                                   std::string(axis->bringup().fault_reason().text));
        }
        all_done = all_done && step.status == BringupStatus::kDone;
        canopen::send_or_throw(*bus.transport, frame, "configure: RPDO");
      }
    }
    wait_until(buses, pump, deadline);
    if (options.answer_timeout_ns > 0) await_tpdos(buses, pump, options.answer_timeout_ns);
    // A cycle that overran skips the missed slots instead of bursting SYNCs to catch up.
    deadline = std::max(deadline, pump.now_ns() - options.period_ns);
    settled = all_done ? settled + 1 : 0;
    if (settled >= options.settle_cycles) break;
  }
  // 5. Armed: the next cycle is the run's first.
  const std::int64_t now_ns = pump.now_ns();
  for (AxisBus& bus : buses) {
    for (CspAxis* axis : bus.axes) axis->arm(now_ns);
  }
}

}  // namespace moth::drivers
