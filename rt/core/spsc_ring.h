#pragma once
// Wait-free single-producer single-consumer ring (the RT -> non-RT snapshot path, and
// non-RT -> RT command queues). Layout after rigtorp/SPSCQueue: the producer's and the consumer's
// indices sit on separate cache lines, and each side keeps a cached copy of the other side's index
// so that the shared line is touched only when the cached view says "full" or "empty".
//
// A full ring drops the new item: the producer never blocks and never overwrites data the consumer
// may be reading. Every drop is counted, and the consumer can report exactly how many items it
// lost (take_lost()).
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <type_traits>

namespace moth::rt {

// Cache-line size used for padding. A fixed constant rather than
// std::hardware_destructive_interference_size: GCC warns (-Winterference-size) that the latter
// may change with -mtune, which would silently change the layout of types in headers. The test
// checks that this is not smaller than the compiler's value.
inline constexpr std::size_t kCacheLineBytes = 64;

namespace detail {

// Written by the producer only; read by the consumer when its cached head says "empty".
struct alignas(kCacheLineBytes) SpscProducerIndex {
  std::atomic<std::uint64_t> head{0};     // next slot to write (monotonic item count)
  std::uint64_t cached_tail = 0;          // producer's last view of the consumer's tail
  std::atomic<std::uint64_t> dropped{0};  // items refused because the ring was full
};

// Written by the consumer only; read by the producer when its cached tail says "full".
struct alignas(kCacheLineBytes) SpscConsumerIndex {
  std::atomic<std::uint64_t> tail{0};  // next slot to read (monotonic item count)
  std::uint64_t cached_head = 0;       // consumer's last view of the producer's head
  std::uint64_t lost_reported = 0;     // dropped count at the last take_lost()
};

// Both index blocks fill whole cache lines, so two of them can never share one.
static_assert(alignof(SpscProducerIndex) == kCacheLineBytes &&
              sizeof(SpscProducerIndex) % kCacheLineBytes == 0);
static_assert(alignof(SpscConsumerIndex) == kCacheLineBytes &&
              sizeof(SpscConsumerIndex) % kCacheLineBytes == 0);
static_assert(std::atomic<std::uint64_t>::is_always_lock_free);

#if defined(__SANITIZE_THREAD__)
// GCC's ThreadSanitizer pass does not instrument an inline-expanded memcpy (nor an aggregate
// copy) of a block that is not 1, 2, 4, 8 or 16 bytes long, so a race on a slot's contents
// would go unreported. Under TSan the copies go through the library memcpy, which TSan
// intercepts and checks; the volatile pointer keeps the compiler from expanding it inline.
inline void* (*volatile tsan_visible_memcpy)(void*, const void*, std::size_t) = &::memcpy;
#endif

// Copies the bytes of a trivially copyable object: the buffers' only access to shared slots.
inline void copy_bytes(void* to, const void* from, std::size_t size) noexcept {
#if defined(__SANITIZE_THREAD__)
  tsan_visible_memcpy(to, from, size);
#else
  std::memcpy(to, from, size);
#endif
}

}  // namespace detail

// T: trivially copyable (copied with memcpy, no constructor runs on the RT path).
// N: a power of two; all N slots are usable (indices are free-running 64-bit counters, so "full"
// is head - tail == N and no slot has to stay empty).
// The storage is inline (N * sizeof(T) bytes): a large ring is owned through std::unique_ptr,
// created at configure time.
template <class T, std::size_t N>
class SpscRing {
  static_assert(N >= 1 && (N & (N - 1)) == 0, "SpscRing: N must be a power of two");
  static_assert(std::is_trivially_copyable_v<T>, "SpscRing: T must be trivially copyable");

 public:
  SpscRing() noexcept = default;
  SpscRing(const SpscRing&) = delete;
  SpscRing& operator=(const SpscRing&) = delete;

  static constexpr std::size_t capacity() noexcept { return N; }

