#include "hil/scenario/summary_json.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace moth::hil {
namespace {

std::string quote(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\t': out += "\\t"; break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          char buf[8];
          std::snprintf(buf, sizeof(buf), "\\u%04x", c);
          out += buf;
        } else {
          out += c;
        }
    }
  }
  return out + "\"";
}

std::string number(double x) {
  if (!std::isfinite(x)) return "null";  // JSON has no NaN/Inf
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.10g", x);
  return buf;
}

std::string stats(const rt::StatsSummary& s) {
  std::ostringstream out;
  out << "{\"count\": " << s.count << ", \"p50_us\": " << number(s.p50_ns * 1e-3)
      << ", \"p99_us\": " << number(s.p99_ns * 1e-3) << ", \"p99.9_us\": " << number(s.p999_ns * 1e-3)
      << ", \"max_us\": " << number(s.max_ns * 1e-3) << "}";
  return out.str();
}

}  // namespace

std::string summary_json(const Scenario& scenario, const rt::ExecutiveConfig& config,
                         const RunOutcome& outcome) {
  const rt::RunResult& r = outcome.result;
  std::ostringstream out;
  out << "{\n";
  out << "  \"scenario\": " << quote(scenario.name) << ",\n";
  out << "  \"kind\": " << quote(scenario.kind) << ",\n";
  out << "  \"file\": " << quote(scenario.file) << ",\n";
  out << "  \"clock\": " << quote(config.clock == rt::ClockKind::kStepped ? "stepped" : "realtime") << ",\n";
  out << "  \"period_s\": " << number(static_cast<double>(config.period_ns) * 1e-9) << ",\n";
  out << "  \"duration_s\": " << number(config.duration_s) << ",\n";
  out << "  \"concurrent_hardware\": " << (config.concurrent_hardware ? "true" : "false") << ",\n";
  out << "  \"state\": " << quote(rt::to_string(r.state)) << ",\n";
  out << "  \"faults\": [";
  if (!r.fault.empty()) out << quote(r.fault);
  out << "],\n";
  out << "  \"warnings\": [";
  for (std::size_t i = 0; i < scenario.warnings.size(); ++i) {
    const ScenarioWarning& w = scenario.warnings[i];
    out << (i ? ",\n    " : "\n    ") << "{\"key\": " << quote(w.key)
        << ", \"message\": " << quote(w.message) << "}";
  }
  out << (scenario.warnings.empty() ? "],\n" : "\n  ],\n");
  // The fault's stable kind and details, when a task named it (null otherwise).
  const auto& m = outcome.metrics;
  if (m.fault_kind().empty()) {
    out << "  \"fault\": null,\n";
  } else {
    out << "  \"fault\": {\"kind\": " << quote(m.fault_kind());
    for (const auto& f : m.fault_fields()) {
      out << ", " << quote(f.key) << ": " << (f.is_number ? number(f.number) : quote(f.text));
    }
    out << "},\n";
  }
  out << "  \"cycles\": " << r.cycles << ",\n";
  out << "  \"sim_time_s\": " << number(r.sim_time_s) << ",\n";
  out << "  \"wall_time_s\": " << number(r.wall_time_s) << ",\n";
  out << "  \"real_time_factor\": " << number(r.wall_time_s > 0 ? r.sim_time_s / r.wall_time_s : 0) << ",\n";
  out << "  \"stats\": {\n";
  out << "    \"wakeup_latency\": " << stats(outcome.wakeup_latency) << ",\n";
  out << "    \"compute_time\": " << stats(outcome.compute_time) << ",\n";
  out << "    \"control_time\": " << stats(outcome.control_time) << ",\n";
  out << "    \"task_time\": {";
  for (std::size_t i = 0; i < outcome.task_time.size(); ++i) {
    out << (i ? ", " : "") << quote(outcome.task_time[i].first) << ": "
        << stats(outcome.task_time[i].second);
  }
  out << "},\n";
  out << "    \"overruns\": " << outcome.overruns << ",\n";
  out << "    \"missed_slots\": " << outcome.missed_slots << ",\n";
  out << "    \"rows_logged\": " << r.rows_logged << ",\n";
  out << "    \"rows_lost\": " << r.rows_lost << ",\n";
  out << "    \"rows_lost_per_consumer\": {";
  for (std::size_t i = 0; i < r.rows_lost_per_consumer.size(); ++i) {
    const auto& lost = r.rows_lost_per_consumer[i];
    out << (i ? ", " : "") << quote(lost.consumer) << ": " << lost.rows;
  }
  out << "},\n";
  out << "    \"rt_allocations\": " << r.rt_allocations << ",\n";
  out << "    \"allocation_guard\": " << (r.allocation_guard_active ? "true" : "false") << "\n";
  out << "  },\n";
  out << "  \"rt_setup\": [";
  for (std::size_t i = 0; i < r.rt_setup.steps.size(); ++i) {
    const auto& s = r.rt_setup.steps[i];
    out << (i ? ",\n    " : "\n    ") << "{\"step\": " << quote(s.step) << ", \"result\": "
        << quote(s.skipped ? "skipped" : (s.ok ? "ok" : "failed")) << ", \"detail\": " << quote(s.detail)
        << "}";
  }
  out << (r.rt_setup.steps.empty() ? "],\n" : "\n  ],\n");
  out << "  \"metrics\": {";
  const auto& entries = outcome.metrics.entries();
  for (std::size_t i = 0; i < entries.size(); ++i) {
    out << (i ? ",\n    " : "\n    ") << quote(entries[i].first) << ": " << number(entries[i].second);
  }
  out << (entries.empty() ? "}\n" : "\n  }\n");
  out << "}\n";
  return out.str();
}

void write_summary_json(const std::string& path, const Scenario& scenario,
                        const rt::ExecutiveConfig& config, const RunOutcome& outcome) {
  std::ofstream file(path);
  if (!file) throw std::runtime_error("cannot write " + path);
  file << summary_json(scenario, config, outcome);
}

}  // namespace moth::hil
