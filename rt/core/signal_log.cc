#include "rt/core/signal_log.h"

#include <stdexcept>

namespace moth::rt {

double* SignalRegistry::add(const std::string& name) {
  if (index_of(name) >= 0) throw std::invalid_argument("signal '" + name + "' registered twice");
  if (names_.size() >= kMaxSignals) {
    throw std::invalid_argument("signal '" + name + "': more than " + std::to_string(kMaxSignals) +
                                " signals registered");
  }
  names_.push_back(name);
  return &row_.values[names_.size() - 1];
}

int SignalRegistry::index_of(const std::string& name) const noexcept {
  for (std::size_t i = 0; i < names_.size(); ++i) {
    if (names_[i] == name) return static_cast<int>(i);
  }
  return -1;
}

}  // namespace moth::rt
