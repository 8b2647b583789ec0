#pragma once
// Per-executive cycle statistics: written by the RT thread every cycle, read by the non-RT side
// (monitor, DDS publisher, end-of-run report) at any time without stopping the loop.
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>

#include "rt/core/histogram.h"

namespace moth::rt {

struct CycleStats {
  LogHistogram wakeup_latency;                 // actual wake-up minus deadline [ns]
  LogHistogram compute_time;                   // wake-up to end of the cycle's work [ns]
  // Running cycles only: each task's step() [ns], in task order (sized by the executive before
  // the loop), and the sum over the tasks that do not stand in for hardware (Task::
  // stands_in_for_hardware), the cycle's cost once a rig replaces the simulated plant.
  std::unique_ptr<LogHistogram[]> task_time;
  std::size_t task_count{0};
  LogHistogram control_time;
  std::atomic<std::uint64_t> cycles{0};        // cycles run
  std::atomic<std::uint64_t> overruns{0};      // cycles whose work ran past the next deadline
  std::atomic<std::uint64_t> missed_slots{0};  // periods skipped by the 'skip' overrun policy

  // RT thread, once per cycle: records both durations and bumps the counters. Single writer, so
  // the counters are updated by load + store rather than a locked read-modify-write.
  void record_cycle(std::int64_t wakeup_latency_ns, std::int64_t compute_ns, bool overrun,
                    std::uint64_t skipped_slots) noexcept;

  // Writer quiescent only (before start() or between runs).
  void reset() noexcept;
};

// Quantiles of one histogram, in ns; all 0 when it is empty.
struct StatsSummary {
  double p50_ns = 0.0;
  double p99_ns = 0.0;
  double p999_ns = 0.0;
  double max_ns = 0.0;
  std::uint64_t count = 0;
};

// From one snapshot, so the quantiles are mutually consistent while the writer goes on.
// No allocation: callable from any thread, the RT one included.
StatsSummary summarize(const LogHistogram& histogram) noexcept;
StatsSummary summarize(const HistogramSnapshot& snapshot) noexcept;

// Non-RT helpers for reports and the monitor (they allocate).
// "n=60000 p50=12.3us p99=35.1us p99.9=80.2us max=120.3us"
std::string format_summary(const StatsSummary& summary);
// One line per non-empty bin, "[   12.02us,   12.59us)      1234 ####", the bar scaled so the
// fullest bin gets bar_width characters; a run of empty bins between them prints as one "...".
std::string format_distribution(const HistogramSnapshot& snapshot, std::size_t bar_width = 40);

}  // namespace moth::rt