  // Producer. Copies `item` into the ring; false when the ring is full, in which case the item
  // is dropped and counted.
  [[nodiscard]] bool try_push(const T& item) noexcept {
    const std::uint64_t head = producer_.head.load(std::memory_order_relaxed);
    if (head - producer_.cached_tail == N) {
      // Acquire: the consumer's reads of the slot we are about to reuse happen before this.
      producer_.cached_tail = consumer_.tail.load(std::memory_order_acquire);
      if (head - producer_.cached_tail == N) {
        // Single writer: a load and a store, no read-modify-write needed.
        producer_.dropped.store(producer_.dropped.load(std::memory_order_relaxed) + 1,
                                std::memory_order_relaxed);
        return false;
      }
    }
    detail::copy_bytes(slot(head), &item, sizeof(T));
    // Release: publishes the slot contents (and any earlier drop count) with the new head.
    producer_.head.store(head + 1, std::memory_order_release);
    return true;
  }

  // Consumer. Moves the oldest item into `out`; false (and `out` untouched) when empty.
  [[nodiscard]] bool try_pop(T& out) noexcept {
    const std::uint64_t tail = consumer_.tail.load(std::memory_order_relaxed);
    if (tail == consumer_.cached_head) {
      // Acquire: pairs with the producer's release of head, making the slot contents visible.
      consumer_.cached_head = producer_.head.load(std::memory_order_acquire);
      if (tail == consumer_.cached_head) return false;
    }
    detail::copy_bytes(&out, slot(tail), sizeof(T));
    // Release: our read of the slot happens before the producer may overwrite it.
    consumer_.tail.store(tail + 1, std::memory_order_release);
    return true;
  }

  // Items in the ring, from any thread; exact when called by the producer or the consumer with
  // the other side idle, otherwise a value the ring held at some instant during the call.
  std::size_t size_approx() const noexcept {
    // Tail first: head only grows, so head - tail cannot be negative; a stale tail can make
    // the difference exceed N, hence the clamp.
    const std::uint64_t tail = consumer_.tail.load(std::memory_order_acquire);
    const std::uint64_t head = producer_.head.load(std::memory_order_acquire);
    const std::uint64_t used = head - tail;
    return used > N ? N : static_cast<std::size_t>(used);
  }

  // Total items dropped by the producer since construction (any thread). Called on the consumer
  // thread after a successful try_pop(), it includes at least every drop that happened before the
  // popped item was pushed (the relaxed load is ordered after the acquire of head).
  std::uint64_t dropped_total() const noexcept {
    return producer_.dropped.load(std::memory_order_relaxed);
  }

  // Consumer: items dropped since the previous take_lost() call (or construction). The sum of
  // all take_lost() results equals dropped_total() once the producer has stopped.
  std::uint64_t take_lost() noexcept {
    const std::uint64_t total = producer_.dropped.load(std::memory_order_relaxed);
    const std::uint64_t lost = total - consumer_.lost_reported;
    consumer_.lost_reported = total;
    return lost;
  }

  // For layout tests: addresses of the two indices.
  const void* head_address() const noexcept { return &producer_.head; }
  const void* tail_address() const noexcept { return &consumer_.tail; }

 private:
  static constexpr std::uint64_t kMask = N - 1;

  static constexpr std::size_t kSlotAlign = alignof(T) > kCacheLineBytes ? alignof(T)
                                                                         : kCacheLineBytes;

  unsigned char* slot(std::uint64_t index) noexcept {
    return &storage_[(index & kMask) * sizeof(T)];
  }

  detail::SpscProducerIndex producer_;
  detail::SpscConsumerIndex consumer_;
  // Raw bytes starting on their own cache line, so no slot shares a line with either index.
  // sizeof(SpscRing) is a multiple of the alignment, so the last slot's line is not shared with
  // a neighbouring object either.
  alignas(kSlotAlign) unsigned char storage_[N * sizeof(T)];
};

}  // namespace moth::rt
