#pragma once
// The publication table (config/dds/topics.yaml, format in hil/dds/README.md): which topics are
// made from which of the row's named signals, the status topics' rates, and the operator input's
// topic and limits. Read with hil/config's reader: unknown or duplicate keys, wrong types and
// bad names are errors with file:line:col.
#include <array>
#include <string>
#include <vector>

namespace moth::hil::dds {

enum class MessageKind { kWrenchStamped, kTwistStamped, kPoseStamped, kJointState };

// ROS spelling, e.g. "geometry_msgs/WrenchStamped".
const char* ros_type_name(MessageKind kind) noexcept;

// One number of a message: a signal of the row, or a constant (an axis the table leaves out is
// the constant 0).
struct FieldSource {
  std::string signal;  // empty: the constant
  double constant = 0.0;
};

struct JointSource {
  std::string name;
  FieldSource position, velocity, effort;
};

struct TopicSpec {
  std::string ros_name;  // "/moth/hil/wrench"
  MessageKind kind = MessageKind::kWrenchStamped;
  std::string frame_id = "world";
  double rate_hz = 0.0;  // 0: every logged row
  // Wrench: force xyz, torque xyz. Twist: linear xyz, angular xyz. Pose: position xyz, then
  // roll pitch yaw (only if has_orientation; otherwise the identity).
  std::array<FieldSource, 6> axes{};
  bool has_orientation = false;
  std::vector<JointSource> joints;  // JointState only
  std::string where;                // "file:line:col" of the entry, for messages
  // Every signal the entry names, in field order.
  [[nodiscard]] std::vector<std::string> signals() const;
};

struct StatusRates {
  double cycle_stats_hz = 10.0;
  double diagnostics_hz = 1.0;
};

struct OperatorInputConfig {
  std::string ros_name = "/moth/operator/wrench";
  double max_force_N = 100.0;
  double max_torque_Nm = 20.0;
  double stale_timeout_s = 0.5;
};

struct PublicationConfig {
  std::vector<TopicSpec> topics;
  StatusRates status;
  OperatorInputConfig operator_input;
};

// Reads a table file. Throws config::ConfigError (every problem, one per line).
PublicationConfig read_publication_config(const std::string& path);
// Same from text (`name` stands for the file in messages).
PublicationConfig parse_publication_config(const std::string& text, const std::string& name);
// config/dds/topics.yaml as it was when moth was built (embedded in the program).
PublicationConfig default_publication_config();

}  // namespace moth::hil::dds
