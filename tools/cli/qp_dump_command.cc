// moth qp dump SCENARIO [--seconds S] [--first N] [--every K] [--out DIR]
// Runs a push_pull scenario (or a combined one holding it) stepped, each QP generator recording
// the exact QP of cycles 0..N-1 and every K-th after them, whatever its status (an infeasible
// instance is recorded with its status: an upstream solver must find it infeasible too), and
// writes DIR/<scenario>-<robot>.qpd per generator. `moth qp bench FILE` replays one.
#include <cstdio>
#include <exception>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "control/qp/replay.h"
#include "hil/catalog/catalog.h"
#include "hil/humanoid/push_pull_tasks.h"
#include "hil/scenario/runner.h"
#include "tools/cli/command_errors.h"
#include "tools/cli/commands.h"

namespace moth::cli {
namespace {

struct QpDumpOptions {
  std::string scenario;
  double seconds{2.0};
  int first{2};
  int every{500};
  std::string out{"."};
};

int run_dump(const QpDumpOptions& o) {
  hil::Scenario scenario = hil::load_scenario(o.scenario);
  const auto cycles = static_cast<int>(
      o.seconds / (static_cast<double>(scenario.executive.period_ns) * 1e-9) + 0.5);
  // The configure-time step is cycle 0 of the generator, so the run's cycles are 1..cycles.
  const int capacity = o.first + (o.every > 0 ? (cycles + 1) / o.every + 1 : 0);
  const control::humanoid::DumpSchedule schedule{o.first, o.every, capacity};
  std::vector<hil::GeneratorTask*> generators;
  for (auto& task : scenario.tasks) {
    auto* g = dynamic_cast<hil::GeneratorTask*>(task.get());
    if (g == nullptr) continue;
    try {
      g->record_qps(schedule);
      generators.push_back(g);
    } catch (const std::invalid_argument& e) {
      std::fprintf(stderr, "moth qp dump: skipped %s\n", e.what());
    }
  }
  if (generators.empty()) {
    std::fprintf(stderr, "moth qp dump: %s has no QP generator (kind push_pull, a QP kind)\n",
                 o.scenario.c_str());
    return 2;
  }
  hil::RunOptions options;
  options.clock = rt::ClockKind::kStepped;
  options.duration_s = o.seconds;
  const hil::RunOutcome run = hil::run_scenario(scenario, options);
  if (!run.result.fault.empty()) {
    std::fprintf(stderr, "moth qp dump: the run ended in a fault: %s\n", run.result.fault.c_str());
  }
  std::filesystem::create_directories(o.out);
  char comment[256];
  std::snprintf(comment, sizeof(comment),
                "%s (stepped, ODE plant), generator cycles 0-%d and every %d-th, %.3f s",
                scenario.name.c_str(), o.first - 1, o.every, o.seconds);
  for (const hil::GeneratorTask* g : generators) {
    std::string robot = g->name();
    robot = robot.substr(robot.find('_') + 1);  // generator_<robot>
    const std::string path = o.out + "/" + scenario.name + "-" + robot + ".qpd";
    const std::size_t written = g->write_qps(path, comment);
    int infeasible = 0;
    for (const auto& instance : control::qp::read_dump(path)) {
      if (instance.has_solution && instance.status != control::qp::QpStatus::kOptimal) ++infeasible;
    }
    std::printf("%s: %zu instances, %d not optimal as recorded\n", path.c_str(), written,
                infeasible);
  }
  return run.result.fault.empty() ? 0 : 1;
}

}  // namespace

void add_qp_dump_command(CLI::App& qp) {
  auto o = std::make_shared<QpDumpOptions>();
  CLI::App* dump = qp.add_subcommand(
      "dump", "Record a push_pull scenario's QPs (every status) as .qpd files, one per robot");
  dump->add_option("scenario", o->scenario, "Scenario file (YAML)")->required();
  dump->add_option("--seconds", o->seconds, "Simulated time (default 2)")
      ->check(CLI::PositiveNumber);
  dump->add_option("--first", o->first, "Record the first N generator cycles (default 2)")
      ->check(CLI::NonNegativeNumber);
  dump->add_option("--every", o->every, "Then every K-th cycle (default 500; 0: none)")
      ->check(CLI::NonNegativeNumber);
  dump->add_option("--out", o->out, "Output folder (default .)");
  dump->callback([o] { run_reporting_errors("qp dump", [&] { return run_dump(*o); }); });
}

}  // namespace moth::cli
