#include "rt/core/row_ring.h"

#include <cstring>
#include <limits>
#include <stdexcept>
#include <string>

namespace moth::rt {

RowRing::RowRing(std::size_t values_per_row, std::size_t min_rows) : values_(values_per_row) {
  const std::size_t words = kHeader + values_per_row;
  stride_ = (words + kLineDoubles - 1) / kLineDoubles * kLineDoubles;
  capacity_ = 2;
  while (capacity_ < min_rows) capacity_ *= 2;
  mask_ = capacity_ - 1;
  const std::size_t limit = std::numeric_limits<std::size_t>::max() / sizeof(double) / stride_;
  if (capacity_ > limit || min_rows > limit) {
    throw std::invalid_argument("row ring: " + std::to_string(min_rows) + " rows of " +
                                std::to_string(values_per_row) + " signals do not fit in memory");
  }
  const std::size_t bytes = capacity_ * stride_ * sizeof(double);
  auto* block = static_cast<double*>(::operator new[](bytes, std::align_val_t{kCacheLineBytes}));
  std::memset(block, 0, bytes);  // touches every page now, not in the first second of the loop
  storage_.reset(block);
}

}  // namespace moth::rt
