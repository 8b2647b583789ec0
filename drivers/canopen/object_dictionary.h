#pragma once
// A small object dictionary for the device side: entries of at most 32 bits (what expedited
// SDO and the PDOs carry), with access rights. Filled at configure time (add() allocates);
// after that, find/read/write never allocate, so a device's cycle can use it.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace moth::drivers::canopen {

enum class OdAccess : std::uint8_t { kReadOnly, kWriteOnly, kReadWrite, kConst };

struct OdEntry {
  std::uint16_t index = 0;
  std::uint8_t subindex = 0;
  std::uint8_t size_bytes = 4;  // 1..4
  OdAccess access = OdAccess::kReadWrite;
  bool pdo_mappable = false;
  bool is_signed = false;
  std::uint32_t value = 0;  // raw little-endian value, zero-extended
  const char* name = "";    // static text

  [[nodiscard]] bool readable() const { return access != OdAccess::kWriteOnly; }
  [[nodiscard]] bool writable() const {
    return access == OdAccess::kWriteOnly || access == OdAccess::kReadWrite;
  }
  // The value sign-extended for signed entries.
  [[nodiscard]] std::int64_t as_int() const;
};

// Called before an SDO write is applied: 0 accepts, an abort code refuses (the value stays).
using OdWriteCheck = std::function<std::uint32_t(const OdEntry& entry, std::uint32_t value)>;

class ObjectDictionary {
 public:
  // Configure time. Throws std::invalid_argument on a duplicate or a size outside 1..4. The
  // reference is valid until the next add() (entries are kept sorted in one array).
  OdEntry& add(const OdEntry& entry);
  void set_write_check(OdWriteCheck check) { write_check_ = std::move(check); }

  [[nodiscard]] OdEntry* find(std::uint16_t index, std::uint8_t subindex) noexcept;
  [[nodiscard]] const OdEntry* find(std::uint16_t index, std::uint8_t subindex) const noexcept;
  [[nodiscard]] bool has_index(std::uint16_t index) const noexcept;
  // Configure-time lookup that throws std::out_of_range naming the object.
  OdEntry& at(std::uint16_t index, std::uint8_t subindex);

  // The SDO server's write path: access, length and the write check; 0 or the abort code.
  std::uint32_t sdo_write(std::uint16_t index, std::uint8_t subindex, std::uint32_t value,
                          std::uint8_t size_bytes) noexcept;
  // The SDO server's read path; 0 or the abort code.
  std::uint32_t sdo_read(std::uint16_t index, std::uint8_t subindex, std::uint32_t& value,
                         std::uint8_t& size_bytes) const noexcept;

  [[nodiscard]] std::size_t size() const { return entries_.size(); }

 private:
  std::vector<OdEntry> entries_;  // kept sorted by (index, subindex)
  OdWriteCheck write_check_;
};

}  // namespace moth::drivers::canopen
