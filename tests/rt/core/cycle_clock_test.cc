#include "rt/core/cycle_clock.h"

#include <gtest/gtest.h>

namespace moth::rt {
namespace {

constexpr std::int64_t kP = 1'000'000;  // 1 ms

TEST(OverrunPolicy, OnTimeCycleAdvancesOnePeriod) {
  for (auto policy : {OverrunPolicy::kSkip, OverrunPolicy::kLate}) {
    const NextSlot n = next_slot(10 * kP, 10 * kP + kP / 2, kP, policy);
    EXPECT_EQ(n.deadline_ns, 11 * kP);
    EXPECT_EQ(n.missed, 0u);
    EXPECT_FALSE(n.overrun);
  }
}

TEST(OverrunPolicy, SkipJumpsPastMissedSlotsAndCountsThem) {
  // Work ended 2.5 periods after the deadline: slots 11 and 12 are gone, next is 13.
  const NextSlot n = next_slot(10 * kP, 12 * kP + kP / 2, kP, OverrunPolicy::kSkip);
  EXPECT_EQ(n.deadline_ns, 13 * kP);
  EXPECT_EQ(n.missed, 2u);
  EXPECT_TRUE(n.overrun);
  // The next deadline is always in the future: no catch-up burst.
  EXPECT_GT(n.deadline_ns, 12 * kP + kP / 2);
}

TEST(OverrunPolicy, LateRunsEveryCycle) {
  const NextSlot n = next_slot(10 * kP, 12 * kP + kP / 2, kP, OverrunPolicy::kLate);
  EXPECT_EQ(n.deadline_ns, 11 * kP);  // already past: runs at once
  EXPECT_EQ(n.missed, 0u);
  EXPECT_TRUE(n.overrun);
}

TEST(OverrunPolicy, EndingExactlyOnTheNextDeadlineIsNotAnOverrun) {
  const NextSlot n = next_slot(0, kP, kP, OverrunPolicy::kSkip);
  EXPECT_FALSE(n.overrun);
  EXPECT_EQ(n.deadline_ns, kP);
}

TEST(SteppedClock, NeverSleepsAndReturnsTheDeadline) {
  CycleClock clock(ClockKind::kStepped);
  EXPECT_EQ(clock.origin_ns(kP), 0);
  EXPECT_EQ(clock.wait_until(123 * kP), 123 * kP);
}

TEST(MonotonicClock, WakesNoEarlierThanTheDeadline) {
  CycleClock clock(ClockKind::kRealtime);
  const std::int64_t origin = clock.origin_ns(kP);
  EXPECT_EQ(origin % kP, 0);
  for (int i = 0; i < 5; ++i) {
    const std::int64_t deadline = origin + i * kP;
    EXPECT_GE(clock.wait_until(deadline), deadline);  // absolute sleep: never early
  }
}

}  // namespace
}  // namespace moth::rt
