#include "drivers/ft/ft_driver.h"

#include <stdexcept>
#include <string>

namespace moth::drivers::ft {

void validate(const FtDriverConfig& config) {
  validate(config.layout);
  if (config.max_consecutive_error_cycles < 1) {
    throw std::invalid_argument("F/T driver max_consecutive_error_cycles: expected >= 1, got " +
                                std::to_string(config.max_consecutive_error_cycles));
  }
  if (config.start_latency_cycles < 0) {
    throw std::invalid_argument("F/T driver start_latency_cycles: expected >= 0, got " +
                                std::to_string(config.start_latency_cycles));
  }
}

void FtDriver::configure(const FtDriverConfig& config) {
  validate(config);
  config_ = config;
  reset();
}

void FtDriver::reset() noexcept {
  health_ = FtHealth{};
  stream_ = Stream::kStopped;
  start_grace_ = 0;
  first_pending_ = false;
  have_sample_ = false;
  cycle_error_ = false;
  last_error_ = "";
  overload_axes_ = 0;
  sample_time_ns_ = 0;
  last_ = FtReading{};
  fault_.clear();
}

void FtDriver::start_command(can::CanFrame& frame) noexcept {
  encode_command(config_.layout, FtCommand::kStart, frame);
  if (stream_ != Stream::kStreaming) {
    stream_ = Stream::kStarting;
    start_grace_ = config_.start_latency_cycles;
  }
}

void FtDriver::stop_command(can::CanFrame& frame) noexcept {
  encode_command(config_.layout, FtCommand::kStop, frame);
  stream_ = Stream::kStopped;
}

void FtDriver::bias_command(bool set, can::CanFrame& frame) noexcept {
  encode_command(config_.layout, set ? FtCommand::kSetBias : FtCommand::kClearBias, frame);
}

void FtDriver::note_error(const char* what) noexcept {
  cycle_error_ = true;
  last_error_ = what;
}

bool FtDriver::on_frame(const can::CanFrame& frame) noexcept {
  if (frame.extended || frame.remote || frame.error || frame.fd) return false;
  const FtLayout& layout = config_.layout;
  if (frame.id == layout.sample_ids[0]) {
    if (first_pending_) {
      ++health_.unpaired_firsts;
      note_error("a first frame followed by another first");
    }
    pending_first_ = frame;
    first_pending_ = true;
    return true;
  }
  if (frame.id != layout.sample_ids[1]) return false;
  if (!first_pending_) {
    ++health_.orphan_seconds;
    note_error("a second frame without its first");
    return true;
  }
  first_pending_ = false;
  FtSample sample;
  const DecodeResult result = decode_sample(layout, pending_first_, frame, sample);
  if (result != DecodeResult::kOk) {
    ++health_.malformed_samples;
    note_error(to_string(result));
    return true;
  }
  if (have_sample_) {
    ++health_.duplicate_samples;
    note_error("two samples in one cycle");
  }
  ++health_.samples;
  have_sample_ = true;
  sample_ = sample;
  sample_time_ns_ = frame.receive_time_ns;
  const std::uint8_t overloaded = overloaded_axes(layout, sample.status);
  if (overloaded != 0) {
    ++health_.overload_samples;
    overload_axes_ |= overloaded;
    overload_status_ = sample.status;
  }
  return true;
}

rt::Status FtDriver::finish_cycle(std::int64_t now_ns, FtReading& out) noexcept {
  ++health_.cycles;
  if (first_pending_) {
    ++health_.unpaired_firsts;
    note_error("a first frame without its second in the same cycle");
    first_pending_ = false;
  }
  if (have_sample_) {
    last_.wrench_S = wrench_of(config_.layout, sample_.counts);
    last_.status = sample_.status;
    if (stream_ == Stream::kStarting) stream_ = Stream::kStreaming;
  } else if (stream_ == Stream::kStarting && start_grace_ > 0) {
    --start_grace_;
  } else if (stream_ != Stream::kStopped) {
    stream_ = Stream::kStreaming;
    ++health_.stale_cycles;
    note_error("no sample for this cycle (stale)");
  }
  last_.fresh = have_sample_;
  last_.sample_age_ns = now_ns - sample_time_ns_;
  if (cycle_error_) {
    ++health_.error_cycles;
    ++health_.consecutive_error_cycles;
  } else {
    health_.consecutive_error_cycles = 0;
  }
  if (fault_.empty() && overload_axes_ != 0) {
    char axes[32] = {};
    int at = 0;
    for (int i = 0; i < kAxes; ++i) {
      if ((overload_axes_ >> i) & 1u) {
        at += std::snprintf(axes + at, sizeof(axes) - at, "%s%s", at > 0 ? ", " : "", axis_name(i));
      }
    }
    fault_.set("F/T sensor overload on %s (status 0x%02X)", axes, overload_status_);
  }
  if (fault_.empty() && health_.consecutive_error_cycles >= config_.max_consecutive_error_cycles) {
    fault_.set("F/T sensor: %d consecutive cycles with frame errors (last: %s)",
               health_.consecutive_error_cycles, last_error_);
  }
  have_sample_ = false;
  cycle_error_ = false;
  overload_axes_ = 0;
  out = last_;
  return fault_.empty() ? rt::Status::kOk : rt::Status::kFault;
}

}  // namespace moth::drivers::ft
