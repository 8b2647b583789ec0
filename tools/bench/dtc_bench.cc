// moth_bench_dtc: per-cycle cost of the space HIL loop's dtc pieces: one payload step, the
// delay-time compensation (the payload integrated 7.6 ms ahead: 8 steps), one table-servo step
// (8 axes), and one identification fit (non-RT, the calibration's report).
#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

#include "control/dtc/delay_compensation.h"
#include "control/dtc/delay_identification.h"
#include "control/payload/payload_dynamics.h"
#include "plant/rig/table_servo.h"

namespace {

using namespace moth;

control::PayloadModel payload_4500() {
  control::PayloadModel model;
  model.mass_kg = 4500.0;
  model.inertia_B_kgm2 = Eigen::Vector3d(67.22, 68.42, 68.46).asDiagonal();
  return model;
}

void BM_PayloadStep(benchmark::State& state) {
  const control::PayloadModel model = payload_4500();
  control::PayloadState s;
  s.w_WB_B_radps << 0.01, 0.02, 0.03;
  control::Wrench w;
  w.force_W_N << 10, 0, 0;
  w.torque_W_Nm << 0, 0.1, 0;
  for (auto _ : state) {
    control::step_payload(model, s, w, 0.001);
    benchmark::DoNotOptimize(s);
  }
}
BENCHMARK(BM_PayloadStep);

void BM_CompensationPredict7ms(benchmark::State& state) {
  const control::PayloadModel payload = payload_4500();
  control::PayloadState s;
  s.v_WB_W_mps << 0.01, 0, 0;
  s.w_WB_B_radps << 0.01, 0.02, 0.03;
  control::Wrench w;
  w.force_W_N << 10, 0, 0;
  control::DelayCompensationModel model;
  model.enabled = true;
  model.delay_s = 0.00757;
  model.hexa_delay_s = 0.003;
  control::TableCommand out;
  for (auto _ : state) {
    control::table_command(model, payload, s, w, out);
    benchmark::DoNotOptimize(out);
  }
}
BENCHMARK(BM_CompensationPredict7ms);

void BM_TableServoStep(benchmark::State& state) {
  plant::TableServoModel model;
  model.xy_response.transport_delay_s = 0.002;
  model.xy_response.dynamics = plant::ServoResponseModel::Dynamics::kSecondOrder;
  model.xy_response.natural_frequency_hz = 40;
  model.xy_response.damping_ratio = 0.7;
  model.hexa_response.transport_delay_s = 0.002;
  model.hexa_response.dynamics = plant::ServoResponseModel::Dynamics::kFirstOrder;
  model.hexa_response.time_constant_s = 0.001;
  plant::TableServo servo;
  servo.configure(model, 0.001);
  control::Pose6 command = control::Pose6::Zero();
  long k = 0;
  for (auto _ : state) {
    command(0) = 0.01 * std::sin(1e-3 * static_cast<double>(++k));
    if (servo.step(command) != rt::Status::kOk) state.SkipWithError(servo.fault_reason());
    benchmark::DoNotOptimize(servo.actual_pose());
  }
}
BENCHMARK(BM_TableServoStep);

void BM_IdentifyDelay20s(benchmark::State& state) {
  // 20 s chirp through 3 samples of delay and a first-order lag; 61 candidate delays.
  const int n = 20000;
  std::vector<double> u(n), y(n, 0.0);
  for (int k = 0; k < n; ++k) {
    const double t = k * 1e-3;
    u[k] = 0.002 * std::sin(2 * M_PI * (0.2 * t + 0.5 * 7.8 / 20.0 * t * t));
  }
  const double a = std::exp(-1.0);
  for (int k = 4; k < n; ++k) y[k] = a * y[k - 1] + (1 - a) * u[k - 4];
  control::DelayFitOptions options;
  options.max_delay_samples = 60;
  for (auto _ : state) {
    benchmark::DoNotOptimize(control::identify_delay(u, y, 1e-3, options));
  }
}
BENCHMARK(BM_IdentifyDelay20s)->Unit(benchmark::kMillisecond);

}  // namespace
BENCHMARK_MAIN();
