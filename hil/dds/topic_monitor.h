#pragma once
// What a DDS domain carries, as `ros2 topic list -t` / `ros2 topic hz` / `ros2 topic echo` show
// it: topics and their types from discovery (the built-in DCPSPublication topic), and for the
// types moth knows (type_support.h) a reader per topic that counts samples (rate) and keeps the
// newest one's text. Non-RT, single-threaded: call poll() every few tens of milliseconds.
#include <dds/dds.h>

#include <cstdint>
#include <deque>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "hil/dds/type_support.h"

namespace moth::hil::dds {

struct MonitoredTopic {
  std::string dds_name;  // rt/moth/hil/wrench
  std::string ros_name;  // /moth/hil/wrench
  std::string dds_type;  // geometry_msgs::msg::dds_::WrenchStamped_
  std::string ros_type;  // geometry_msgs/msg/WrenchStamped
  std::size_t writers{};
  bool reliable{};
  bool transient_local{};
  bool known_type{};
  std::uint64_t samples{};  // received since the monitor started
  double rate_hz{};         // over the arrivals of the rate window; 0 with fewer than two
  std::string latest;       // summary of the newest sample
  std::string latest_echo;  // its echo form
};

class TopicMonitor {
 public:
  // rate_window_s: the span of arrivals the rate is computed over (the newest ones).
  explicit TopicMonitor(dds_entity_t participant, double rate_window_s = 2.0);
  ~TopicMonitor();
  TopicMonitor(const TopicMonitor&) = delete;
  TopicMonitor& operator=(const TopicMonitor&) = delete;

  // Takes discovery data and samples; calls on_sample(topic, echo text) for every sample of the
  // topic set_echo() names.
  void poll();
  void set_echo(const std::string& ros_or_dds_name,
                std::function<void(const MonitoredTopic&, const std::string&)> on_sample);

  [[nodiscard]] std::vector<MonitoredTopic> topics() const;  // sorted by name

 private:
  struct Entry {
    MonitoredTopic info;
    const TypeSupport* type = nullptr;
    dds_entity_t reader = 0;
    std::deque<std::int64_t> arrivals_ns;  // source timestamps of the newest samples
    std::int64_t last_poll_with_data_ns = 0;
    std::map<std::string, bool> writer_keys;  // writer GUIDs (hex) alive on this topic
  };
  void take_discovery();
  void take_samples(Entry& e, std::int64_t now_ns);
  void ensure_reader(Entry& e);

  dds_entity_t participant_;
  dds_entity_t publications_ = 0;
  std::int64_t window_ns_;
  std::map<std::string, std::unique_ptr<Entry>> entries_;  // by DDS topic name
  std::string echo_topic_;
  std::function<void(const MonitoredTopic&, const std::string&)> on_sample_;
};

}  // namespace moth::hil::dds
