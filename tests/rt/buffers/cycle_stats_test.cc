#include "rt/core/cycle_stats.h"

#include <gtest/gtest.h>

#include <atomic>
#include <cstdint>
#include <memory>
#include <regex>
#include <string>
#include <thread>

#include "rt/core/alloc_guard.h"
#include "tests/rt/buffers/stress_scale.h"

namespace moth::rt {
namespace {

TEST(CycleStats, RecordCycleFillsHistogramsAndCounters) {
  CycleStats stats;
  for (int k = 0; k < 1000; ++k) {
    const bool overrun = k % 100 == 99;
    stats.record_cycle(/*wakeup_latency_ns=*/5'000 + k, /*compute_ns=*/200'000, overrun,
                       overrun ? 2 : 0);
  }
  EXPECT_EQ(stats.cycles.load(), 1000u);
  EXPECT_EQ(stats.overruns.load(), 10u);
  EXPECT_EQ(stats.missed_slots.load(), 20u);
  EXPECT_EQ(stats.wakeup_latency.count(), 1000u);
  EXPECT_EQ(stats.wakeup_latency.min_ns(), 5'000);
  EXPECT_EQ(stats.wakeup_latency.max_ns(), 5'999);
  EXPECT_EQ(stats.compute_time.max_ns(), 200'000);

  stats.reset();
  EXPECT_EQ(stats.cycles.load(), 0u);
  EXPECT_EQ(stats.overruns.load(), 0u);
  EXPECT_EQ(stats.missed_slots.load(), 0u);
  EXPECT_EQ(stats.wakeup_latency.count(), 0u);
  EXPECT_EQ(stats.compute_time.count(), 0u);
}

TEST(CycleStats, SummaryMatchesTheHistogramQuantiles) {
  LogHistogram h;
  // 1000 samples 1..1000 µs: p50 is the 500th (500 µs), p99 the 990th, p99.9 the 999th.
  for (std::int64_t us = 1; us <= 1000; ++us) h.record(us * 1'000);
  const StatsSummary s = summarize(h);
  EXPECT_EQ(s.count, 1000u);
  EXPECT_EQ(s.p50_ns, h.quantile_ns(0.5));
  EXPECT_EQ(s.p99_ns, h.quantile_ns(0.99));
  EXPECT_EQ(s.p999_ns, h.quantile_ns(0.999));
  EXPECT_EQ(s.max_ns, 1'000'000.0);
  // One bin width (4.71 %, see histogram_test.cc) above the exact sample quantiles.
  EXPECT_GE(s.p50_ns, 500'000.0);
  EXPECT_LE(s.p50_ns, 500'000.0 * LogHistogram::kBinRatio + 1.1);
  EXPECT_GE(s.p99_ns, 990'000.0);
  EXPECT_LE(s.p99_ns, 990'000.0 * LogHistogram::kBinRatio + 1.1);
  EXPECT_GE(s.p999_ns, 999'000.0);
  EXPECT_LE(s.p999_ns, 1'000'000.0);  // clamped to max

  const StatsSummary empty = summarize(LogHistogram{});
  EXPECT_EQ(empty.count, 0u);
  EXPECT_EQ(empty.p99_ns, 0.0);
  EXPECT_EQ(empty.max_ns, 0.0);
}

TEST(CycleStats, RecordCycleAndSummarizeDoNotAllocate) {
  auto stats = std::make_unique<CycleStats>();
  double sink = 0.0;
  AllocationCounter counter;
  for (int k = 0; k < 5000; ++k) stats->record_cycle(3'000 + k, 150'000 - k, k % 7 == 0, 0);
  sink += summarize(stats->wakeup_latency).p99_ns;
  EXPECT_EQ(counter.count(), 0u);
  EXPECT_GT(sink, 0.0);
}

TEST(CycleStats, FormatsSummaryAndDistribution) {
  LogHistogram h;
  for (int i = 0; i < 90; ++i) h.record(12'100);
  for (int i = 0; i < 10; ++i) h.record(250'000);
  EXPECT_TRUE(std::regex_match(format_summary(summarize(h)),
                               std::regex(R"(n=100 p50=12\.\dus p99=250\.0us p99\.9=250\.0us )"
                                          R"(max=250\.0us)")))
      << format_summary(summarize(h));

  HistogramSnapshot snapshot;
  h.snapshot(snapshot);
  const std::string text = format_distribution(snapshot, 10);
  // Two bins with a gap between them: the fullest gets the full bar.
  EXPECT_TRUE(std::regex_search(text, std::regex(R"(\[ +12\.\d\dus, +12\.\d\dus\) +90 #{10}\n)")))
      << text;
  EXPECT_TRUE(std::regex_search(text, std::regex(R"(  \.\.\.\n)"))) << text;
  EXPECT_TRUE(std::regex_search(text, std::regex(R"(us\) +10 #\n)"))) << text;

  LogHistogram outliers;
  outliers.record(-20);
  outliers.record(200'000'000);
  outliers.snapshot(snapshot);
  const std::string open_ends = format_distribution(snapshot, 10);
  EXPECT_TRUE(std::regex_search(open_ends, std::regex(R"(\[ +-inf, +1\.00us\) +1 )"))) << open_ends;
  EXPECT_TRUE(std::regex_search(open_ends, std::regex(R"(\[ *100000\.00us, +inf\) +1 )")))
      << open_ends;
  HistogramSnapshot none;
  EXPECT_EQ(format_distribution(none), "(empty)\n");
}

// The RT side records while the non-RT side summarizes: race-free (checked under TSan) and the
// counters never run ahead of what was recorded.
TEST(CycleStatsStress, SummariesWhileRecordingAreConsistent) {
  const std::uint64_t cycles = test::stress_count(500'000);
  auto stats = std::make_unique<CycleStats>();
  std::atomic<bool> done{false};
  std::thread rt_side([&] {
    for (std::uint64_t k = 0; k < cycles; ++k) {
      stats->record_cycle(static_cast<std::int64_t>(1'000 + k % 50'000), 100'000, false, 0);
    }
    done.store(true, std::memory_order_release);
  });
  std::uint64_t inconsistent = 0;
  for (bool last = false; !last;) {
    last = done.load(std::memory_order_acquire);
    const StatsSummary s = summarize(stats->wakeup_latency);
    if (s.count > 0 && !(s.p50_ns <= s.p99_ns && s.p99_ns <= s.p999_ns && s.p999_ns <= s.max_ns)) {
      ++inconsistent;
    }
  }
  rt_side.join();
  EXPECT_EQ(inconsistent, 0u);
  EXPECT_EQ(stats->cycles.load(), cycles);
  EXPECT_EQ(summarize(stats->compute_time).count, cycles);
}

}  // namespace
}  // namespace moth::rt
