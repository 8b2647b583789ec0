#pragma once
// CRC-32 as MCAP uses it (the zlib/PNG CRC: reflected polynomial 0xEDB88320, initial value and
// final xor 0xFFFFFFFF). Incremental: crc32_update(crc32_update(kCrc32Init, a), b) then
// crc32_final gives the CRC of a followed by b.

#include <cstddef>
#include <cstdint>

namespace moth::tools::mcap {

inline constexpr uint32_t kCrc32Init = 0xFFFFFFFFu;
uint32_t crc32_update(uint32_t state, const void* data, std::size_t size);
inline uint32_t crc32_final(uint32_t state) { return state ^ 0xFFFFFFFFu; }
inline uint32_t crc32(const void* data, std::size_t size) {
  return crc32_final(crc32_update(kCrc32Init, data, size));
}

}  // namespace moth::tools::mcap
