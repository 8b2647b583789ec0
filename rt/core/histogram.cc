#include "rt/core/histogram.h"

#include <cmath>

namespace moth::rt {
namespace {
constexpr auto kRelaxed = std::memory_order_relaxed;
}  // namespace

void LogHistogram::record(std::int64_t duration_ns) noexcept {
  // Single writer: each update is a plain load and store (no locked read-modify-write); the
  // atomics exist so that concurrent readers never race.
  // Extremes and sum first, then the bin with release: a reader that acquires a bin count also
  // sees extremes covering that sample, so clamping a quantile to max never cuts below a sample.
  if (duration_ns < min_ns_.load(kRelaxed)) min_ns_.store(duration_ns, kRelaxed);
  if (duration_ns > max_ns_.load(kRelaxed)) max_ns_.store(duration_ns, kRelaxed);
  // Summed in uint64 so that absurd inputs wrap instead of overflowing a signed integer (UB).
  const auto sum =
      static_cast<std::uint64_t>(sum_ns_.load(kRelaxed)) + static_cast<std::uint64_t>(duration_ns);
  sum_ns_.store(static_cast<std::int64_t>(sum), kRelaxed);
  std::atomic<std::uint64_t>& bin = bins_[bin_index(duration_ns)];
  bin.store(bin.load(kRelaxed) + 1, std::memory_order_release);
  count_.store(count_.load(kRelaxed) + 1, std::memory_order_release);
}

std::uint64_t LogHistogram::count() const noexcept {
  return count_.load(std::memory_order_acquire);
}

std::int64_t LogHistogram::min_ns() const noexcept {
  return count() == 0 ? 0 : min_ns_.load(kRelaxed);
}

std::int64_t LogHistogram::max_ns() const noexcept {
  return count() == 0 ? 0 : max_ns_.load(kRelaxed);
}

std::int64_t LogHistogram::sum_ns() const noexcept { return sum_ns_.load(kRelaxed); }

double LogHistogram::mean_ns() const noexcept {
  const std::uint64_t n = count();
  return n == 0 ? 0.0 : static_cast<double>(sum_ns_.load(kRelaxed)) / static_cast<double>(n);
}

std::uint64_t LogHistogram::bin_count(std::size_t bin) const noexcept {
  return bin < kBins ? bins_[bin].load(std::memory_order_acquire) : 0;
}

double LogHistogram::quantile_ns(double q) const noexcept {
  HistogramSnapshot view;
  snapshot(view);
  return view.quantile_ns(q);
}

void LogHistogram::snapshot(HistogramSnapshot& out) const noexcept {
  out.count = 0;
  for (std::size_t i = 0; i < kBins; ++i) {
    out.counts[i] = bins_[i].load(std::memory_order_acquire);
    out.count += out.counts[i];
  }
  // Read after the bins (see record()): these cover every sample counted above.
  out.sum_ns = sum_ns_.load(kRelaxed);
  out.min_ns = out.count == 0 ? 0 : min_ns_.load(kRelaxed);
  out.max_ns = out.count == 0 ? 0 : max_ns_.load(kRelaxed);
}

void LogHistogram::reset() noexcept {
  for (auto& bin : bins_) bin.store(0, kRelaxed);
  count_.store(0, kRelaxed);
  sum_ns_.store(0, kRelaxed);
  min_ns_.store(std::numeric_limits<std::int64_t>::max(), kRelaxed);
  max_ns_.store(std::numeric_limits<std::int64_t>::min(), kRelaxed);
}

double HistogramSnapshot::quantile_ns(double q) const noexcept {
  if (count == 0) return 0.0;
  if (!(q > 0.0)) q = 0.0;  // also maps NaN to 0
  if (q > 1.0) q = 1.0;
  // Rank of the wanted sample, 1-based: ceil(q·n), at least 1.
  auto rank = static_cast<std::uint64_t>(std::ceil(q * static_cast<double>(count)));
  if (rank < 1) rank = 1;
  if (rank > count) rank = count;
  std::uint64_t seen = 0;
  std::size_t bin = 0;
  for (; bin < LogHistogram::kBins; ++bin) {
    seen += counts[bin];
    if (seen >= rank) break;
  }
  const std::int64_t upper = LogHistogram::bin_upper_edge_ns(bin);
  return static_cast<double>(std::min(upper, max_ns));
}

}  // namespace moth::rt
