#include "tools/mcap/writer.h"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <stdexcept>

#include "tools/mcap/crc32.h"

namespace moth::tools::mcap {
namespace {

// Record opcodes (spec, "Records").
enum Op : uint8_t {
  kHeader = 0x01,
  kFooter = 0x02,
  kSchema = 0x03,
  kChannel = 0x04,
  kMessage = 0x05,
  kChunk = 0x06,
  kMessageIndex = 0x07,
  kChunkIndex = 0x08,
  kStatistics = 0x0B,
  kSummaryOffset = 0x0E,
  kDataEnd = 0x0F,
};

constexpr uint8_t kMagic[8] = {0x89, 'M', 'C', 'A', 'P', 0x30, '\r', '\n'};

// Little-endian field encoders: every MCAP integer is little endian; strings and byte arrays
// carry a uint32 length prefix, maps and arrays a uint32 prefix of their size in bytes.
struct Bytes {
  std::vector<uint8_t> b;
  template <typename T>
  void le(T value) {
    for (std::size_t i = 0; i < sizeof(T); ++i) b.push_back(static_cast<uint8_t>(value >> (8 * i)));
  }
  void u8(uint8_t v) { b.push_back(v); }
  void u16(uint16_t v) { le(v); }
  void u32(uint32_t v) { le(v); }
  void u64(uint64_t v) { le(v); }
  void raw(const void* data, std::size_t size) {
    const auto* p = static_cast<const uint8_t*>(data);
    b.insert(b.end(), p, p + size);
  }
  void str(const std::string& s) {
    u32(static_cast<uint32_t>(s.size()));
    raw(s.data(), s.size());
  }
  void string_map(const std::map<std::string, std::string>& m) {
    Bytes body;
    for (const auto& [k, v] : m) {
      body.str(k);
      body.str(v);
    }
    u32(static_cast<uint32_t>(body.b.size()));
    raw(body.b.data(), body.b.size());
  }
};

// <opcode><uint64 content length><content>
void append_record(std::vector<uint8_t>& out, uint8_t op, const Bytes& content) {
  Bytes r;
  r.u8(op);
  r.u64(content.b.size());
  out.insert(out.end(), r.b.begin(), r.b.end());
  out.insert(out.end(), content.b.begin(), content.b.end());
}

Bytes schema_content(uint16_t id, const std::string& name, const std::string& encoding,
                     const std::string& data) {
  Bytes c;
  c.u16(id);
  c.str(name);
  c.str(encoding);
  c.str(data);  // uint32-prefixed bytes, same layout as a string
  return c;
}

Bytes channel_content(uint16_t id, uint16_t schema_id, const std::string& topic,
                      const std::string& encoding, const std::map<std::string, std::string>& md) {
  Bytes c;
  c.u16(id);
  c.u16(schema_id);
  c.str(topic);
  c.str(encoding);
  c.string_map(md);
  return c;
}

}  // namespace

Writer::Writer(const std::string& path, WriterOptions options)
    : path_(path), options_(std::move(options)) {
  file_ = std::fopen(path.c_str(), "wb");
  if (file_ == nullptr) {
    throw std::runtime_error(path + ": cannot create the MCAP file (" + std::strerror(errno) + ")");
  }
  std::vector<uint8_t> head(kMagic, kMagic + sizeof(kMagic));
  Bytes header;
  header.str(options_.profile);
  header.str(options_.library);
  append_record(head, kHeader, header);
  write_file(head);
}

Writer::~Writer() {
  try {
    finish();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s\n", e.what());
  }
}

void Writer::write_file(const std::vector<uint8_t>& bytes) {
  if (bytes.empty()) return;
  if (std::fwrite(bytes.data(), 1, bytes.size(), file_) != bytes.size()) {
    throw std::runtime_error(path_ + ": write failed (" + std::strerror(errno) + ")");
  }
  file_offset_ += bytes.size();
}

uint16_t Writer::add_schema(const std::string& name, const std::string& encoding,
                            const std::string& data) {
  if (file_ == nullptr) throw std::logic_error(path_ + ": add_schema after finish");
  const auto id = static_cast<uint16_t>(schemas_.size() + 1);
  schemas_.push_back({id, name, encoding, data});
  std::vector<uint8_t> out;
  append_record(out, kSchema, schema_content(id, name, encoding, data));
  write_file(out);
  return id;
}

uint16_t Writer::add_channel(uint16_t schema_id, const std::string& topic,
                             const std::string& message_encoding,
                             const std::map<std::string, std::string>& metadata) {
  if (file_ == nullptr) throw std::logic_error(path_ + ": add_channel after finish");
  if (schema_id > schemas_.size()) {
    throw std::invalid_argument(path_ + ": channel " + topic + ": unknown schema id " +
                                std::to_string(schema_id));
  }
  const auto id = static_cast<uint16_t>(channels_.size() + 1);
  channels_.push_back({id, schema_id, topic, message_encoding, metadata});
  // Written outside the open chunk, so it precedes that chunk's messages in the file.
  std::vector<uint8_t> out;
  append_record(out, kChannel, channel_content(id, schema_id, topic, message_encoding, metadata));
  write_file(out);
  return id;
}

void Writer::write_message(uint16_t channel_id, uint32_t sequence, uint64_t log_time_ns,
                           uint64_t publish_time_ns, std::span<const uint8_t> data) {
  if (file_ == nullptr) throw std::logic_error(path_ + ": write_message after finish");
  if (channel_id == 0 || channel_id > channels_.size()) {
    throw std::invalid_argument(path_ + ": unknown channel id " + std::to_string(channel_id));
  }
  if (chunk_message_index_.empty() && chunk_records_.empty()) {
    chunk_start_time_ = chunk_end_time_ = log_time_ns;
  }
  chunk_start_time_ = std::min(chunk_start_time_, log_time_ns);
  chunk_end_time_ = std::max(chunk_end_time_, log_time_ns);
  chunk_message_index_[channel_id].emplace_back(log_time_ns, chunk_records_.size());
  Bytes m;
  m.u16(channel_id);
  m.u32(sequence);
  m.u64(log_time_ns);
  m.u64(publish_time_ns);
  m.raw(data.data(), data.size());
  append_record(chunk_records_, kMessage, m);

  if (stats_.message_count == 0) {
    stats_.message_start_time_ns = stats_.message_end_time_ns = log_time_ns;
  }
  stats_.message_start_time_ns = std::min(stats_.message_start_time_ns, log_time_ns);
  stats_.message_end_time_ns = std::max(stats_.message_end_time_ns, log_time_ns);
  ++stats_.message_count;
  ++stats_.channel_message_counts[channel_id];
  if (chunk_records_.size() >= options_.chunk_size_bytes) flush_chunk();
}

void Writer::flush_chunk() {
  if (chunk_records_.empty()) return;
  ChunkIndexRecord index{};
  index.message_start_time = chunk_start_time_;
  index.message_end_time = chunk_end_time_;
  index.chunk_start_offset = file_offset_;
  index.size = chunk_records_.size();

  Bytes chunk;
  chunk.u64(chunk_start_time_);
  chunk.u64(chunk_end_time_);
  chunk.u64(chunk_records_.size());  // uncompressed size
  chunk.u32(crc32(chunk_records_.data(), chunk_records_.size()));
  chunk.str("");                     // compression: none
  chunk.u64(chunk_records_.size());  // records: uint64-prefixed
  chunk.raw(chunk_records_.data(), chunk_records_.size());
  std::vector<uint8_t> out;
  append_record(out, kChunk, chunk);
  index.chunk_length = out.size();

  // One MessageIndex per channel that has messages in the chunk, right after it; offsets are
  // into the chunk's uncompressed records.
  const uint64_t indexes_start = file_offset_ + out.size();
  for (const auto& [channel, entries] : chunk_message_index_) {
    index.message_index_offsets[channel] = file_offset_ + out.size();
    Bytes mi;
    mi.u16(channel);
    mi.u32(static_cast<uint32_t>(entries.size() * 16));
    for (const auto& [time, offset] : entries) {
      mi.u64(time);
      mi.u64(offset);
    }
    append_record(out, kMessageIndex, mi);
  }
  index.message_index_length = file_offset_ + out.size() - indexes_start;
  write_file(out);
  chunk_indexes_.push_back(std::move(index));
  ++stats_.chunk_count;
  chunk_records_.clear();
  chunk_message_index_.clear();
}

void Writer::finish() {
  if (file_ == nullptr) return;
  flush_chunk();
  std::vector<uint8_t> out;
  append_record(out, kDataEnd, [] {
    Bytes d;
    d.u32(0);  // data section CRC: not computed (the spec allows 0 = unavailable)
    return d;
  }());
  write_file(out);
  out.clear();

  // Summary: groups of one record type each, and a SummaryOffset per group.
  const uint64_t summary_start = file_offset_;
  struct Group {
    uint8_t op;
    uint64_t start, length;
  };
  std::vector<Group> groups;
  auto group = [&](uint8_t op, auto&& append_all) {
    const uint64_t start = summary_start + out.size();
    append_all();
    const uint64_t length = summary_start + out.size() - start;
    if (length > 0) groups.push_back({op, start, length});
  };
  group(kSchema, [&] {
    for (const auto& s : schemas_)
      append_record(out, kSchema, schema_content(s.id, s.name, s.encoding, s.data));
  });
  group(kChannel, [&] {
    for (const auto& c : channels_) {
      append_record(out, kChannel,
                    channel_content(c.id, c.schema_id, c.topic, c.message_encoding, c.metadata));
    }
  });
  group(kStatistics, [&] {
    Bytes s;
    s.u64(stats_.message_count);
    s.u16(static_cast<uint16_t>(schemas_.size()));
    s.u32(static_cast<uint32_t>(channels_.size()));
    s.u32(0);  // attachments
    s.u32(0);  // metadata
    s.u32(stats_.chunk_count);
    s.u64(stats_.message_start_time_ns);
    s.u64(stats_.message_end_time_ns);
    s.u32(static_cast<uint32_t>(stats_.channel_message_counts.size() * 10));
    for (const auto& [channel, count] : stats_.channel_message_counts) {
      s.u16(channel);
      s.u64(count);
    }
    append_record(out, kStatistics, s);
  });
  group(kChunkIndex, [&] {
    for (const auto& ci : chunk_indexes_) {
      Bytes c;
      c.u64(ci.message_start_time);
      c.u64(ci.message_end_time);
      c.u64(ci.chunk_start_offset);
      c.u64(ci.chunk_length);
      c.u32(static_cast<uint32_t>(ci.message_index_offsets.size() * 10));
      for (const auto& [channel, offset] : ci.message_index_offsets) {
        c.u16(channel);
        c.u64(offset);
      }
      c.u64(ci.message_index_length);
      c.str("");
      c.u64(ci.size);  // compressed size (no compression)
      c.u64(ci.size);  // uncompressed size
      append_record(out, kChunkIndex, c);
    }
  });
  const uint64_t summary_offset_start = summary_start + out.size();
  for (const Group& g : groups) {
    Bytes so;
    so.u8(g.op);
    so.u64(g.start);
    so.u64(g.length);
    append_record(out, kSummaryOffset, so);
  }
  // Footer; its CRC covers the summary, the summary offsets and the footer up to the CRC field.
  Bytes footer;
  footer.u64(summary_start);
  footer.u64(summary_offset_start);
  std::vector<uint8_t> footer_head;
  append_record(footer_head, kFooter, [&] {
    Bytes full = footer;
    full.u32(0);
    return full;
  }());
  footer_head.resize(footer_head.size() - 4);  // opcode, length, the two offsets
  uint32_t crc = crc32_update(kCrc32Init, out.data(), out.size());
  crc = crc32_final(crc32_update(crc, footer_head.data(), footer_head.size()));
  out.insert(out.end(), footer_head.begin(), footer_head.end());
  Bytes crc_bytes;
  crc_bytes.u32(crc);
  out.insert(out.end(), crc_bytes.b.begin(), crc_bytes.b.end());
  out.insert(out.end(), kMagic, kMagic + sizeof(kMagic));
  write_file(out);

  std::FILE* file = file_;
  file_ = nullptr;
  if (std::fclose(file) != 0) {
    throw std::runtime_error(path_ + ": close failed (" + std::strerror(errno) + ")");
  }
}

}  // namespace moth::tools::mcap
