// ExecutiveConfig::concurrent_hardware: a hardware stand-in that steps_concurrently() steps on a
// thread of its own beside the other tasks. A controller writes its cycle number, a plant reads
// it: sequentially the plant sees the same cycle's value, concurrently the previous cycle's (one
// period of command latency, as a rig latches at the next SYNC), always through before_step,
// taken on the cycle thread; the plant's output published in after_step reaches the controller of
// the next cycle either way. Also: the step runs on another thread, nothing is allocated on
// either thread, and a fault in the concurrent step ends the run in a safe stop naming the task.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdint>
#include <thread>
#include <vector>

#include "rt/core/alloc_guard.h"
#include "rt/core/cycle_stats.h"
#include "rt/core/executive.h"

namespace moth::rt {
namespace {

// What the controller and the plant exchange (the channel a scenario's tasks share).
struct Channel {
  std::int64_t command{-1};      // written by the controller's step: its cycle
  std::int64_t measurement{-1};  // published by the plant's after_step: the command it stepped on
};

class ControllerTask final : public Task {
 public:
  explicit ControllerTask(Channel& channel) : channel_(channel) {}
  const char* name() const noexcept override { return "controller"; }
  void configure(TaskSetup& setup) override { seen_ = setup.signals.add("measurement_seen"); }
  Status step(const CycleTime& t) noexcept override {
    *seen_ = static_cast<double>(channel_.measurement);
    measurements[t.cycle] = channel_.measurement;
    channel_.command = static_cast<std::int64_t>(t.cycle);
    return Status::kOk;
  }
  std::vector<std::int64_t> measurements = std::vector<std::int64_t>(100, -2);

 private:
  Channel& channel_;
  double* seen_{nullptr};
};

class PlantTask final : public Task {
 public:
  explicit PlantTask(Channel& channel, std::int64_t fault_at_cycle = -1, bool concurrent = true)
      : channel_(channel), fault_at_cycle_(fault_at_cycle), concurrent_(concurrent) {}
  const char* name() const noexcept override { return "plant"; }
  bool stands_in_for_hardware() const noexcept override { return true; }
  bool steps_concurrently() const noexcept override { return concurrent_; }
  void configure(TaskSetup& setup) override { stepped_on_ = setup.signals.add("command_stepped"); }
  void before_step(const CycleTime&) noexcept override {
    input_ = channel_.command;
    hook_thread_ok = hook_thread_ok && std::this_thread::get_id() == cycle_thread_;
  }
  Status step(const CycleTime& t) noexcept override {
    if (t.cycle == 0) step_thread = std::this_thread::get_id();
    *stepped_on_ = static_cast<double>(input_);
    commands[t.cycle] = input_;
    output_ = input_;
    if (static_cast<std::int64_t>(t.cycle) == fault_at_cycle_) {
      fault_.set("test fault in the concurrent step");
      return Status::kFault;
    }
    return Status::kOk;
  }
  void after_step(const CycleTime&) noexcept override {
    channel_.measurement = output_;
    hook_thread_ok = hook_thread_ok && std::this_thread::get_id() == cycle_thread_;
  }
  Status start(const CycleTime&) noexcept override {
    cycle_thread_ = std::this_thread::get_id();
    return Status::kOk;
  }
  [[nodiscard]] std::thread::id cycle_thread() const { return cycle_thread_; }
  std::vector<std::int64_t> commands = std::vector<std::int64_t>(100, -2);
  std::thread::id step_thread;
  bool hook_thread_ok{true};

