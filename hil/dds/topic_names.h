#pragma once
// ROS 2 topic names and the DDS topic names rmw_cyclonedds maps them to: a ROS topic /a/b is the
// DDS topic rt/a/b (the "rt" prefix marks a ROS topic; services use rq/rr, which moth does not
// publish). Only fully qualified names are accepted: moth has no node namespace to resolve a
// relative name or ~ against.

#include <optional>
#include <string>
#include <string_view>

namespace moth::hil::dds {

// Why `ros_name` is not a valid fully qualified ROS 2 topic name, or nullopt when it is. Rules
// (as ROS 2 validates them): starts with '/'; tokens separated by single '/'; no trailing '/';
// only [A-Za-z0-9_]; a token does not start with a digit. The message names the column (1-based):
//   ros topic name "/moth//x": col 7: expected a token (letter, digit or '_'), got '/'
std::optional<std::string> ros_topic_name_error(std::string_view ros_name);

// The DDS topic name for a ROS topic ("/moth/hil/wrench" -> "rt/moth/hil/wrench"). Throws
// std::invalid_argument with ros_topic_name_error's message for an invalid name.
std::string dds_topic_name(std::string_view ros_name);

}  // namespace moth::hil::dds
