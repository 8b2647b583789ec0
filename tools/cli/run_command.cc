// moth run SCENARIO.yaml [--clock stepped|realtime] [--duration S] [--out DIR] [--require-rt]
//          [--no-dds] [--dds-config FILE|XML] [--dds-domain N] [--dds-topics FILE]
//          [--can IF[,IF...]]   the rig's buses on SocketCAN, in the rig file's bus order
//          [--refuse-rig-mismatch]   refuse a delay file identified on another rig
#include <atomic>
#include <csignal>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "hil/catalog/catalog.h"
#include "hil/dds/run_session.h"
#include "hil/scenario/runner.h"
#include "hil/space/rig_backend_factory.h"
#include "hil/space/rig_identity.h"
#include "tools/cli/commands.h"

namespace moth::cli {
namespace {

std::atomic<bool> g_stop_requested{false};

extern "C" void on_stop_signal(int /*signal*/) {
  // Only an atomic store: the executive sees it and performs a safe stop.
  g_stop_requested.store(true, std::memory_order_relaxed);
}

std::string default_out_dir(const std::string& scenario_name) {
  char stamp[32];
  const std::time_t now = std::time(nullptr);
  std::strftime(stamp, sizeof(stamp), "%Y%m%d-%H%M%S", std::localtime(&now));
  std::string base = "runs/" + scenario_name + "-" + stamp;
  std::string dir = base;
  for (int i = 2; std::filesystem::exists(dir); ++i) dir = base + "-" + std::to_string(i);
  return dir;
}

struct RunArgs {
  std::string scenario;
  std::string clock;
  double duration_s = -1.0;
  std::string out_dir;
  bool require_rt = false;
  bool quiet = false;
  bool no_dds = false;
  bool refuse_rig_mismatch = false;
  hil::dds::DdsRunOptions dds;
  std::vector<std::string> can;
};

int run(const RunArgs& args) {
  hil::Scenario scenario;
  // --can: the rig back-end `can` by default, on these interfaces (hil/space/README.md).
  hil::set_rig_can_interfaces(args.can);
  try {
    scenario = hil::load_scenario(args.scenario);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  }
  for (const hil::ScenarioWarning& w : scenario.warnings) {
    const bool refused = args.refuse_rig_mismatch && w.key == hil::kDelayRecordRigMismatch;
    std::fprintf(stderr, "moth run: %s [%s]: %s\n", refused ? "error" : "warning", w.key.c_str(),
                 w.message.c_str());
    if (refused) {
      std::fprintf(stderr, "moth run: refused (--refuse-rig-mismatch)\n");
      return 2;
    }
  }
  hil::RunOptions options;
  if (args.clock == "stepped") options.clock = rt::ClockKind::kStepped;
  if (args.clock == "realtime") options.clock = rt::ClockKind::kRealtime;
  if (args.duration_s > 0) options.duration_s = args.duration_s;
  options.require_rt = args.require_rt;
  options.out_dir = args.out_dir.empty() ? default_out_dir(scenario.name) : args.out_dir;
  options.show_progress = !args.quiet;
  options.stop_flag = &g_stop_requested;

  // DDS publication (hil/dds/README.md): every configuration error is found before the run.
  std::unique_ptr<hil::dds::DdsRunSession> dds;
  if (!args.no_dds) {
    try {
      dds = std::make_unique<hil::dds::DdsRunSession>(args.dds);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "moth run: %s\n", e.what());
      return 2;
    }
    options.before_run = [&dds](rt::Executive& executive) { dds->attach(executive); };
    options.after_run = [&dds] { dds->detach(); };
  }

  struct sigaction action {};
  action.sa_handler = on_stop_signal;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);

  const rt::ClockKind clock = options.clock.value_or(scenario.executive.clock);
  std::fprintf(stderr, "moth run: %s (%s, %s clock, %.3f s at %.0f Hz) -> %s\n",
               scenario.name.c_str(), scenario.kind.c_str(),
               clock == rt::ClockKind::kStepped ? "stepped" : "realtime",
               options.duration_s.value_or(scenario.executive.duration_s),
               1e9 / static_cast<double>(scenario.executive.period_ns), options.out_dir.c_str());

