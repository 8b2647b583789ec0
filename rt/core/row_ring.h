#pragma once
// Wait-free single-producer single-consumer ring of logged rows whose width is set at
// construction (configure time), not by a type: SpscRing<T, N> with a runtime row stride.
//
// Storage: one block of doubles, allocated, zeroed (so its pages are touched before the loop
// starts) and 64-byte aligned once. A slot is [cycle bits, time_s, values...], padded to whole
// cache lines so that the producer writing slot k + 1 never shares a line with the consumer
// reading slot k. Indices and drop counting as in SpscRing (rt/core/spsc_ring.h): free-running
// 64-bit counters on their own cache lines, each side caching the other's index.
//
// The consumer reads a row in place (front() gives a view into the slot) and releases it with
// pop(); the producer cannot reuse the slot before that.
#include <atomic>
#include <bit>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <new>
#include <span>

#include "rt/core/signal_log.h"
#include "rt/core/spsc_ring.h"

namespace moth::rt {

class RowRing {
 public:
  // values_per_row may be 0 (rows of cycle and time only). Capacity: the smallest power of two
  // >= min_rows (and >= 2). Throws std::invalid_argument when the ring would not fit in memory.
  RowRing(std::size_t values_per_row, std::size_t min_rows);
  RowRing(const RowRing&) = delete;
  RowRing& operator=(const RowRing&) = delete;

  [[nodiscard]] std::size_t capacity() const noexcept { return capacity_; }
  [[nodiscard]] std::size_t values_per_row() const noexcept { return values_; }
  [[nodiscard]] std::size_t stride_bytes() const noexcept { return stride_ * sizeof(double); }

  // Producer: true when a push now would fail (the consumer has not freed a slot). Exact for the
  // producer: the consumer only frees slots, so once this is false the next push succeeds.
  [[nodiscard]] bool full() noexcept {
    const std::uint64_t head = producer_.head.load(std::memory_order_relaxed);
    if (head - producer_.cached_tail < capacity_) return false;
    producer_.cached_tail = consumer_.tail.load(std::memory_order_acquire);
    return head - producer_.cached_tail >= capacity_;
  }

  // Producer: copies a row (the pieces laid end to end, values_per_row() doubles in all) into
  // the ring; false when the ring is full, in which case the row is dropped and counted.
  [[nodiscard]] bool try_push(std::uint64_t cycle, double time_s,
                              std::span<const std::span<const double>> pieces) noexcept {
    if (full()) {
      producer_.dropped.store(producer_.dropped.load(std::memory_order_relaxed) + 1,
                              std::memory_order_relaxed);
      return false;
    }
    const std::uint64_t head = producer_.head.load(std::memory_order_relaxed);
    double* slot = slot_at(head);
    const double header[2] = {std::bit_cast<double>(cycle), time_s};
    detail::copy_bytes(slot, header, sizeof(header));
    double* to = slot + kHeader;
    for (const auto& piece : pieces) {
      detail::copy_bytes(to, piece.data(), piece.size_bytes());
      to += piece.size();
    }
    // Release: publishes the slot contents (and any earlier drop count) with the new head.
    producer_.head.store(head + 1, std::memory_order_release);
    return true;
  }

  // Consumer: a view of the oldest row; false (and `row` untouched) when the ring is empty.
  [[nodiscard]] bool front(RowView& row) noexcept {
    const std::uint64_t tail = consumer_.tail.load(std::memory_order_relaxed);
    if (tail == consumer_.cached_head) {
      // Acquire: pairs with the producer's release of head, making the slot contents visible.
      consumer_.cached_head = producer_.head.load(std::memory_order_acquire);
      if (tail == consumer_.cached_head) return false;
    }
    const double* slot = slot_at(tail);
    row.cycle = std::bit_cast<std::uint64_t>(slot[0]);
    row.time_s = slot[1];
    row.values = std::span<const double>(slot + kHeader, values_);
    return true;
  }

  // Consumer: releases the row front() returned (call only after a successful front()).
  void pop() noexcept {
    // Release: our reads of the slot happen before the producer may overwrite it.
    consumer_.tail.store(consumer_.tail.load(std::memory_order_relaxed) + 1,
                         std::memory_order_release);
  }

  // Rows in the ring, from any thread (see SpscRing::size_approx()).
  [[nodiscard]] std::size_t size_approx() const noexcept {
    const std::uint64_t tail = consumer_.tail.load(std::memory_order_acquire);
    const std::uint64_t head = producer_.head.load(std::memory_order_acquire);
    const std::uint64_t used = head - tail;
    return used > capacity_ ? capacity_ : static_cast<std::size_t>(used);
  }

  // Rows dropped by the producer since construction (any thread).
  [[nodiscard]] std::uint64_t dropped_total() const noexcept {
    return producer_.dropped.load(std::memory_order_relaxed);
  }

 private:
  static constexpr std::size_t kHeader = 2;  // cycle (as bits), time_s
  static constexpr std::size_t kLineDoubles = kCacheLineBytes / sizeof(double);

  struct AlignedDelete {
    void operator()(double* p) const noexcept {
      ::operator delete[](p, std::align_val_t{kCacheLineBytes});
    }
  };

  [[nodiscard]] double* slot_at(std::uint64_t index) const noexcept {
    return storage_.get() + (index & mask_) * stride_;
  }

  detail::SpscProducerIndex producer_;
  detail::SpscConsumerIndex consumer_;
  std::size_t values_;
  std::size_t stride_;  // doubles per slot, a whole number of cache lines
  std::size_t capacity_;
  std::uint64_t mask_;
  std::unique_ptr<double[], AlignedDelete> storage_;
};

}  // namespace moth::rt
