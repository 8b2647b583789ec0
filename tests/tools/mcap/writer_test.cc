// The MCAP writer's layout, read back byte by byte against the spec: the magic at both ends,
// the footer's offsets, each summary offset pointing at a group of its opcode, each chunk
// index pointing at its chunk and message indexes, and the CRCs. (An independent reader checks
// the same files in tests/tools/record.)
#include "tools/mcap/writer.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <string>
#include <vector>

#include "tools/mcap/crc32.h"

namespace moth::tools::mcap {
namespace {

std::vector<uint8_t> read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

template <typename T>
T le(const std::vector<uint8_t>& b, uint64_t at) {
  T v = 0;
  for (std::size_t i = 0; i < sizeof(T); ++i)
    v |= static_cast<T>(static_cast<T>(b.at(at + i)) << (8 * i));
  return v;
}

const uint8_t kMagic[8] = {0x89, 'M', 'C', 'A', 'P', 0x30, '\r', '\n'};

TEST(McapCrc32, MatchesTheStandardCheckValue) {
  EXPECT_EQ(crc32("123456789", 9), 0xCBF43926u);  // the CRC-32 (ISO-HDLC) check value
  uint32_t s = crc32_update(kCrc32Init, "1234", 4);
  EXPECT_EQ(crc32_final(crc32_update(s, "56789", 5)), 0xCBF43926u);
}

class McapWriterLayout : public ::testing::Test {
 protected:
  std::string path_ = (std::filesystem::temp_directory_path() /
                       ("moth-mcap-writer-" + std::to_string(getpid()) + ".mcap"))
                          .string();
  void TearDown() override { std::filesystem::remove(path_); }
};

TEST_F(McapWriterLayout, IndexedFileWithSummaryAndChunkIndexes) {
  {
    WriterOptions options;
    options.chunk_size_bytes = 200;  // several chunks from a few messages
    Writer w(path_, options);
    const uint16_t schema = w.add_schema("pkg/msg/T", "ros2msg", "float64 x\n");
    const uint16_t a = w.add_channel(schema, "/a", "cdr", {{"k", "v"}});
    const uint16_t b = w.add_channel(schema, "/b", "cdr", {});
    const uint8_t payload[12] = {0, 1, 0, 0, 1, 2, 3, 4, 5, 6, 7, 8};
    for (uint32_t i = 0; i < 20; ++i) {
      w.write_message(i % 3 == 0 ? b : a, i, 1000 + i, 900 + i, payload);
    }
    EXPECT_EQ(w.statistics().message_count, 20u);
    EXPECT_EQ(w.statistics().channel_message_counts.at(b), 7u);
  }
  const auto f = read_file(path_);
  ASSERT_GT(f.size(), 100u);
  EXPECT_EQ(std::memcmp(f.data(), kMagic, 8), 0);
  EXPECT_EQ(std::memcmp(f.data() + f.size() - 8, kMagic, 8), 0);
  EXPECT_EQ(f[8], 0x01);  // Header first
  // Footer: opcode, length 20, summary start, summary offset start, CRC.
  const uint64_t footer = f.size() - 8 - (1 + 8 + 20);
  ASSERT_EQ(f[footer], 0x02);
  EXPECT_EQ(le<uint64_t>(f, footer + 1), 20u);
  const auto summary = le<uint64_t>(f, footer + 9);
  const auto offsets = le<uint64_t>(f, footer + 17);
  ASSERT_LT(summary, offsets);
  ASSERT_LT(offsets, footer);
  EXPECT_EQ(le<uint32_t>(f, footer + 25), crc32(f.data() + summary, footer + 25 - summary));
  // DataEnd right before the summary.
  EXPECT_EQ(f[summary - 13], 0x0F);

  // Summary offsets: each names a group whose records all have its opcode.
  std::map<uint8_t, int> groups;
  for (uint64_t at = offsets; at < footer;) {
    ASSERT_EQ(f[at], 0x0E);
    const uint8_t op = f[at + 9];
    uint64_t start = le<uint64_t>(f, at + 10), length = le<uint64_t>(f, at + 18);
    for (uint64_t r = start; r < start + length; r += 9 + le<uint64_t>(f, r + 1)) {
      ASSERT_EQ(f[r], op);
      ++groups[op];
    }
    at += 9 + le<uint64_t>(f, at + 1);
  }
  EXPECT_EQ(groups[0x03], 1);  // schema
  EXPECT_EQ(groups[0x04], 2);  // channels
  EXPECT_EQ(groups[0x0B], 1);  // statistics
  ASSERT_GE(groups[0x08], 2);  // chunk indexes: several chunks

  // Statistics: 20 messages, 1 schema, 2 channels, log times 1000..1019.
  uint64_t stats = summary;
  while (f[stats] != 0x0B) stats += 9 + le<uint64_t>(f, stats + 1);
  EXPECT_EQ(le<uint64_t>(f, stats + 9), 20u);
  EXPECT_EQ(le<uint16_t>(f, stats + 17), 1u);
  EXPECT_EQ(le<uint32_t>(f, stats + 19), 2u);
  EXPECT_EQ(le<uint32_t>(f, stats + 31), static_cast<uint32_t>(groups[0x08]));
  EXPECT_EQ(le<uint64_t>(f, stats + 35), 1000u);
  EXPECT_EQ(le<uint64_t>(f, stats + 43), 1019u);

  // Chunk indexes point at chunks (whose CRC matches) followed by their message indexes.
  uint64_t messages_indexed = 0;
  for (uint64_t at = summary; at < offsets; at += 9 + le<uint64_t>(f, at + 1)) {
    if (f[at] != 0x08) continue;
    const uint64_t chunk = le<uint64_t>(f, at + 25);
    const uint64_t chunk_length = le<uint64_t>(f, at + 33);
    ASSERT_EQ(f[chunk], 0x06);
    EXPECT_EQ(9 + le<uint64_t>(f, chunk + 1), chunk_length);
    const uint64_t records_size = le<uint64_t>(f, chunk + 9 + 16);
    const uint32_t crc = le<uint32_t>(f, chunk + 9 + 24);
    const uint64_t records_at = chunk + 9 + 24 + 4 + 4 + 8;  // + empty compression string
    EXPECT_EQ(le<uint64_t>(f, records_at - 8), records_size);
    EXPECT_EQ(crc, crc32(f.data() + records_at, records_size));
    const uint32_t map_bytes = le<uint32_t>(f, at + 41);
    for (uint32_t e = 0; e < map_bytes; e += 10) {
      const uint64_t index = le<uint64_t>(f, at + 45 + e + 2);
      ASSERT_EQ(f[index], 0x07);
      const uint32_t entries_bytes = le<uint32_t>(f, index + 11);
      messages_indexed += entries_bytes / 16;
      // Each entry's offset lands on a Message record inside the chunk.
      for (uint32_t k = 0; k < entries_bytes; k += 16) {
        EXPECT_EQ(f[records_at + le<uint64_t>(f, index + 15 + k + 8)], 0x05);
      }
    }
  }
  EXPECT_EQ(messages_indexed, 20u);
}

TEST_F(McapWriterLayout, UnknownIdsAndUnwritablePathsAreErrors) {
  EXPECT_THROW(Writer("/nonexistent-dir/x.mcap"), std::runtime_error);
  Writer w(path_);
  EXPECT_THROW(w.add_channel(3, "/a", "cdr", {}), std::invalid_argument);
  EXPECT_THROW(w.write_message(1, 0, 0, 0, {}), std::invalid_argument);
}

}  // namespace
}  // namespace moth::tools::mcap
