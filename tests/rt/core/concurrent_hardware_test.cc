// ExecutiveConfig::concurrent_hardware: a hardware stand-in that steps_concurrently() steps on a
// thread of its own beside the other tasks. A controller writes its cycle number, a plant reads
// it: sequentially the plant sees the same cycle's value, concurrently the previous cycle's (one
// period of command latency, as a rig latches at the next SYNC), always through before_step,
// taken on the cycle thread; the plant's output published in after_step reaches the controller of
// the next cycle either way. Also: the step runs on another thread, nothing is allocated on
// either thread, and a fault in the concurrent step ends the run in a safe stop naming the task.
#include <gtest/gtest.h>
#include <sched.h>

#include <atomic>
#include <chrono>
#include <cstdint>
#include <stdexcept>
#include <string>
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

// At cycle 5, each task of the pair marks that it entered its step and waits (at most 1 s) for
// the other's mark: only steps that really overlap both see the other's.
struct Rendezvous {
  std::atomic<bool> controller_in{false}, plant_in{false};
  bool controller_saw_plant{false}, plant_saw_controller{false};
  static bool await(const std::atomic<bool>& flag) {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(1);
    while (!flag.load(std::memory_order_acquire)) {
      if (std::chrono::steady_clock::now() > deadline) return false;
    }
    return true;
  }
};

class ControllerTask final : public Task {
 public:
  explicit ControllerTask(Channel& channel, Rendezvous* meet = nullptr,
                          std::int64_t fault_at_cycle = -1)
      : channel_(channel), meet_(meet), fault_at_cycle_(fault_at_cycle) {}
  const char* name() const noexcept override { return "controller"; }
  void configure(TaskSetup& setup) override { seen_ = setup.signals.add("measurement_seen"); }
  Status step(const CycleTime& t) noexcept override {
    if (meet_ != nullptr && t.cycle == 5) {
      meet_->controller_in.store(true, std::memory_order_release);
      meet_->controller_saw_plant = Rendezvous::await(meet_->plant_in);
    }
    *seen_ = static_cast<double>(channel_.measurement);
    if (t.cycle < measurements.size()) measurements[t.cycle] = channel_.measurement;
    channel_.command = static_cast<std::int64_t>(t.cycle);
    if (static_cast<std::int64_t>(t.cycle) == fault_at_cycle_) {
      fault_.set("test fault beside the concurrent step");
      return Status::kFault;
    }
    return Status::kOk;
  }
  std::vector<std::int64_t> measurements = std::vector<std::int64_t>(2000, -2);

 private:
  Channel& channel_;
  Rendezvous* meet_;
  std::int64_t fault_at_cycle_;
  double* seen_{nullptr};
};

