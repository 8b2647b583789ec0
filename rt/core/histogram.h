#pragma once
// Log-scale histogram of durations in nanoseconds (wake-up latency, compute time).
//
// Fixed bins, 50 per decade from 1 µs to 100 ms: bin k of the regular range covers
// [1 µs · 10^(k/50), 1 µs · 10^((k+1)/50)), so every bin is 10^(1/50) - 1 = 4.71 % of its lower
// edge wide (edges are rounded to whole nanoseconds, adding at most 0.5 ns). Below 1 µs (and any
// negative duration) goes to the underflow bin; 100 ms and above to the overflow bin.
//
// One writer (the RT thread) calls record(); any number of readers on other threads may read at
// the same time. All state is std::atomic, so concurrent reads are never data races; record()
// never allocates, locks or calls libm (a binary search over a constexpr edge table).
#include <algorithm>
#include <array>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <limits>

namespace moth::rt {

namespace detail {
// 10^(j/den) for 0 <= j < den, as a constexpr Taylor series of exp(j·ln10/den) (argument below
// ln 10, 60 terms: the truncation error is far below long double precision).
constexpr long double pow10_fraction(int j, int den) {
  const long double x = static_cast<long double>(j) * 2.30258509299404568401799145468436421L /
                        static_cast<long double>(den);
  long double term = 1.0L;
  long double sum = 1.0L;
  for (int n = 1; n < 60; ++n) {
    term *= x / static_cast<long double>(n);
    sum += term;
  }
  return sum;
}
}  // namespace detail

struct HistogramSnapshot;

class LogHistogram {
 public:
  static constexpr int kDecades = 5;  // 1 µs .. 100 ms
  static constexpr int kBinsPerDecade = 50;
  static constexpr std::int64_t kLowestEdgeNs = 1'000;         // 1 µs
  static constexpr std::int64_t kHighestEdgeNs = 100'000'000;  // 100 ms
  static constexpr std::size_t kRegularBins = kDecades * kBinsPerDecade;
  static constexpr std::size_t kBins = kRegularBins + 2;  // [0] underflow, [kBins-1] overflow
  static constexpr std::size_t kUnderflowBin = 0;
  static constexpr std::size_t kOverflowBin = kBins - 1;
  // Upper edge of a bin divided by its lower edge (before rounding to whole ns).
  static constexpr double kBinRatio =
      static_cast<double>(detail::pow10_fraction(1, kBinsPerDecade));

  // Regular-bin edges in ns: kEdgesNs[k] = round(1000 · 10^(k/50)), kEdgesNs[0] = 1 µs,
  // kEdgesNs[kRegularBins] = 100 ms exactly.
  static constexpr std::array<std::int64_t, kRegularBins + 1> kEdgesNs = [] {
    std::array<std::int64_t, kRegularBins + 1> edges{};
    for (std::size_t k = 0; k <= kRegularBins; ++k) {
      long double decade = 1.0L;
      for (std::size_t d = 0; d < k / kBinsPerDecade; ++d) decade *= 10.0L;
      const long double edge =
          static_cast<long double>(kLowestEdgeNs) * decade *
          detail::pow10_fraction(static_cast<int>(k % kBinsPerDecade), kBinsPerDecade);
      edges[k] = static_cast<std::int64_t>(edge + 0.5L);
    }
    return edges;
  }();
  static_assert(kEdgesNs.front() == kLowestEdgeNs && kEdgesNs.back() == kHighestEdgeNs);

  // Bin receiving a duration: lower edges are inclusive.
  static constexpr std::size_t bin_index(std::int64_t duration_ns) noexcept {
    if (duration_ns < kLowestEdgeNs) return kUnderflowBin;
    if (duration_ns >= kHighestEdgeNs) return kOverflowBin;
    // First edge above the duration; regular bin k is histogram bin k + 1.
    return static_cast<std::size_t>(
        std::upper_bound(kEdgesNs.begin(), kEdgesNs.end(), duration_ns) - kEdgesNs.begin());
  }
  // Inclusive lower edge; the underflow bin starts at the lowest int64.
  static constexpr std::int64_t bin_lower_edge_ns(std::size_t bin) noexcept {
    return bin == kUnderflowBin ? std::numeric_limits<std::int64_t>::min() : kEdgesNs[bin - 1];
  }
  // Exclusive upper edge; the overflow bin ends at the highest int64.
  static constexpr std::int64_t bin_upper_edge_ns(std::size_t bin) noexcept {
    return bin >= kOverflowBin ? std::numeric_limits<std::int64_t>::max() : kEdgesNs[bin];
  }

  LogHistogram() noexcept = default;
  LogHistogram(const LogHistogram&) = delete;
  LogHistogram& operator=(const LogHistogram&) = delete;

  // Writer only. Negative durations count into the underflow bin (and into min_ns()).
  void record(std::int64_t duration_ns) noexcept;

  // Readers, any thread.
  std::uint64_t count() const noexcept;
  std::int64_t min_ns() const noexcept;  // 0 if empty
  std::int64_t max_ns() const noexcept;  // 0 if empty
  std::int64_t sum_ns() const noexcept;
  double mean_ns() const noexcept;  // 0 if empty
  std::uint64_t bin_count(std::size_t bin) const noexcept;
  // Quantile q in [0, 1] (clamped): the upper edge of the bin holding the ceil(q·n)-th smallest
  // sample (at least the first), clamped to max_ns(); 0 if empty. Never below the true sample
  // quantile, and less than one bin width (4.71 % + 0.5 ns) above it, except in the underflow bin.
  double quantile_ns(double q) const noexcept;
  // Copies every bin and the extremes into `out` (no allocation), so that several quantiles and a
  // printout can be taken from one consistent view while the writer goes on.
  void snapshot(HistogramSnapshot& out) const noexcept;

  // Writer quiescent only (e.g. between runs): clears every bin and extreme.
  void reset() noexcept;

 private:
  std::array<std::atomic<std::uint64_t>, kBins> bins_{};
  std::atomic<std::uint64_t> count_{0};
  std::atomic<std::int64_t> sum_ns_{0};
  std::atomic<std::int64_t> min_ns_{std::numeric_limits<std::int64_t>::max()};
  std::atomic<std::int64_t> max_ns_{std::numeric_limits<std::int64_t>::min()};
};

// A plain copy of a histogram. `count` is the sum of the copied bins; min/max cover at least the
// samples in those bins (the writer updates the extremes before the bin).
struct HistogramSnapshot {
  std::array<std::uint64_t, LogHistogram::kBins> counts{};
  std::uint64_t count = 0;
  std::int64_t min_ns = 0;  // 0 if empty
  std::int64_t max_ns = 0;  // 0 if empty
  std::int64_t sum_ns = 0;

  // Same definition as LogHistogram::quantile_ns.
  double quantile_ns(double q) const noexcept;
};

}  // namespace moth::rt