 private:
  Channel& channel_;
  std::int64_t fault_at_cycle_;
  bool concurrent_;
  std::int64_t input_{-1}, output_{-1};
  std::thread::id cycle_thread_;
  double* stepped_on_{nullptr};
};

ExecutiveConfig config(bool concurrent, double duration_s = 0.05) {
  ExecutiveConfig c;
  c.clock = ClockKind::kStepped;
  c.duration_s = duration_s;
  c.concurrent_hardware = concurrent;
  return c;
}

TEST(ConcurrentHardware, SequentialPlantStepsOnTheSameCyclesCommand) {
  Channel channel;
  ControllerTask controller(channel);
  PlantTask plant(channel);
  Executive exec(config(false), {&controller, &plant});
  RunObserver quiet;
  const RunResult r = exec.run(quiet);
  ASSERT_EQ(r.state, State::kStopped) << r.fault;
  for (std::int64_t k = 0; k < 50; ++k) {
    const auto i = static_cast<std::size_t>(k);
    EXPECT_EQ(plant.commands[i], k);
    EXPECT_EQ(controller.measurements[i], k - 1);  // the plant's last step, one cycle back
  }
  EXPECT_TRUE(plant.hook_thread_ok);
}

TEST(ConcurrentHardware, ConcurrentPlantStepsOnThePreviousCommandOnAnotherThread) {
  ASSERT_TRUE(allocation_hook_installed());
  Channel channel;
  ControllerTask controller(channel);
  PlantTask plant(channel);
  Executive exec(config(true), {&controller, &plant});
  RunObserver quiet;
  const RunResult r = exec.run(quiet);
  ASSERT_EQ(r.state, State::kStopped) << r.fault;
  EXPECT_EQ(r.cycles, 51u);          // 50 running cycles, then the safe stop's one
  EXPECT_EQ(plant.commands[0], -1);  // nothing written before the first cycle
  for (std::int64_t k = 1; k < 50; ++k) {
    const auto i = static_cast<std::size_t>(k);
    EXPECT_EQ(plant.commands[i], k - 1);
    EXPECT_EQ(controller.measurements[i], k - 2);  // published after the previous cycle's step
  }
  EXPECT_TRUE(plant.hook_thread_ok);  // before_step and after_step on the cycle thread
  EXPECT_NE(plant.step_thread, plant.cycle_thread());
  EXPECT_EQ(r.rt_allocations, 0u);
  // Both tasks timed every running cycle; the control time leaves the stand-in out.
  const CycleStats& stats = exec.stats();
  EXPECT_EQ(summarize(stats.task_time[0]).count, 50u);
  EXPECT_EQ(summarize(stats.task_time[1]).count, 50u);
  EXPECT_EQ(summarize(stats.control_time).count, 50u);
}

TEST(ConcurrentHardware, AFaultInTheConcurrentStepEndsInASafeStopNamingTheTask) {
  Channel channel;
  ControllerTask controller(channel);
  PlantTask plant(channel, 7);
  Executive exec(config(true, 1.0), {&controller, &plant});
  RunObserver quiet;
  const RunResult r = exec.run(quiet);
  EXPECT_EQ(r.state, State::kFault);
  EXPECT_NE(r.fault.find("cycle 7"), std::string::npos) << r.fault;
  EXPECT_NE(r.fault.find("plant: test fault in the concurrent step"), std::string::npos) << r.fault;
  EXPECT_LT(r.cycles, 20u);
}

// The flag moves only the stand-ins that say steps_concurrently(): one that does not steps in
// its place on the cycle thread, on the same cycle's command, as without the flag.
TEST(ConcurrentHardware, TheFlagMovesOnlyStandInsThatAsked) {
  Channel channel;
  ControllerTask controller(channel);
  PlantTask plant(channel, -1, false);
  Executive exec(config(true), {&controller, &plant});
  RunObserver quiet;
  const RunResult r = exec.run(quiet);
  ASSERT_EQ(r.state, State::kStopped) << r.fault;
  for (std::int64_t k = 0; k < 50; ++k) {
    EXPECT_EQ(plant.commands[static_cast<std::size_t>(k)], k);
  }
  EXPECT_EQ(plant.step_thread, plant.cycle_thread());
}

}  // namespace
}  // namespace moth::rt
