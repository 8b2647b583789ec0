// moth_bench_teleop: per-cycle cost of the teleoperation pieces (thesis ch. 2), and of one whole
// hils2 cycle: the 9 tasks of kind space_hil (earth side, uplink, slave law, HIL payload,
// compensation, tables, slave rig, downlink, metrics), stepped as the executive does.
//   cd <source tree> && moth_bench_teleop   (or MOTH_SOURCE_DIR=<source tree> moth_bench_teleop)
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <string>

#include "control/delay/delay_line.h"
#include "control/teleop/earth_side.h"
#include "control/teleop/slave_arm_law.h"
#include "hil/catalog/catalog.h"
#include "hil/space/teleop_tasks.h"
#include "rt/core/signal_log.h"

namespace {

using namespace moth;
using control::Vector6;

Vector6 xyz(double v) { return (Vector6() << v, v, v, 0, 0, 0).finished(); }

void BM_SlaveArmLaw(benchmark::State& state) {
  control::SlaveArmLawModel model;
  model.force_scale = Vector6::Constant(10.0);
  model.force_feedback_gain = xyz(1.0 / 1400.0);
  model.coupling_gain = xyz(0.08);
  model.damping = xyz(0.3);
  control::SlaveArmLawData data;
  control::SlaveArmLawIn in;
  in.master_force_delayed_W_N = xyz(1.4);
  in.measured_wrench_W_N = xyz(7.0);
  control::SlaveArmLawOut out;
  for (auto _ : state) {
    control::slave_velocity_command(model, data, in, out);
    benchmark::DoNotOptimize(out);
  }
}
BENCHMARK(BM_SlaveArmLaw);

void BM_EarthSide(benchmark::State& state) {
  control::EarthSideModel model;
  model.arm.force_scale = Vector6::Constant(10.0);
  model.arm.force_feedback_gain = xyz(1.0 / 1400.0);
  model.arm.damping = xyz(0.3);
  model.contact.stiffness = xyz(746000.0);
  model.contact.damping = xyz(1000.0);
  model.payload = control::make_virtual_payload_model(
      4500.0, Eigen::Vector3d(67.22, 68.42, 68.46).asDiagonal());
  control::EarthSideData data;
  control::reset(data, control::Pose6::Zero());
  for (auto _ : state) {
    benchmark::DoNotOptimize(control::step_earth_side(model, data, xyz(1.4), 0.001));
  }
}
BENCHMARK(BM_EarthSide);

void BM_DelayLine5s(benchmark::State& state) {
  control::DelayLine<hil::UplinkSample> line;
  line.configure(5.0, 0.001, hil::UplinkSample{});
  hil::UplinkSample in;
  for (auto _ : state) {
    in.master_force_W_N(0) += 1.0;
    benchmark::DoNotOptimize(line.push(in));
  }
}
BENCHMARK(BM_DelayLine5s);

// One cycle of config/scenarios/hils2.yaml (all tasks, signals written, no logging thread).
void BM_Hils2Cycle(benchmark::State& state) {
  // Run from the source tree, or set MOTH_SOURCE_DIR.
  const char* root = std::getenv("MOTH_SOURCE_DIR");
  hil::Scenario scenario = hil::load_scenario(std::string(root != nullptr ? root : ".") +
                                              "/config/scenarios/hils2.yaml");
  rt::SignalRegistry signals;
  rt::TaskSetup setup{signals, 0.001};
  for (auto& task : scenario.tasks) task->configure(setup);
  rt::CycleTime time{0, 0.0, 0.001};
  for (auto& task : scenario.tasks) (void)task->start(time);
  for (auto _ : state) {
    for (auto& task : scenario.tasks) {
      if (task->step(time) != rt::Status::kOk) state.SkipWithError(task->fault_reason());
    }
    ++time.cycle;  // past the script's end the operator holds 0 and the loop keeps running
    time.time_s = 0.001 * static_cast<double>(time.cycle);
  }
}
BENCHMARK(BM_Hils2Cycle);

}  // namespace

BENCHMARK_MAIN();
