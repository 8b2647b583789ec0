#include "rt/core/signal_log.h"

#include <stdexcept>

namespace moth::rt {

double* SignalRegistry::add(const std::string& name) {
  if (frozen_) {
    throw std::logic_error("signal '" + name + "' registered after configure (the row is sized)");
  }
  if (index_of(name) >= 0) throw std::invalid_argument("signal '" + name + "' registered twice");
  const std::size_t i = names_.size();
  if (i % kChunkValues == 0) chunks_.push_back(std::make_unique<double[]>(kChunkValues));
  names_.push_back(name);
  return &chunks_[i / kChunkValues][i % kChunkValues];
}

int SignalRegistry::index_of(const std::string& name) const noexcept {
  for (std::size_t i = 0; i < names_.size(); ++i) {
    if (names_[i] == name) return static_cast<int>(i);
  }
  return -1;
}

std::vector<std::span<const double>> SignalRegistry::pieces() const {
  std::vector<std::span<const double>> out;
  std::size_t left = names_.size();
  for (const auto& chunk : chunks_) {
    const std::size_t n = left < kChunkValues ? left : kChunkValues;
    out.emplace_back(chunk.get(), n);
    left -= n;
  }
  return out;
}

}  // namespace moth::rt
