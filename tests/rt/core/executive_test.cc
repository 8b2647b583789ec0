#include "rt/core/executive.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstring>
#include <memory>
#include <optional>
#include <stdexcept>
#include <vector>

#include "rt/core/alloc_guard.h"
#include "rt/core/cycle_stats.h"

namespace moth::rt {
namespace {

// Integrates a constant acceleration and records what the executive asked of it.
class CountingTask final : public Task {
 public:
  explicit CountingTask(double fault_at_s = -1.0, int stop_cycles = 3)
      : fault_at_s_(fault_at_s), stop_cycles_(stop_cycles) {}
  const char* name() const noexcept override { return "counting"; }
  void configure(TaskSetup& setup) override {
    x_ = setup.signals.add("x_m");
    v_ = setup.signals.add("v_mps");
    dt_s_ = setup.period_s;
    clock_ = setup.clock;
    history_.reserve(1);  // configure may allocate
  }
  Status start(const CycleTime& t) noexcept override {
    ++starts_;
    first_cycle_ = t.cycle;
    return Status::kOk;
  }
  Status step(const CycleTime& t) noexcept override {
    see(t);
    if (fault_at_s_ >= 0 && t.time_s >= fault_at_s_) {
      fault_.set("test fault at %.3f s", t.time_s);
      return Status::kFault;
    }
    ++steps_;
    last_time_s_ = t.time_s;
    v_mps_ += 1.0 * dt_s_;
    x_m_ += v_mps_ * dt_s_;
    *x_ = x_m_;
    *v_ = v_mps_;
    return Status::kOk;
  }
  StopProgress stopping_step(const CycleTime& t) noexcept override {
    see(t);
    ++stopping_steps_;
    return stopping_steps_ >= stop_cycles_ ? StopProgress::kDone : StopProgress::kInProgress;
  }
  void stop(const CycleTime&) noexcept override { ++stops_; }
  void report(Metrics& m) const override { m.set("steps", static_cast<double>(steps_)); }

  int starts_ = 0, stops_ = 0, stopping_steps_ = 0;
  std::uint64_t steps_ = 0, first_cycle_ = 99;
  double last_time_s_ = 0.0;
  std::uint64_t last_cycle_ = 0;      // slot index of the last cycle seen (skips included)
  std::uint64_t non_increasing_ = 0;  // cycles whose slot was not after the previous one
  std::optional<ClockKind> clock_;    // what TaskSetup said

