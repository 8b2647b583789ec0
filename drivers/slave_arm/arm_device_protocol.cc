#include "drivers/slave_arm/arm_device_protocol.h"

namespace moth::drivers::slave_arm {

void ArmDeviceProtocol::configure(const ArmProfile& profile) {
  validate(profile);
  profile_ = profile;
  reset();
}

void ArmDeviceProtocol::reset() noexcept {
  pending_ = ArmCommand{};
  received_ = false;
  latched_ = ArmCommand{};
  command_missed_ = false;
  sync_counter_ = 0;
  malformed_ = 0;
}

bool ArmDeviceProtocol::on_frame(const can::CanFrame& frame) noexcept {
  ArmCommand command;
  switch (decode_command(profile_, frame, command)) {
    case ArmDecode::kWrongId:
      return false;
    case ArmDecode::kWrongFormat:
      ++malformed_;
      return true;
    case ArmDecode::kOk:
      break;
  }
  pending_ = command;
  received_ = true;
  return true;
}

void ArmDeviceProtocol::latch(std::uint8_t sync_counter) noexcept {
  sync_counter_ = sync_counter;
  command_missed_ = !received_;
  if (received_) latched_ = pending_;
  received_ = false;
}

std::uint16_t ArmDeviceProtocol::encode(const Vector6& pose_W, const Vector6& velocity_W,
                                        std::uint16_t status, can::CanFrame& frame) noexcept {
  ArmState state;
  state.sync_counter = sync_counter_;
  state.status = static_cast<std::uint16_t>(status | (command_missed_ ? kStatusCommandMissed : 0u));
  state.pose_W = pose_W;
  state.velocity_W = velocity_W;
  return encode_state(profile_, state, frame);
}

}  // namespace moth::drivers::slave_arm
