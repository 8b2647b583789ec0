#pragma once
// The two clocks of the periodic loop and the overrun rule.
#include <time.h>

#include <cerrno>
#include <cstdint>

#include "rt/core/executive_config.h"

namespace moth::rt {

[[nodiscard]] inline std::int64_t monotonic_now_ns() noexcept {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
}

// Sleeps until an absolute CLOCK_MONOTONIC time (never a relative sleep, which would drift by
// the wake-up latency every cycle). Restarts after signals.
inline void sleep_until_ns(std::int64_t deadline_ns) noexcept {
  timespec ts{};
  ts.tv_sec = static_cast<time_t>(deadline_ns / 1'000'000'000);
  ts.tv_nsec = static_cast<long>(deadline_ns % 1'000'000'000);
  while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr) == EINTR) {
  }
}

// Stepped: time is the deadline itself, advanced one period per cycle; waiting is free.
// Realtime (MonotonicClock): time is CLOCK_MONOTONIC; waiting sleeps to the deadline.
class CycleClock {
 public:
  explicit CycleClock(ClockKind kind) noexcept : kind_(kind) {}
  [[nodiscard]] ClockKind kind() const noexcept { return kind_; }

  // Time origin of the loop: the next whole period after now (realtime), 0 (stepped).
  [[nodiscard]] std::int64_t origin_ns(std::int64_t period_ns) const noexcept {
    if (kind_ == ClockKind::kStepped) return 0;
    const std::int64_t now = monotonic_now_ns();
    return (now / period_ns + 2) * period_ns;
  }
  // Waits for the deadline and returns the wake-up time.
  std::int64_t wait_until(std::int64_t deadline_ns) noexcept {
    if (kind_ == ClockKind::kStepped) return deadline_ns;
    sleep_until_ns(deadline_ns);
    return monotonic_now_ns();
  }
  [[nodiscard]] std::int64_t now_ns(std::int64_t stepped_now_ns) const noexcept {
    return kind_ == ClockKind::kStepped ? stepped_now_ns : monotonic_now_ns();
  }

 private:
  ClockKind kind_;
};

struct NextSlot {
  std::int64_t deadline_ns;  // the next cycle's deadline
  std::uint64_t missed;      // slots skipped (policy skip only)
  bool overrun;              // this cycle's work ended past the next nominal deadline
};

// The rule for the deadline after a cycle whose work ended at end_ns. skip: jump to the first
// slot still in the future, counting the ones passed over (no catch-up burst). late: the very
// next slot, even if it has passed (every cycle runs; late ones back to back).
[[nodiscard]] constexpr NextSlot next_slot(std::int64_t deadline_ns, std::int64_t end_ns,
                                           std::int64_t period_ns, OverrunPolicy policy) noexcept {
  const std::int64_t nominal = deadline_ns + period_ns;
  const bool overrun = end_ns > nominal;
  if (!overrun || policy == OverrunPolicy::kLate) return {nominal, 0, overrun};
  const auto passed = static_cast<std::uint64_t>((end_ns - deadline_ns) / period_ns);
  return {deadline_ns + static_cast<std::int64_t>(passed + 1) * period_ns, passed, true};
}

}  // namespace moth::rt
