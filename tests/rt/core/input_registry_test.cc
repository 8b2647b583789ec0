// Inputs from outside the cycle: named, typed, stamped slots over LatestValue.
#include "rt/core/input_registry.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <stdexcept>
#include <thread>
#include <vector>

#include "rt/core/alloc_guard.h"
#include "rt/core/executive.h"

namespace moth::rt {
namespace {

struct Setpoint {
  double force_N[3]{};
};

TEST(InputRegistry, ReaderSeesNothingUntilAWriteThenTheValueItsSequenceAndAge) {
  InputRegistry inputs;
  InputReader<Setpoint> reader = inputs.add<Setpoint>("setpoint");
  ASSERT_TRUE(reader.bound());
  EXPECT_FALSE(reader.update());
  EXPECT_FALSE(reader.has_value());
  EXPECT_EQ(reader.stamp().sequence, 0u);
  EXPECT_EQ(reader.value().force_N[0], 0.0);

  inputs.freeze();
  InputWriter<Setpoint> writer = inputs.writer<Setpoint>("setpoint");
  writer.write({{1.0, 2.0, 3.0}}, /*written_ns=*/5'000);
  writer.write({{4.0, 5.0, 6.0}}, /*written_ns=*/7'000);
  EXPECT_EQ(writer.last_sequence(), 2u);
  EXPECT_TRUE(reader.update());  // the newest of the two
  EXPECT_TRUE(reader.has_value());
  EXPECT_EQ(reader.value().force_N[2], 6.0);
  EXPECT_EQ(reader.stamp().sequence, 2u);
  EXPECT_EQ(reader.age_ns(10'000), 3'000);
  EXPECT_FALSE(reader.update());  // nothing new: the last value holds
  EXPECT_EQ(reader.value().force_N[0], 4.0);
}

TEST(InputRegistry, LookupErrorsNameTheSlot) {
  InputRegistry inputs;
  (void)inputs.add<Setpoint>("setpoint");
  EXPECT_THROW((void)inputs.add<Setpoint>("setpoint"), std::invalid_argument);
  EXPECT_THROW((void)inputs.writer<Setpoint>("setpoint"), std::logic_error);  // not frozen yet
  inputs.freeze();
  EXPECT_THROW((void)inputs.add<double>("late"), std::logic_error);
  try {
    (void)inputs.writer<Setpoint>("setpiont");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "no input 'setpiont' (registered: setpoint)");
  }
  EXPECT_THROW((void)inputs.writer<double>("setpoint"), std::invalid_argument);  // wrong type
  EXPECT_EQ(inputs.names(), std::vector<std::string>{"setpoint"});
}

TEST(InputRegistry, OneWriterAtATimeAndTheSequenceGoesOnAcrossWriters) {
  InputRegistry inputs;
  InputReader<Setpoint> reader = inputs.add<Setpoint>("setpoint");
  inputs.freeze();
  {
    InputWriter<Setpoint> first = inputs.writer<Setpoint>("setpoint");
    first.write({{1.0, 0.0, 0.0}});
    EXPECT_THROW((void)inputs.writer<Setpoint>("setpoint"), std::logic_error);
  }
  InputWriter<Setpoint> second = inputs.writer<Setpoint>("setpoint");
  second.write({{2.0, 0.0, 0.0}});
  ASSERT_TRUE(reader.update());
  EXPECT_EQ(reader.stamp().sequence, 2u);
  EXPECT_EQ(reader.value().force_N[0], 2.0);
}

TEST(InputRegistry, ReadAndWriteDoNotAllocate) {
  InputRegistry inputs;
  InputReader<Setpoint> reader = inputs.add<Setpoint>("setpoint");
  inputs.freeze();
  InputWriter<Setpoint> writer = inputs.writer<Setpoint>("setpoint");
  AllocationCounter counter;
  for (int k = 0; k < 100; ++k) {
    writer.write({{static_cast<double>(k), 0.0, 0.0}});
    (void)reader.update();
  }
  EXPECT_EQ(counter.count(), 0u);
  EXPECT_EQ(reader.value().force_N[0], 99.0);
}

// Reads the slot "setpoint" each cycle and logs what it holds and its sequence number.
class SetpointTask final : public Task {
 public:
  const char* name() const noexcept override { return "setpoint_reader"; }
  void configure(TaskSetup& setup) override {
    input_ = setup.input_registry().add<Setpoint>("setpoint");
    force_ = setup.signals.add("force_x_N");
    sequence_ = setup.signals.add("setpoint_seq");
  }
  Status step(const CycleTime&) noexcept override {
    (void)input_.update();
    *force_ = input_.value().force_N[0];
    *sequence_ = static_cast<double>(input_.stamp().sequence);
    return Status::kOk;
  }

 private:
  InputReader<Setpoint> input_;
  double* force_ = nullptr;
  double* sequence_ = nullptr;
};

class KeepRows final : public RowSink {
 public:
  void on_row(const RowView& row) override { rows.push_back(SignalRow::copy_of(row)); }
  std::vector<SignalRow> rows;
};

class StopFlag final : public RunObserver {
 public:
  bool stop_requested() override { return stop.load(std::memory_order_acquire); }
  std::atomic<bool> stop{false};
};

// A non-RT thread writes the slot while the run reads it: write value k, wait until a logged row
// shows sequence k, write the next. The log must follow the writes exactly: every row shows the
// value of the sequence number it shows (f = 0.5 N * k), the sequence never goes back, and all
// values appear. Both clocks; the cycle must not allocate.
class InputDuringRun : public ::testing::TestWithParam<ClockKind> {};

TEST_P(InputDuringRun, LoggedValueFollowsTheWrites) {
  SetpointTask task;
  ExecutiveConfig c;
  c.clock = GetParam();
  c.duration_s = 1e6;  // ended by the stop request once every value was seen
  c.rt.lock_memory = false;
  c.rt.heap_reserve_bytes = 0;
  c.rt.priority = 0;
  Executive exec(c, {&task});
  exec.configure();
  KeepRows kept;
  exec.add_row_sink("rows", kept);
  RowConsumer& probe = exec.add_row_consumer("probe");
  const int force_col = exec.signals().index_of("force_x_N");
  const int seq_col = exec.signals().index_of("setpoint_seq");
  ASSERT_GE(force_col, 0);
  ASSERT_GE(seq_col, 0);
  InputWriter<Setpoint> writer = exec.inputs().writer<Setpoint>("setpoint");

  constexpr std::uint64_t kWrites = 20;
  StopFlag observer;
  std::uint64_t seen_all = 0;
  std::thread source([&] {
    std::uint64_t seen = 0;
    auto watch = [&](const RowView& row) {
      seen = std::max(seen, static_cast<std::uint64_t>(row.values[seq_col]));
    };
    for (std::uint64_t k = 1; k <= kWrites; ++k) {
      writer.write({{0.5 * static_cast<double>(k), 0.0, 0.0}});
      while (seen < k && !probe.closed()) {
        if (probe.drain(watch) == 0) std::this_thread::yield();
      }
    }
    seen_all = seen;
    observer.stop.store(true, std::memory_order_release);
    while (!probe.closed()) {  // a stepped run waits for every consumer: keep draining
      probe.drain(watch);
      std::this_thread::yield();
    }
    probe.drain(watch);
  });
  const RunResult r = exec.run(observer);
  source.join();

  EXPECT_EQ(r.state, State::kStopped);
  EXPECT_TRUE(r.allocation_guard_active);
  EXPECT_EQ(r.rt_allocations, 0u);
  EXPECT_EQ(r.rows_lost, 0u);
  EXPECT_EQ(seen_all, kWrites);
  ASSERT_FALSE(kept.rows.empty());
  std::uint64_t previous = 0, mismatched = 0, went_back = 0;
  std::vector<bool> appeared(kWrites + 1, false);
  for (const SignalRow& row : kept.rows) {
    const auto seq = static_cast<std::uint64_t>(row.values[static_cast<std::size_t>(seq_col)]);
    const double force = row.values[static_cast<std::size_t>(force_col)];
    if (force != 0.5 * static_cast<double>(seq)) ++mismatched;  // exact: k/2 is a double
    if (seq < previous) ++went_back;
    previous = seq;
    if (seq <= kWrites) appeared[seq] = true;
  }
  EXPECT_EQ(mismatched, 0u);
  EXPECT_EQ(went_back, 0u);
  EXPECT_EQ(previous, kWrites);
  // The writer waits for each value to be logged before the next, so none is overwritten unseen.
  for (std::uint64_t k = 1; k <= kWrites; ++k) EXPECT_TRUE(appeared[k]) << "value " << k;
}

INSTANTIATE_TEST_SUITE_P(Clocks, InputDuringRun,
                         ::testing::Values(ClockKind::kStepped, ClockKind::kRealtime),
                         [](const auto& test_info) {
                           return test_info.param == ClockKind::kStepped ? "Stepped" : "Realtime";
                         });

}  // namespace
}  // namespace moth::rt
