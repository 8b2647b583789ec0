// moth_bench_row_fanout: the cycle-side cost of logging one row into N row consumers
// (RowFanout::push, what the executive does each logged cycle), for rows of 160 and 600 signals
// and 1 and 3 consumers.
//   moth_bench_row_fanout [--benchmark_repetitions=5]
//
// BM_PushOnly: push only; the rings are drained outside the timed region (every half ring), so
// the figure is the producer's copy with the slots warm in this core's cache.
// BM_PushWithReaders: every consumer is drained by its own thread while the cycle pushes, so the
// slots and indices the producer touches were last used on another core (the real case). Only
// the push is timed; before it the producer waits (untimed) until every ring is at most half
// full, so no push takes the cheap "full, drop" path. With fewer cores than threads the figure
// also includes the machine's contention: read it with the push-only one.
#include <benchmark/benchmark.h>

#include <atomic>
#include <chrono>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "rt/core/row_fanout.h"
#include "rt/core/signal_log.h"

namespace {

using namespace moth;

struct Rows {
  rt::SignalRegistry signals;
  std::vector<double*> slots;
  rt::RowFanout fanout;
  std::vector<rt::RowConsumer*> consumers;

  Rows(std::size_t n_signals, std::size_t n_consumers) {
    for (std::size_t i = 0; i < n_signals; ++i) {
      slots.push_back(signals.add("s" + std::to_string(i)));
    }
    signals.freeze();
    fanout.configure(signals, 1000);  // 1 s at 1 kHz, as the executive sizes it
    for (std::size_t c = 0; c < n_consumers; ++c) {
      consumers.push_back(&fanout.add("c" + std::to_string(c)));
    }
  }
  void write(std::uint64_t cycle) noexcept {
    for (std::size_t i = 0; i < slots.size(); ++i) *slots[i] = static_cast<double>(cycle + i);
  }
};

void BM_PushOnly(benchmark::State& state) {
  Rows rows(static_cast<std::size_t>(state.range(0)), static_cast<std::size_t>(state.range(1)));
  const std::size_t drain_every = rows.consumers.front()->capacity_rows() / 2;
  std::uint64_t cycle = 0;
  rows.write(0);
  for (auto _ : state) {
    rows.fanout.push(cycle, 1e-3 * static_cast<double>(cycle), /*wait_for_room=*/false);
    if (++cycle % drain_every == 0) {
      state.PauseTiming();
      for (auto* c : rows.consumers)
        c->drain([](const rt::RowView& r) { benchmark::DoNotOptimize(r); });
      rows.write(cycle);
      state.ResumeTiming();
    }
  }
  std::uint64_t lost = 0;
  for (auto* c : rows.consumers) lost += c->rows_lost();
  state.counters["rows_lost"] = static_cast<double>(lost);
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations()) * state.range(0) *
                          state.range(1) * static_cast<std::int64_t>(sizeof(double)));
}
BENCHMARK(BM_PushOnly)->ArgNames({"signals", "consumers"})->ArgsProduct({{160, 600}, {1, 3}});

void BM_PushWithReaders(benchmark::State& state) {
  Rows rows(static_cast<std::size_t>(state.range(0)), static_cast<std::size_t>(state.range(1)));
  std::atomic<bool> done{false};
  std::vector<std::thread> readers;
  for (auto* c : rows.consumers) {
    readers.emplace_back([c, &done] {
      double sum = 0.0;
      while (!done.load(std::memory_order_relaxed)) {
        c->drain([&](const rt::RowView& r) { sum += r.values[0]; });
        std::this_thread::yield();
      }
      benchmark::DoNotOptimize(sum);
    });
  }
  std::uint64_t cycle = 0;
  rows.write(0);
  const std::size_t half = rows.consumers.front()->capacity_rows() / 2;
  for (auto _ : state) {
    for (auto* c : rows.consumers) {
      while (c->rows_waiting() > half) std::this_thread::yield();
    }
    const auto start = std::chrono::steady_clock::now();
    rows.fanout.push(cycle, 1e-3 * static_cast<double>(cycle), /*wait_for_room=*/false);
    const auto end = std::chrono::steady_clock::now();
    state.SetIterationTime(std::chrono::duration<double>(end - start).count());
    ++cycle;
  }
  done.store(true);
  for (auto& t : readers) t.join();
  std::uint64_t lost = 0;
  for (auto* c : rows.consumers) lost += c->rows_lost();
  state.counters["rows_lost"] = static_cast<double>(lost);
}
BENCHMARK(BM_PushWithReaders)
    ->ArgNames({"signals", "consumers"})
    ->ArgsProduct({{160, 600}, {1, 3}})
    ->UseManualTime();

}  // namespace

BENCHMARK_MAIN();
