#include "drivers/slave_arm/arm_driver.h"

#include <stdexcept>
#include <string>

namespace moth::drivers::slave_arm {

void validate(const ArmDriverConfig& config) {
  validate(config.profile);
  if (config.max_consecutive_missing < 1) {
    throw std::invalid_argument("slave arm driver max_consecutive_missing: expected >= 1, got " +
                                std::to_string(config.max_consecutive_missing));
  }
}

void ArmDriver::configure(const ArmDriverConfig& config) {
  validate(config);
  config_ = config;
  reset();
}

void ArmDriver::reset() noexcept {
  health_ = ArmHealth{};
  received_count_ = 0;
  last_ = ArmReading{};
  fault_.clear();
}

void ArmDriver::encode_command(const Vector6& velocity_W, bool enable, bool fault_reset,
                               can::CanFrame& frame) noexcept {
  ArmCommand command;
  command.velocity_W = velocity_W;
  command.control = static_cast<std::uint16_t>((enable ? kControlEnable : 0u) |
                                               (fault_reset ? kControlFaultReset : 0u));
  if (slave_arm::encode_command(config_.profile, command, frame) != 0)
    ++health_.command_saturations;
}

bool ArmDriver::on_frame(const can::CanFrame& frame) noexcept {
  ArmState state;
  switch (decode_state(config_.profile, frame, state)) {
    case ArmDecode::kWrongId:
      return false;
    case ArmDecode::kWrongFormat:
      ++health_.malformed;
      return true;
    case ArmDecode::kOk:
      break;
  }
  ++health_.states;
  if (received_count_ > 0) ++health_.extra_states;
  ++received_count_;
  received_ = state;  // the newest wins
  return true;
}

rt::Status ArmDriver::finish_cycle(std::uint8_t expected_sync_counter, ArmReading& out) noexcept {
  ++health_.cycles;
  bool fresh = false;
  if (received_count_ > 0) {
    if (expected_sync_counter != 0 && received_.sync_counter != expected_sync_counter) {
      ++health_.wrong_counter;
    } else {
      fresh = true;
      last_.pose_W = received_.pose_W;
      last_.velocity_W = received_.velocity_W;
      last_.status = received_.status;
      last_.sync_counter = received_.sync_counter;
    }
  }
  received_count_ = 0;
  last_.fresh = fresh;
  if (expected_sync_counter != 0) {
    if (fresh) {
      health_.consecutive_missing = 0;
    } else {
      ++health_.missing;
      ++health_.consecutive_missing;
    }
  }
  if (fault_.empty() && fresh && (last_.status & kStatusFault) != 0) {
    fault_.set("slave arm reports a fault (status 0x%04X%s)", last_.status,
               (last_.status & kStatusSpeedTrip) != 0 ? ": speed-limit trip" : "");
  }
  if (fault_.empty() && health_.consecutive_missing >= config_.max_consecutive_missing) {
    fault_.set("slave arm: no state TPDO (0x%03X) answering SYNC %u for %d consecutive cycles",
               state_id(config_.profile), static_cast<unsigned>(expected_sync_counter),
               health_.consecutive_missing);
  }
  out = last_;
  return fault_.empty() ? rt::Status::kOk : rt::Status::kFault;
}

}  // namespace moth::drivers::slave_arm
