// moth operator [--step N] [--large-step N] [--max-force N] [--rate HZ] [--domain N] [--dds-config
// FILE] [topics]
#include <unistd.h>

#include <cstdio>
#include <memory>
#include <string>

#include "tools/cli/commands.h"
#include "tools/cli/dds_config_option.h"
#include "tools/operator/console.h"
#include "tools/operator/topics.h"

namespace moth::cli {
namespace {

struct OperatorArgs {
  tools::op::ConsoleOptions options;
  int domain = -1;
  std::shared_ptr<std::string> dds_config = std::make_shared<std::string>();
};

int operate(OperatorArgs& args) {
  if (!apply_dds_config(*args.dds_config)) return 2;
  if (args.domain >= 0) args.options.domain = static_cast<dds_domainid_t>(args.domain);
  if (args.options.model.large_step_N < args.options.model.step_N) {
    std::fprintf(stderr, "moth operator: --large-step (%g N) is smaller than --step (%g N)\n",
                 args.options.model.large_step_N, args.options.model.step_N);
    return 2;
  }
  if (isatty(args.options.in_fd) == 0) {
    std::fprintf(stderr, "moth operator: standard input is not a terminal (run it in one)\n");
    return 2;
  }
  try {
    return tools::op::run_console(args.options);
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "moth operator: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 1;
  }
}

}  // namespace

void add_operator_command(CLI::App& app) {
  auto args = std::make_shared<OperatorArgs>();
  auto& o = args->options;
  o.wrench_topic = tools::op::kOperatorWrenchTopic;
  o.slave_pose_topic = tools::op::kSlavePoseTopic;
  o.slave_twist_topic = tools::op::kSlaveTwistTopic;
  o.slave_wrench_topic = tools::op::kSlaveWrenchTopic;
  CLI::App* cmd = app.add_subcommand(
      "operator",
      "Keyboard console: arrow keys command the master force over DDS, with a live "
      "readout of the delayed slave state");
  cmd->add_option("--step", o.model.step_N, "Force step per arrow key [N]")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_option("--large-step", o.model.large_step_N, "Force step per shift+arrow key [N]")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_option("--max-force", o.model.limit_N, "Bound of each force component [N]")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_option("--rate", o.publish_rate_Hz, "Publication rate of the force [Hz]")
      ->check(CLI::Range(1.0, 1000.0))
      ->capture_default_str();
  cmd->add_option("--domain", args->domain,
                  "DDS domain id (default: Cyclone's; the network config comes from "
                  "CYCLONEDDS_URI)")
      ->check(CLI::Range(0, 232));
  cmd->add_option("--wrench-topic", o.wrench_topic, "ROS topic the force is published on")
      ->capture_default_str();
  cmd->add_option("--slave-pose-topic", o.slave_pose_topic, "PoseStamped of the slave arm")
      ->capture_default_str();
  cmd->add_option("--slave-twist-topic", o.slave_twist_topic, "TwistStamped of the slave arm")
      ->capture_default_str();
  cmd->add_option("--slave-wrench-topic", o.slave_wrench_topic,
                  "WrenchStamped the slave arm measures")
      ->capture_default_str();
  add_dds_config_option(cmd, args->dds_config);
  cmd->callback([args] {
    const int code = operate(*args);
    if (code != 0) throw CLI::RuntimeError(code);
  });
}

}  // namespace moth::cli
