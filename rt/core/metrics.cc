#include "rt/core/metrics.h"

#include <stdexcept>

namespace moth::rt {

void Metrics::set(const std::string& key, double value) {
  for (auto& [k, v] : entries_) {
    if (k == key) {
      v = value;
      return;
    }
  }
  entries_.emplace_back(key, value);
}

double Metrics::at(const std::string& key) const {
  for (const auto& [k, v] : entries_) {
    if (k == key) return v;
  }
  throw std::out_of_range("no metric '" + key + "'");
}

bool Metrics::has(const std::string& key) const noexcept {
  for (const auto& [k, v] : entries_) {
    if (k == key) return true;
  }
  return false;
}

bool Metrics::set_fault_kind(const std::string& kind) {
  if (!fault_kind_.empty()) return false;
  fault_kind_ = kind;
  return true;
}

void Metrics::add_fault_field(const std::string& key, const std::string& text) {
  fault_fields_.push_back({key, text, 0.0, false});
}

void Metrics::add_fault_field(const std::string& key, double number) {
  fault_fields_.push_back({key, {}, number, true});
}

}  // namespace moth::rt
