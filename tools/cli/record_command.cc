// moth record --mcap FILE [--csv DIR] [--duration S] [--domain N] [--dds-config FILE]
#include <atomic>
#include <csignal>
#include <cstdio>
#include <memory>
#include <string>

#include "tools/cli/commands.h"
#include "tools/cli/dds_config_option.h"
#include "tools/record/recorder.h"

namespace moth::cli {
namespace {

std::atomic<bool> g_record_stop{false};

extern "C" void on_record_signal(int /*signal*/) {
  g_record_stop.store(true, std::memory_order_relaxed);
}

struct RecordArgs {
  std::string mcap;
  std::string csv;
  double duration_s = 0.0;
  int domain = -1;
  std::shared_ptr<std::string> dds_config = std::make_shared<std::string>();
};

int record(const RecordArgs& args) {
  struct sigaction action {};
  action.sa_handler = on_record_signal;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);

  tools::record::RecordOptions options;
  options.mcap_path = args.mcap;
  options.csv_dir = args.csv;
  options.duration_s = args.duration_s;
  if (!apply_dds_config(*args.dds_config)) return 2;
  if (args.domain >= 0) options.domain = static_cast<dds_domainid_t>(args.domain);
  options.stop = &g_record_stop;
  char until[64] = "until Ctrl-C";
  if (args.duration_s > 0) std::snprintf(until, sizeof(until), "%g s", args.duration_s);
  std::fprintf(stderr, "moth record: -> %s%s%s (%s)\n", args.mcap.c_str(),
               args.csv.empty() ? "" : ", CSV in ", args.csv.c_str(), until);
  tools::record::RecordResult result;
  try {
    result = tools::record::record(options);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  }
  for (const auto& t : result.topics) {
    std::printf("%-36s %-36s %10llu messages\n", t.ros_topic.c_str(), t.ros_type.c_str(),
                static_cast<unsigned long long>(t.messages));
    if (t.csv_dropped_values > 0) {
      std::printf("  CSV: %llu values beyond the first sample's columns were dropped\n",
                  static_cast<unsigned long long>(t.csv_dropped_values));
    }
  }
  if (result.topics.empty()) std::printf("no topic with a known type was discovered\n");
  if (result.csv_decode_errors > 0) {
    std::printf("CSV: %llu samples could not be decoded (first error above)\n",
                static_cast<unsigned long long>(result.csv_decode_errors));
  }
  std::printf("wrote      %s (%llu messages)\n", args.mcap.c_str(),
              static_cast<unsigned long long>(result.messages));
  return 0;
}

}  // namespace

void add_record_command(CLI::App& app) {
  auto args = std::make_shared<RecordArgs>();
  CLI::App* cmd = app.add_subcommand(
      "record", "Record moth's DDS topics to MCAP (ros2 profile) and optionally CSV");
  cmd->add_option("--mcap", args->mcap, "Output MCAP file")->required();
  cmd->add_option("--csv", args->csv, "Also write one CSV per topic into this folder");
  cmd->add_option("--duration", args->duration_s, "Stop after S seconds (default: Ctrl-C)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--domain", args->domain,
                  "DDS domain id (default: Cyclone's default; the network config comes from "
                  "CYCLONEDDS_URI)")
      ->check(CLI::Range(0, 232));
  add_dds_config_option(cmd, args->dds_config);
  cmd->callback([args] {
    const int code = record(*args);
    if (code != 0) throw CLI::RuntimeError(code);
  });
}

}  // namespace moth::cli
