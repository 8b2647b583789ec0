#include "rt/core/spsc_ring.h"

#include <gtest/gtest.h>

#include <atomic>
#include <cstdint>
#include <memory>
#include <new>
#include <thread>

#include "rt/core/alloc_guard.h"
#include "tests/rt/buffers/stress_scale.h"

namespace moth::rt {
namespace {

// An item whose payload is derived from its sequence number and sealed by a checksum, so the
// consumer can tell a torn or misplaced copy from a good one.
struct Item {
  std::uint64_t seq = 0;
  std::uint64_t payload[4] = {};
  std::uint64_t checksum = 0;
};

constexpr std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

std::uint64_t checksum_of(const Item& item) {
  std::uint64_t c = splitmix64(item.seq);
  for (std::uint64_t p : item.payload) c = splitmix64(c ^ p);
  return c;
}

Item make_item(std::uint64_t seq) {
  Item item;
  item.seq = seq;
  for (std::uint64_t i = 0; i < 4; ++i) item.payload[i] = splitmix64(seq * 4 + i);
  item.checksum = checksum_of(item);
  return item;
}

bool intact(const Item& item) {
  for (std::uint64_t i = 0; i < 4; ++i) {
    if (item.payload[i] != splitmix64(item.seq * 4 + i)) return false;
  }
  return item.checksum == checksum_of(item);
}

// Layout: the producer's and the consumer's indices never share a cache line.
using SnapshotRing = SpscRing<Item, 1024>;
#ifdef __cpp_lib_hardware_interference_size  // GCC's libstdc++ has it, clang's use of it not
static_assert(kCacheLineBytes >= std::hardware_destructive_interference_size);
#endif
static_assert(alignof(detail::SpscProducerIndex) == kCacheLineBytes);
static_assert(sizeof(detail::SpscProducerIndex) % kCacheLineBytes == 0);
static_assert(alignof(detail::SpscConsumerIndex) == kCacheLineBytes);
static_assert(sizeof(detail::SpscConsumerIndex) % kCacheLineBytes == 0);
static_assert(alignof(SnapshotRing) >= kCacheLineBytes);
static_assert(sizeof(SnapshotRing) % kCacheLineBytes == 0);
static_assert(SnapshotRing::capacity() == 1024);

TEST(SpscRingLayout, HeadAndTailOnDistinctCacheLines) {
  SpscRing<std::uint32_t, 8> ring;
  const auto head = reinterpret_cast<std::uintptr_t>(ring.head_address());
  const auto tail = reinterpret_cast<std::uintptr_t>(ring.tail_address());
  EXPECT_NE(head / kCacheLineBytes, tail / kCacheLineBytes);
  const std::uintptr_t gap = head > tail ? head - tail : tail - head;
  EXPECT_GE(gap, kCacheLineBytes);
}

TEST(SpscRing, FillsToCapacityThenDropsAndCountsEachDrop) {
  SpscRing<std::uint32_t, 8> ring;
  EXPECT_EQ(ring.capacity(), 8u);
  for (std::uint32_t i = 0; i < 8; ++i) {
    EXPECT_TRUE(ring.try_push(i));
    EXPECT_EQ(ring.size_approx(), i + 1u);
  }
  EXPECT_FALSE(ring.try_push(100));
  EXPECT_FALSE(ring.try_push(101));
  EXPECT_EQ(ring.dropped_total(), 2u);
  EXPECT_EQ(ring.take_lost(), 2u);
  EXPECT_EQ(ring.take_lost(), 0u);  // reported once only
  EXPECT_EQ(ring.size_approx(), 8u);

  // Dropping never overwrote: the ring still holds 0..7 in order.
  std::uint32_t value = 0;
  for (std::uint32_t i = 0; i < 8; ++i) {
    ASSERT_TRUE(ring.try_pop(value));
    EXPECT_EQ(value, i);
  }
  value = 77;
  EXPECT_FALSE(ring.try_pop(value));
  EXPECT_EQ(value, 77u);  // untouched when empty
  EXPECT_EQ(ring.size_approx(), 0u);

  EXPECT_TRUE(ring.try_push(5));
  EXPECT_EQ(ring.dropped_total(), 2u);
  EXPECT_EQ(ring.take_lost(), 0u);
}

TEST(SpscRing, WrapsAroundManyTimesPreservingOrder) {
  // Fill levels cycle through 1..capacity so that head and tail cross the slot array boundary
  // at every offset.
  SpscRing<Item, 16> ring;
  std::uint64_t next_push = 0;
  std::uint64_t next_pop = 0;
  for (int round = 0; round < 200; ++round) {
    const int burst = 1 + round % 16;
    for (int i = 0; i < burst; ++i) ASSERT_TRUE(ring.try_push(make_item(next_push++)));
    Item item;
    for (int i = 0; i < burst; ++i) {
      ASSERT_TRUE(ring.try_pop(item));
      ASSERT_EQ(item.seq, next_pop++);
      ASSERT_TRUE(intact(item));
    }
  }
  EXPECT_EQ(ring.dropped_total(), 0u);
}

TEST(SpscRing, PushPopAndLossAccountingDoNotAllocate) {
  SpscRing<Item, 64> ring;
  const Item in = make_item(1);
  Item out;
  AllocationCounter counter;
  for (int i = 0; i < 1000; ++i) {
    (void)ring.try_push(in);  // overflows after 64: exercises the drop path too
  }
  for (int i = 0; i < 100; ++i) (void)ring.try_pop(out);
  const std::uint64_t lost = ring.take_lost();
  const std::size_t size = ring.size_approx();
  EXPECT_EQ(counter.count(), 0u);
  EXPECT_EQ(lost, 1000u - 64u);
  EXPECT_EQ(size, 0u);
}

// Two threads, a producer that retries until each item is accepted: every item arrives exactly
// once, in order and intact, and each refused try was counted as a drop.
TEST(SpscRingStress, LosslessTransferKeepsOrderAndIntegrity) {
  const std::uint64_t items = test::stress_count(4'000'000);
  auto ring = std::make_unique<SpscRing<Item, 1024>>();
  std::uint64_t refused_tries = 0;  // producer's own count, read after join

  std::thread producer([&] {
    for (std::uint64_t seq = 0; seq < items; ++seq) {
      const Item item = make_item(seq);
      while (!ring->try_push(item)) {
        ++refused_tries;
        std::this_thread::yield();  // progress even when both threads share one core
      }
    }
  });

  std::uint64_t received = 0;
  std::uint64_t out_of_order = 0;
  std::uint64_t corrupt = 0;
  Item item;
  while (received < items) {
    if (!ring->try_pop(item)) {
      std::this_thread::yield();
      continue;
    }
    if (item.seq != received) ++out_of_order;
    if (!intact(item)) ++corrupt;
    ++received;
  }
  producer.join();

  EXPECT_EQ(out_of_order, 0u);
  EXPECT_EQ(corrupt, 0u);
  EXPECT_FALSE(ring->try_pop(item));
  // Produced = attempts = accepted + refused; accepted all arrived.
  EXPECT_EQ(ring->dropped_total(), refused_tries);
  EXPECT_EQ(received + ring->dropped_total(), items + refused_tries);
  EXPECT_EQ(ring->take_lost(), refused_tries);
}

// Busy work standing in for a slow consumer (a DDS write or a disk flush) or for the producer's
// own cycle work.
std::uint64_t burn(std::uint64_t rounds) {
  std::uint64_t x = rounds;
  for (std::uint64_t i = 0; i < rounds; ++i) x = splitmix64(x);
  return x;
}

// Producer never retries and is paced (a little work every 16 items); the consumer stalls for
// much longer every 256 items, so the ring overflows in bursts and drains in between: drops and
// deliveries interleave all through the run. Each item's sequence number tells the consumer how
// many were lost before it, which must agree exactly with take_lost().
TEST(SpscRingStress, SlowConsumerAccountsEveryLossExactly) {
  const std::uint64_t attempts = test::stress_count(1'000'000);
  auto ring = std::make_unique<SpscRing<Item, 256>>();
  std::atomic<bool> first_drop_seen{false};
  std::atomic<std::uint64_t> producer_sink{0};

  std::thread producer([&] {
    std::uint64_t sink = 0;
    for (std::uint64_t seq = 0; seq < attempts; ++seq) {
      if (!ring->try_push(make_item(seq))) first_drop_seen.store(true, std::memory_order_release);
      if (seq % 16 == 15) sink += burn(500);
    }
    producer_sink.store(sink, std::memory_order_relaxed);
  });

  // Gate: no pop before the first drop, so the test is about drops whatever the scheduling.
  while (!first_drop_seen.load(std::memory_order_acquire)) std::this_thread::yield();

  std::uint64_t received = 0;
  std::uint64_t gaps = 0;           // items missing from the sequence
  std::uint64_t lost_reported = 0;  // sum of take_lost()
  std::uint64_t next_seq = 0;
  std::uint64_t out_of_order = 0;
  std::uint64_t corrupt = 0;
  std::uint64_t under_reported = 0;  // pops where drops before the item were not yet reported
  std::uint64_t sink = 0;
  bool producer_done = false;
  Item item;
  for (;;) {
    if (!ring->try_pop(item)) {
      if (producer_done) break;
      std::this_thread::yield();
      // Every attempt accounted for means the producer is done and the ring is drained; one more
      // pop attempt above confirms it before leaving.
      producer_done = received + ring->dropped_total() == attempts;
      continue;
    }
    if (item.seq < next_seq) ++out_of_order;
    if (!intact(item)) ++corrupt;
    gaps += item.seq - next_seq;
    next_seq = item.seq + 1;
    ++received;
    // Every drop before this item happened before its push, so it is already visible.
    lost_reported += ring->take_lost();
    if (lost_reported < gaps) ++under_reported;
    if (received % 256 == 0) sink += burn(6'000);
  }
  producer.join();
  lost_reported += ring->take_lost();
  gaps += attempts - next_seq;  // drops after the last received item

  EXPECT_NE(sink + producer_sink.load(), 1u);  // keeps burn() alive
  EXPECT_EQ(out_of_order, 0u);
  EXPECT_EQ(corrupt, 0u);
  EXPECT_EQ(under_reported, 0u);
  EXPECT_GT(ring->dropped_total(), 0u);
  EXPECT_GE(received, ring->capacity());  // the ring was full when the consumer started
  EXPECT_EQ(received + ring->dropped_total(), attempts);
  EXPECT_EQ(lost_reported, ring->dropped_total());
  EXPECT_EQ(gaps, ring->dropped_total());
}

}  // namespace
}  // namespace moth::rt
