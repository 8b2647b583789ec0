#include <cmath>
#include <filesystem>

#include "hil/scenario/scenario.h"

namespace moth::hil {

std::string read_common_keys(config::Map& root, const config::Document& doc, Scenario& out) {
  using config::Range;
  out.file = doc.file();
  out.name = root.string_or("name", std::filesystem::path(doc.file()).stem().string());
  out.description = root.string_or("description", "");
  const std::string kind = root.string("kind");
  out.kind = kind;
  rt::ExecutiveConfig& exec = out.executive;
  exec.duration_s = root.number("duration_s", Range::positive());

  if (auto e = root.map_if("executive")) {
    const double period_s = e->number_or("period_s", 0.001, Range::closed(1e-5, 1.0));
    exec.period_ns = static_cast<std::int64_t>(std::llround(period_s * 1e9));
    exec.clock = e->choice_or("clock", "stepped", {"stepped", "realtime"}) == "realtime"
                     ? rt::ClockKind::kRealtime
                     : rt::ClockKind::kStepped;
    exec.overrun_policy = e->choice_or("overrun_policy", "skip", {"skip", "late"}) == "late"
                              ? rt::OverrunPolicy::kLate
                              : rt::OverrunPolicy::kSkip;
    exec.log_every_n_cycles = static_cast<int>(e->integer_or("log_every_n_cycles", 1, 1, 1'000'000));
    exec.safe_stop_timeout_s = e->number_or("safe_stop_timeout_s", 2.0, Range::positive());
    if (auto r = e->map_if("rt")) {
      exec.rt.lock_memory = r->boolean_or("lock_memory", true);
      exec.rt.priority = static_cast<int>(r->integer_or("priority", 80, 0, 99));
      exec.rt.cpu = static_cast<int>(r->integer_or("cpu", -1, -1, 1023));
      exec.rt.stack_prefault_bytes = r->integer_or("stack_prefault_kB", 512, 0, 65536) * 1024;
      exec.rt.heap_reserve_bytes = r->integer_or("heap_reserve_MB", 64, 0, 65536) * 1024 * 1024;
      r->done();
    }
    e->done();
  }
  return kind;
}

}  // namespace moth::hil
