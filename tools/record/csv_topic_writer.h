#pragma once
// One CSV file per recorded topic: log_time_ns, publish_time_ns, then every field of the message
// flattened (ros2msg.h: "wrench.force.x", "position[0]"). The columns are those of the first
// sample; a later sample with more elements in a sequence loses the extra ones (counted in
// dropped_values), one with fewer leaves those cells empty.

#include <cstdint>
#include <fstream>
#include <string>
#include <vector>

#include "tools/record/ros2msg.h"

namespace moth::tools::record {

// "/moth/hil/wrench" -> "moth_hil_wrench.csv"
std::string csv_file_name(const std::string& ros_topic);

class CsvTopicWriter {
 public:
  explicit CsvTopicWriter(const std::string& path);  // throws std::runtime_error
  void write(uint64_t log_time_ns, uint64_t publish_time_ns, const FlatSample& sample);
  uint64_t dropped_values() const { return dropped_values_; }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  std::ofstream out_;
  std::vector<std::string> columns_;
  uint64_t dropped_values_ = 0;
};

}  // namespace moth::tools::record