 private:
  void see(const CycleTime& t) noexcept {
    if (seen_any_ && t.cycle <= last_cycle_) ++non_increasing_;
    seen_any_ = true;
    last_cycle_ = t.cycle;
  }
  bool seen_any_ = false;
  double fault_at_s_;
  int stop_cycles_;
  double* x_ = nullptr;
  double* v_ = nullptr;
  double dt_s_ = 0.0;
  double x_m_ = 0.0, v_mps_ = 0.0;
  std::vector<int> history_;
};

// Keeps every row; registered as the row consumer "rows" of an executive (configures it).
class RowCollector final : public RowSink {
 public:
  void on_row(const RowView& row) override { rows.push_back(SignalRow::copy_of(row)); }
  void attach(Executive& exec) {
    exec.configure();
    exec.add_row_sink("rows", *this);
  }
  std::vector<SignalRow> rows;
};

ExecutiveConfig stepped(double duration_s) {
  ExecutiveConfig c;
  c.clock = ClockKind::kStepped;
  c.duration_s = duration_s;
  return c;
}

TEST(Executive, SteppedRunStepsExactlyDurationOverPeriodCycles) {
  CountingTask task;
  Executive exec(stepped(2.0), {&task});
  RowCollector rows;
  rows.attach(exec);
  RunObserver quiet;
  const RunResult r = exec.run(quiet);
  EXPECT_EQ(r.state, State::kStopped);
  EXPECT_EQ(task.clock_, ClockKind::kStepped);  // TaskSetup told the task
  EXPECT_EQ(task.starts_, 1);
  EXPECT_EQ(task.first_cycle_, 0u);
  EXPECT_EQ(task.steps_, 2000u);
  EXPECT_DOUBLE_EQ(task.last_time_s_, 1.999);  // cycle k runs at k * 1 ms
  EXPECT_EQ(task.stopping_steps_, 3);
  EXPECT_EQ(task.stops_, 1);
  // Every cycle is logged, running and stopping alike, and nothing is lost.
  EXPECT_EQ(r.rows_logged, 2003u);
  EXPECT_EQ(rows.rows.size(), 2003u);
  EXPECT_EQ(r.rows_lost, 0u);
  ASSERT_EQ(r.rows_lost_per_consumer.size(), 1u);
  EXPECT_EQ(r.rows_lost_per_consumer[0].consumer, "rows");
  EXPECT_EQ(r.rows_lost_per_consumer[0].rows, 0u);
  for (std::size_t i = 0; i < rows.rows.size(); ++i) ASSERT_EQ(rows.rows[i].cycle, i);
  // x = a t^2 / 2 with the semi-implicit Euler sum: a dt^2 n(n+1)/2.
  const double n = 2000;
  EXPECT_NEAR(rows.rows[1999].values[0], 1e-6 * n * (n + 1) / 2, 1e-12);
}

// Spins for a fixed time per step and says it stands in for hardware (a simulated plant).
class SpinningPlantTask final : public Task {
 public:
  const char* name() const noexcept override { return "plant"; }
  void configure(TaskSetup&) override {}
  Status step(const CycleTime&) noexcept override {
    const auto until = std::chrono::steady_clock::now() + std::chrono::milliseconds(2);
    while (std::chrono::steady_clock::now() < until) {
    }
    return Status::kOk;
  }
  bool stands_in_for_hardware() const noexcept override { return true; }
};

TEST(Executive, TimesEachTaskAndLeavesHardwareStandInsOutOfTheControlTime) {
  CountingTask control;
  SpinningPlantTask plant;
  Executive exec(stepped(0.05), {&control, &plant});
  exec.configure();
  RunObserver quiet;
  const RunResult r = exec.run(quiet);
  ASSERT_EQ(r.state, State::kStopped);
  const CycleStats& stats = exec.stats();
  ASSERT_EQ(stats.task_count, 2u);
  // Running cycles only (the three stopping cycles are not steps).
  EXPECT_EQ(summarize(stats.task_time[0]).count, 50u);
  EXPECT_EQ(summarize(stats.task_time[1]).count, 50u);
  EXPECT_EQ(summarize(stats.control_time).count, 50u);
  // The plant spins >= 2 ms every step. The control time is the counting task's alone, cycle by
  // cycle, so the two histograms are the same: same quantiles, same maximum.
  EXPECT_GE(summarize(stats.task_time[1]).p50_ns, 2e6 * 0.95);  // bins are 4.7 % wide
  const StatsSummary control_time = summarize(stats.control_time);
  const StatsSummary counting_time = summarize(stats.task_time[0]);
  EXPECT_EQ(control_time.p50_ns, counting_time.p50_ns);
  EXPECT_EQ(control_time.p99_ns, counting_time.p99_ns);
  EXPECT_EQ(control_time.max_ns, counting_time.max_ns);
}

TEST(Executive, NoAllocationOnTheCycleThreadAfterStart) {
  ASSERT_TRUE(allocation_hook_installed());
  CountingTask task;
  Executive exec(stepped(1.0), {&task});
  RunObserver quiet;
  const RunResult r = exec.run(quiet);
  EXPECT_TRUE(r.allocation_guard_active);
  EXPECT_EQ(r.rt_allocations, 0u);
}

class AllocatingTask final : public Task {
 public:
  const char* name() const noexcept override { return "allocating"; }
  void configure(TaskSetup&) override {}
  Status step(const CycleTime& t) noexcept override {
    if (t.cycle == 10) {
      auto* p = new int(3);  // deliberately breaks the rule
      asm volatile("" : : "g"(p) : "memory");
      delete p;
    }
    return Status::kOk;
  }
};

TEST(Executive, AllocationGuardCatchesAnAllocatingTask) {
  AllocatingTask task;
  Executive exec(stepped(0.1), {&task});
  RunObserver quiet;
  EXPECT_EQ(exec.run(quiet).rt_allocations, 1u);
}

TEST(Executive, FaultEndsInSafeStopThenFaultStateWithReason) {
  CountingTask task(/*fault_at_s=*/0.5);
  Executive exec(stepped(2.0), {&task});
  RunObserver quiet;
  const RunResult r = exec.run(quiet);
  EXPECT_EQ(r.state, State::kFault);
  EXPECT_EQ(task.steps_, 500u);
  EXPECT_EQ(task.stopping_steps_, 3);  // the safe stop ran
  EXPECT_EQ(task.stops_, 1);
  EXPECT_NE(r.fault.find("cycle 500"), std::string::npos) << r.fault;
  EXPECT_NE(r.fault.find("counting: test fault at 0.500 s"), std::string::npos) << r.fault;
}

TEST(Executive, SafeStopTimeoutIsAFault) {
  CountingTask task(-1.0, /*stop_cycles=*/1'000'000);
  ExecutiveConfig c = stepped(0.1);
  c.safe_stop_timeout_s = 0.05;
  Executive exec(c, {&task});
  RunObserver quiet;
  const RunResult r = exec.run(quiet);
  EXPECT_EQ(r.state, State::kFault);
  EXPECT_NEAR(task.stopping_steps_, 51, 1);
  EXPECT_NE(r.fault.find("safe stop did not finish"), std::string::npos) << r.fault;
}

class StopAfter final : public RunObserver, public RowSink {
 public:
  explicit StopAfter(std::size_t rows) : rows_(rows) {}
  void on_row(const RowView&) override { ++seen_; }
  bool stop_requested() override { return seen_ >= rows_; }

