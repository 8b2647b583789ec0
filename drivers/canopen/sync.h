#pragma once
// SYNC (CiA 301 §7.2.5) with the 1-byte counter: the producer sends 0x080 with a counter that
// runs 1..overflow (0x1019, 240 here) and wraps to 1; devices key their cycle on it. The
// consumer (device side) reports the counter and notices a skipped one (a lost SYNC).
#include <cstdint>

#include "drivers/can/can_frame.h"

namespace moth::drivers::canopen {

inline constexpr std::uint8_t kSyncCounterOverflow = 240;

// The counter after `counter` (1..240 -> 2..240, 1).
constexpr std::uint8_t next_sync_counter(std::uint8_t counter,
                                         std::uint8_t overflow = kSyncCounterOverflow) {
  return counter >= overflow ? std::uint8_t{1} : static_cast<std::uint8_t>(counter + 1);
}

class SyncProducer {
 public:
  // overflow: 2..240 (CiA 301 0x1019).
  explicit SyncProducer(std::uint8_t overflow = kSyncCounterOverflow);

  // The next SYNC frame (1 data byte: the counter); the first carries 1.
  can::CanFrame next_frame() noexcept;
  // The counter of the last frame made (0 before the first).
  [[nodiscard]] std::uint8_t last_counter() const noexcept { return counter_; }
  [[nodiscard]] std::uint64_t frames_made() const noexcept { return frames_; }

 private:
  std::uint8_t overflow_;
  std::uint8_t counter_ = 0;
  std::uint64_t frames_ = 0;
};

struct SyncEvent {
  bool is_sync = false;      // the frame was a SYNC
  std::uint8_t counter = 0;  // 0: a SYNC without counter
  std::uint8_t skipped = 0;  // SYNCs missed since the last one seen (0: none)
};

class SyncConsumer {
 public:
  explicit SyncConsumer(std::uint8_t overflow = kSyncCounterOverflow);
  SyncEvent on_frame(const can::CanFrame& frame) noexcept;
  [[nodiscard]] std::uint8_t last_counter() const noexcept { return last_; }
  [[nodiscard]] std::uint64_t skipped_total() const noexcept { return skipped_total_; }

 private:
  std::uint8_t overflow_;
  std::uint8_t last_ = 0;
  std::uint64_t skipped_total_ = 0;
};

}  // namespace moth::drivers::canopen
