#pragma once
// Scalar results a scenario reports at the end of a run (summary.json "metrics"). Non-RT.
#include <string>
#include <utility>
#include <vector>

namespace moth::rt {

class Metrics {
 public:
  // Sets (or replaces) a metric. Keys carry their unit: "max_force_N", "settle_time_s".
  void set(const std::string& key, double value);
  [[nodiscard]] const std::vector<std::pair<std::string, double>>& entries() const noexcept {
    return entries_;
  }
  // Value of a key; throws std::out_of_range naming the key if absent.
  [[nodiscard]] double at(const std::string& key) const;
  [[nodiscard]] bool has(const std::string& key) const noexcept;

 private:
  std::vector<std::pair<std::string, double>> entries_;  // insertion order, as reported
};

}  // namespace moth::rt
