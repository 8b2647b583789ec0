#include "drivers/ft/ft_layout.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "drivers/can/can_frame.h"

namespace moth::drivers::ft {
namespace {
constexpr const char* kAxisName[kAxes] = {"Fx", "Fy", "Fz", "Tx", "Ty", "Tz"};
constexpr const char* kAxisUnit[kAxes] = {"N", "N", "N", "Nm", "Nm", "Nm"};

[[noreturn]] void fail(const std::string& field, const std::string& expected,
                       const std::string& got) {
  throw std::invalid_argument("F/T layout " + field + ": expected " + expected + ", got " + got);
}

std::string hex(std::uint32_t value) {
  char text[16];
  std::snprintf(text, sizeof(text), "0x%X", value);
  return text;
}

// Marks bytes [offset, offset + width) of the sample as used by `field`.
void claim(std::array<const char*, kSampleBytes>& owner, int offset, int width, const char* field) {
  if (offset < 0 || offset + width > static_cast<int>(kSampleBytes)) {
    fail(field,
         "an offset within the 16-byte sample (0.." + std::to_string(kSampleBytes - width) + ")",
         std::to_string(offset));
  }
  for (int b = offset; b < offset + width; ++b) {
    if (owner[b] != nullptr) {
      fail(field, "bytes not used by another field",
           "byte " + std::to_string(b) + ", used by " + owner[b]);
    }
    owner[b] = field;
  }
}
}  // namespace

const char* axis_name(int axis) noexcept {
  return axis >= 0 && axis < kAxes ? kAxisName[axis] : "?";
}
const char* axis_unit(int axis) noexcept {
  return axis >= 0 && axis < kAxes ? kAxisUnit[axis] : "?";
}

void validate(const FtLayout& layout) {
  const std::uint32_t ids[3] = {layout.command_id, layout.sample_ids[0], layout.sample_ids[1]};
  const char* id_names[3] = {"command_id", "sample_ids[0]", "sample_ids[1]"};
  for (int i = 0; i < 3; ++i) {
    if ((ids[i] & ~can::kStandardIdMask) != 0)
      fail(id_names[i], "an 11-bit identifier (<= 0x7FF)", hex(ids[i]));
    for (int j = 0; j < i; ++j) {
      if (ids[i] == ids[j])
        fail(id_names[i], std::string("an id distinct from ") + id_names[j], hex(ids[i]));
    }
  }
  std::array<const char*, kSampleBytes> owner{};
  static constexpr const char* kValueField[kAxes] = {"value_offset[0]", "value_offset[1]",
                                                     "value_offset[2]", "value_offset[3]",
                                                     "value_offset[4]", "value_offset[5]"};
  for (int i = 0; i < kAxes; ++i) claim(owner, layout.value_offset[i], 2, kValueField[i]);
  claim(owner, layout.status_offset, 1, "status_offset");
  if (layout.tag_offset != kNoTag) claim(owner, layout.tag_offset, 1, "tag_offset");
  for (int i = 0; i < kAxes; ++i) {
    const unsigned mask = layout.overload_mask[i];
    if (mask != 0 && (mask & (mask - 1)) != 0)
      fail("overload_mask[" + std::to_string(i) + "]", "a single bit or 0", hex(mask));
    for (int j = 0; j < i; ++j) {
      if (mask != 0 && mask == layout.overload_mask[j])
        fail("overload_mask[" + std::to_string(i) + "]",
             "a bit distinct from overload_mask[" + std::to_string(j) + "]", hex(mask));
    }
  }
  if (!std::isfinite(layout.counts_per_N) || layout.counts_per_N <= 0.0)
    fail("counts_per_N", "a positive number", std::to_string(layout.counts_per_N));
  if (!std::isfinite(layout.counts_per_Nm) || layout.counts_per_Nm <= 0.0)
    fail("counts_per_Nm", "a positive number", std::to_string(layout.counts_per_Nm));
  if (layout.start_code == layout.stop_code || layout.start_code == layout.bias_code ||
      layout.stop_code == layout.bias_code) {
    fail("start_code/stop_code/bias_code", "three distinct codes",
         hex(layout.start_code) + "/" + hex(layout.stop_code) + "/" + hex(layout.bias_code));
  }
}

}  // namespace moth::drivers::ft
