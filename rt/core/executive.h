#pragma once
// The executive: one RT thread stepping a fixed, ordered list of tasks at a fixed rate.
//
// Threads. run() is called on the non-RT side. It starts the cycle thread, which sets itself up
// (SCHED_FIFO, affinity, stack prefault), marks itself RT for the allocation guard and then only
// talks to the rest through lock-free buffers:
//   non-RT -> RT: requests (start, stop) through an SpscRing, and the inputs (InputRegistry:
//   named LatestValue slots that tasks register at configure time and outside sources write);
//   RT -> non-RT: each logged cycle's row to every row consumer (RowFanout: a ring per consumer
//   holding >= config.row_buffer_s of rows), and the state and statistics as atomics.
// Row consumers are registered after configure() and before run(), each with a name: a RowSink
// is called back on run()'s thread, a RowConsumer is drained by a thread of the caller's.
// In stepped mode the clock advances exactly one period per cycle and nothing sleeps; when a
// consumer's ring is full the cycle thread waits for that consumer instead of dropping (time is
// virtual, and nothing may be lost). In real-time mode a full ring drops the row for that
// consumer only and counts it (RunResult::rows_lost_per_consumer).
#include <atomic>
#include <cstdint>
#include <memory>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "rt/core/cycle_stats.h"
#include "rt/core/executive_config.h"
#include "rt/core/input_registry.h"
#include "rt/core/row_fanout.h"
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
  virtual void on_progress(const Progress& /*progress*/) {}
  // Polled about every millisecond; true asks for a safe stop (e.g. after SIGINT).
  virtual bool stop_requested() { return false; }
};

// A row consumer called back on the thread that called run() (Executive::add_row_sink).
class RowSink {
 public:
  virtual ~RowSink() = default;
  virtual void on_row(const RowView& row) = 0;
};

struct RowsLost {
  std::string consumer;
  std::uint64_t rows{};
};

struct RunResult {
  State state{State::kConfigured};
  std::string fault;              // empty unless state == kFault
  std::uint64_t cycles{};         // cycles run (skipped slots not included)
  double sim_time_s{};            // time of the last cycle
  double wall_time_s{};
  std::uint64_t rows_logged{};  // rows the cycle logged (each offered to every consumer)
  std::uint64_t rows_lost{};    // sum of rows_lost_per_consumer (must stay 0)
  // Rows each consumer lost because it fell behind (real-time only), in registration order.
  std::vector<RowsLost> rows_lost_per_consumer;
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

  // Non-RT, after configure() and before run(): a consumer of every logged row, read by a thread
  // of the caller's (which must drain it while the run goes on, see row_fanout.h). Throws
  // std::invalid_argument on a duplicate name, std::logic_error outside that window.
  RowConsumer& add_row_consumer(const std::string& name);
  // Same, drained on run()'s thread: sink.on_row() for every row. The sink must outlive run().
  void add_row_sink(const std::string& name, RowSink& sink);

  // The input slots the tasks registered; writers are taken after configure() (any thread).
  [[nodiscard]] InputRegistry& inputs() noexcept { return inputs_; }

  // Runs to the end: arm, start, duration, safe stop. Throws std::runtime_error when RT set-up
  // fails and config.rt.require is set (nothing has moved then).
  RunResult run(RunObserver& observer);

  [[nodiscard]] const SignalRegistry& signals() const noexcept { return signals_; }
  [[nodiscard]] const CycleStats& stats() const noexcept { return *stats_; }
  [[nodiscard]] State state() const noexcept { return state_.load(std::memory_order_acquire); }
  [[nodiscard]] const ExecutiveConfig& config() const noexcept { return config_; }

 private:
  enum class Request : std::uint8_t { kStart, kStop };

  void cycle_thread_main();
  // The hardware thread (concurrent_hardware): steps the concurrent tasks on each kick.
  void hardware_thread_main();
  void kick_hardware(const CycleTime& time) noexcept;
  bool wait_for_hardware() noexcept;  // false: not done within the timeout
  void apply(Event event) noexcept;
  void latch_fault(const CycleTime& time, const char* who, const char* reason) noexcept;
  std::size_t drain_sinks();  // run()'s thread: every sink's waiting rows

  ExecutiveConfig config_;
  std::vector<Task*> tasks_;
  std::vector<bool> hardware_stand_in_;  // per task, fixed at construction
  SignalRegistry signals_;
  std::unique_ptr<CycleStats> stats_;
  InputRegistry inputs_;
  RowFanout rows_;
  std::vector<std::pair<RowConsumer*, RowSink*>> sinks_;
  SpscRing<Request, 16> requests_;
  std::atomic<State> state_{State::kConfigured};
  std::atomic<bool> thread_ready_{false};
  std::atomic<bool> thread_done_{false};  // the cycle thread has pushed its last row
  std::atomic<std::uint64_t> cycles_run_{0};
  std::atomic<std::int64_t> sim_time_ns_{0};
  std::atomic<std::uint64_t> ignored_requests_{0};
  std::atomic<std::uint64_t> rt_allocations_{0};
  bool configured_ = false;
  bool ran_ = false;
  bool fault_latched_ = false;  // RT thread only
  FaultText fault_;             // written by the RT thread before it publishes a terminal state
  RtSetupReport thread_report_;  // written by the cycle thread before thread_ready_

  // Concurrent hardware: the tasks that step on the hardware thread (indices into tasks_), what
  // it hands back, and the hand-over. kick_ counts the steps asked for, done_ the steps done;
  // time_, status_ and step_ns_ are written before the release store that publishes them.
  std::vector<std::size_t> concurrent_;
  std::vector<bool> is_concurrent_;  // per task
  std::vector<Status> hardware_status_;
  std::vector<std::int64_t> hardware_step_ns_;
  CycleTime hardware_time_{};
  std::atomic<std::uint32_t> kick_{0};
  std::atomic<std::uint32_t> done_{0};
  std::atomic<bool> hardware_quit_{false};
  std::atomic<bool> hardware_ready_{false};
  bool hardware_hung_{false};      // cycle thread only: a concurrent step timed out
  RtSetupReport hardware_report_;  // written by the hardware thread before hardware_ready_
  std::string hardware_error_;     // the same: what its set-up threw (empty: none)
};

}  // namespace moth::rt
