#include "tools/record/csv_topic_writer.h"

#include <cerrno>
#include <cstring>
#include <map>
#include <stdexcept>

namespace moth::tools::record {
namespace {

// RFC 4180: quote a cell holding a comma, quote or line break; double the quotes inside.
std::string cell(const std::string& value) {
  if (value.find_first_of(",\"\r\n") == std::string::npos) return value;
  std::string q = "\"";
  for (char c : value) {
    if (c == '"') q += '"';
    q += c;
  }
  return q + "\"";
}

}  // namespace

std::string csv_file_name(const std::string& ros_topic) {
  std::string name = ros_topic.substr(ros_topic.find_first_not_of('/'));
  for (char& c : name)
    if (c == '/') c = '_';
  return name + ".csv";
}

CsvTopicWriter::CsvTopicWriter(const std::string& path) : path_(path), out_(path) {
  if (!out_) {
    throw std::runtime_error(path + ": cannot create the CSV file (" + std::strerror(errno) + ")");
  }
}

void CsvTopicWriter::write(uint64_t log_time_ns, uint64_t publish_time_ns,
                           const FlatSample& sample) {
  if (columns_.empty()) {
    out_ << "log_time_ns,publish_time_ns";
    for (const auto& [name, value] : sample) {
      columns_.push_back(name);
      out_ << ',' << cell(name);
    }
    out_ << '\n';
  }
  out_ << log_time_ns << ',' << publish_time_ns;
  bool same_shape = sample.size() == columns_.size();
  for (std::size_t i = 0; same_shape && i < sample.size(); ++i)
    same_shape = sample[i].first == columns_[i];
  if (same_shape) {  // the usual case: the columns in the same order
    for (const auto& [name, value] : sample) out_ << ',' << cell(value);
  } else {
    const std::map<std::string, std::string> values(sample.begin(), sample.end());
    std::size_t used = 0;
    for (const std::string& column : columns_) {
      out_ << ',';
      if (auto it = values.find(column); it != values.end()) {
        out_ << cell(it->second);
        ++used;
      }
    }
    dropped_values_ += values.size() - used;
  }
  out_ << '\n';
}

}  // namespace moth::tools::record
