// moth_bench_qp: the dense QP solver on random control-loop sequences of the anchor shapes.
//
// Anchors (README.md of control/qp): n = 36, 48 general rows plus bounds, ~29 active, H changing
// each tick (qpmad 101 µs, DAQP 29 µs median; DAQP 3.6 µs with H fixed and warm start), and
// TSID's n = 60 with 36 equalities and 40 inequalities (0.25–0.27 ms).
// Each benchmark iteration solves the next tick of a slowly varying sequence; every solve is
// timed on its own, and the counters report median, p99 and max per solve in µs, plus the mean
// iteration count and active-set size. Google Benchmark's own time is the mean.
#include <benchmark/benchmark.h>

#include <Eigen/Cholesky>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <vector>

#include "control/qp/random_qp.h"
#include "control/qp/solver.h"
#include "control/qp/structured_hessian.h"

namespace {

using moth::control::qp::QpInstance;
using moth::control::qp::QpResult;
using moth::control::qp::QpSettings;
using moth::control::qp::QpSolver;
using moth::control::qp::QpStatus;
using moth::control::qp::RandomQpSequence;
using moth::control::qp::RandomQpShape;
using moth::control::qp::WarmStart;

constexpr int kTicks = 1000;

RandomQpShape shape_of(int n, int m_eq, int m_in, bool bounds, bool fixed) {
  RandomQpShape s;
  s.n = n;
  s.m_eq = m_eq;
  s.m_in = m_in;
  s.bounds = bounds;
  s.active_fraction = 0.5;
  s.condition = 1e3;
  s.fixed_hessian = fixed;
  s.fixed_constraints = fixed;
  return s;
}

std::vector<QpInstance> make_ticks(const RandomQpShape& shape) {
  const RandomQpSequence seq(shape, 2024);
  std::vector<QpInstance> ticks(kTicks);
  Eigen::VectorXd x_star;
  std::vector<std::int8_t> active_star;
  for (int k = 0; k < kTicks; ++k)
    seq.make(k, ticks[static_cast<std::size_t>(k)], x_star, active_star);
  return ticks;
}

void report(benchmark::State& state, std::vector<double>& times_us, double iterations,
            double active, int failures) {
  std::sort(times_us.begin(), times_us.end());
  const auto at = [&](double f) {
    return times_us[std::min(times_us.size() - 1, static_cast<std::size_t>(f * times_us.size()))];
  };
  state.counters["median_us"] = at(0.5);
  state.counters["p99_us"] = at(0.99);
  state.counters["max_us"] = times_us.back();
  state.counters["iters"] = iterations / static_cast<double>(times_us.size());
  state.counters["active"] = active / static_cast<double>(times_us.size());
  state.counters["failures"] = failures;
}

// args: n, m_eq, m_in, bounds, warm, fixed (H and constraint matrices constant)
void BM_Solve(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const int m_eq = static_cast<int>(state.range(1));
  const int m_in = static_cast<int>(state.range(2));
  const bool bounds = state.range(3) != 0;
  const bool warm = state.range(4) != 0;
  const bool fixed = state.range(5) != 0;
  const std::vector<QpInstance> ticks = make_ticks(shape_of(n, m_eq, m_in, bounds, fixed));
  QpSolver solver;
  solver.reserve(n, m_eq, m_in);
  QpResult result;
  result.reserve(n, m_eq, m_in);
  QpSettings settings;
  settings.warm_start = warm ? WarmStart::kFromWorkingSet : WarmStart::kCold;
  std::vector<double> times_us;
  times_us.reserve(1 << 20);
  double iterations = 0.0, active = 0.0;
  int failures = 0;
  std::size_t k = 0;
  for (auto _ : state) {
    if (k == ticks.size()) {  // wrap: restart the sequence untimed, as a loop would at start-up
      state.PauseTiming();
      k = 0;
      settings.hessian_unchanged = false;
      (void)solver.solve(ticks[0].view(), QpSettings{}, result);
      ++k;
      state.ResumeTiming();
    }
    const QpInstance& q = ticks[k++];
    const auto t0 = std::chrono::steady_clock::now();
    const QpStatus status = solver.solve(q.view(), settings, result);
    const auto t1 = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(result.x.data());
    if (times_us.size() < times_us.capacity()) {
      times_us.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count());
    }
    iterations += result.iterations;
    active += result.active_count;
    failures += status != QpStatus::kOptimal;
    // From the second tick on, a fixed-H sequence may promise the solver what it knows.
    settings.hessian_unchanged = fixed;
    settings.constraints_unchanged = fixed;
  }
  report(state, times_us, iterations, active, failures);
}

void solve_args(benchmark::internal::Benchmark* b) {
  b->ArgNames({"n", "meq", "min", "bounds", "warm", "fixedH"});
  for (const int warm : {0, 1}) {
    b->Args({36, 0, 48, 1, warm, 0});     // anchor: qpmad / DAQP, H changing
    b->Args({36, 0, 48, 1, warm, 1});     // anchor: DAQP, H (and A) fixed
    b->Args({60, 36, 40, 0, warm, 0});    // anchor: TSID
    b->Args({120, 10, 250, 1, warm, 0});  // the largest size the tests cover
  }
  b->Unit(benchmark::kMicrosecond);
}
BENCHMARK(BM_Solve)->Apply(solve_args);

// Factorisation paths for the humanoid Hessian H = (D M)ᵀ(D M) + CᵀC (M a mass matrix, D
// diagonal, C a few task rows): forming H and factorising it, or the structured inverse factor.
void BM_HessianFactor(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const bool structured = state.range(1) != 0;
  const int k = 4;
  Eigen::MatrixXd G = Eigen::MatrixXd::Random(n, n);
  const Eigen::MatrixXd M = G * G.transpose() + n * Eigen::MatrixXd::Identity(n, n);
  const Eigen::VectorXd d = Eigen::VectorXd::Random(n).cwiseAbs().array() + 0.1;
  const Eigen::MatrixXd C = Eigen::MatrixXd::Random(k, n);
  moth::control::qp::StructuredHessianFactor factor;
  factor.reserve(n, k);
  Eigen::MatrixXd H(n, n), J0(n, n), DM(n, n);
  Eigen::LLT<Eigen::MatrixXd> llt(n);
  for (auto _ : state) {
    if (structured) {
      if (!factor.compute(M, d, C, J0)) state.SkipWithError("factorisation failed");
      benchmark::DoNotOptimize(J0.data());
    } else {
      // What a caller without the structure does: form H, and the solver factorises it
      // (Cholesky + triangular inverse, as QpSolver does; Eigen's LLT stands in here).
      DM.noalias() = d.asDiagonal() * M;
      H.noalias() = DM.transpose() * DM;
      H.noalias() += C.transpose() * C;
      llt.compute(H);
      J0.setIdentity();
      llt.matrixU().solveInPlace(J0);
      benchmark::DoNotOptimize(J0.data());
    }
  }
}
BENCHMARK(BM_HessianFactor)
    ->ArgNames({"n", "structured"})
    ->Args({36, 0})
    ->Args({36, 1})
    ->Args({60, 0})
    ->Args({60, 1})
    ->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
