#pragma once
// A task is one block of a scenario, stepped once per cycle in a fixed order.
//
// Lifecycle (ros2_control's split between non-RT prepare and RT perform):
//   configure()  non-RT, before the loop starts: may allocate, read files, register signals,
//                throw std::exception with a clear message. All storage is sized here.
//   start()      RT thread, once, at the first cycle: must not allocate, lock, log or block.
//   step()       RT thread, every cycle while running.
//   stopping_step()  RT thread, every cycle while the executive is in its safe stop: bring
//                the hardware to rest (ramp velocities down, hold position) and return kDone
//                when it is; the executive stops when every task is done or the safe-stop
//                timeout runs out.
//   stop()       RT thread, once, after the safe stop.
//   report()     non-RT, after the loop has ended: metrics for summary.json.
#include <cstdint>
#include <stdexcept>

#include "rt/core/executive_config.h"
#include "rt/core/input_registry.h"
#include "rt/core/metrics.h"
#include "rt/core/signal_log.h"
#include "rt/core/status.h"

namespace moth::rt {

// Time as the tasks see it. In stepped mode time_s advances by exactly period_s per cycle; in
// real-time mode it is the cycle's deadline, so skipped slots (overrun policy "skip") show as a
// jump of cycle and time_s while period_s stays the nominal step of the task models.
struct CycleTime {
  std::uint64_t cycle{};  // 0 at the first running cycle
  double time_s{};        // cycle * period_s in stepped mode
  double period_s{};      // nominal period (the fixed step of every discrete model)
};

enum class StopProgress : std::uint8_t { kDone, kInProgress };

// What a task may use at configure time.
struct TaskSetup {
  SignalRegistry& signals;
  double period_s;
  // How time runs. Stepped: time is virtual, so a task that talks to devices (a CAN task) waits
  // for their answers within the cycle. Real time: it must never wait; a late answer is late.
  ClockKind clock = ClockKind::kStepped;
  // Inputs from outside the cycle (input_registry.h). Null only for a task driven by hand,
  // outside an executive (benchmarks); input_registry() throws then.
  InputRegistry* inputs = nullptr;
  // ExecutiveConfig::concurrent_hardware: the stand-ins that ask step beside the other tasks,
  // so what a task writes in cycle k reaches them in k+1 (a controller may compensate).
  bool concurrent_hardware = false;

  [[nodiscard]] InputRegistry& input_registry() const {
    if (inputs == nullptr) throw std::logic_error("no input registry (task outside an executive)");
    return *inputs;
  }
};

class Task {
 public:
  virtual ~Task() = default;

  [[nodiscard]] virtual const char* name() const noexcept = 0;

  virtual void configure(TaskSetup& setup) = 0;
  virtual Status start(const CycleTime& /*time*/) noexcept { return Status::kOk; }
  virtual Status step(const CycleTime& time) noexcept = 0;
  virtual StopProgress stopping_step(const CycleTime& /*time*/) noexcept {
    return StopProgress::kDone;
  }
  virtual void stop(const CycleTime& /*time*/) noexcept {}
  virtual void report(Metrics& /*metrics*/) const {}

  // True for a task that stands in for hardware (a simulated plant the rig would replace). The
  // executive leaves its step time out of control_time: what the cycle costs on the rig.
  [[nodiscard]] virtual bool stands_in_for_hardware() const noexcept { return false; }

  // A hardware stand-in that can step on the executive's hardware thread, concurrently with the
  // other tasks (ExecutiveConfig::concurrent_hardware). Such a task keeps what its step touches
  // apart from what the others read and write: before_step() takes in what they wrote, and
  // after_step() publishes what the step produced; both run on the cycle thread while no other
  // task runs (before the hardware thread is started on step(), after it is done). Run
  // sequentially, the three are called back to back at the task's place in the order, so the
  // task behaves the same either way but for the one cycle its inputs wait when concurrent.
  // stopping_step() and stop() always run on the cycle thread, without the two hooks.
  [[nodiscard]] virtual bool steps_concurrently() const noexcept { return false; }
  // Called once on the thread that will step the task (the cycle thread, or the hardware thread
  // for a concurrent one) before it is marked RT: per-thread set-up of a library (may allocate).
  virtual void prepare_thread() {}
  virtual void before_step(const CycleTime& /*time*/) noexcept {}
  virtual void after_step(const CycleTime& /*time*/) noexcept {}

  // Why the last start/step returned kFault. Fixed storage; valid until the next call.
  [[nodiscard]] const char* fault_reason() const noexcept { return fault_.text; }

 protected:
  FaultText fault_;
};

}  // namespace moth::rt
