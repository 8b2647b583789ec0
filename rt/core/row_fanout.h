#pragma once
// Fan-out of the logged rows: every consumer (the CSV writer, a DDS publisher, a recorder, ...)
// gets every row, through a RowRing of its own.
//
// Threads. The cycle thread is the only producer: each logged cycle it copies the row into each
// consumer's ring (one copy of size() doubles per consumer). Each consumer is read by one thread
// of its choice, the only one that calls its front()/pop()/drain(): the thread that called
// Executive::run() (a RowSink, called back there), or its own thread, which drains until
// closed().
//
// Who waits. Stepped clock: a full ring makes the cycle wait until that consumer frees a slot
// (time is virtual and nothing may be lost), so every consumer must be drained while the run
// goes on. Real-time clock: a full ring drops the row for that consumer only and counts it
// (rows_lost()); the cycle and the other consumers never wait for a slow one.
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "rt/core/row_ring.h"
#include "rt/core/signal_log.h"

namespace moth::rt {

class RowConsumer {
 public:
  RowConsumer(std::string name, std::size_t values_per_row, std::size_t min_rows)
      : name_(std::move(name)), ring_(values_per_row, min_rows) {}
  RowConsumer(const RowConsumer&) = delete;
  RowConsumer& operator=(const RowConsumer&) = delete;

  [[nodiscard]] const std::string& name() const noexcept { return name_; }
  [[nodiscard]] std::size_t capacity_rows() const noexcept { return ring_.capacity(); }

  // Consumer thread: the oldest row not yet read, in place; false when none is waiting. The view
  // stays valid until pop().
  [[nodiscard]] bool front(RowView& row) noexcept { return ring_.front(row); }
  void pop() noexcept {
    ring_.pop();
    ++rows_read_;
  }
  // Consumer thread: calls f(const RowView&) for every waiting row, in order; returns how many.
  template <class F>
  std::size_t drain(F&& f) {
    std::size_t n = 0;
    RowView row;
    while (ring_.front(row)) {
      f(static_cast<const RowView&>(row));
      pop();
      ++n;
    }
    return n;
  }
  // Any thread: rows pushed and not yet read (a consumer's backlog, for monitoring).
  [[nodiscard]] std::size_t rows_waiting() const noexcept { return ring_.size_approx(); }
  // Consumer thread: rows read so far.
  [[nodiscard]] std::uint64_t rows_read() const noexcept { return rows_read_; }

  // Any thread. True once the run has ended: no row comes after those waiting now, so a consumer
  // that sees closed() and then drains has had every row.
  [[nodiscard]] bool closed() const noexcept { return closed_.load(std::memory_order_acquire); }
  // Any thread: rows this consumer lost because its ring was full (real-time clock only). Final
  // once closed().
  [[nodiscard]] std::uint64_t rows_lost() const noexcept { return ring_.dropped_total(); }

 private:
  friend class RowFanout;
  std::string name_;
  RowRing ring_;
  std::uint64_t rows_read_ = 0;
  std::atomic<bool> closed_{false};
};

class RowFanout {
 public:
  // Non-RT: fixes the row (the frozen registry's chunks) and each ring's capacity in rows.
  void configure(const SignalRegistry& signals, std::size_t min_rows);
  [[nodiscard]] bool configured() const noexcept { return configured_; }

  // Non-RT, after configure() and before the cycle starts. Throws std::invalid_argument on an
  // empty or duplicate name, std::logic_error before configure().
  RowConsumer& add(const std::string& name);

  // RT, the single producer: offers one row to every consumer. wait_for_room (stepped clock):
  // wait until each ring has a free slot; otherwise a full ring drops the row and counts it.
  void push(std::uint64_t cycle, double time_s, bool wait_for_room) noexcept;

  // Non-RT, once the producer has pushed its last row: closed() turns true for every consumer.
  void close() noexcept;

  // Rows offered to the consumers so far (any thread).
  [[nodiscard]] std::uint64_t rows_offered() const noexcept {
    return rows_offered_.load(std::memory_order_relaxed);
  }
  [[nodiscard]] const std::vector<std::unique_ptr<RowConsumer>>& consumers() const noexcept {
    return consumers_;
  }

 private:
  std::vector<std::span<const double>> pieces_;
  std::size_t values_ = 0;
  std::size_t min_rows_ = 0;
  bool configured_ = false;
  std::vector<std::unique_ptr<RowConsumer>> consumers_;
  std::vector<RowRing*> rings_;  // the consumers' rings, flat for the cycle
  std::atomic<std::uint64_t> rows_offered_{0};
};

}  // namespace moth::rt
