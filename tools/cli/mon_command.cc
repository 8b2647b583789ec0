// moth mon [--once] [--duration S] [--window S] [--dds-config ..] [--dds-domain N]
// moth mon echo TOPIC [--count N] [--timeout S]
//
// Lists the DDS topics of a domain with type, writers and rate (ros2 topic list -t / hz), as a
// live table with each topic's newest value, or once (--once) in a form scripts parse:
//   one line per topic, fields separated by one TAB:
//     ROS_TOPIC  ROS_TYPE  RATE_HZ  WRITERS  SAMPLES
//   e.g. "/moth/hil/wrench\tgeometry_msgs/msg/WrenchStamped\t1000.0\t1\t1998"; sorted by topic;
//   RATE_HZ is "-" for a type moth cannot decode (rate and samples unknown).
// `echo` prints every sample of one topic as ros2 topic echo does (YAML, "---" after each).
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <memory>
#include <string>
#include <thread>

#include "hil/dds/domain.h"
#include "hil/dds/topic_monitor.h"
#include "rt/core/cycle_clock.h"
#include "tools/cli/commands.h"

namespace moth::cli {
namespace {

std::atomic<bool> g_mon_stop{false};
extern "C" void on_mon_signal(int /*signal*/) { g_mon_stop.store(true); }

struct MonArgs {
  bool once = false;
  double duration_s = 0.0;  // 0: until Ctrl-C (live table); --once: 2 s
  double window_s = 2.0;
  std::string dds_config;
  long dds_domain = -1;
  // echo
  std::string topic;
  long count = 0;  // 0: until Ctrl-C
  double timeout_s = 0.0;
};

std::unique_ptr<hil::dds::DdsDomain> join_domain(const MonArgs& args) {
  return std::make_unique<hil::dds::DdsDomain>(hil::dds::choose_dds_config(args.dds_config),
                                               hil::dds::choose_domain_id(args.dds_domain));
}

void install_signals() {
  struct sigaction action {};
  action.sa_handler = on_mon_signal;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

double seconds_since(std::int64_t start_ns) {
  return 1e-9 * static_cast<double>(rt::monotonic_now_ns() - start_ns);
}

void print_once(const std::vector<hil::dds::MonitoredTopic>& topics) {
  for (const auto& t : topics) {
    if (t.known_type) {
      std::printf("%s\t%s\t%.1f\t%zu\t%llu\n", t.ros_name.c_str(), t.ros_type.c_str(), t.rate_hz,
                  t.writers, static_cast<unsigned long long>(t.samples));
    } else {
      std::printf("%s\t%s\t-\t%zu\t-\n", t.ros_name.c_str(), t.ros_type.c_str(), t.writers);
    }
  }
  std::fflush(stdout);
}

void print_table(const std::vector<hil::dds::MonitoredTopic>& topics, double since_s) {
  std::printf("\033[H\033[2J");  // home, clear
  std::printf("moth mon: %zu topics (%.0f s)   Ctrl-C to quit\n\n", topics.size(), since_s);
  std::printf("%-30s %-34s %9s %3s  %s\n", "TOPIC", "TYPE", "RATE Hz", "W", "LATEST");
  for (const auto& t : topics) {
    std::string latest = t.latest.substr(0, 110);
    if (t.known_type) {
      std::printf("%-30s %-34s %9.1f %3zu  %s\n", t.ros_name.c_str(), t.ros_type.c_str(), t.rate_hz,
                  t.writers, latest.c_str());
    } else {
      std::printf("%-30s %-34s %9s %3zu  (type not known to moth)\n", t.ros_name.c_str(),
                  t.ros_type.c_str(), "-", t.writers);
    }
  }
  std::fflush(stdout);
}

int list(const MonArgs& args) {
  std::unique_ptr<hil::dds::DdsDomain> domain;
  try {
    domain = join_domain(args);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "moth mon: %s\n", e.what());
    return 2;
  }
  install_signals();
  hil::dds::TopicMonitor monitor(domain->participant(), args.window_s);
  const std::int64_t start = rt::monotonic_now_ns();
  const double duration = args.duration_s > 0 ? args.duration_s : (args.once ? 2.0 : 0.0);
  double next_draw = 0.0;
  while (!g_mon_stop.load()) {
    monitor.poll();
    const double t = seconds_since(start);
    if (duration > 0 && t >= duration) break;
    if (!args.once && t >= next_draw) {
      print_table(monitor.topics(), t);
      next_draw = t + 0.5;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  if (args.once) print_once(monitor.topics());
  return 0;
}

int echo(const MonArgs& args) {
  std::unique_ptr<hil::dds::DdsDomain> domain;
  try {
    domain = join_domain(args);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "moth mon echo: %s\n", e.what());
    return 2;
  }
  install_signals();
  hil::dds::TopicMonitor monitor(domain->participant(), args.window_s);
  long printed = 0;
  monitor.set_echo(args.topic, [&](const hil::dds::MonitoredTopic&, const std::string& text) {
    if (args.count > 0 && printed >= args.count) return;
    std::fputs(text.c_str(), stdout);
    std::fputs("---\n", stdout);
    ++printed;
  });
  const std::int64_t start = rt::monotonic_now_ns();
  while (!g_mon_stop.load()) {
    monitor.poll();
    std::fflush(stdout);
    if (args.count > 0 && printed >= args.count) return 0;
    if (args.timeout_s > 0 && seconds_since(start) >= args.timeout_s) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  if (printed == 0) {
    bool seen = false;
    for (const auto& t : monitor.topics()) {
      if (t.ros_name == args.topic || t.dds_name == args.topic) {
        seen = true;
        if (!t.known_type) {
          std::fprintf(stderr, "moth mon echo: %s has type %s, which moth cannot decode\n",
                       args.topic.c_str(), t.ros_type.c_str());
          return 2;
        }
      }
    }
    if (!seen) std::fprintf(stderr, "moth mon echo: no writer of %s found\n", args.topic.c_str());
    return args.timeout_s > 0 ? 1 : 0;
  }
  return 0;
}

void add_domain_options(CLI::App* cmd, MonArgs& args) {
  cmd->add_option("--dds-config", args.dds_config,
                  "Cyclone DDS configuration (file, file:// URI or XML; default: "
                  "$MOTH_DDS_CONFIG, else the built-in loopback config)");
  cmd->add_option("--dds-domain", args.dds_domain,
                  "DDS domain id (default: $ROS_DOMAIN_ID, else 0)")
      ->check(CLI::Range(0, 232));
}

}  // namespace

void add_mon_command(CLI::App& app) {
  auto args = std::make_shared<MonArgs>();
  CLI::App* cmd = app.add_subcommand(
      "mon", "Monitor the DDS topics of a run: types, rates, latest values (moth mon echo TOPIC)");
  cmd->add_flag("--once", args->once,
                "Listen for --duration (default 2 s), print one TAB-separated line per topic "
                "(topic, type, rate_hz, writers, samples) and exit");
  cmd->add_option("--duration", args->duration_s, "Stop after S seconds")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--window", args->window_s, "Rate over the samples of the last S seconds")
      ->check(CLI::PositiveNumber);
  add_domain_options(cmd, *args);
  cmd->callback([args, cmd] {
    if (!cmd->get_subcommands().empty()) return;  // echo runs its own callback
    const int code = list(*args);
    if (code != 0) throw CLI::RuntimeError(code);
  });

  CLI::App* e = cmd->add_subcommand("echo", "Print every sample of TOPIC (ros2 topic echo form)");
  e->add_option("topic", args->topic, "ROS topic (/moth/hil/wrench) or DDS topic (rt/...)")
      ->required();
  e->add_option("-n,--count", args->count, "Exit after N samples")->check(CLI::PositiveNumber);
  e->add_option("--timeout", args->timeout_s,
                "Give up after S seconds (exit status 1 if nothing was printed)")
      ->check(CLI::PositiveNumber);
  add_domain_options(e, *args);
  e->callback([args] {
    const int code = echo(*args);
    if (code != 0) throw CLI::RuntimeError(code);
  });
}

}  // namespace moth::cli
