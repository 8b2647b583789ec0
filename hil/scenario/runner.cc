#include "hil/scenario/runner.h"

#include <unistd.h>

#include <charconv>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "hil/scenario/summary_json.h"

namespace moth::hil {
namespace {

// log.csv, written as rows arrive: the row consumer "csv", on run()'s thread.
class CsvWriter final : public rt::RowSink {
 public:
  CsvWriter(const std::string& path, const std::vector<std::string>& names)
      : columns_(names.size()) {
    csv_ = std::fopen(path.c_str(), "w");
    if (csv_ == nullptr) throw std::runtime_error("cannot write " + path);
    std::setvbuf(csv_, nullptr, _IOFBF, 1 << 20);
    std::fputs("cycle,time_s", csv_);
    for (const auto& n : names) std::fprintf(csv_, ",%s", n.c_str());
    std::fputc('\n', csv_);
  }
  ~CsvWriter() override { close(); }
  CsvWriter(const CsvWriter&) = delete;
  CsvWriter& operator=(const CsvWriter&) = delete;

  void close() {
    if (csv_ != nullptr) std::fclose(csv_);
    csv_ = nullptr;
  }

  // The same text as fprintf's "%.9g" per value, by std::to_chars into one line and one write:
  // two robots log ~500 values a cycle, and fprintf's per-call cost made the CSV writer the
  // third busiest thread of a two-robot run (it shares the cores with the cycle).
  void on_row(const rt::RowView& row) override {
    if (csv_ == nullptr) return;
    std::fprintf(csv_, "%llu,%.6f", static_cast<unsigned long long>(row.cycle), row.time_s);
    line_.resize(columns_ * kMaxChars + 1);
    char* out = line_.data();
    char* const end = line_.data() + line_.size();
    for (std::size_t i = 0; i < columns_; ++i) {
      *out++ = ',';
      out = std::to_chars(out, end, row.values[i], std::chars_format::general, 9).ptr;
    }
    *out++ = '\n';
    std::fwrite(line_.data(), 1, static_cast<std::size_t>(out - line_.data()), csv_);
  }

 private:
  // ',' and the longest %.9g: sign, 9 digits, point, e-308 (16), with room to spare.
  static constexpr std::size_t kMaxChars = 24;
  std::size_t columns_;
  std::string line_;
  std::FILE* csv_ = nullptr;
};

// Keeps a copy of every row (RunOptions::keep_rows): the row consumer "rows".
class RowKeeper final : public rt::RowSink {
 public:
  explicit RowKeeper(std::vector<rt::SignalRow>& kept) : kept_(kept) {}
  void on_row(const rt::RowView& row) override { kept_.push_back(rt::SignalRow::copy_of(row)); }

 private:
  std::vector<rt::SignalRow>& kept_;
};

// The progress line on stderr, and the stop flag.
class RunWatcher final : public rt::RunObserver {
 public:
  explicit RunWatcher(const RunOptions& options) : options_(options) {
    tty_ = isatty(STDERR_FILENO) != 0;
  }

  void on_progress(const rt::Progress& p) override {
    if (!options_.show_progress) return;
    const double rtf = p.wall_time_s > 0 ? p.sim_time_s / p.wall_time_s : 0.0;
    const bool final_line = rt::is_terminal(p.state);
    // The executive reports a terminal state from its loop and once more after the join: one
    // final line is enough.
    if (final_printed_) return;
    final_printed_ = final_line;
    // On a terminal: one line rewritten in place. In a log (CI): a line every 10 % of the run.
    if (tty_) {
      std::fprintf(stderr, "\r  sim %8.3f / %.3f s   wall %7.2f s   real-time factor %7.2fx   %-9s",
                   p.sim_time_s, p.duration_s, p.wall_time_s, rtf, rt::to_string(p.state));
      if (final_line) std::fputc('\n', stderr);
      std::fflush(stderr);
    } else {
      const int decile = p.duration_s > 0 ? static_cast<int>(10.0 * p.sim_time_s / p.duration_s) : 10;
      if (decile > last_decile_ || final_line) {
        last_decile_ = decile;
        std::fprintf(stderr, "  sim %8.3f / %.3f s   wall %7.2f s   real-time factor %7.2fx   %s\n",
                     p.sim_time_s, p.duration_s, p.wall_time_s, rtf, rt::to_string(p.state));
      }
    }
  }

  bool stop_requested() override {
    return options_.stop_flag != nullptr && options_.stop_flag->load(std::memory_order_relaxed);
  }

 private:
  const RunOptions& options_;
  bool tty_ = false;
  bool final_printed_ = false;
  int last_decile_ = -1;
};

}  // namespace

std::vector<double> RunOutcome::column(const std::string& signal) const {
  for (std::size_t i = 0; i < signal_names.size(); ++i) {
    if (signal_names[i] == signal) {
      std::vector<double> out;
      out.reserve(rows.size());
      for (const auto& row : rows) out.push_back(row.values[i]);
      return out;
    }
  }
  throw std::out_of_range("no signal '" + signal + "' in this run");
}

RunOutcome run_scenario(Scenario& scenario, const RunOptions& options) {
  rt::ExecutiveConfig config = scenario.executive;
  if (options.clock) config.clock = *options.clock;
  if (options.duration_s) config.duration_s = *options.duration_s;
  config.rt.require = options.require_rt;

  std::vector<rt::Task*> tasks;
  tasks.reserve(scenario.tasks.size());
  for (auto& t : scenario.tasks) tasks.push_back(t.get());
  rt::Executive executive(config, tasks);
  executive.configure();

  RunOutcome outcome;
  outcome.signal_names = executive.signals().names();
  std::optional<CsvWriter> csv;
  if (!options.out_dir.empty()) {
    std::filesystem::create_directories(options.out_dir);
    csv.emplace(options.out_dir + "/log.csv", outcome.signal_names);
    executive.add_row_sink("csv", *csv);
  }
  RowKeeper keeper(outcome.rows);
  if (options.keep_rows) executive.add_row_sink("rows", keeper);
  if (options.before_run) options.before_run(executive);
  RunWatcher watcher(options);
  outcome.result = executive.run(watcher);
  if (options.after_run) options.after_run();
  if (csv) csv->close();

  for (const auto& task : scenario.tasks) task->report(outcome.metrics);
  outcome.wakeup_latency = rt::summarize(executive.stats().wakeup_latency);
  outcome.compute_time = rt::summarize(executive.stats().compute_time);
  outcome.control_time = rt::summarize(executive.stats().control_time);
  for (std::size_t i = 0; i < scenario.tasks.size(); ++i) {
    outcome.task_time.emplace_back(scenario.tasks[i]->name(),
                                   rt::summarize(executive.stats().task_time[i]));
  }
  outcome.overruns = executive.stats().overruns.load();
  outcome.missed_slots = executive.stats().missed_slots.load();

  if (!options.out_dir.empty()) {
    write_summary_json(options.out_dir + "/summary.json", scenario, config, outcome);
  }
  return outcome;
}

RunOutcome run_stepped(Scenario& scenario, double duration_s) {
  RunOptions options;
  options.clock = rt::ClockKind::kStepped;
  if (duration_s >= 0) options.duration_s = duration_s;
  options.keep_rows = true;
  return run_scenario(scenario, options);
}

}  // namespace moth::hil
