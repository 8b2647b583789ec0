#pragma once
// The ROS 2 message definitions (.msg text) moth records, keyed by full name
// ("geometry_msgs/msg/WrenchStamped"). Generated at configure time (msg_table.cmake) from the
// .msg files: the standard ones moth publishes (tools/record/msg/) and moth's own
// (hil/dds/msg/), so the text in a recording is the file, never a second copy of it.

#include <map>
#include <string>

namespace moth::tools::record {

const std::map<std::string, std::string>& msg_texts();

}  // namespace moth::tools::record
