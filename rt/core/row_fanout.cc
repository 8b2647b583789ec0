#include "rt/core/row_fanout.h"

#include <sched.h>

#include <stdexcept>

namespace moth::rt {

void RowFanout::configure(const SignalRegistry& signals, std::size_t min_rows) {
  if (!consumers_.empty()) throw std::logic_error("row fan-out: configured twice");
  pieces_ = signals.pieces();
  values_ = signals.size();
  min_rows_ = min_rows;
  configured_ = true;
}

RowConsumer& RowFanout::add(const std::string& name) {
  if (!configured_) {
    throw std::logic_error("row consumer '" + name +
                           "': add it after configure() (the row width is known only then)");
  }
  if (name.empty()) throw std::invalid_argument("row consumer: the name must not be empty");
  for (const auto& c : consumers_) {
    if (c->name() == name) {
      throw std::invalid_argument("row consumer '" + name + "' registered twice");
    }
  }
  consumers_.push_back(std::make_unique<RowConsumer>(name, values_, min_rows_));
  rings_.push_back(&consumers_.back()->ring_);
  return *consumers_.back();
}

void RowFanout::push(std::uint64_t cycle, double time_s, bool wait_for_room) noexcept {
  for (RowRing* ring : rings_) {
    // Stepped: once full() is false the push cannot fail (only the producer fills the ring).
    if (wait_for_room) {
      while (ring->full()) sched_yield();
    }
    (void)ring->try_push(cycle, time_s, pieces_);
  }
  rows_offered_.store(rows_offered_.load(std::memory_order_relaxed) + 1, std::memory_order_relaxed);
}

void RowFanout::close() noexcept {
  for (const auto& c : consumers_) c->closed_.store(true, std::memory_order_release);
}

}  // namespace moth::rt
