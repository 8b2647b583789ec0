#pragma once
// The executive: one RT thread stepping a fixed, ordered list of tasks at a fixed rate.
//
// Threads. run() is called on the non-RT side. It starts the cycle thread, which sets itself up
// (SCHED_FIFO, affinity, stack prefault), marks itself RT for the allocation guard and then only
// talks to the rest through lock-free buffers:
//   non-RT -> RT: requests (start, stop) through an SpscRing;
//   RT -> non-RT: one SignalRow per logged cycle through an SpscRing sized for > 1 s, and the
//   state and statistics as atomics.
// In stepped mode the clock advances exactly one period per cycle and nothing sleeps; when the
// log ring is full the cycle thread waits for the consumer instead of dropping (time is virtual,
// and nothing may be lost). In real-time mode a full ring drops the row and counts it.
#include <atomic>
#include <cstdint>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "rt/core/cycle_stats.h"
#include "rt/core/executive_config.h"
#include "rt/core/rt_setup.h"
#include "rt/core/signal_log.h"
#include "rt/core/spsc_ring.h"
#include "rt/core/state_machine.h"
#include "rt/core/status.h"
#include "rt/core/task.h"

namespace moth::rt {

struct Progress {
  double sim_time_s{};
  double wall_time_s{};
  double duration_s{};
  std::uint64_t cycles{};
  State state{State::kConfigured};
};

// Non-RT callbacks, all called on the thread that called run().
class RunObserver {
 public:
  virtual ~RunObserver() = default;
  virtual void on_row(const SignalRow& /*row*/) {}
  virtual void on_progress(const Progress& /*progress*/) {}
  // Polled about every millisecond; true asks for a safe stop (e.g. after SIGINT).
  virtual bool stop_requested() { return false; }
};

struct RunResult {
  State state{State::kConfigured};
  std::string fault;              // empty unless state == kFault
  std::uint64_t cycles{};         // cycles run (skipped slots not included)
  double sim_time_s{};            // time of the last cycle
  double wall_time_s{};
  std::uint64_t rows_logged{};
  std::uint64_t rows_lost{};      // dropped because the consumer fell behind (real-time only)
  std::uint64_t rt_allocations{};  // heap allocations on the cycle thread after start (must be 0)
  std::uint64_t ignored_requests{};
  bool allocation_guard_active{};
  RtSetupReport rt_setup;
};

class Executive {
 public:
  // The tasks are not owned; they must outlive the executive.
  Executive(const ExecutiveConfig& config, std::vector<Task*> tasks);
  ~Executive();
  Executive(const Executive&) = delete;
  Executive& operator=(const Executive&) = delete;

  // Non-RT: configures every task in order (they register signals, size their data). A task's
  // exception propagates with the task's name prefixed.
  void configure();

  // Runs to the end: arm, start, duration, safe stop. Throws std::runtime_error when RT set-up
  // fails and config.rt.require is set (nothing has moved then).
  RunResult run(RunObserver& observer);

  [[nodiscard]] const SignalRegistry& signals() const noexcept { return signals_; }
  [[nodiscard]] const CycleStats& stats() const noexcept { return *stats_; }
  [[nodiscard]] State state() const noexcept { return state_.load(std::memory_order_acquire); }
  [[nodiscard]] const ExecutiveConfig& config() const noexcept { return config_; }

  static constexpr std::size_t kRowRingSize = 1024;  // > 1 s of rows at 1 kHz

 private:
  enum class Request : std::uint8_t { kStart, kStop };

  void cycle_thread_main();
  void apply(Event event) noexcept;
  void latch_fault(const CycleTime& time, const char* who, const char* reason) noexcept;
  [[nodiscard]] bool publish_row(std::uint64_t cycle, double time_s) noexcept;

  ExecutiveConfig config_;
  std::vector<Task*> tasks_;
  SignalRegistry signals_;
  std::unique_ptr<CycleStats> stats_;
  std::unique_ptr<SpscRing<SignalRow, kRowRingSize>> rows_;
  SpscRing<Request, 16> requests_;
  std::atomic<State> state_{State::kConfigured};
  std::atomic<bool> thread_ready_{false};
  std::atomic<std::uint64_t> cycles_run_{0};
  std::atomic<std::int64_t> sim_time_ns_{0};
  std::atomic<std::uint64_t> ignored_requests_{0};
  std::atomic<std::uint64_t> rt_allocations_{0};
  bool configured_ = false;
  bool fault_latched_ = false;  // RT thread only
  FaultText fault_;             // written by the RT thread before it publishes a terminal state
  RtSetupReport thread_report_;  // written by the cycle thread before thread_ready_
};

}  // namespace moth::rt
