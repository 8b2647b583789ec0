#pragma once
// Latest-value buffer (triple buffer): one writer publishes whole values, one reader takes the
// newest complete one. Used where only the current value matters (operator set-points, parameter
// sets, the last state for a monitor), so a slow reader must not hold the writer up.
//
// Three slots: the writer owns `back`, the reader owns `front`, and `middle` is handed over with
// one atomic exchange on each side. A fresh bit in the shared index says the middle slot holds a
// value the reader has not taken yet. Neither side ever waits for the other and no slot is ever
// read while it is being written, so the copies are plain memory accesses that ThreadSanitizer
// can prove race-free (a seqlock's speculative read of a slot being written is a data race, i.e.
// undefined behaviour, even when the torn copy is discarded afterwards).
#include <atomic>
#include <cstdint>
#include <type_traits>

#include "rt/core/spsc_ring.h"  // kCacheLineBytes, detail::copy_bytes

namespace moth::rt {

template <class T>
class LatestValue {
  static_assert(std::is_trivially_copyable_v<T>, "LatestValue: T must be trivially copyable");
  static_assert(std::is_default_constructible_v<T>, "LatestValue: T must be default constructible");

 public:
  LatestValue() noexcept = default;
  LatestValue(const LatestValue&) = delete;
  LatestValue& operator=(const LatestValue&) = delete;

  // Writer: publishes a copy of `value`. Wait-free: one copy and one atomic exchange.
  void write(const T& value) noexcept {
    detail::copy_bytes(&slots_[writer_.back].value, &value, sizeof(T));
    // Release publishes the slot just written; acquire makes the reader's last reads of the slot
    // we get back happen before we overwrite it on the next write().
    const std::uint8_t previous = middle_.index.exchange(
        static_cast<std::uint8_t>(writer_.back | kFresh), std::memory_order_acq_rel);
    writer_.back = static_cast<std::uint8_t>(previous & kIndexMask);
  }

  // Reader: the newest complete value. False (and `out` untouched) if nothing was ever written.
  [[nodiscard]] bool read(T& out) noexcept {
    take_fresh();
    if (!reader_.has_value) return false;
    detail::copy_bytes(&out, &slots_[reader_.front].value, sizeof(T));
    return true;
  }

  // Reader: like read(), but true only if a value newer than the last one read arrived.
  [[nodiscard]] bool read_if_new(T& out) noexcept {
    if (!take_fresh()) return false;
    detail::copy_bytes(&out, &slots_[reader_.front].value, sizeof(T));
    return true;
  }

 private:
  static constexpr std::uint8_t kIndexMask = 0x3;
  static constexpr std::uint8_t kFresh = 0x4;

  // Swaps `front` with the middle slot if the writer has published since the last swap.
  bool take_fresh() noexcept {
    // Only the reader clears kFresh, so once this relaxed load sees it set, the exchange below
    // returns a fresh index too (possibly an even newer one).
    if ((middle_.index.load(std::memory_order_relaxed) & kFresh) == 0) return false;
    // Acquire pairs with the writer's release; release hands our old front back to the writer.
    const std::uint8_t previous = middle_.index.exchange(reader_.front, std::memory_order_acq_rel);
    reader_.front = static_cast<std::uint8_t>(previous & kIndexMask);
    reader_.has_value = true;
    return true;
  }

  struct alignas(kCacheLineBytes) Slot {
    T value{};
  };
  struct alignas(kCacheLineBytes) WriterSide {
    std::uint8_t back = 0;
  };
  struct alignas(kCacheLineBytes) Middle {
    std::atomic<std::uint8_t> index{1};  // slot index | kFresh
  };
  struct alignas(kCacheLineBytes) ReaderSide {
    std::uint8_t front = 2;
    bool has_value = false;  // a value was ever taken from the writer
  };
  static_assert(std::atomic<std::uint8_t>::is_always_lock_free);

  WriterSide writer_;
  Middle middle_;
  ReaderSide reader_;
  Slot slots_[3];
};

}  // namespace moth::rt
