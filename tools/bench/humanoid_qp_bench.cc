// moth_bench_humanoid_qp: one robot's motion-generator step (control/humanoid) at 1 kHz on
// HRP-2 (30 DOF) and HRP-2A (32 DOF): rbd terms, assembly, structured factor and solve. The
// sequence is a push or a pull from standing (p_r = FK(phi_ref) +- 0.025 m, §4.3.1) closed by
// the kinematic plant of offline_loop.h, 1000 cycles; every step is timed on its own and the
// counters give p50 / p99 / max in us (target: p99 <= 100 us for the QP), the mean iteration
// count and the solve failures. Arguments: robot (0 hrp2, 1 hrp2a), kind, direction, warm.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <filesystem>
#include <string>
#include <vector>

#include "control/humanoid/generator.h"
#include "control/humanoid/offline_loop.h"
#include "control/rbd/urdf_loader.h"

namespace {

namespace hum = moth::control::humanoid;

std::string robot_path(int robot) {
  const std::filesystem::path root =
      std::filesystem::path(__FILE__).parent_path().parent_path().parent_path();
  return (root / "config" / "robots" / (robot == 0 ? "hrp2.urdf" : "hrp2a.urdf")).string();
}

constexpr int kCycles = 1000;

// This thread's CPU time: on the shared build machine the wall clock includes preemption by
// other jobs; the CPU time of the step does not (both are reported).
double thread_cpu_us() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) * 1e6 + static_cast<double>(t.tv_nsec) * 1e-3;
}

void BM_HumanoidStep(benchmark::State& state) {
  hum::GeneratorConfig config;
  config.kind = static_cast<hum::GeneratorKind>(state.range(1));
  config.hand_ref_from_command = true;
  config.hand_ref_offset_m = hum::Vector3(state.range(2) == 0 ? 0.025 : -0.025, 0.0, 0.0);
  config.warm_start = state.range(3) != 0;
  config.structured_factor = state.range(4) != 0;
  const hum::GeneratorModel model = hum::make_generator_model(
      moth::control::rbd::load_urdf_file(robot_path(static_cast<int>(state.range(0)))), config);
  std::vector<double> times_us, cpu_us;
  times_us.reserve(kCycles * 8);
  cpu_us.reserve(kCycles * 8);
  long iterations = 0, solves = 0;
  std::uint64_t failures = 0;
  for (auto _ : state) {
    hum::GeneratorData data(model);
    hum::GeneratorIn in(model);
    hum::GeneratorOut out(model);
    hum::standing_posture(model, in);
    hum::KinematicPlant plant(model);
    for (int k = 0; k < kCycles; ++k) {
      const double c0 = thread_cpu_us();
      const auto t0 = std::chrono::steady_clock::now();
      hum::step(model, data, in, out);
      const auto t1 = std::chrono::steady_clock::now();
      cpu_us.push_back(thread_cpu_us() - c0);
      benchmark::DoNotOptimize(out.phi_ref.data());
      times_us.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count());
      iterations += out.iterations;
      ++solves;
      plant.step(model, out, in);
    }
    failures += out.failures;
  }
  std::sort(times_us.begin(), times_us.end());
  const auto at = [&](double f) {
    return times_us[std::min(times_us.size() - 1, static_cast<std::size_t>(f * times_us.size()))];
  };
  state.counters["p50_us"] = at(0.5);
  state.counters["p99_us"] = at(0.99);
  std::sort(cpu_us.begin(), cpu_us.end());
  state.counters["cpu_p50_us"] = cpu_us[cpu_us.size() / 2];
  state.counters["cpu_p99_us"] = cpu_us[std::min(cpu_us.size() - 1, cpu_us.size() * 99 / 100)];
  state.counters["max_us"] = times_us.back();
  state.counters["iter_mean"] = static_cast<double>(iterations) / static_cast<double>(solves);
  state.counters["failures"] = static_cast<double>(failures);
  state.SetLabel(std::string(model.robot.name) + " " + hum::generator_kind_name(config.kind) +
                 (state.range(2) == 0 ? " push" : " pull") +
                 (config.warm_start ? " warm" : " cold") +
                 (config.structured_factor ? " structured" : " dense-H"));
}

// robot, kind (0 qp, 1 qp-nojt, 2 qp-cone, 3 pd), direction (0 push, 1 pull), warm, structured.
BENCHMARK(BM_HumanoidStep)
    ->Args({0, 0, 1, 1, 1})
    ->Args({1, 0, 0, 1, 1})
    ->Args({0, 0, 1, 0, 1})
    ->Args({1, 0, 0, 0, 1})
    ->Args({0, 0, 1, 1, 0})
    ->Args({1, 0, 0, 1, 0})
    ->Args({1, 1, 0, 1, 1})
    ->Args({0, 2, 1, 1, 1})
    ->Args({1, 3, 0, 1, 1})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(3);

}  // namespace

BENCHMARK_MAIN();
