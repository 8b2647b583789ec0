#pragma once
// The ROS topic names the operator console uses (DDS names: hil/dds/topic_names.h adds "rt").
// The operator's force is the run's operator input (issue "operator input over DDS"); the slave
// state is what the run publishes of the slave arm as earth receives it, i.e. after the
// downlink delay: that is what a human operator on earth sees. Each can be changed on the
// command line (moth operator --help) should a run publish under another name.

namespace moth::tools::op {

inline constexpr const char* kOperatorWrenchTopic = "/moth/operator/wrench";  // WrenchStamped
inline constexpr const char* kSlavePoseTopic = "/moth/earth/slave/pose";      // PoseStamped
inline constexpr const char* kSlaveTwistTopic = "/moth/earth/slave/twist";    // TwistStamped
inline constexpr const char* kSlaveWrenchTopic = "/moth/earth/slave/wrench";  // WrenchStamped

}  // namespace moth::tools::op
