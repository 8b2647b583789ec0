#pragma once
// Runs a scenario with the executive and collects what a run produces: the result, the
// scenario's metrics, the cycle statistics, and (optionally) the logged rows and output files.
//
// Output files (when out_dir is set):
//   DIR/log.csv       one row per logged cycle: cycle, time_s, then every registered signal
//                     (written by the row consumer "csv"; kept rows come through "rows")
//   DIR/summary.json  scenario, state, faults, cycle statistics, RT set-up, "metrics"
#include <atomic>
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "hil/scenario/scenario.h"
#include "rt/core/cycle_stats.h"
#include "rt/core/executive.h"

namespace moth::hil {

struct RunOptions {
  std::optional<rt::ClockKind> clock;  // overrides the file's executive.clock
  std::optional<double> duration_s;    // overrides the file's duration_s
  bool require_rt = false;             // a failed RT set-up step is an error
  std::string out_dir;                 // empty: write no files
  bool keep_rows = false;              // keep every logged row in RunOutcome::rows (tests)
  bool show_progress = false;          // one progress line on stderr
  const std::atomic<bool>* stop_flag = nullptr;  // set (e.g. by SIGINT) to request a safe stop
  // Called after configure() and before run(): register row consumers (a DDS publisher, a
  // recorder), take input writers. Consumers on other threads must drain until closed().
  std::function<void(rt::Executive&)> before_run;
  // Called once run() has returned (the consumers are closed), while the executive still exists:
  // join the threads started in before_run here. The executive, with the consumers' rings and
  // the input slots, is destroyed after it.
  std::function<void()> after_run;
};

struct RunOutcome {
  rt::RunResult result;
  rt::Metrics metrics;
  std::vector<std::string> signal_names;
  std::vector<rt::SignalRow> rows;  // only with keep_rows
  rt::StatsSummary wakeup_latency{};
  rt::StatsSummary compute_time{};
  // Running cycles: each task's step (task order), and every task but the hardware stand-ins.
  std::vector<std::pair<std::string, rt::StatsSummary>> task_time;
  rt::StatsSummary control_time{};
  std::uint64_t overruns{};
  std::uint64_t missed_slots{};

  // Column of a signal across the kept rows; throws std::out_of_range naming it if unknown.
  [[nodiscard]] std::vector<double> column(const std::string& signal) const;
};

// Configures and runs the scenario's tasks. Throws std::runtime_error on a configure error of a
// task, or when require_rt is set and RT set-up fails.
RunOutcome run_scenario(Scenario& scenario, const RunOptions& options);

// Convenience for tests: stepped clock, rows kept, no files. duration_s < 0: the file's.
RunOutcome run_stepped(Scenario& scenario, double duration_s = -1.0);

}  // namespace moth::hil
