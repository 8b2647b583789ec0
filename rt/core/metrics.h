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

  // What a task knows about the fault that ended the run (summary.json "fault": {"kind": ...,
  // then the fields}): a stable kind ("can_heartbeat_lost") and its details (node, bus, the
  // cycles). The first task to set it wins; fields are text or numbers, in insertion order.
  struct FaultField {
    std::string key;
    std::string text;  // used when !is_number
    double number = 0.0;
    bool is_number = false;
  };
  // True when this call set the kind (no fault kind was set before).
  bool set_fault_kind(const std::string& kind);
  void add_fault_field(const std::string& key, const std::string& text);
  void add_fault_field(const std::string& key, double number);
  [[nodiscard]] const std::string& fault_kind() const noexcept { return fault_kind_; }
  [[nodiscard]] const std::vector<FaultField>& fault_fields() const noexcept {
    return fault_fields_;
  }

 private:
  std::vector<std::pair<std::string, double>> entries_;  // insertion order, as reported
  std::string fault_kind_;
  std::vector<FaultField> fault_fields_;
};

}  // namespace moth::rt
