// moth busload RIG.yaml [--rate-hz HZ] [--json]: the worst-case load of each bus of a rig.
// Text: per bus, every frame of a cycle with its worst-case bits and time, then the load in %
// of the cycle at the bus's bit rate, against the rig's budget. --json prints
//   {"buses": [{"name": ..., "bitrate": ..., "frames_per_cycle": ..., "load_percent": ...}, ...]}
// in the rig's bus order (plus data_bitrate, busy_us_per_cycle and budget_percent).
// Exit status 0 when every bus is within the budget, 1 when one is over, 2 for a bad file.
#include <cstdio>
#include <memory>
#include <string>

#include "drivers/rig/rig_layout.h"
#include "hil/config/rig_layout_reader.h"
#include "tools/cli/commands.h"

namespace moth::cli {
namespace {

struct BusloadOptions {
  std::string file;
  double rate_hz = 0.0;
  bool json = false;
};

void print_text(const drivers::rig::RigLayout& rig, const std::vector<drivers::can::BusLoad>& loads,
                double rate_hz) {
  std::printf("rig %s: %zu buses at %.0f Hz (cycle %.0f us), budget %.0f %% per bus\n",
              rig.name.c_str(), loads.size(), rate_hz, 1e6 / rate_hz, rig.budget_percent);
  for (const drivers::can::BusLoad& load : loads) {
    if (load.timing.data_bps > 0) {
      std::printf("\nbus %s (%u bit/s, data %u bit/s)\n", load.name.c_str(),
                  load.timing.nominal_bps, load.timing.data_bps);
    } else {
      std::printf("\nbus %s (%u bit/s)\n", load.name.c_str(), load.timing.nominal_bps);
    }
    std::printf("  %-6s %5s %6s %9s %9s  %s\n", "id", "bytes", "bits", "per_cycle", "us/cycle",
                "frame");
    for (const drivers::can::FrameLoad& f : load.frames) {
      std::printf("  0x%03X  %5zu %6u %9.3f %9.2f  %s\n", f.frame.id, f.frame.data_bytes,
                  f.cost.nominal_bits + f.cost.data_bits, f.frame.per_cycle,
                  f.busy_s_per_cycle * 1e6, f.frame.name.c_str());
    }
    std::printf("  load: %.2f frames per cycle, %.1f us per cycle = %.1f %% %s\n",
                load.frames_per_cycle, load.busy_s_per_cycle * 1e6, load.load_percent,
                load.load_percent <= rig.budget_percent ? "(within budget)" : "(OVER BUDGET)");
  }
}

void print_json(const drivers::rig::RigLayout& rig, const std::vector<drivers::can::BusLoad>& loads,
                double rate_hz) {
  std::printf("{\"rig\": \"%s\", \"rate_hz\": %.10g, \"budget_percent\": %.10g, \"buses\": [",
              rig.name.c_str(), rate_hz, rig.budget_percent);
  for (std::size_t i = 0; i < loads.size(); ++i) {
    const drivers::can::BusLoad& l = loads[i];
    std::printf(
        "%s{\"name\": \"%s\", \"bitrate\": %u, \"data_bitrate\": %u, \"frames_per_cycle\": "
        "%.10g, \"busy_us_per_cycle\": %.10g, \"load_percent\": %.10g}",
        i == 0 ? "" : ", ", l.name.c_str(), l.timing.nominal_bps, l.timing.data_bps,
        l.frames_per_cycle, l.busy_s_per_cycle * 1e6, l.load_percent);
  }
  std::printf("]}\n");
}

int run_busload(const BusloadOptions& options) {
  drivers::rig::RigLayout rig;
  try {
    auto doc = hil::config::Document::load(options.file);
    hil::config::Map root = doc.root();
    rig = hil::config::read_rig_layout(root);
    root.done();
    doc.throw_if_errors();
  } catch (const hil::config::ConfigError& e) {
    for (const std::string& m : e.messages()) std::fprintf(stderr, "%s\n", m.c_str());
    return 2;
  }
  const double rate_hz = options.rate_hz > 0.0 ? options.rate_hz : rig.rate_hz;
  std::vector<drivers::can::BusLoad> loads;
  try {
    loads = drivers::rig::bus_loads(rig, rate_hz);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: %s\n", options.file.c_str(), e.what());
    return 2;
  }
  if (options.json) {
    print_json(rig, loads, rate_hz);
  } else {
    print_text(rig, loads, rate_hz);
  }
  for (const auto& l : loads) {
    if (l.load_percent > rig.budget_percent) return 1;
  }
  return 0;
}

}  // namespace

void add_busload_command(CLI::App& app) {
  auto options = std::make_shared<BusloadOptions>();
  CLI::App* cmd = app.add_subcommand(
      "busload", "Worst-case load of each CAN bus of a rig file (exit 1 when one is over budget)");
  cmd->add_option("rig", options->file, "Rig file (config/rig/*.yaml with buses and devices)")
      ->required();
  cmd->add_option("--rate-hz", options->rate_hz, "Cycle rate [Hz] (default: the rig's rate_hz)")
      ->check(CLI::PositiveNumber);
  cmd->add_flag("--json", options->json, "Print JSON: {\"buses\": [{name, bitrate, ...}]}");
  cmd->callback([options] {
    const int status = run_busload(*options);
    if (status != 0) throw CLI::RuntimeError(status);
  });
}

}  // namespace moth::cli
