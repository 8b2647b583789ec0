#include "rt/core/cycle_stats.h"

#include <cinttypes>
#include <cstdio>
#include <limits>

namespace moth::rt {
namespace {

constexpr auto kRelaxed = std::memory_order_relaxed;

void add_single_writer(std::atomic<std::uint64_t>& counter, std::uint64_t n) noexcept {
  counter.store(counter.load(kRelaxed) + n, kRelaxed);
}

// A bin edge as text in µs; the open ends of the under- and overflow bins print as "-inf"/"inf".
void format_edge_us(char* out, std::size_t size, std::int64_t edge_ns) {
  if (edge_ns == std::numeric_limits<std::int64_t>::min()) {
    std::snprintf(out, size, "%10s", "-inf");
  } else if (edge_ns == std::numeric_limits<std::int64_t>::max()) {
    std::snprintf(out, size, "%10s", "inf");
  } else {
    std::snprintf(out, size, "%8.2fus", static_cast<double>(edge_ns) * 1e-3);
  }
}

}  // namespace

void CycleStats::record_cycle(std::int64_t wakeup_latency_ns, std::int64_t compute_ns, bool overrun,
                              std::uint64_t skipped_slots) noexcept {
  wakeup_latency.record(wakeup_latency_ns);
  compute_time.record(compute_ns);
  if (overrun) add_single_writer(overruns, 1);
  if (skipped_slots != 0) add_single_writer(missed_slots, skipped_slots);
  add_single_writer(cycles, 1);
}

void CycleStats::reset() noexcept {
  wakeup_latency.reset();
  compute_time.reset();
  control_time.reset();
  for (std::size_t i = 0; i < task_count; ++i) task_time[i].reset();
  cycles.store(0, kRelaxed);
  overruns.store(0, kRelaxed);
  missed_slots.store(0, kRelaxed);
}

StatsSummary summarize(const HistogramSnapshot& snapshot) noexcept {
  StatsSummary summary;
  summary.count = snapshot.count;
  if (snapshot.count == 0) return summary;
  summary.p50_ns = snapshot.quantile_ns(0.5);
  summary.p99_ns = snapshot.quantile_ns(0.99);
  summary.p999_ns = snapshot.quantile_ns(0.999);
  summary.max_ns = static_cast<double>(snapshot.max_ns);
  return summary;
}

StatsSummary summarize(const LogHistogram& histogram) noexcept {
  HistogramSnapshot snapshot;
  histogram.snapshot(snapshot);
  return summarize(snapshot);
}

std::string format_summary(const StatsSummary& summary) {
  char line[160];
  std::snprintf(line, sizeof line, "n=%" PRIu64 " p50=%.1fus p99=%.1fus p99.9=%.1fus max=%.1fus",
                summary.count, summary.p50_ns * 1e-3, summary.p99_ns * 1e-3, summary.p999_ns * 1e-3,
                summary.max_ns * 1e-3);
  return line;
}

std::string format_distribution(const HistogramSnapshot& snapshot, std::size_t bar_width) {
  std::size_t first = LogHistogram::kBins;
  std::size_t last = 0;
  std::uint64_t fullest = 0;
  for (std::size_t bin = 0; bin < LogHistogram::kBins; ++bin) {
    if (snapshot.counts[bin] == 0) continue;
    if (first == LogHistogram::kBins) first = bin;
    last = bin;
    if (snapshot.counts[bin] > fullest) fullest = snapshot.counts[bin];
  }
  std::string text;
  if (fullest == 0) return "(empty)\n";
  bool in_gap = false;
  for (std::size_t bin = first; bin <= last; ++bin) {
    const std::uint64_t n = snapshot.counts[bin];
    if (n == 0) {
      if (!in_gap) text += "  ...\n";
      in_gap = true;
      continue;
    }
    in_gap = false;
    char lower[32];
    char upper[32];
    format_edge_us(lower, sizeof lower, LogHistogram::bin_lower_edge_ns(bin));
    format_edge_us(upper, sizeof upper, LogHistogram::bin_upper_edge_ns(bin));
    char line[96];
    std::snprintf(line, sizeof line, "[%s, %s) %10" PRIu64 " ", lower, upper, n);
    text += line;
    // At least one '#' for a non-empty bin, so rare outliers stay visible.
    const auto bar = static_cast<std::size_t>(
        (static_cast<long double>(n) * static_cast<long double>(bar_width)) /
        static_cast<long double>(fullest));
    text.append(bar == 0 ? 1 : bar, '#');
    text += '\n';
  }
  return text;
}

}  // namespace moth::rt
