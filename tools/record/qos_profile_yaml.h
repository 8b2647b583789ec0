#pragma once
// A writer's QoS as the `offered_qos_profiles` channel metadata of MCAP's ros2 profile: the YAML
// list rosbag2 writes, one entry per offering writer, with rmw's enum numbers (history 1 keep
// last / 2 keep all; reliability 1 reliable / 2 best effort; durability 1 transient local /
// 2 volatile; liveliness 1 automatic / 3 manual by topic) and an infinite duration as
// sec 2147483647, nsec 4294967295.

#include <dds/dds.h>

#include <string>
#include <vector>

namespace moth::tools::record {

std::string offered_qos_profiles_yaml(const std::vector<const dds_qos_t*>& writer_qos);

}  // namespace moth::tools::record
