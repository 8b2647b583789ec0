#include "drivers/canopen/sync.h"

#include <stdexcept>
#include <string>

#include "drivers/canopen/cob_id.h"

namespace moth::drivers::canopen {

SyncProducer::SyncProducer(std::uint8_t overflow) : overflow_(overflow) {
  if (overflow < 2 || overflow > kSyncCounterOverflow) {
    throw std::invalid_argument("SYNC counter overflow (0x1019): expected 2..240, got " +
                                std::to_string(overflow));
  }
}

can::CanFrame SyncProducer::next_frame() noexcept {
  counter_ = next_sync_counter(counter_, overflow_);
  ++frames_;
  can::CanFrame frame = make_frame(kSyncCobId, 1);
  frame.data[0] = counter_;
  return frame;
}

SyncConsumer::SyncConsumer(std::uint8_t overflow) : overflow_(overflow) {
  if (overflow < 2 || overflow > kSyncCounterOverflow) {
    throw std::invalid_argument("SYNC counter overflow (0x1019): expected 2..240, got " +
                                std::to_string(overflow));
  }
}

SyncEvent SyncConsumer::on_frame(const can::CanFrame& frame) noexcept {
  SyncEvent event;
  if (frame.id != kSyncCobId || frame.extended || frame.remote || frame.len > 1) return event;
  event.is_sync = true;
  if (frame.len == 0) return event;
  event.counter = frame.data[0];
  if (last_ != 0 && event.counter >= 1 && event.counter <= overflow_) {
    // Distance from the expected counter, on the 1..overflow circle.
    const int expected = next_sync_counter(last_, overflow_);
    const int gap = (event.counter - expected + overflow_) % overflow_;
    event.skipped = static_cast<std::uint8_t>(gap);
    skipped_total_ += static_cast<std::uint64_t>(gap);
  }
  last_ = event.counter;
  return event;
}

}  // namespace moth::drivers::canopen