class PlantTask final : public Task {
 public:
  explicit PlantTask(Channel& channel, std::int64_t fault_at_cycle = -1, bool concurrent = true,
                     Rendezvous* meet = nullptr)
      : channel_(channel), fault_at_cycle_(fault_at_cycle), concurrent_(concurrent), meet_(meet) {}
  const char* name() const noexcept override { return "plant"; }
  bool stands_in_for_hardware() const noexcept override { return true; }
  bool steps_concurrently() const noexcept override { return concurrent_; }
  void configure(TaskSetup& setup) override { stepped_on_ = setup.signals.add("command_stepped"); }
  void before_step(const CycleTime&) noexcept override {
    input_ = channel_.command;
    hook_thread_ok = hook_thread_ok && std::this_thread::get_id() == cycle_thread_;
  }
  void prepare_thread() override {
    prepared_on = std::this_thread::get_id();
    if (throw_in_prepare) throw std::runtime_error("test: no ODE thread data");
  }
  Status step(const CycleTime& t) noexcept override {
    if (t.cycle == 0) step_thread = std::this_thread::get_id();
    if (t.cycle < cpus.size()) cpus[t.cycle] = sched_getcpu();
    if (meet_ != nullptr && t.cycle == 5) {
      meet_->plant_in.store(true, std::memory_order_release);
      meet_->plant_saw_controller = Rendezvous::await(meet_->controller_in);
    }
    *stepped_on_ = static_cast<double>(input_);
    if (t.cycle < commands.size()) commands[t.cycle] = input_;
    output_ = input_;
    if (static_cast<std::int64_t>(t.cycle) == hang_at_cycle) {
      std::this_thread::sleep_for(std::chrono::milliseconds(2200));  // past the 2 s timeout
    }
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
  void stop(const CycleTime&) noexcept override { ++stops; }
  [[nodiscard]] std::thread::id cycle_thread() const { return cycle_thread_; }
  std::vector<std::int64_t> commands = std::vector<std::int64_t>(2000, -2);
  std::vector<int> cpus = std::vector<int>(2000, -2);  // sched_getcpu() in each step
  std::thread::id step_thread;
  std::thread::id prepared_on;
  bool hook_thread_ok{true};
  std::int64_t hang_at_cycle{-1};
  bool throw_in_prepare{false};
  int stops{0};

 private:
  Channel& channel_;
  std::int64_t fault_at_cycle_;
  bool concurrent_;
  Rendezvous* meet_;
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

// A controller and a plant on one channel, run to the end by an executive that is kept (stats).
struct Pair {
  explicit Pair(bool concurrent, double duration_s = 0.05)
      : exec(config(concurrent, duration_s), {&controller, &plant}) {}
  RunResult run() {
    RunObserver quiet;
    return exec.run(quiet);
  }
  Channel channel;
  ControllerTask controller{channel};
  PlantTask plant{channel};
  Executive exec;
};

TEST(ConcurrentHardware, SequentialPlantStepsOnTheSameCyclesCommand) {
  Pair pair(false);
  const RunResult r = pair.run();
  const PlantTask& plant = pair.plant;
  const ControllerTask& controller = pair.controller;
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
  Pair pair(true);
  const RunResult r = pair.run();
  const PlantTask& plant = pair.plant;
  const ControllerTask& controller = pair.controller;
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
  EXPECT_EQ(plant.prepared_on, plant.step_thread);  // its per-thread set-up where it steps
  EXPECT_EQ(r.rt_allocations, 0u);
  // Both tasks timed every running cycle; the control time leaves the stand-in out.
  const CycleStats& stats = pair.exec.stats();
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

// The two steps overlap in time: at cycle 5 each waits for the other to have entered its step,
// which only a step on another thread can satisfy for the task that steps first.
TEST(ConcurrentHardware, ThePlantStepsWhileTheOthersStep) {
  for (const bool concurrent : {true, false}) {
    Channel channel;
    Rendezvous meet;
    ControllerTask controller(channel, &meet);
    PlantTask plant(channel, -1, true, &meet);
    Executive exec(config(concurrent, 0.01), {&controller, &plant});
    RunObserver quiet;
    const RunResult r = exec.run(quiet);
    ASSERT_EQ(r.state, State::kStopped) << r.fault;
    EXPECT_EQ(meet.controller_saw_plant, concurrent);  // sequentially: waited 1 s in vain
    EXPECT_TRUE(meet.plant_saw_controller);  // sequentially the controller's step came first
  }
}

// A fault on the cycle thread while the plant steps beside it: the plant's step is waited for,
// the run ends in a safe stop naming the faulty task, and the plant never stepped again.
TEST(ConcurrentHardware, AFaultBesideTheConcurrentStepEndsInASafeStop) {
  Channel channel;
  ControllerTask controller(channel, nullptr, 9);
  PlantTask plant(channel);
  Executive exec(config(true, 1.0), {&controller, &plant});
  RunObserver quiet;
  const RunResult r = exec.run(quiet);
  EXPECT_EQ(r.state, State::kFault);
  EXPECT_NE(r.fault.find("cycle 9 (t=0.009 s): controller: test fault beside the concurrent step"),
            std::string::npos)
      << r.fault;
  EXPECT_EQ(plant.commands[9], 8);    // cycle 9's step ran, on cycle 8's command
  EXPECT_EQ(plant.commands[10], -2);  // and none after it
}

// A concurrent step that does not end within 2 s is a fault: the run ends in a safe stop, and the
// task, still stepping on the hardware thread, is left alone (no safe-stop calls on it).
TEST(ConcurrentHardware, AHungConcurrentStepIsAFaultAndTheTaskIsLeftAlone) {
  Pair pair(true, 1.0);
  pair.plant.hang_at_cycle = 3;
  const RunResult r = pair.run();
  EXPECT_EQ(r.state, State::kFault);
  EXPECT_NE(r.fault.find("cycle 3 (t=0.003 s): plant: hardware thread: step not done within 2 s"),
            std::string::npos)
      << r.fault;
  EXPECT_EQ(pair.plant.stops, 0);
  EXPECT_LT(r.cycles, 20u);
}

// rt.hardware_cpu pins the hardware thread under the real-time clock (the cycle thread keeps
// rt.cpu): every concurrent step runs on that CPU, and the set-up report says so.
TEST(ConcurrentHardware, TheHardwareThreadStepsOnItsCpuUnderTheRealtimeClock) {
  cpu_set_t allowed;
  ASSERT_EQ(sched_getaffinity(0, sizeof(allowed), &allowed), 0);
  int cpu = -1;
  for (int c = 0; c < CPU_SETSIZE; ++c) {
    if (CPU_ISSET(c, &allowed)) cpu = c;  // the last CPU this process may use
  }
  ASSERT_GE(cpu, 0);
  ExecutiveConfig c = config(true, 0.05);
  c.clock = ClockKind::kRealtime;
  c.rt.priority = 0;  // SCHED_OTHER: the test needs no privilege
  c.rt.lock_memory = false;
  c.rt.heap_reserve_bytes = 0;
  c.rt.hardware_cpu = cpu;
  c.overrun_policy = OverrunPolicy::kLate;  // a late cycle (TSan, a loaded machine) skips no slot
  Channel channel;
  ControllerTask controller{channel};
  PlantTask plant{channel};
  Executive exec(c, {&controller, &plant});
  RunObserver quiet;
  const RunResult r = exec.run(quiet);
  ASSERT_EQ(r.state, State::kStopped) << r.fault;
  ASSERT_GE(r.cycles, 40u);
  for (std::size_t k = 0; k < 40; ++k) EXPECT_EQ(plant.cpus[k], cpu) << "cycle " << k;
  bool reported = false;
  for (const RtStepResult& s : r.rt_setup.steps) {
    if (s.step == "hardware-thread cpu-affinity") {
      reported = true;
      EXPECT_TRUE(s.ok) << s.detail;
      EXPECT_EQ(s.detail, "cpu " + std::to_string(cpu));
    }
  }
  EXPECT_TRUE(reported);
}

// What a concurrent task's prepare_thread() throws on the hardware thread is an error of run(),
// before the first cycle, naming what went wrong (not a termination of the process).
TEST(ConcurrentHardware, ASetUpFailureOnTheHardwareThreadIsAnErrorOfRun) {
  Pair pair(true);
  pair.plant.throw_in_prepare = true;
  try {
    (void)pair.run();
    FAIL() << "run() returned";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(
                  "executive: the hardware thread's set-up failed: test: no ODE thread data"),
              std::string::npos)
        << e.what();
  }
  EXPECT_EQ(pair.plant.commands[0], -2);  // never stepped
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
