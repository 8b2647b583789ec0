#pragma once
// ROS 2 .msg definitions, as MCAP's ros2 profile needs them and as moth's CSV export reads them:
//  - ros2msg_schema: the schema data of encoding "ros2msg": the type's own .msg text, then each
//    type it depends on (transitively, each once) after a line of 80 '=' and "MSG: pkg/Type".
//  - flatten_cdr: decodes a plain-CDR (XCDR1) sample by walking the .msg fields, into
//    (column, value) pairs: nested fields joined by '.', sequence elements as name[i]
//    ("header.stamp.sec", "wrench.force.x", "position[2]"). This reads the bytes as received,
//    independent of the idlc types that wrote them.
// Names are full ROS names, "geometry_msgs/msg/WrenchStamped". Unknown types and malformed data
// throw std::invalid_argument saying which type/field and byte offset.

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

namespace moth::tools::record {

// "geometry_msgs::msg::dds_::WrenchStamped_" -> "geometry_msgs/msg/WrenchStamped"; nullopt for a
// DDS type name that is not in ROS 2's <pkg>::msg::dds_::<Type>_ form.
std::optional<std::string> ros_type_from_dds(const std::string& dds_type_name);

// True when moth has the .msg definition of `ros_type` and of everything it uses.
bool has_msg_definition(const std::string& ros_type);

std::string ros2msg_schema(const std::string& ros_type);

using FlatSample = std::vector<std::pair<std::string, std::string>>;
FlatSample flatten_cdr(const std::string& ros_type, std::span<const uint8_t> cdr);

}  // namespace moth::tools::record
