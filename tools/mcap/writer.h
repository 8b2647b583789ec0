#pragma once
// An MCAP (format version 0) writer, written to the published specification (mcap.dev/spec):
//   magic, Header, data section, DataEnd, summary section, summary offsets, Footer, magic.
// Messages go into uncompressed Chunks (a new one once `chunk_size_bytes` is reached), each
// followed by one MessageIndex per channel; the summary repeats every Schema and Channel and holds
// a Statistics record and one ChunkIndex per chunk, and the summary offsets point at each group.
// That is the "indexed" layout Foxglove and the mcap CLI read without scanning the file.
// Schemas and Channels are also written into the data section, outside chunks, before the first
// message that uses them, so a streaming reader that never looks at the summary decodes the file
// too. Until finish() (or the destructor) runs, the file has no summary and no trailing magic: a
// process that dies mid-recording leaves a file `mcap recover` can read, not a valid one.
//
// Not RT code: it allocates and does blocking file I/O. Errors (open, write) throw
// std::runtime_error naming the file and the system error.

#include <cstdint>
#include <cstdio>
#include <map>
#include <span>
#include <string>
#include <vector>

namespace moth::tools::mcap {

struct WriterOptions {
  std::string profile = "ros2";  // Header.profile (registry: "ros1", "ros2", or empty)
  std::string library = "moth";  // Header.library: who wrote the file
  uint64_t chunk_size_bytes = 1u << 20;
};

struct WriterStatistics {
  uint64_t message_count = 0;
  uint32_t chunk_count = 0;
  uint64_t message_start_time_ns = 0;  // 0 with no messages
  uint64_t message_end_time_ns = 0;
  std::map<uint16_t, uint64_t> channel_message_counts;
};

class Writer {
 public:
  Writer(const std::string& path, WriterOptions options = {});
  ~Writer();  // finishes the file if finish() was not called (errors are then only printed)
  Writer(const Writer&) = delete;
  Writer& operator=(const Writer&) = delete;

  // Ids start at 1 (0 means "no schema" for a channel).
  uint16_t add_schema(const std::string& name, const std::string& encoding,
                      const std::string& data);
  uint16_t add_channel(uint16_t schema_id, const std::string& topic,
                       const std::string& message_encoding,
                       const std::map<std::string, std::string>& metadata);
  // log_time: when the message was received; publish_time: when it was sent (both ns since the
  // epoch). `data` is the message exactly as encoded on the wire.
  void write_message(uint16_t channel_id, uint32_t sequence, uint64_t log_time_ns,
                     uint64_t publish_time_ns, std::span<const uint8_t> data);
  // Writes the last chunk, the summary and the footer, and closes the file. Idempotent.
  void finish();

  const WriterStatistics& statistics() const { return stats_; }
  const std::string& path() const { return path_; }

 private:
  struct SchemaRecord {
    uint16_t id;
    std::string name, encoding, data;
  };
  struct ChannelRecord {
    uint16_t id, schema_id;
    std::string topic, message_encoding;
    std::map<std::string, std::string> metadata;
  };
  struct ChunkIndexRecord {
    uint64_t message_start_time, message_end_time, chunk_start_offset, chunk_length;
    std::map<uint16_t, uint64_t> message_index_offsets;
    uint64_t message_index_length, size;
  };

  void write_file(const std::vector<uint8_t>& bytes);
  void flush_chunk();

  std::string path_;
  WriterOptions options_;
  std::FILE* file_ = nullptr;
  uint64_t file_offset_ = 0;
  std::vector<SchemaRecord> schemas_;
  std::vector<ChannelRecord> channels_;
  std::vector<ChunkIndexRecord> chunk_indexes_;
  // The open chunk: its records, and per channel the (log time, offset in chunk) of each message.
  std::vector<uint8_t> chunk_records_;
  std::map<uint16_t, std::vector<std::pair<uint64_t, uint64_t>>> chunk_message_index_;
  uint64_t chunk_start_time_ = 0, chunk_end_time_ = 0;
  WriterStatistics stats_;
};

}  // namespace moth::tools::mcap