  hil::RunOutcome outcome;
  try {
    outcome = hil::run_scenario(scenario, options);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "moth run: %s\n", e.what());
    return 2;
  }
  const rt::RunResult& r = outcome.result;
  if (dds) dds->finish(r);
  for (const auto& step : r.rt_setup.steps) {
    if (!step.ok && !step.skipped) {
      std::fprintf(stderr, "warning: RT set-up step %s failed: %s\n", step.step.c_str(),
                   step.detail.c_str());
    }
  }
  std::printf("scenario   %s\n", scenario.name.c_str());
  std::printf("state      %s%s\n", rt::to_string(r.state),
              g_stop_requested.load() ? " (stop requested by signal)" : "");
  if (!r.fault.empty()) std::printf("fault      %s\n", r.fault.c_str());
  std::printf("cycles     %llu (sim %.3f s, wall %.3f s, real-time factor %.2fx)\n",
              static_cast<unsigned long long>(r.cycles), r.sim_time_s, r.wall_time_s,
              r.wall_time_s > 0 ? r.sim_time_s / r.wall_time_s : 0.0);
  if (clock == rt::ClockKind::kRealtime) {
    const auto& w = outcome.wakeup_latency;
    std::printf(
        "latency    p50 %.1f us  p99 %.1f us  p99.9 %.1f us  max %.1f us  overruns %llu  missed "
        "%llu\n",
        w.p50_ns * 1e-3, w.p99_ns * 1e-3, w.p999_ns * 1e-3, w.max_ns * 1e-3,
        static_cast<unsigned long long>(outcome.overruns),
        static_cast<unsigned long long>(outcome.missed_slots));
  }
  const auto& c = outcome.compute_time;
  std::printf("compute    p50 %.1f us  p99 %.1f us  max %.1f us\n", c.p50_ns * 1e-3,
              c.p99_ns * 1e-3, c.max_ns * 1e-3);
  bool simulated_plant = false;
  for (const auto& task : scenario.tasks) simulated_plant |= task->stands_in_for_hardware();
  if (simulated_plant) {
    const auto& k = outcome.control_time;
    std::printf(
        "control    p50 %.1f us  p99 %.1f us  max %.1f us  (every task but the simulated "
        "plant)\n",
        k.p50_ns * 1e-3, k.p99_ns * 1e-3, k.max_ns * 1e-3);
  }
  std::printf("log        %llu rows, %llu lost; RT allocations %llu%s\n",
              static_cast<unsigned long long>(r.rows_logged),
              static_cast<unsigned long long>(r.rows_lost),
              static_cast<unsigned long long>(r.rt_allocations),
              r.allocation_guard_active ? "" : " (allocation guard not linked)");
  if (dds) dds->print_summary(stdout);
  if (!outcome.metrics.entries().empty()) {
    std::printf("metrics\n");
    for (const auto& [key, value] : outcome.metrics.entries())
      std::printf("  %-28s %.6g\n", key.c_str(), value);
  }
  std::printf("wrote      %s/summary.json, %s/log.csv\n", options.out_dir.c_str(),
              options.out_dir.c_str());
  if (r.state == rt::State::kFault) return 1;
  if (r.rows_lost > 0 || r.rt_allocations > 0) return 1;  // nothing may be lost or allocated
  return 0;
}

}  // namespace

void add_run_command(CLI::App& app) {
  auto args = std::make_shared<RunArgs>();
  CLI::App* cmd = app.add_subcommand("run", "Run a scenario (e.g. config/scenarios/hils2.yaml)");
  // No CLI::ExistingFile check: load_scenario reports a missing file like every other bad input
  // (file: cannot open the file (no such file)), with status 2.
  cmd->add_option("scenario", args->scenario, "Scenario file (YAML)")->required();
  cmd->add_option("--can", args->can,
                  "The rig's CAN buses on these SocketCAN interfaces, in the rig file's bus order "
                  "(back-end can; default: the in-process emulated rig)")
      ->delimiter(',');
  cmd->add_option("--clock", args->clock,
                  "stepped: one period per cycle, no sleep; realtime: 1 kHz wall clock")
      ->check(CLI::IsMember({"stepped", "realtime"}));
  cmd->add_option("--duration", args->duration_s, "Run length in seconds (overrides the file)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--out", args->out_dir,
                  "Output folder for summary.json and log.csv (default: runs/NAME-TIME)");
  cmd->add_flag("--require-rt", args->require_rt,
                "A failed RT set-up step is an error, not a warning");
  cmd->add_flag("--refuse-rig-mismatch", args->refuse_rig_mismatch,
                "Refuse to start when the compensation's delay file was identified on another "
                "rig (otherwise a warning, also in summary.json)");
  cmd->add_flag("-q,--quiet", args->quiet, "No progress line");
  cmd->add_flag("--no-dds", args->no_dds, "Do not publish over DDS (published by default)");
  cmd->add_option("--dds-config", args->dds.config,
                  "Cyclone DDS configuration: a file, file:// URI or inline XML, as "
                  "CYCLONEDDS_URI (default: $MOTH_DDS_CONFIG, else the built-in "
                  "config/dds/loopback.xml)");
  cmd->add_option("--dds-domain", args->dds.domain_id,
                  "DDS domain id (default: $ROS_DOMAIN_ID, else 0)")
      ->check(CLI::Range(0, 232));
  cmd->add_option("--dds-topics", args->dds.topics_file,
                  "Publication table (default: the built-in config/dds/topics.yaml)");
  cmd->callback([args] {
    const int code = run(*args);
    if (code != 0) throw CLI::RuntimeError(code);
  });
}

}  // namespace moth::cli
