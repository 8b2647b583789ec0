// moth_bench_humanoid_friction: the thesis' claim (§3.2.3, §4.2.2, summary of ch. 3) that the
// friction constraint through the virtual foot mass (eq. 4.10-4.11: rows on phi_ddot) solves
// about 1.64x faster than the approximated friction cone (eq. 4.9: m coefficients rho_i >= 0 per
// foot as extra variables and 3 equality rows per foot). Both generators see the same cycles:
// the virtual-mass QP closes the loop (kinematic plant, a pull from standing, where friction is
// active) and the cone QP is stepped on the same input every cycle. Reported per variant: the
// whole step and the solve alone (the recorded problems replayed warm through QpSolver), p50 /
// p99 in us, and the ratios cone / virtual mass.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "control/humanoid/generator.h"
#include "control/humanoid/offline_loop.h"
#include "control/qp/replay.h"
#include "control/rbd/urdf_loader.h"

namespace {

namespace hum = moth::control::humanoid;
namespace qp = moth::control::qp;

std::string robot_path(int robot) {
  const std::filesystem::path root =
      std::filesystem::path(__FILE__).parent_path().parent_path().parent_path();
  return (root / "config" / "robots" / (robot == 0 ? "hrp2.urdf" : "hrp2a.urdf")).string();
}

constexpr int kCycles = 1000;

double percentile(std::vector<double> v, double f) {
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<std::size_t>(f * v.size()))];
}

void BM_FrictionConstraint(benchmark::State& state) {
  const int robot = static_cast<int>(state.range(0));
  const double offset = state.range(1) == 0 ? 0.025 : -0.025;
  auto config_of = [&](hum::GeneratorKind kind) {
    hum::GeneratorConfig c;
    c.kind = kind;
    c.hand_ref_from_command = true;
    c.hand_ref_offset_m = hum::Vector3(offset, 0.0, 0.0);
    c.dump = hum::DumpSchedule{kCycles, 0, kCycles};
    return c;
  };
  const moth::control::rbd::Model robot_model =
      moth::control::rbd::load_urdf_file(robot_path(robot));
  const hum::GeneratorModel vm =
      hum::make_generator_model(robot_model, config_of(hum::GeneratorKind::kQp));
  const hum::GeneratorModel cone =
      hum::make_generator_model(robot_model, config_of(hum::GeneratorKind::kQpFrictionCone));
  std::vector<double> step_vm, step_cone;
  double solve_vm_p50 = 0, solve_vm_p99 = 0, solve_cone_p50 = 0, solve_cone_p99 = 0;
  int failures = 0;
  for (auto _ : state) {
    hum::GeneratorData d_vm(vm), d_cone(cone);
    hum::GeneratorIn in(vm);
    hum::GeneratorOut out_vm(vm), out_cone(cone);
    hum::standing_posture(vm, in);
    hum::KinematicPlant plant(vm);
    for (int k = 0; k < kCycles; ++k) {
      const auto t0 = std::chrono::steady_clock::now();
      hum::step(vm, d_vm, in, out_vm);
      const auto t1 = std::chrono::steady_clock::now();
      hum::step(cone, d_cone, in, out_cone);
      const auto t2 = std::chrono::steady_clock::now();
      step_vm.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count());
      step_cone.push_back(std::chrono::duration<double, std::micro>(t2 - t1).count());
      plant.step(vm, out_vm, in);
    }
    failures += static_cast<int>(out_vm.failures + out_cone.failures);
    // Solve alone: replay what each generator recorded (same cycles), warm, 3 passes.
    d_vm.recorder.write("/tmp/moth_friction_bench_vm.qpd", "friction bench");
    d_cone.recorder.write("/tmp/moth_friction_bench_cone.qpd", "friction bench");
    qp::ReplayOptions options;
    options.repeat = 3;
    const qp::ReplayReport r_vm =
        qp::replay(qp::read_dump("/tmp/moth_friction_bench_vm.qpd"), options);
    const qp::ReplayReport r_cone =
        qp::replay(qp::read_dump("/tmp/moth_friction_bench_cone.qpd"), options);
    solve_vm_p50 = r_vm.median_us;
    solve_vm_p99 = r_vm.p99_us;
    solve_cone_p50 = r_cone.median_us;
    solve_cone_p99 = r_cone.p99_us;
    failures += r_vm.failures + r_cone.failures;
  }
  std::filesystem::remove("/tmp/moth_friction_bench_vm.qpd");
  std::filesystem::remove("/tmp/moth_friction_bench_cone.qpd");
  const double s_vm = percentile(step_vm, 0.5), s_cone = percentile(step_cone, 0.5);
  state.counters["step_vm_p50_us"] = s_vm;
  state.counters["step_cone_p50_us"] = s_cone;
  state.counters["step_vm_p99_us"] = percentile(step_vm, 0.99);
  state.counters["step_cone_p99_us"] = percentile(step_cone, 0.99);
  state.counters["solve_vm_p50_us"] = solve_vm_p50;
  state.counters["solve_cone_p50_us"] = solve_cone_p50;
  state.counters["ratio_step_p50"] = s_cone / s_vm;
  state.counters["ratio_solve_p50"] = solve_cone_p50 / solve_vm_p50;
  state.counters["failures"] = failures;
  std::printf(
      "%s %s: virtual mass vs cone: step p50 %.1f / %.1f us (ratio %.2f), solve p50 %.1f / %.1f "
      "us (ratio %.2f), solve p99 %.1f / %.1f us; thesis: 1.64\n",
      vm.robot.name.c_str(), offset > 0 ? "push" : "pull", s_vm, s_cone, s_cone / s_vm,
      solve_vm_p50, solve_cone_p50, solve_cone_p50 / solve_vm_p50, solve_vm_p99, solve_cone_p99);
}

// robot (0 hrp2, 1 hrp2a), direction (0 push, 1 pull).
BENCHMARK(BM_FrictionConstraint)
    ->Args({0, 1})
    ->Args({1, 0})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
