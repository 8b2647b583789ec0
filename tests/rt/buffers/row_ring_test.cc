#include "rt/core/row_ring.h"

#include <gtest/gtest.h>

#include <atomic>
#include <cstdint>
#include <span>
#include <thread>
#include <vector>

#include "rt/core/alloc_guard.h"
#include "stress_scale.h"

namespace moth::rt {
namespace {

TEST(RowRing, CapacityIsAPowerOfTwoAndSlotsAreWholeCacheLines) {
  const RowRing ring(600, 1000);
  EXPECT_EQ(ring.capacity(), 1024u);
  EXPECT_EQ(ring.values_per_row(), 600u);
  // 2 header words + 600 values = 4816 bytes, padded to 76 lines of 64 bytes.
  EXPECT_EQ(ring.stride_bytes(), 4864u);
  EXPECT_EQ(RowRing(0, 1).capacity(), 2u);
  EXPECT_EQ(RowRing(0, 1).stride_bytes(), 64u);
}

TEST(RowRing, RowsComeOutInOrderAndAFullRingDropsAndCounts) {
  RowRing ring(3, 4);
  ASSERT_EQ(ring.capacity(), 4u);
  const double a[2] = {1.0, 2.0};
  const double b[1] = {3.0};
  const std::span<const double> pieces[2] = {a, b};
  for (std::uint64_t k = 0; k < 6; ++k) {
    const bool pushed = ring.try_push(k, 0.001 * static_cast<double>(k), pieces);
    EXPECT_EQ(pushed, k < 4) << k;
  }
  EXPECT_EQ(ring.dropped_total(), 2u);
  EXPECT_TRUE(ring.full());
  RowView row;
  for (std::uint64_t k = 0; k < 4; ++k) {
    ASSERT_TRUE(ring.front(row));
    EXPECT_EQ(row.cycle, k);
    EXPECT_DOUBLE_EQ(row.time_s, 0.001 * static_cast<double>(k));
    ASSERT_EQ(row.values.size(), 3u);
    EXPECT_EQ(row.values[0], 1.0);
    EXPECT_EQ(row.values[1], 2.0);
    EXPECT_EQ(row.values[2], 3.0);
    ring.pop();
  }
  EXPECT_FALSE(ring.front(row));
  EXPECT_FALSE(ring.full());
}

TEST(RowRing, PushAndPopDoNotAllocate) {
  RowRing ring(600, 8);
  std::vector<double> values(600, 1.5);
  const std::span<const double> pieces[1] = {values};
  AllocationCounter counter;
  RowView row;
  for (int k = 0; k < 100; ++k) {
    ASSERT_TRUE(ring.try_push(static_cast<std::uint64_t>(k), 0.0, pieces));
    ASSERT_TRUE(ring.front(row));
    ring.pop();
  }
  EXPECT_EQ(counter.count(), 0u);
}

// One producer, one consumer on two threads: every row arrives whole (each value is a function of
// the row's cycle, so a torn or reordered row shows), in order, and rows are either delivered or
// counted as dropped. Run under ThreadSanitizer too.
TEST(RowRing, TwoThreadsSeeWholeRowsInOrder) {
  constexpr std::size_t kValues = 300;  // two pieces, like two registry chunks
  const std::uint64_t rows = test::stress_count(100'000);
  RowRing ring(kValues, 64);
  std::vector<double> first(256), second(kValues - 256);
  const std::span<const double> pieces[2] = {first, second};
  std::uint64_t delivered = 0, bad = 0, out_of_order = 0;
  std::atomic<bool> done{false};
  std::thread consumer([&] {
    RowView row;
    std::uint64_t next_min = 0;
    for (;;) {
      const bool finished = done.load(std::memory_order_acquire);
      while (ring.front(row)) {
        if (row.cycle < next_min) ++out_of_order;
        next_min = row.cycle + 1;
        for (std::size_t i = 0; i < kValues; ++i) {
          if (row.values[i] != static_cast<double>(row.cycle * kValues + i)) ++bad;
        }
        if (row.time_s != static_cast<double>(row.cycle)) ++bad;
        ring.pop();
        ++delivered;
      }
      if (finished) break;
      std::this_thread::yield();
    }
  });
  for (std::uint64_t k = 0; k < rows; ++k) {
    for (std::size_t i = 0; i < kValues; ++i) {
      (i < 256 ? first[i] : second[i - 256]) = static_cast<double>(k * kValues + i);
    }
    (void)ring.try_push(k, static_cast<double>(k), pieces);
  }
  done.store(true, std::memory_order_release);
  consumer.join();
  EXPECT_EQ(bad, 0u);
  EXPECT_EQ(out_of_order, 0u);
  EXPECT_EQ(delivered + ring.dropped_total(), rows);
  EXPECT_GT(delivered, 0u);
}

}  // namespace
}  // namespace moth::rt
