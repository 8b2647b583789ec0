// The push/pull scenarios' benchmarks (kind push_pull, thesis ch. 3-4), under `moth bench`:
//   moth bench cycle SCENARIO [--seconds S]     compute time per task and per cycle
//   moth bench friction [SCENARIO] [--seconds S]  virtual-mass rows vs the friction cone
//   moth bench stepping [SCENARIO] [--seconds S]  QuickStep vs dWorldStep, and dt convergence
// Every run is stepped (no sleeping), so the times are compute times on this machine as loaded;
// they go to stdout, never into a test.
#include <cstdio>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "hil/catalog/catalog.h"
#include "hil/config/reader.h"
#include "hil/humanoid/push_pull_tasks.h"
#include "hil/scenario/runner.h"
#include "tools/cli/command_errors.h"
#include "tools/cli/commands.h"

namespace moth::cli {
namespace {

struct HumanoidBenchArgs {
  std::string scenario;
  double seconds = 0.0;  // 0: the scenario's duration (cycle), or 2 s (friction, stepping)
};

hil::RunOutcome run_for(hil::Scenario& scenario, double seconds) {
  hil::RunOptions options;
  options.clock = rt::ClockKind::kStepped;
  if (seconds > 0.0) options.duration_s = seconds;
  return hil::run_scenario(scenario, options);
}

double metric_or(const rt::Metrics& m, const std::string& key, double fallback = 0.0) {
  return m.has(key) ? m.at(key) : fallback;
}

void print_times(const char* label, double p50, double p99, double p999, double max) {
  std::printf("  %-38s p50 %8.1f us  p99 %8.1f us  p99.9 %8.1f us  max %8.1f us\n", label, p50, p99,
              p999, max);
}

int bench_cycle(const HumanoidBenchArgs& args) {
  hil::Scenario scenario = hil::load_scenario(args.scenario);
  const hil::RunOutcome run = run_for(scenario, args.seconds);
  std::printf("moth bench cycle %s: %llu cycles, stepped, state %s%s\n", scenario.name.c_str(),
              static_cast<unsigned long long>(run.result.cycles),
              run.result.fault.empty() ? "ok" : "fault: ", run.result.fault.c_str());
  const auto us = [](const rt::StatsSummary& t, const char* label) {
    print_times(label, t.p50_ns * 1e-3, t.p99_ns * 1e-3, t.p999_ns * 1e-3, t.max_ns * 1e-3);
  };
  std::printf(
      "compute time per task (step() as the executive timed it; * stands in for "
      "hardware):\n");
  for (std::size_t i = 0; i < run.task_time.size(); ++i) {
    const std::string label =
        run.task_time[i].first + (scenario.tasks[i]->stands_in_for_hardware() ? " *" : "");
    us(run.task_time[i].second, label.c_str());
  }
  std::printf("per cycle:\n");
  us(run.control_time, "every task but the hardware stand-ins");
  us(run.compute_time, "whole cycle (executive)");
  const double wall_s = run.result.wall_time_s;
  std::printf("  real-time factor (stepped, stand-ins included): %.2f\n",
              wall_s > 0.0 ? run.result.sim_time_s / wall_s : 0.0);
  return run.result.fault.empty() ? 0 : 1;
}

int bench_friction(const HumanoidBenchArgs& args) {
  hil::Scenario scenario = hil::load_scenario(args.scenario);
  int shadows = 0;
  for (auto& task : scenario.tasks) {
    if (auto* g = dynamic_cast<hil::GeneratorTask*>(task.get())) {
      g->add_shadow(control::humanoid::GeneratorKind::kQpFrictionCone);
      ++shadows;
    }
  }
  if (shadows == 0) {
    std::fprintf(stderr, "moth bench friction: %s has no generator task (kind push_pull)\n",
                 args.scenario.c_str());
    return 2;
  }
  const hil::RunOutcome run = run_for(scenario, args.seconds > 0.0 ? args.seconds : 2.0);
  std::printf(
      "moth bench friction %s: %llu cycles; each cycle the cone QP (eq. 4.9) is stepped on the "
      "same input as the scenario's generator (whole generator step: rbd terms, assembly, factor, "
      "solve)\n",
      scenario.name.c_str(), static_cast<unsigned long long>(run.result.cycles));
  for (auto& task : scenario.tasks) {
    auto* g = dynamic_cast<hil::GeneratorTask*>(task.get());
    if (g == nullptr) continue;
    const std::string k = std::string("task_") + g->name();
    const double vm50 = metric_or(run.metrics, k + "_us_p50");
    const double vm99 = metric_or(run.metrics, k + "_us_p99");
    const double c50 = metric_or(run.metrics, k + "_shadow_us_p50");
    const double c99 = metric_or(run.metrics, k + "_shadow_us_p99");
    std::printf(
        "  %-20s virtual mass p50 %7.1f us p99 %7.1f us | cone p50 %7.1f us p99 %7.1f us "
        "| ratio p50 %.2f p99 %.2f (thesis 1.64) | cone failures %.0f\n",
        g->name(), vm50, vm99, c50, c99, vm50 > 0 ? c50 / vm50 : 0.0, vm99 > 0 ? c99 / vm99 : 0.0,
        metric_or(run.metrics, std::string(g->name()) + "_shadow_failures"));
  }
  return run.result.fault.empty() ? 0 : 1;
}

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Replaces the first line containing `key` (after its indentation) with `line`; false if none.
bool replace_line(std::string& text, const std::string& key, const std::string& line) {
  std::size_t at = text.find("\n" + key);
  if (at == std::string::npos) return false;
  const std::size_t end = text.find('\n', at + 1);
  text.replace(at + 1, end - at - 1, line);
  return true;
}

int bench_stepping(const HumanoidBenchArgs& args) {
  struct Variant {
    const char* label;
    const char* stepper;
    const char* period;
  };
  const Variant variants[] = {
      {"quick 50 it, 1 ms (shipped)", "  stepper: {kind: quick, quick_iterations: 50}", "0.001"},
      {"quick 50 it, 0.5 ms", "  stepper: {kind: quick, quick_iterations: 50}", "0.0005"},
      {"quick 200 it, 1 ms", "  stepper: {kind: quick, quick_iterations: 200}", "0.001"},
      {"quick 200 it, 0.5 ms", "  stepper: {kind: quick, quick_iterations: 200}", "0.0005"},
      {"dWorldStep, 1 ms", "  stepper: {kind: exact}", "0.001"},
      {"dWorldStep, 0.5 ms", "  stepper: {kind: exact}", "0.0005"},
  };
  const std::string original = read_text(args.scenario);
  if (original.find("\n  stepper:") == std::string::npos) {
    std::fprintf(stderr, "moth bench stepping: %s has no world.stepper line to vary\n",
                 args.scenario.c_str());
    return 2;
  }
  const std::string dir = args.scenario.substr(0, args.scenario.find_last_of('/') + 1);
  const char* keys[] = {"object_transported_m", "object_max_tilt_rad",  "push_foot_slip_m",
                        "pull_foot_slip_m",     "min_cond_push_N",      "min_cond_pull_N",
                        "avg_norm_torque_push", "avg_norm_torque_pull", "qp_failures",
                        "real_time_factor"};
  std::printf("moth bench stepping %s, %.2f s each\n%-30s", args.scenario.c_str(),
              args.seconds > 0 ? args.seconds : 2.0, "variant");
  for (const char* k : keys) std::printf(" %14.14s", k);
  std::printf("\n");
  for (const Variant& v : variants) {
    std::string text = original;
    replace_line(text, "  stepper:", v.stepper);
    replace_line(text, "  period_s:", std::string("  period_s: ") + v.period);
    // Next to the original, so its relative paths still resolve.
    const std::string path = dir + ".moth-bench-stepping.yaml";
    std::ofstream(path) << text;
    hil::Scenario scenario = hil::load_scenario(path);
    std::remove(path.c_str());
    const hil::RunOutcome run = run_for(scenario, args.seconds > 0 ? args.seconds : 2.0);
    std::printf("%-30s", v.label);
    for (const char* k : keys) {
      if (run.metrics.has(k)) {
        std::printf(" %14.6g", run.metrics.at(k));
      } else {
        std::printf(" %14s", "-");
      }
    }
    std::printf("%s\n", run.result.fault.empty() ? "" : "  (fault)");
    std::fflush(stdout);
  }
  return 0;
}

void with_errors(int (*fn)(const HumanoidBenchArgs&), const HumanoidBenchArgs& args) {
  run_reporting_errors("bench", [&] { return fn(args); });
}

}  // namespace

void add_humanoid_bench_commands(CLI::App& bench) {
  auto args = std::make_shared<HumanoidBenchArgs>();
  const std::string two_robot_qp = "config/scenarios/push-pull-2robots-qp.yaml";
  CLI::App* cycle = bench.add_subcommand(
      "cycle", "Compute time per task and per cycle (p50/p99/p99.9/max) of a scenario, stepped");
  cycle->add_option("scenario", args->scenario, "Scenario file (YAML)")->required();
  cycle->add_option("--seconds", args->seconds, "Simulated time (default: the file's duration)");
  cycle->callback([args] { with_errors(&bench_cycle, *args); });

  CLI::App* friction = bench.add_subcommand(
      "friction",
      "QP with the virtual-mass friction rows vs the approximated friction cone, same cycles");
  friction->add_option("scenario", args->scenario,
                       "push_pull scenario (default: " + two_robot_qp + ")");
  friction->add_option("--seconds", args->seconds, "Simulated time (default 2)");
  friction->callback([args, two_robot_qp] {
    if (args->scenario.empty()) args->scenario = two_robot_qp;
    with_errors(&bench_friction, *args);
  });

  CLI::App* stepping = bench.add_subcommand(
      "stepping", "A push_pull scenario's metrics under QuickStep and dWorldStep, at 1 and 0.5 ms");
  stepping->add_option("scenario", args->scenario,
                       "push_pull scenario (default: " + two_robot_qp + ")");
  stepping->add_option("--seconds", args->seconds, "Simulated time per variant (default 2)");
  stepping->callback([args, two_robot_qp] {
    if (args->scenario.empty()) args->scenario = two_robot_qp;
    with_errors(&bench_stepping, *args);
  });
}

}  // namespace moth::cli
