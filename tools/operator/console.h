#pragma once
// `moth operator`: a keyboard console for the master force f_m. The terminal is put in raw mode
// (termios; no curses), keys change the force (force_command.h), and the force is published as
// geometry_msgs/WrenchStamped on the operator topic at a fixed rate, and at once after every
// key, RELIABLE with KEEP_LAST 1 (a write never blocks; the run's best-effort reader matches it
// and a lost sample there is replaced by the next one a period later), and the run's staleness
// timeout sees a live console even while no key is pressed. The screen shows the commanded force
// and the latest slave arm pose, velocity and wrench the run publishes (the delayed state earth
// receives), with their stamps and age. q, Ctrl-C or Escape end it; the terminal is restored on
// every exit path, and a last zero force is published and acknowledged by the reliable readers
// (up to 1 s), so the slave is not left pushing.

#include <dds/dds.h>

#include <string>

#include "tools/operator/force_command.h"

namespace moth::tools::op {

struct ConsoleOptions {
  ForceCommandModel model;
  double publish_rate_Hz = 100.0;
  dds_domainid_t domain = DDS_DOMAIN_DEFAULT;
  std::string wrench_topic;  // ROS names
  std::string slave_pose_topic;
  std::string slave_twist_topic;
  std::string slave_wrench_topic;
  std::string frame_id = "world";  // frame of the published force
  int in_fd = 0;                   // a terminal (raw mode is set on it)
  int out_fd = 1;
};

// Returns 0 on a normal quit; throws std::runtime_error for a DDS or terminal error.
int run_console(const ConsoleOptions& options);

}  // namespace moth::tools::op
