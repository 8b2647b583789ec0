#include "rt/core/histogram.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <random>
#include <thread>
#include <vector>

#include "rt/core/alloc_guard.h"
#include "tests/rt/buffers/stress_scale.h"

namespace moth::rt {
namespace {

using H = LogHistogram;

static_assert(H::kBinsPerDecade >= 40);
static_assert(H::kBins == H::kRegularBins + 2);
// 10^(1/50) = 1.0471285480508996: each bin is 4.71 % of its lower edge wide.
static_assert(H::kBinRatio > 1.04712854805 && H::kBinRatio < 1.04712854806);

// A quantile from the bins may exceed the exact sample quantile x by at most one bin: x lies in
// [e_k, e_k+1) and the result is at most e_k+1. With edges rounded to whole ns
// (|e - exact| <= 0.5), e_k+1 <= r·(e_k + 0.5) + 0.5 <= r·x + 0.5·(r + 1), r = kBinRatio.
double one_bin_above(double x_ns) { return H::kBinRatio * x_ns + 0.5 * (H::kBinRatio + 1.0); }

TEST(LogHistogramBins, EdgesAreLogSpacedFromOneMicrosecondToOneHundredMilliseconds) {
  EXPECT_EQ(H::kEdgesNs.front(), 1'000);
  EXPECT_EQ(H::kEdgesNs.back(), 100'000'000);
  // Decade boundaries are exact powers of ten.
  std::int64_t decade_ns = 1'000;
  for (int d = 0; d <= H::kDecades; ++d, decade_ns *= 10) {
    EXPECT_EQ(H::kEdgesNs[static_cast<std::size_t>(d * H::kBinsPerDecade)], decade_ns) << d;
  }
  // Consecutive edges in ratio r, up to the 0.5 ns rounding of each edge.
  for (std::size_t k = 0; k + 1 < H::kEdgesNs.size(); ++k) {
    const double lower = static_cast<double>(H::kEdgesNs[k]);
    const double upper = static_cast<double>(H::kEdgesNs[k + 1]);
    EXPECT_NEAR(upper, H::kBinRatio * lower, 0.5 * (H::kBinRatio + 1.0)) << k;
    EXPECT_GT(upper, lower);
  }
}

TEST(LogHistogramBins, LowerEdgesAreInclusive) {
  EXPECT_EQ(H::bin_index(std::numeric_limits<std::int64_t>::min()), H::kUnderflowBin);
  EXPECT_EQ(H::bin_index(-1), H::kUnderflowBin);
  EXPECT_EQ(H::bin_index(999), H::kUnderflowBin);
  EXPECT_EQ(H::bin_index(100'000'000), H::kOverflowBin);
  EXPECT_EQ(H::bin_index(std::numeric_limits<std::int64_t>::max()), H::kOverflowBin);
  for (std::size_t k = 0; k < H::kRegularBins; ++k) {
    const std::size_t bin = k + 1;
    EXPECT_EQ(H::bin_index(H::kEdgesNs[k]), bin);
    EXPECT_EQ(H::bin_index(H::kEdgesNs[k + 1] - 1), bin);
    EXPECT_EQ(H::bin_lower_edge_ns(bin), H::kEdgesNs[k]);
    EXPECT_EQ(H::bin_upper_edge_ns(bin), H::kEdgesNs[k + 1]);
  }
}

TEST(LogHistogram, EmptyReportsZeros) {
  LogHistogram h;
  EXPECT_EQ(h.count(), 0u);
  EXPECT_EQ(h.min_ns(), 0);
  EXPECT_EQ(h.max_ns(), 0);
  EXPECT_EQ(h.mean_ns(), 0.0);
  EXPECT_EQ(h.quantile_ns(0.5), 0.0);
}

TEST(LogHistogram, CountsUnderflowOverflowAndKeepsExactExtremes) {
  LogHistogram h;
  for (std::int64_t d : std::initializer_list<std::int64_t>{-5, 0, 999, 1'000, 99'999'999,
                                                            100'000'000, 5'000'000'000}) {
    h.record(d);
  }
  EXPECT_EQ(h.count(), 7u);
  EXPECT_EQ(h.bin_count(H::kUnderflowBin), 3u);  // -5, 0, 999
  EXPECT_EQ(h.bin_count(1), 1u);                 // 1000
  EXPECT_EQ(h.bin_count(H::kRegularBins), 1u);   // just below 100 ms
  EXPECT_EQ(h.bin_count(H::kOverflowBin), 2u);   // 100 ms and 5 s
  EXPECT_EQ(h.min_ns(), -5);
  EXPECT_EQ(h.max_ns(), 5'000'000'000);
  EXPECT_EQ(h.sum_ns(), -5 + 999 + 1'000 + 99'999'999 + 100'000'000 + 5'000'000'000);
  // The top quantile lands in the overflow bin (no upper edge) and is clamped to the exact max.
  EXPECT_EQ(h.quantile_ns(1.0), 5'000'000'000.0);
  EXPECT_EQ(h.quantile_ns(0.9), 5'000'000'000.0);
  // The lowest lands in the underflow bin, whose upper edge is 1 µs.
  EXPECT_EQ(h.quantile_ns(0.0), 1'000.0);
  EXPECT_EQ(h.quantile_ns(3.0 / 7.0), 1'000.0);
}

TEST(LogHistogram, ConstantSamplesGiveExactQuantiles) {
  // Every quantile is the upper edge of the one bin, clamped to max: the value itself.
  LogHistogram h;
  for (int i = 0; i < 1000; ++i) h.record(12'345);
  for (double q : {0.0, 0.5, 0.99, 1.0}) EXPECT_EQ(h.quantile_ns(q), 12'345.0) << q;
  EXPECT_EQ(h.min_ns(), 12'345);
  EXPECT_EQ(h.mean_ns(), 12'345.0);
}

// Exact sample quantile with the histogram's rank rule: the ceil(q·n)-th smallest, at least 1st.
double exact_quantile(std::vector<std::int64_t> samples, double q) {
  auto rank = static_cast<std::size_t>(std::ceil(q * static_cast<double>(samples.size())));
  rank = std::clamp<std::size_t>(rank, 1, samples.size());
  std::nth_element(samples.begin(), samples.begin() + static_cast<std::ptrdiff_t>(rank - 1),
                   samples.end());
  return static_cast<double>(samples[rank - 1]);
}

void expect_quantiles_within_one_bin(const std::vector<std::int64_t>& samples) {
  LogHistogram h;
  for (std::int64_t s : samples) h.record(s);
  ASSERT_EQ(h.count(), samples.size());
  EXPECT_EQ(h.max_ns(), *std::max_element(samples.begin(), samples.end()));
  EXPECT_EQ(h.min_ns(), *std::min_element(samples.begin(), samples.end()));
  for (double q : {0.0, 0.01, 0.1, 0.25, 0.5, 0.75, 0.9, 0.99, 0.999, 1.0}) {
    const double exact = exact_quantile(samples, q);
    const double estimate = h.quantile_ns(q);
    EXPECT_GE(estimate, exact) << "q=" << q;
    if (exact >= static_cast<double>(H::kLowestEdgeNs) &&
        exact < static_cast<double>(H::kHighestEdgeNs)) {
      EXPECT_LE(estimate, one_bin_above(exact)) << "q=" << q;
    }
  }
  EXPECT_EQ(h.quantile_ns(1.0), static_cast<double>(h.max_ns()));
}

TEST(LogHistogram, UniformQuantilesWithinOneBinWidth) {
  std::mt19937_64 rng(20240601);
  std::uniform_int_distribution<std::int64_t> uniform_ns(10'000, 1'000'000);
  std::vector<std::int64_t> samples(100'000);
  for (auto& s : samples) s = uniform_ns(rng);
  expect_quantiles_within_one_bin(samples);
}

TEST(LogHistogram, LogNormalQuantilesWithinOneBinWidth) {
  // Median 50 µs, spread over four decades: a latency-like long tail, with a few samples in the
  // underflow and overflow bins.
  std::mt19937_64 rng(7);
  std::lognormal_distribution<double> lognormal(std::log(50'000.0), 1.5);
  std::vector<std::int64_t> samples(100'000);
  for (auto& s : samples) s = static_cast<std::int64_t>(lognormal(rng));
  expect_quantiles_within_one_bin(samples);
}

TEST(LogHistogram, ResetClearsEverything) {
  LogHistogram h;
  for (int i = 0; i < 10; ++i) h.record(5'000 + i);
  h.reset();
  EXPECT_EQ(h.count(), 0u);
  EXPECT_EQ(h.max_ns(), 0);
  EXPECT_EQ(h.sum_ns(), 0);
  for (std::size_t b = 0; b < H::kBins; ++b) EXPECT_EQ(h.bin_count(b), 0u);
  h.record(2'000);
  EXPECT_EQ(h.min_ns(), 2'000);
  EXPECT_EQ(h.max_ns(), 2'000);
}

TEST(LogHistogram, RecordAndQueriesDoNotAllocate) {
  LogHistogram h;
  HistogramSnapshot snapshot;
  double sink = 0.0;
  AllocationCounter counter;
  for (std::int64_t i = 0; i < 10'000; ++i) h.record(i * 997 - 5'000);
  sink += h.quantile_ns(0.99);
  h.snapshot(snapshot);
  sink += snapshot.quantile_ns(0.5);
  EXPECT_EQ(counter.count(), 0u);
  EXPECT_GT(sink, 0.0);
}

// A writer records while readers snapshot: each view must be self-consistent (the extremes cover
// every sample in the copied bins) and views only grow. Under TSan this also proves the reads
// race-free.
TEST(LogHistogramStress, ConcurrentReadersSeeConsistentViews) {
  const std::uint64_t n = test::stress_count(1'000'000);
  auto h = std::make_unique<LogHistogram>();
  std::atomic<bool> done{false};

  std::thread writer([&] {
    // A rising sweep from 2 µs (to 10 ms at the default count): every sample is a new maximum,
    // the case where a reader could see a bin before the max that covers it.
    for (std::uint64_t i = 0; i < n; ++i) h->record(2'000 + static_cast<std::int64_t>(i * 10));
    done.store(true, std::memory_order_release);
  });

  auto view = std::make_unique<HistogramSnapshot>();
  std::uint64_t previous_count = 0;
  std::uint64_t shrank = 0;
  std::uint64_t max_below_bin = 0;
  std::uint64_t min_above_bin = 0;
  std::uint64_t views = 0;
  for (bool last = false; !last;) {
    last = done.load(std::memory_order_acquire);
    h->snapshot(*view);
    ++views;
    if (view->count < previous_count) ++shrank;
    previous_count = view->count;
    if (view->count == 0) continue;
    std::size_t lowest = 0;
    while (view->counts[lowest] == 0) ++lowest;
    std::size_t highest = H::kBins - 1;
    while (view->counts[highest] == 0) --highest;
    if (view->max_ns < H::bin_lower_edge_ns(highest)) ++max_below_bin;
    if (view->min_ns >= H::bin_upper_edge_ns(lowest)) ++min_above_bin;
  }
  writer.join();

  EXPECT_EQ(shrank, 0u);
  EXPECT_EQ(max_below_bin, 0u);
  EXPECT_EQ(min_above_bin, 0u);
  EXPECT_EQ(previous_count, n);  // the last view was taken after the writer finished
  EXPECT_GE(views, 1u);
}

}  // namespace
}  // namespace moth::rt
