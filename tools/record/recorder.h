#pragma once
// `moth record`: discovers the ROS 2 topics on a DDS domain (the built-in DCPSPublication topic
// names each writer's topic, type and QoS), subscribes to every "rt/..." topic whose type moth
// has an idlc type and a .msg definition for, and writes what arrives:
//  - to MCAP (tools/mcap) in the ros2 profile: one schema per type (encoding ros2msg, the .msg
//    text), one channel per topic (the ROS name, message_encoding cdr, offered_qos_profiles
//    metadata from the first writer discovered), each message the CDR bytes exactly as received
//    (dds_takecdr: the serialised sample with its encapsulation header, never re-encoded);
//    log time = receive time, publish time = the writer's source timestamp;
//  - optionally to one CSV per topic (csv_topic_writer.h), decoded from those same bytes.
// The reader QoS follows the writer's reliability and durability (so a TRANSIENT_LOCAL status
// topic delivers its latched sample), with KEEP_ALL history so that 1 kHz streams lose nothing
// between two takes. Stops after `duration_s` or when *stop becomes true; the MCAP file is
// finished (summary, footer) either way.

#include <dds/dds.h>

#include <atomic>
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

namespace moth::tools::record {

struct RecordOptions {
  std::string mcap_path;                       // required
  std::string csv_dir;                         // empty: no CSV
  double duration_s = 0.0;                     // <= 0: until *stop
  dds_domainid_t domain = DDS_DOMAIN_DEFAULT;  // the Cyclone config comes from CYCLONEDDS_URI
  const std::atomic<bool>* stop = nullptr;
  std::FILE* log = stderr;  // one line per topic subscribed or skipped
};

struct RecordedTopic {
  std::string ros_topic;  // "/moth/hil/wrench"
  std::string ros_type;   // "geometry_msgs/msg/WrenchStamped"
  uint64_t messages = 0;
  uint64_t csv_dropped_values = 0;
};

struct RecordResult {
  std::vector<RecordedTopic> topics;
  std::vector<std::string> skipped;  // "rt/x (type T): why"
  uint64_t messages = 0;
  uint64_t csv_decode_errors = 0;
};

// Throws std::runtime_error for a DDS or file error (what failed and why).
RecordResult record(const RecordOptions& options);

}  // namespace moth::tools::record