 private:
  std::size_t rows_;
  std::size_t seen_ = 0;
};

TEST(Executive, StopRequestFromTheNonRtSideEndsInSafeStop) {
  CountingTask task;
  Executive exec(stepped(1e6), {&task});  // would run for ~11 days of sim time
  StopAfter observer(100);
  exec.configure();
  exec.add_row_sink("counter", observer);
  const RunResult r = exec.run(observer);
  EXPECT_EQ(r.state, State::kStopped);
  EXPECT_EQ(task.stopping_steps_, 3);
  EXPECT_GE(task.steps_, 100u);
  EXPECT_LT(task.steps_, 100'000'000u);
}

TEST(Executive, StopRequestLongAfterTheStartStillGetsTheWholeSafeStop) {
  // The safe-stop timeout counts from the stop, not from the start of the run: a stop requested
  // after 5 s of running (well past safe_stop_timeout_s = 2 s) ends in kStopped, with the task's
  // 3 stopping cycles, not in a timeout fault.
  CountingTask task;
  Executive exec(stepped(1e6), {&task});
  StopAfter observer(5000);
  exec.configure();
  exec.add_row_sink("counter", observer);
  const RunResult r = exec.run(observer);
  EXPECT_EQ(r.state, State::kStopped) << r.fault;
  EXPECT_EQ(task.stopping_steps_, 3);
  EXPECT_GE(task.steps_, 5000u);
}

// A row consumer that fails (a full disk, a dead peer) throws on the caller's thread while the
// cycle thread runs. run() passes the exception on, after the safe stop: the cycle thread is
// stopped and joined first (destroying it running would be std::terminate, the rig without its
// stop).
class FailingSink final : public RowSink {
 public:
  explicit FailingSink(std::size_t after) : after_(after) {}
  void on_row(const RowView&) override {
    if (++seen_ == after_) throw std::runtime_error("sink: the disk is full");
  }

