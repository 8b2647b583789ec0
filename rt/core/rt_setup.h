#pragma once
// Real-time set-up, step by step, each step reporting success or failure with the reason.
//
// Process-wide steps (memory locking, heap reservation) run on the non-RT thread before the
// cycle thread starts; per-thread steps (SCHED_FIFO, affinity, stack prefault) run on the cycle
// thread itself. A failed step is a warning unless RtSetupConfig::require is set.
#include <string>
#include <vector>

#include "rt/core/executive_config.h"

namespace moth::rt {

struct RtStepResult {
  std::string step;    // "mlockall", "heap-reserve", "sched-fifo", "cpu-affinity", "stack-prefault"
  bool ok = false;
  bool skipped = false;  // not attempted (disabled in config, or not meaningful in this build)
  std::string detail;  // what was done, or why it failed ("EPERM: ...")
};

struct RtSetupReport {
  std::vector<RtStepResult> steps;
  [[nodiscard]] bool all_ok() const;  // every attempted step succeeded
  void append(const RtSetupReport& other);
};

// mlockall(MCL_CURRENT | MCL_FUTURE), then the heap reservation: glibc told never to trim or
// mmap, a block of heap_reserve_bytes allocated, touched and freed, so later allocations of the
// configure phase come from locked, already-faulted memory.
RtSetupReport prepare_process(const RtSetupConfig& config);

// SCHED_FIFO at config.priority, affinity to config.cpu, stack prefault. Call on the RT thread.
// Allocates only for the report (before the thread is marked RT).
RtSetupReport prepare_this_thread(const RtSetupConfig& config);

}  // namespace moth::rt
