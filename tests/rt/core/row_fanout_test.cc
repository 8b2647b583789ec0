// The row of signals sized at configure time, and the fan-out of rows to several consumers.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "rt/core/executive.h"

namespace moth::rt {
namespace {

TEST(SignalRegistry, SlotsStayValidWhileLaterSignalsAreRegistered) {
  SignalRegistry signals;
  std::vector<double*> slots;
  for (int i = 0; i < 600; ++i) slots.push_back(signals.add("s" + std::to_string(i)));
  for (int i = 0; i < 600; ++i) *slots[static_cast<std::size_t>(i)] = 10.0 * i;
  ASSERT_EQ(signals.size(), 600u);
  for (std::size_t i = 0; i < 600; ++i) ASSERT_EQ(signals.value(i), 10.0 * static_cast<double>(i));
  // The pieces lay the values end to end in registration order: 256 + 256 + 88.
  const auto pieces = signals.pieces();
  ASSERT_EQ(pieces.size(), 3u);
  EXPECT_EQ(pieces[0].size(), 256u);
  EXPECT_EQ(pieces[2].size(), 88u);
  EXPECT_EQ(pieces[1][0], 2560.0);
  EXPECT_EQ(pieces[2][87], 5990.0);
  EXPECT_EQ(signals.index_of("s599"), 599);
  signals.freeze();
  EXPECT_THROW((void)signals.add("late"), std::logic_error);
}

TEST(SignalRegistry, DuplicateNameIsAnError) {
  SignalRegistry signals;
  (void)signals.add("x_m");
  EXPECT_THROW((void)signals.add("x_m"), std::invalid_argument);
}

// Writes n signals, value(i) = cycle * 1000 + i, in every cycle it is given.
class WideTask final : public Task {
 public:
  explicit WideTask(int n) : n_(n) {}
  const char* name() const noexcept override { return "wide"; }
  void configure(TaskSetup& setup) override {
    for (int i = 0; i < n_; ++i) slots_.push_back(setup.signals.add("s" + std::to_string(i)));
  }
  Status step(const CycleTime& t) noexcept override {
    write(t);
    return Status::kOk;
  }
  StopProgress stopping_step(const CycleTime& t) noexcept override {
    write(t);
    return StopProgress::kDone;
  }

 private:
  void write(const CycleTime& t) noexcept {
    for (std::size_t i = 0; i < slots_.size(); ++i) {
      *slots_[i] = static_cast<double>(t.cycle) * 1000.0 + static_cast<double>(i);
    }
  }
  int n_;
  std::vector<double*> slots_;
};

// Counts rows and checks each: in order, every value as WideTask wrote it.
struct RowChecker {
  std::uint64_t rows = 0;
  std::uint64_t bad = 0;
  std::uint64_t last_cycle = 0;
  void check(const RowView& row, std::size_t width) {
    if (row.values.size() != width || (rows > 0 && row.cycle <= last_cycle)) ++bad;
    for (std::size_t i = 0; i < row.values.size(); ++i) {
      if (row.values[i] != static_cast<double>(row.cycle) * 1000.0 + static_cast<double>(i)) ++bad;
    }
    last_cycle = row.cycle;
    ++rows;
  }
};

class CheckingSink final : public RowSink {
 public:
  explicit CheckingSink(std::size_t width) : width_(width) {}
  void on_row(const RowView& row) override { checker.check(row, width_); }
  RowChecker checker;