 private:
  std::size_t after_;
  std::size_t seen_ = 0;
};

TEST(Executive, AConsumerThatThrowsEndsTheRunInASafeStopAndTheErrorReachesTheCaller) {
  CountingTask task;
  Executive exec(stepped(1e6), {&task});
  FailingSink sink(100);
  exec.configure();
  exec.add_row_sink("failing", sink);
  RunObserver quiet;
  try {
    (void)exec.run(quiet);
    FAIL() << "run() returned";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "sink: the disk is full");
  }
  EXPECT_EQ(exec.state(), State::kStopped);
  EXPECT_EQ(task.stopping_steps_, 3);  // the whole safe stop ran
  EXPECT_EQ(task.stops_, 1);
  EXPECT_GE(task.steps_, 99u);
}

class ThrowingObserver final : public RunObserver {
 public:
  bool stop_requested() override {
    if (++polls_ == 50) throw std::runtime_error("observer: lost its terminal");
    return false;
  }

 private:
  int polls_ = 0;
};

TEST(Executive, AnObserverThatThrowsEndsTheRunInASafeStopToo) {
  CountingTask task;
  Executive exec(stepped(1e6), {&task});
  RowCollector rows;  // a consumer on the caller's thread, which the stepped cycle waits for
  rows.attach(exec);
  ThrowingObserver observer;
  EXPECT_THROW((void)exec.run(observer), std::runtime_error);
  EXPECT_EQ(exec.state(), State::kStopped);
  EXPECT_EQ(task.stopping_steps_, 3);
  EXPECT_EQ(task.stops_, 1);
}

TEST(Executive, SteppedRunsAreDeterministic) {
  auto run_once = [] {
    CountingTask task;
    Executive exec(stepped(0.5), {&task});
    RowCollector rows;
    rows.attach(exec);
    RunObserver quiet;
    (void)exec.run(quiet);
    return rows.rows;
  };
  const auto a = run_once();
  const auto b = run_once();
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(a[i].cycle, b[i].cycle);
    ASSERT_EQ(a[i].values.size(), 2u);
    ASSERT_EQ(std::memcmp(a[i].values.data(), b[i].values.data(), 2 * sizeof(double)), 0)
        << "row " << i;
  }
}

TEST(Executive, RealtimeClockRunsAtThePeriod) {
  CountingTask task;
  ExecutiveConfig c;
  c.clock = ClockKind::kRealtime;
  c.duration_s = 0.05;
  c.rt.lock_memory = false;
  c.rt.heap_reserve_bytes = 0;
  c.rt.priority = 0;
  Executive exec(c, {&task});
  RunObserver quiet;
  const auto wall_start = std::chrono::steady_clock::now();
  const RunResult r = exec.run(quiet);
  const double wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  EXPECT_EQ(r.state, State::kStopped);
  EXPECT_EQ(task.clock_, ClockKind::kRealtime);
  // 50 running slots (0..49): the run ends at the first cycle whose slot is >= 49, so however
  // many slots a loaded machine skips, no more than 50 steps run, and no slot runs twice.
  EXPECT_GE(task.steps_, 1u);
  EXPECT_LE(task.steps_, 50u);
  EXPECT_EQ(task.non_increasing_, 0u);
  EXPECT_GE(task.last_cycle_, 49u + 3u - 1u);  // and then 3 stopping cycles
  EXPECT_EQ(exec.stats().wakeup_latency.count(), r.cycles);
  // The clock really sleeps: slot k runs at or after origin + k periods (absolute
  // clock_nanosleep never wakes early) and the origin lies after run() was called, so the wall
  // time is at least last_cycle periods. A lower bound only: 1 us for the two clock reads.
  EXPECT_GE(wall_s, static_cast<double>(task.last_cycle_) * 1e-3 - 1e-6);
}

TEST(Executive, ConfigureErrorNamesTheTask) {
  class Bad final : public Task {
   public:
    const char* name() const noexcept override { return "bad-task"; }
    void configure(TaskSetup&) override { throw std::invalid_argument("mass_kg must be positive"); }
    Status step(const CycleTime&) noexcept override { return Status::kOk; }
  } bad;
  Executive exec(stepped(1.0), {&bad});
  try {
    exec.configure();
    FAIL() << "expected an exception";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "task 'bad-task': mass_kg must be positive");
  }
}

}  // namespace
}  // namespace moth::rt
