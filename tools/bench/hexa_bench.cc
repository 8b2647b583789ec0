// moth_bench_hexa: per-cycle cost of the HEXA table's kinematics: the closed-form IK (six
// cranks), FK warm-started from the previous cycle's solution (the RT use: a small motion per
// cycle), FK from the home pose to a workspace corner (a cold start), and the crank-rate Jacobian.
#include <benchmark/benchmark.h>

#include <cmath>

#include "drivers/hexa/hexa_kinematics.h"

namespace {

using namespace moth::drivers;

// A pose on a slow circular motion (radius 20 mm, yaw and roll of 3 deg), at phase s (rad).
HexaPose pose_on_circle(const HexaGeometry& geometry, double s) {
  HexaPose pose = geometry.home;
  pose.p_BP_m += Eigen::Vector3d(0.02 * std::cos(s), 0.02 * std::sin(s), 0.005 * std::sin(2 * s));
  const Eigen::Vector3d dphi_rad(0.05 * std::sin(s), 0.0, 0.05 * std::cos(s));
  pose.R_BP = Eigen::AngleAxisd(dphi_rad.norm(), dphi_rad.normalized()).toRotationMatrix();
  return pose;
}

void BM_InverseKinematics(benchmark::State& state) {
  const HexaGeometry geometry = make_symmetric_hexa_geometry();
  const HexaPose pose = pose_on_circle(geometry, 0.3);
  CrankAngles angles_rad;
  for (auto _ : state) {
    benchmark::DoNotOptimize(inverse_kinematics(geometry, pose, angles_rad));
    benchmark::DoNotOptimize(angles_rad);
  }
}
BENCHMARK(BM_InverseKinematics);

// One 1 kHz cycle of the circle at 1 rad/s: the pose moves ~2e-5 m per cycle.
void BM_ForwardKinematicsWarmStart(benchmark::State& state) {
  const HexaGeometry geometry = make_symmetric_hexa_geometry();
  constexpr int kCycles = 1000;
  static CrankAngles angles_rad[kCycles];
  for (int k = 0; k < kCycles; ++k) {
    (void)inverse_kinematics(geometry, pose_on_circle(geometry, 1e-3 * k), angles_rad[k]);
  }
  HexaPose estimate = pose_on_circle(geometry, 0.0);
  int k = 0;
  long iterations = 0;
  for (auto _ : state) {
    const FkResult result = forward_kinematics(geometry, angles_rad[k], estimate);
    iterations += result.iterations;
    benchmark::DoNotOptimize(estimate);
    k = (k + 1) % kCycles;
    if (k == 0) estimate = pose_on_circle(geometry, 0.0);
  }
  state.counters["newton_steps"] =
      benchmark::Counter(static_cast<double>(iterations), benchmark::Counter::kAvgIterations);
}
BENCHMARK(BM_ForwardKinematicsWarmStart);

// From home to (+30 mm, -30 mm, +30 mm, 5 deg, -5 deg, 5 deg): the worst start the round-trip
// test uses.
void BM_ForwardKinematicsFromHome(benchmark::State& state) {
  const HexaGeometry geometry = make_symmetric_hexa_geometry();
  HexaPose target = geometry.home;
  target.p_BP_m += Eigen::Vector3d(0.03, -0.03, 0.03);
  const Eigen::Vector3d dphi_rad = 0.0872664626 * Eigen::Vector3d(1, -1, 1);
  target.R_BP = Eigen::AngleAxisd(dphi_rad.norm(), dphi_rad.normalized()).toRotationMatrix();
  CrankAngles angles_rad;
  (void)inverse_kinematics(geometry, target, angles_rad);
  long iterations = 0;
  for (auto _ : state) {
    HexaPose estimate = geometry.home;
    const FkResult result = forward_kinematics(geometry, angles_rad, estimate);
    iterations += result.iterations;
    benchmark::DoNotOptimize(estimate);
  }
  state.counters["newton_steps"] =
      benchmark::Counter(static_cast<double>(iterations), benchmark::Counter::kAvgIterations);
}
BENCHMARK(BM_ForwardKinematicsFromHome);

void BM_CrankRateJacobian(benchmark::State& state) {
  const HexaGeometry geometry = make_symmetric_hexa_geometry();
  const HexaPose pose = pose_on_circle(geometry, 0.3);
  CrankAngles angles_rad;
  (void)inverse_kinematics(geometry, pose, angles_rad);
  HexaMatrix6 J;
  for (auto _ : state) {
    benchmark::DoNotOptimize(crank_rate_jacobian(geometry, pose, angles_rad, J));
    benchmark::DoNotOptimize(J);
  }
}
BENCHMARK(BM_CrankRateJacobian);

}  // namespace

BENCHMARK_MAIN();