 private:
  std::size_t width_;
};

ExecutiveConfig stepped(double duration_s) {
  ExecutiveConfig c;
  c.clock = ClockKind::kStepped;
  c.duration_s = duration_s;
  return c;
}

TEST(RowFanout, SteppedRunGivesEveryConsumerEveryRowAndWaitsForASlowOne) {
  // 600 signals (beyond the old fixed 160), two sinks on run()'s thread and one consumer on its
  // own thread that is slower than the cycle: the 1 s ring (1024 rows) fills, the cycle waits,
  // and still every consumer gets all 3001 rows (3000 running + 1 stopping cycle), intact.
  WideTask task(600);
  Executive exec(stepped(3.0), {&task});
  exec.configure();
  CheckingSink csv(600), recorder(600);
  exec.add_row_sink("csv", csv);
  RowConsumer& slow = exec.add_row_consumer("dds");
  exec.add_row_sink("recorder", recorder);
  EXPECT_EQ(slow.capacity_rows(), 1024u);
  RowChecker slow_checker;
  std::thread slow_thread([&] {
    for (;;) {
      const bool closed = slow.closed();
      slow.drain([&](const RowView& row) {
        slow_checker.check(row, 600);
        if (slow_checker.rows % 64 == 0) std::this_thread::sleep_for(std::chrono::milliseconds(1));
      });
      if (closed) break;
      std::this_thread::sleep_for(std::chrono::microseconds(100));
    }
  });
  RunObserver quiet;
  const RunResult r = exec.run(quiet);
  slow_thread.join();
  EXPECT_EQ(r.state, State::kStopped);
  EXPECT_EQ(r.rt_allocations, 0u);
  EXPECT_EQ(r.rows_logged, 3001u);
  for (const RowChecker* c : {&csv.checker, &recorder.checker, &slow_checker}) {
    EXPECT_EQ(c->rows, 3001u);
    EXPECT_EQ(c->bad, 0u);
    EXPECT_EQ(c->last_cycle, 3000u);
  }
  EXPECT_EQ(slow.rows_read(), 3001u);
  EXPECT_EQ(r.rows_lost, 0u);
  ASSERT_EQ(r.rows_lost_per_consumer.size(), 3u);
  EXPECT_EQ(r.rows_lost_per_consumer[0].consumer, "csv");
  EXPECT_EQ(r.rows_lost_per_consumer[1].consumer, "dds");
  EXPECT_EQ(r.rows_lost_per_consumer[2].consumer, "recorder");
  for (const auto& lost : r.rows_lost_per_consumer) EXPECT_EQ(lost.rows, 0u) << lost.consumer;
}

TEST(RowFanout, RealtimeSlowConsumerLosesRowsAloneAndNeverStallsTheCycle) {
  // A consumer nobody reads until run() has returned: in real time its ring (0.25 s, 256 rows)
  // fills and every later row is dropped for it alone and counted; the sink drained on run()'s
  // thread meanwhile gets every row. Had the cycle waited for the stuck consumer, run() would
  // never return (the consumer is read only after it).
  WideTask task(200);
  ExecutiveConfig c;
  c.clock = ClockKind::kRealtime;
  c.duration_s = 1.0;
  c.row_buffer_s = 0.25;
  c.rt.lock_memory = false;
  c.rt.heap_reserve_bytes = 0;
  c.rt.priority = 0;
  Executive exec(c, {&task});
  exec.configure();
  CheckingSink csv(200);
  exec.add_row_sink("csv", csv);
  RowConsumer& stuck = exec.add_row_consumer("stuck");
  ASSERT_EQ(stuck.capacity_rows(), 256u);
  RunObserver quiet;
  const RunResult r = exec.run(quiet);
  ASSERT_TRUE(stuck.closed());
  RowChecker stuck_checker;
  stuck.drain([&](const RowView& row) { stuck_checker.check(row, 200); });

  EXPECT_EQ(r.state, State::kStopped);
  EXPECT_EQ(r.rt_allocations, 0u);
  EXPECT_GT(r.rows_logged, 256u);  // ~1001 rows, fewer only by skipped slots
  EXPECT_EQ(r.rows_logged, r.cycles);
  EXPECT_EQ(stuck_checker.rows, 256u);  // what its ring held: the first 256 rows
  EXPECT_EQ(stuck_checker.bad, 0u);
  EXPECT_EQ(stuck.rows_lost(), r.rows_logged - 256u);
  EXPECT_EQ(csv.checker.rows, r.rows_logged);
  EXPECT_EQ(csv.checker.bad, 0u);
  ASSERT_EQ(r.rows_lost_per_consumer.size(), 2u);
  EXPECT_EQ(r.rows_lost_per_consumer[0].consumer, "csv");
  EXPECT_EQ(r.rows_lost_per_consumer[0].rows, 0u);
  EXPECT_EQ(r.rows_lost_per_consumer[1].consumer, "stuck");
  EXPECT_EQ(r.rows_lost_per_consumer[1].rows, r.rows_logged - 256u);
  EXPECT_EQ(r.rows_lost, r.rows_logged - 256u);
}

TEST(RowFanout, ConsumersAreRegisteredAfterConfigureAndBeforeRunWithUniqueNames) {
  WideTask task(2);
  Executive exec(stepped(0.01), {&task});
  EXPECT_THROW((void)exec.add_row_consumer("early"), std::logic_error);
  exec.configure();
  (void)exec.add_row_consumer("a");
  EXPECT_THROW((void)exec.add_row_consumer("a"), std::invalid_argument);
  EXPECT_THROW((void)exec.add_row_consumer(""), std::invalid_argument);
  RunObserver quiet;
  // "a" is never drained: 11 rows fit in its ring, so the stepped run does not wait.
  const RunResult r = exec.run(quiet);
  EXPECT_EQ(r.rows_logged, 11u);
  EXPECT_THROW((void)exec.add_row_consumer("late"), std::logic_error);
}

TEST(RowFanout, RowBufferIsAtLeastOneSecondOfLoggedRows) {
  WideTask task(1);
  ExecutiveConfig c = stepped(0.01);
  c.period_ns = 100'000;     // 10 kHz
  c.log_every_n_cycles = 4;  // 2500 rows/s
  Executive exec(c, {&task});
  exec.configure();
  EXPECT_EQ(exec.add_row_consumer("csv").capacity_rows(), 4096u);
}

}  // namespace
}  // namespace moth::rt
