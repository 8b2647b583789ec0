#include "rt/core/latest_value.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cstdint>
#include <memory>
#include <thread>

#include "rt/core/alloc_guard.h"
#include "tests/rt/buffers/stress_scale.h"

namespace moth::rt {
namespace {

// 128 bytes: two cache lines, so a torn copy (half old, half new) is plausible if the buffer
// were wrong.
struct Wide {
  std::uint64_t field[16] = {};
};

Wide wide_of(std::uint64_t value) {
  Wide w;
  for (auto& f : w.field) f = value;
  return w;
}

bool uniform(const Wide& w) {
  for (auto f : w.field) {
    if (f != w.field[0]) return false;
  }
  return true;
}

TEST(LatestValue, ReadsNothingBeforeTheFirstWrite) {
  LatestValue<Wide> buffer;
  Wide out = wide_of(7);
  EXPECT_FALSE(buffer.read(out));
  EXPECT_FALSE(buffer.read_if_new(out));
  EXPECT_EQ(out.field[0], 7u);  // untouched
}

TEST(LatestValue, ReadGivesTheNewestValueAndReadIfNewOnlyOnce) {
  LatestValue<Wide> buffer;
  Wide out;
  buffer.write(wide_of(1));
  ASSERT_TRUE(buffer.read_if_new(out));
  EXPECT_EQ(out.field[0], 1u);
  EXPECT_FALSE(buffer.read_if_new(out));  // nothing newer
  ASSERT_TRUE(buffer.read(out));          // but the last value stays readable
  EXPECT_EQ(out.field[0], 1u);

  // The writer never waits for the reader: many writes with no read in between, and the reader
  // then sees only the last one.
  for (std::uint64_t v = 2; v <= 1000; ++v) buffer.write(wide_of(v));
  ASSERT_TRUE(buffer.read(out));
  EXPECT_EQ(out.field[15], 1000u);
  EXPECT_FALSE(buffer.read_if_new(out));  // read() consumed the newness
  buffer.write(wide_of(1001));
  ASSERT_TRUE(buffer.read_if_new(out));
  EXPECT_EQ(out.field[0], 1001u);
  ASSERT_TRUE(buffer.read(out));
  EXPECT_EQ(out.field[0], 1001u);
}

TEST(LatestValue, WriteAndReadDoNotAllocate) {
  LatestValue<Wide> buffer;
  Wide out;
  AllocationCounter counter;
  for (std::uint64_t v = 0; v < 1000; ++v) {
    buffer.write(wide_of(v));
    if (v % 3 == 0) (void)buffer.read(out);
    if (v % 5 == 0) (void)buffer.read_if_new(out);
  }
  EXPECT_EQ(counter.count(), 0u);
}

// A writer publishes 1, 2, ..., n as fast as it can while a reader polls. The reader must never
// see a mix of two values, never go backwards, and must see n in the end.
TEST(LatestValueStress, ReaderNeverSeesTornOrOlderValuesAndSeesTheLast) {
  const std::uint64_t n = test::stress_count(2'000'000);
  auto buffer = std::make_unique<LatestValue<Wide>>();

  std::thread writer([&] {
    for (std::uint64_t v = 1; v <= n; ++v) buffer->write(wide_of(v));
  });

  std::uint64_t torn = 0;
  std::uint64_t backwards = 0;
  std::uint64_t stale_new = 0;  // read_if_new() true but not newer than what was seen
  std::uint64_t fresh_reads = 0;
  std::uint64_t last = 0;
  // A guard against a hang if the final value never showed up; not a speed check.
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  Wide out;
  for (std::uint64_t i = 0; last < n; ++i) {
    const bool use_if_new = (i % 2) == 0;
    const bool got = use_if_new ? buffer->read_if_new(out) : buffer->read(out);
    if (!got) {
      if ((i & 0xfff) == 0 && std::chrono::steady_clock::now() > give_up) break;
      continue;
    }
    if (!uniform(out)) ++torn;
    if (out.field[0] < last) ++backwards;
    if (use_if_new) {
      ++fresh_reads;
      if (out.field[0] <= last) ++stale_new;
    }
    last = out.field[0];
    if ((i & 0xfff) == 0 && std::chrono::steady_clock::now() > give_up) break;
  }
  writer.join();

  EXPECT_EQ(torn, 0u);
  EXPECT_EQ(backwards, 0u);
  EXPECT_EQ(stale_new, 0u);
  EXPECT_EQ(last, n);
  EXPECT_GE(fresh_reads, 1u);
  EXPECT_LE(fresh_reads, n);  // never more "new" values than writes
}

}  // namespace
}  // namespace moth::rt
