// moth bench rt [--seconds S]: wake-up latency of the executive's loop against a bare
// clock_nanosleep loop, interleaved in the same run so both see the same machine.
//
// The executive runs the demo scenario's tasks with a small compute load; the bare loop only
// sleeps to absolute deadlines and reads the clock. Both threads get the same RT set-up. They run
// in alternating blocks of 0.5 s, never at the same time. The bare loop is the platform's own
// limit; the figure of merit is the ratio of the executive's p99.9 to the bare loop's (goal <= 1.1).
#include <cstdio>
#include <memory>
#include <string>
#include <thread>

#include "hil/config/reader.h"
#include "hil/demo/demo_scenario.h"
#include "rt/core/cycle_clock.h"
#include "rt/core/cycle_stats.h"
#include "rt/core/executive.h"
#include "rt/core/rt_setup.h"
#include "tools/cli/commands.h"

namespace moth::cli {
namespace {

struct BenchArgs {
  double seconds = 10.0;
  double busy_us = 20.0;
  int priority = 80;
  int cpu = -1;
};

void accumulate(rt::HistogramSnapshot& into, const rt::HistogramSnapshot& from) {
  if (from.count == 0) return;
  for (std::size_t i = 0; i < into.counts.size(); ++i) into.counts[i] += from.counts[i];
  into.min_ns = into.count == 0 ? from.min_ns : std::min(into.min_ns, from.min_ns);
  into.max_ns = into.count == 0 ? from.max_ns : std::max(into.max_ns, from.max_ns);
  into.count += from.count;
  into.sum_ns += from.sum_ns;
}

// The bare loop: clock_nanosleep to absolute deadlines, nothing else.
void bare_block(const rt::RtSetupConfig& rt_config, std::int64_t period_ns, std::uint64_t cycles,
                rt::LogHistogram& latency, rt::RtSetupReport& report) {
  std::thread thread([&] {
    report = rt::prepare_this_thread(rt_config);
    std::int64_t deadline = (rt::monotonic_now_ns() / period_ns + 2) * period_ns;
    for (std::uint64_t i = 0; i < cycles; ++i) {
      rt::sleep_until_ns(deadline);
      latency.record(rt::monotonic_now_ns() - deadline);
      deadline += period_ns;
    }
  });
  thread.join();
}

void print(const char* label, const rt::StatsSummary& s, std::uint64_t overruns, std::uint64_t missed) {
  std::printf("  %-10s n=%-8llu p50 %8.1f us   p99 %8.1f us   p99.9 %8.1f us   max %8.1f us   overruns %llu   missed %llu\n",
              label, static_cast<unsigned long long>(s.count), s.p50_ns * 1e-3, s.p99_ns * 1e-3,
              s.p999_ns * 1e-3, s.max_ns * 1e-3, static_cast<unsigned long long>(overruns),
              static_cast<unsigned long long>(missed));
}

int bench_rt(const BenchArgs& args) {
  rt::ExecutiveConfig config;
  config.clock = rt::ClockKind::kRealtime;
  config.overrun_policy = rt::OverrunPolicy::kSkip;
  config.rt.priority = args.priority;
  config.rt.cpu = args.cpu;
  const double block_s = 0.5;
  config.duration_s = block_s;
  const auto block_cycles = static_cast<std::uint64_t>(block_s * 1e9 / static_cast<double>(config.period_ns));

  const rt::RtSetupReport process = rt::prepare_process(config.rt);
  rt::HistogramSnapshot exec_all, bare_all;
  std::uint64_t exec_overruns = 0, exec_missed = 0;
  rt::RtSetupReport thread_report;
  const int blocks = std::max(2, static_cast<int>(args.seconds / block_s));
  std::fprintf(stderr, "moth bench rt: %d blocks of %.1f s, alternating executive (demo tasks, %.0f us load) and bare loop\n",
               blocks, block_s, args.busy_us);
  for (int b = 0; b < blocks; ++b) {
    if (b % 2 == 0) {
      auto doc = hil::config::Document::parse(
          "kind: demo\nduration_s: 1\nload: {busy_us: " + std::to_string(args.busy_us) + "}\n", "bench");
      auto root = doc.root();
      hil::Scenario scenario;
      (void)root.string("kind");
      (void)root.number("duration_s");
      hil::build_demo_scenario(root, doc, scenario);
      root.done();
      doc.throw_if_errors();
      std::vector<rt::Task*> tasks;
      for (auto& t : scenario.tasks) tasks.push_back(t.get());
      rt::Executive executive(config, tasks);
      rt::RunObserver quiet;
      const rt::RunResult r = executive.run(quiet);
      thread_report = r.rt_setup;
      rt::HistogramSnapshot s;
      executive.stats().wakeup_latency.snapshot(s);
      accumulate(exec_all, s);
      exec_overruns += executive.stats().overruns.load();
      exec_missed += executive.stats().missed_slots.load();
    } else {
      rt::LogHistogram latency;
      rt::RtSetupReport ignored;
      bare_block(config.rt, config.period_ns, block_cycles, latency, ignored);
      rt::HistogramSnapshot s;
      latency.snapshot(s);
      accumulate(bare_all, s);
    }
    std::fprintf(stderr, "\r  block %d/%d", b + 1, blocks);
  }
  std::fprintf(stderr, "\n");
  for (const auto& step : process.steps) {
    std::printf("  rt-setup %-15s %s %s\n", step.step.c_str(), step.skipped ? "skipped" : (step.ok ? "ok" : "FAILED"),
                step.detail.c_str());
  }
  for (const auto& step : thread_report.steps) {
    if (step.step == "mlockall" || step.step == "heap-reserve") continue;
    std::printf("  rt-setup %-15s %s %s\n", step.step.c_str(), step.skipped ? "skipped" : (step.ok ? "ok" : "FAILED"),
                step.detail.c_str());
  }
  std::printf("wake-up latency (actual minus deadline), 1 kHz, %.1f s each:\n", blocks / 2 * block_s);
  const rt::StatsSummary exec = rt::summarize(exec_all);
  const rt::StatsSummary bare = rt::summarize(bare_all);
  print("executive", exec, exec_overruns, exec_missed);
  print("bare", bare, 0, 0);
  const double ratio = bare.p999_ns > 0 ? exec.p999_ns / bare.p999_ns : 0.0;
  std::printf("ratio p99.9 executive/bare: %.3f (goal <= 1.1)\n", ratio);
  return 0;
}

}  // namespace

void add_bench_command(CLI::App& app) {
  CLI::App* bench = app.add_subcommand("bench", "Benchmarks of the platform and the executive");
  bench->require_subcommand(1);
  auto args = std::make_shared<BenchArgs>();
  CLI::App* rt_cmd = bench->add_subcommand("rt", "Executive loop vs bare clock_nanosleep loop wake-up latency");
  rt_cmd->add_option("--seconds", args->seconds, "Total run time (split evenly between the two loops)")
      ->check(CLI::PositiveNumber);
  rt_cmd->add_option("--load-us", args->busy_us, "Compute load per executive cycle, in microseconds");
  rt_cmd->add_option("--priority", args->priority, "SCHED_FIFO priority of both loops (0: none)");
  rt_cmd->add_option("--cpu", args->cpu, "CPU to pin both loops to (-1: none)");
  rt_cmd->callback([args] {
    const int code = bench_rt(*args);
    if (code != 0) throw CLI::RuntimeError(code);
  });
  add_humanoid_bench_commands(*bench);
}

}  // namespace moth::cli
