#pragma once
// The message types moth knows by their DDS type name, for tools that subscribe to whatever a
// run publishes (moth mon): the generated descriptor, the ROS spelling, and text forms of a
// sample (a one-line summary for a table, and the YAML-like form `ros2 topic echo` prints).
#include <dds/dds.h>

#include <string>
#include <string_view>
#include <vector>

namespace moth::hil::dds {

struct TypeSupport {
  const char* dds_type_name;  // "geometry_msgs::msg::dds_::WrenchStamped_"
  const dds_topic_descriptor_t* descriptor;
  std::string (*summary)(const void* sample);
  std::string (*echo)(const void* sample);
};

// nullptr for a type moth does not know.
const TypeSupport* find_type_support(std::string_view dds_type_name) noexcept;
// Every known type.
const std::vector<TypeSupport>& known_types();

// "geometry_msgs::msg::dds_::WrenchStamped_" -> "geometry_msgs/msg/WrenchStamped" (ros2 topic
// list -t spelling); a name not of that form is returned unchanged.
std::string ros_type_of(std::string_view dds_type_name);
// "rt/moth/hil/wrench" -> "/moth/hil/wrench"; a name without the rt/ prefix is not a ROS topic
// and is returned unchanged.
std::string ros_topic_of(std::string_view dds_topic_name);

}  // namespace moth::hil::dds
