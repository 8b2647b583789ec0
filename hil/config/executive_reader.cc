#include "hil/config/executive_reader.h"

#include <cmath>
#include <cstdint>
#include <string>

namespace moth::hil::config {
namespace {

const char* clock_name(rt::ClockKind clock) {
  return clock == rt::ClockKind::kRealtime ? "realtime" : "stepped";
}

const char* policy_name(rt::OverrunPolicy policy) {
  return policy == rt::OverrunPolicy::kLate ? "late" : "skip";
}

void read_rt_setup(Map& map, rt::RtSetupConfig& rt) {
  constexpr std::int64_t kKiB = 1024;
  constexpr std::int64_t kMiB = 1024 * 1024;
  rt.lock_memory = map.boolean_or("lock_memory", rt.lock_memory);
  rt.priority = static_cast<int>(map.integer_or("priority", rt.priority, 0, 99));
  rt.cpu = static_cast<int>(map.integer_or("cpu", rt.cpu, -1, 1023));
  rt.hardware_cpu = static_cast<int>(map.integer_or("hardware_cpu", rt.hardware_cpu, -1, 1023));
  // The hardware thread steps beside the cycle thread at the same SCHED_FIFO priority: on one
  // CPU they take turns, so the concurrency the file asks for would be a serial cycle that
  // overruns where the sequential one would not.
  if (rt.cpu >= 0 && rt.hardware_cpu == rt.cpu) {
    map.where("hardware_cpu")
        .error("expected a CPU other than rt.cpu (" + std::to_string(rt.cpu) +
               "): the hardware thread runs beside the cycle thread, got " +
               std::to_string(rt.hardware_cpu));
    rt.hardware_cpu = -1;
  }
  rt.stack_prefault_bytes =
      map.integer_or("stack_prefault_kB", static_cast<long>(rt.stack_prefault_bytes / kKiB), 0,
                     65536) *
      kKiB;
  rt.heap_reserve_bytes =
      map.integer_or("heap_reserve_MB", static_cast<long>(rt.heap_reserve_bytes / kMiB), 0, 65536) *
      kMiB;
}

}  // namespace

void read_executive(Map& map, rt::ExecutiveConfig& config) {
  const double period_s = map.number_or("period_s", static_cast<double>(config.period_ns) * 1e-9,
                                        Range::closed(1e-5, 1.0));
  config.period_ns = static_cast<std::int64_t>(std::llround(period_s * 1e9));
  config.clock =
      map.choice_or("clock", clock_name(config.clock), {"stepped", "realtime"}) == "realtime"
          ? rt::ClockKind::kRealtime
          : rt::ClockKind::kStepped;
  config.overrun_policy = map.choice_or("overrun_policy", policy_name(config.overrun_policy),
                                        {"skip", "late"}) == "late"
                              ? rt::OverrunPolicy::kLate
                              : rt::OverrunPolicy::kSkip;
  config.log_every_n_cycles = static_cast<int>(
      map.integer_or("log_every_n_cycles", config.log_every_n_cycles, 1, 1'000'000));
  config.safe_stop_timeout_s =
      map.number_or("safe_stop_timeout_s", config.safe_stop_timeout_s, Range::positive());
  config.concurrent_hardware = map.boolean_or("concurrent_hardware", config.concurrent_hardware);
  if (auto rt = map.map_if("rt")) {
    read_rt_setup(*rt, config.rt);
    rt->done();
  }
}

}  // namespace moth::hil::config
