#pragma once
// How the executive runs: period, clock, overrun policy, RT set-up, logging, safe stop.
#include <cstdint>

namespace moth::rt {

enum class ClockKind : std::uint8_t {
  kStepped,   // advances exactly one period per cycle, never sleeps (tests, CI, fast simulation)
  kRealtime,  // MonotonicClock: clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME) on deadlines
};

enum class OverrunPolicy : std::uint8_t {
  kSkip,  // a late cycle advances past the missed slots and counts them; no catch-up burst
  kLate,  // every cycle runs, late ones back to back until the loop has caught up
};

struct RtSetupConfig {
  bool lock_memory = true;        // mlockall(MCL_CURRENT | MCL_FUTURE)
  int priority = 80;  // SCHED_FIFO priority of the cycle (and hardware) thread; 0: SCHED_OTHER
  int cpu = -1;                   // CPU to pin the cycle thread to; -1: no affinity
  int hardware_cpu = -1;  // CPU to pin the hardware thread to (concurrent_hardware); -1: none
  std::int64_t stack_prefault_bytes = 512 * 1024;   // touched before start
  std::int64_t heap_reserve_bytes = 64 * 1024 * 1024;  // allocated, touched and kept (no trim)
  bool require = false;           // --require-rt: a failed step is an error, not a warning
};

struct ExecutiveConfig {
  std::int64_t period_ns = 1'000'000;  // 1 kHz
  ClockKind clock = ClockKind::kStepped;
  OverrunPolicy overrun_policy = OverrunPolicy::kSkip;
  double duration_s = 10.0;            // run length; the safe stop follows
  double safe_stop_timeout_s = 2.0;    // longest safe stop before a forced stop (and a fault)
  int log_every_n_cycles = 1;          // log.csv decimation (1: every cycle)
  double row_buffer_s = 1.0;           // each row consumer's ring holds this much of logged rows
  // Hardware stand-ins that can (Task::steps_concurrently) step on a thread of their own, beside
  // the other tasks, as the hardware they stand in for runs beside the controller: what the
  // others write in a cycle reaches them in the next one (README.md, "Concurrent hardware").
  bool concurrent_hardware = false;
  RtSetupConfig rt;
};

}  // namespace moth::rt
