// The push/pull ODE world (plant/ode/push_pull_world.h) with two robots (HRP-2A pushing,
// HRP-2 pulling), a 200 kg box, four hand welds and the foot contacts, stepped at 1 ms under a
// known push on the box: microseconds per step for each stepper variant, and the real-time
// factor (1 ms / step time) as a counter. tests/plant/ode/push_pull_stepping_test checks what
// each variant computes against dWorldStep; this only measures how long it takes.
#include <benchmark/benchmark.h>

#include <string>

#include "plant/ode/push_pull_world.h"
#include "tests/plant/ode/push_pull_support.h"

namespace {

namespace ode = moth::plant::ode;

void run(benchmark::State& state, ode::Stepper kind, int iterations) {
  ode::PushPullWorldModel model = ode::testing::two_robot_model(200.0);
  model.stepper.kind = kind;
  model.stepper.quick_iterations = iterations;
  ode::PushPullWorld world(model);
  constexpr double kDt = 1e-3;
  for (int k = 0; k < 200; ++k) world.step(kDt);  // settle, size ODE's arenas
  world.set_object_external_force(Eigen::Vector3d(1800.0, 0.0, 0.0),
                                  Eigen::Vector3d(-0.3, 0.0, -0.3));
  for (auto _ : state) {
    world.step(kDt);
    benchmark::DoNotOptimize(world.object_data().pose.p_W.x());
  }
  // Real-time factor: simulated time over wall time (1 / (us per step / 1000)).
  state.counters["rt_factor"] = benchmark::Counter(kDt * static_cast<double>(state.iterations()),
                                                   benchmark::Counter::kIsRate);
}

void BM_DWorldStep(benchmark::State& state) { run(state, ode::Stepper::kExact, 1); }
void BM_QuickStep(benchmark::State& state) {
  run(state, ode::Stepper::kQuick, static_cast<int>(state.range(0)));
}

}  // namespace

BENCHMARK(BM_DWorldStep)->Unit(benchmark::kMicrosecond)->MinTime(2.0);
BENCHMARK(BM_QuickStep)
    ->Arg(20)
    ->Arg(50)
    ->Arg(100)
    ->Arg(200)
    ->Unit(benchmark::kMicrosecond)
    ->MinTime(1.0);

BENCHMARK_MAIN();
