#pragma once
// The host side of the F/T sensor: pairs the two frames of each sample, scales them to N and
// Nm, checks freshness and overload, and counts what went wrong.
//
// Per executive cycle (drivers/README.md, "F/T sensor"): on_frame() for every frame drained
// this cycle (the answers to the previous SYNC), then finish_cycle() once. Within one cycle a
// first frame followed by its second is a sample. Errors, each counted (FtHealth):
//   - orphan second: a second frame with no first pending in this cycle;
//   - unpaired first: a first frame followed by another first, or still pending at the end of
//     the cycle (its second, if it comes next cycle, is then an orphan: a pair split across
//     cycles costs one of each);
//   - duplicate: a second complete sample in one cycle (the newest is kept);
//   - malformed: a pair that fails decode_sample (length, tag);
//   - stale: a cycle that ends without a sample while the sensor is expected to stream.
// A cycle with any of these is an error cycle; max_consecutive_error_cycles of them in a row is
// a fault. An overload bit in a sample is a fault at once, naming the axes. Faults latch until
// reset(). Everything after configure() is allocation-free and never blocks; time is passed in.
#include <cstdint>

#include "drivers/can/can_frame.h"
#include "drivers/ft/ft_codec.h"
#include "drivers/ft/ft_layout.h"
#include "rt/core/status.h"

namespace moth::drivers::ft {

struct FtDriverConfig {
  FtLayout layout;
  int max_consecutive_error_cycles = 3;  // N; >= 1
  // Cycles after the one whose start command went out that may end without a sample: the
  // command is latched at the next SYNC and its first sample read one cycle later (1 at the
  // CAN.md timing).
  int start_latency_cycles = 1;
};

// Throws std::invalid_argument naming the field.
void validate(const FtDriverConfig& config);

struct FtHealth {
  std::uint64_t cycles = 0;
  std::uint64_t samples = 0;  // complete, well-formed pairs
  std::uint64_t orphan_seconds = 0;
  std::uint64_t unpaired_firsts = 0;
  std::uint64_t duplicate_samples = 0;
  std::uint64_t malformed_samples = 0;
  std::uint64_t stale_cycles = 0;
  std::uint64_t error_cycles = 0;
  int consecutive_error_cycles = 0;
  std::uint64_t overload_samples = 0;
};

struct FtReading {
  Wrench wrench_S{};               // [N; Nm], sensor frame; the last sample's (held when not fresh)
  bool fresh = false;              // a sample arrived this cycle
  std::uint8_t status = 0;         // the last sample's status byte
  std::int64_t sample_age_ns = 0;  // now - receive time of the last sample's second frame
};

class FtDriver {
 public:
  void configure(const FtDriverConfig& config);  // throws on a bad config
  void reset() noexcept;                         // counters, fault and stream state cleared

  // Command frames for the caller to send (executive step 4). start: stale detection begins
  // start_latency_cycles after this cycle; stop: no more samples are expected.
  void start_command(can::CanFrame& frame) noexcept;
  void stop_command(can::CanFrame& frame) noexcept;
  void bias_command(bool set, can::CanFrame& frame) noexcept;

  // One frame drained this cycle. True when it is one of the sensor's sample frames.
  bool on_frame(const can::CanFrame& frame) noexcept;
  // Ends the cycle: fills `out`, updates the counters. kFault (latched): fault_reason().
  [[nodiscard]] rt::Status finish_cycle(std::int64_t now_ns, FtReading& out) noexcept;

  [[nodiscard]] const FtHealth& health() const noexcept { return health_; }
  [[nodiscard]] bool faulted() const noexcept { return !fault_.empty(); }
  [[nodiscard]] const char* fault_reason() const noexcept { return fault_.text; }
  [[nodiscard]] const FtLayout& layout() const noexcept { return config_.layout; }
  // The identifiers the host receives (for the transport's filters).
  [[nodiscard]] std::uint32_t first_id() const noexcept { return config_.layout.sample_ids[0]; }
  [[nodiscard]] std::uint32_t second_id() const noexcept { return config_.layout.sample_ids[1]; }

 private:
  enum class Stream : std::uint8_t { kStopped, kStarting, kStreaming };
  void note_error(const char* what) noexcept;

  FtDriverConfig config_;
  FtHealth health_;
  Stream stream_ = Stream::kStopped;
  int start_grace_ = 0;
  // Pairing state of the current cycle.
  bool first_pending_ = false;
  can::CanFrame pending_first_{};
  bool have_sample_ = false;
  bool cycle_error_ = false;
  const char* last_error_ = "";
  std::uint8_t overload_axes_ = 0;
  std::uint8_t overload_status_ = 0;  // the status byte of the last overloaded sample
  FtSample sample_{};
  std::int64_t sample_time_ns_ = 0;
  FtReading last_{};
  rt::FaultText fault_;
};

}  // namespace moth::drivers::ft
