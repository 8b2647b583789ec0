#include "rt/core/rt_setup.h"

#include <malloc.h>
#include <pthread.h>
#include <sched.h>
#include <sys/mman.h>
#include <sys/resource.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>

namespace moth::rt {
namespace {

#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
constexpr bool kSanitizerBuild = true;
#else
constexpr bool kSanitizerBuild = false;
#endif

std::string errno_text(int error) {
  return std::string(strerrorname_np(error) ? strerrorname_np(error) : "E?") + ": " +
         std::strerror(error);
}

RtStepResult skipped(const char* step, const char* why) { return {step, false, true, why}; }

// Touches `bytes` of this thread's stack so the pages are resident before the first cycle.
__attribute__((noinline)) void touch_stack(std::size_t bytes) {
  auto* block = static_cast<volatile unsigned char*>(__builtin_alloca(bytes));
  for (std::size_t i = 0; i < bytes; i += 4096) block[i] = 0;
}

}  // namespace

bool RtSetupReport::all_ok() const {
  for (const auto& s : steps) {
    if (!s.skipped && !s.ok) return false;
  }
  return true;
}

void RtSetupReport::append(const RtSetupReport& other) {
  steps.insert(steps.end(), other.steps.begin(), other.steps.end());
}

RtSetupReport prepare_process(const RtSetupConfig& config) {
  RtSetupReport report;
  if (!config.lock_memory) {
    report.steps.push_back(skipped("mlockall", "disabled (rt.lock_memory: false)"));
  } else if (kSanitizerBuild) {
    // A sanitizer maps terabytes of shadow memory; locking it would exhaust RAM.
    report.steps.push_back(skipped("mlockall", "not in a sanitizer build"));
  } else if (mlockall(MCL_CURRENT | MCL_FUTURE) != 0) {
    const int error = errno;
    rlimit limit{};
    getrlimit(RLIMIT_MEMLOCK, &limit);
    report.steps.push_back({"mlockall", false, false,
                            errno_text(error) + " (RLIMIT_MEMLOCK " +
                                (limit.rlim_cur == RLIM_INFINITY ? std::string("unlimited")
                                                                 : std::to_string(limit.rlim_cur)) +
                                " bytes; needs CAP_IPC_LOCK or a larger limit)"});
  } else {
    report.steps.push_back({"mlockall", true, false, "MCL_CURRENT|MCL_FUTURE"});
  }

  if (config.heap_reserve_bytes <= 0) {
    report.steps.push_back(skipped("heap-reserve", "disabled (rt.heap_reserve_MB: 0)"));
  } else if (kSanitizerBuild) {
    report.steps.push_back(skipped("heap-reserve", "not in a sanitizer build"));
  } else {
    // Keep freed memory in the heap and never hand allocations to mmap, so the reserved and
    // locked pages are reused instead of returned and faulted again.
    const bool tuned = mallopt(M_TRIM_THRESHOLD, -1) == 1 && mallopt(M_MMAP_MAX, 0) == 1;
    const auto bytes = static_cast<std::size_t>(config.heap_reserve_bytes);
    auto* block = static_cast<unsigned char*>(std::malloc(bytes));
    if (block == nullptr || !tuned) {
      report.steps.push_back({"heap-reserve", false, false,
                              block == nullptr ? "malloc of the reserve failed" : "mallopt refused"});
    } else {
      for (std::size_t i = 0; i < bytes; i += 4096) block[i] = 1;
      std::free(block);
      report.steps.push_back(
          {"heap-reserve", true, false, std::to_string(bytes / (1024 * 1024)) + " MiB, no trim, no mmap"});
    }
  }
  return report;
}

RtSetupReport prepare_this_thread(const RtSetupConfig& config) {
  RtSetupReport report;
  if (config.priority <= 0) {
    report.steps.push_back(skipped("sched-fifo", "disabled (rt.priority: 0)"));
  } else {
    sched_param param{};
    param.sched_priority = config.priority;
    const int error = pthread_setschedparam(pthread_self(), SCHED_FIFO, &param);
    if (error != 0) {
      report.steps.push_back({"sched-fifo", false, false,
                              "priority " + std::to_string(config.priority) + ": " + errno_text(error) +
                                  " (needs CAP_SYS_NICE or an RLIMIT_RTPRIO)"});
    } else {
      report.steps.push_back({"sched-fifo", true, false, "priority " + std::to_string(config.priority)});
    }
  }

  if (config.cpu < 0) {
    report.steps.push_back(skipped("cpu-affinity", "disabled (rt.cpu: -1)"));
  } else {
    cpu_set_t set;
    CPU_ZERO(&set);
    CPU_SET(config.cpu, &set);
    const int error = pthread_setaffinity_np(pthread_self(), sizeof(set), &set);
    if (error != 0) {
      report.steps.push_back({"cpu-affinity", false, false,
                              "cpu " + std::to_string(config.cpu) + ": " + errno_text(error)});
    } else {
      report.steps.push_back({"cpu-affinity", true, false, "cpu " + std::to_string(config.cpu)});
    }
  }

  if (config.stack_prefault_bytes <= 0) {
    report.steps.push_back(skipped("stack-prefault", "disabled (rt.stack_prefault_kB: 0)"));
  } else {
    touch_stack(static_cast<std::size_t>(config.stack_prefault_bytes));
    report.steps.push_back(
        {"stack-prefault", true, false, std::to_string(config.stack_prefault_bytes / 1024) + " KiB"});
  }
  return report;
}

}  // namespace moth::rt
