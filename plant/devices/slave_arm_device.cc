#include "plant/devices/slave_arm_device.h"

namespace moth::plant {

namespace sa = drivers::slave_arm;

void SlaveArmDevice::configure(const sa::ArmProfile& profile) {
  protocol_.configure(profile);
  reset();
}

void SlaveArmDevice::reset() noexcept {
  protocol_.reset();
  command_W_.setZero();
}

void SlaveArmDevice::latch(std::uint8_t sync_counter) noexcept {
  protocol_.latch(sync_counter);
  if (protocol_.enabled()) {
    for (int i = 0; i < 6; ++i) command_W_(i) = protocol_.command().velocity_W[i];
  } else {
    command_W_.setZero();
  }
}

void SlaveArmDevice::emit(const SlaveArm& arm, drivers::can::CanFrame& frame) noexcept {
  sa::Vector6 pose{};
  sa::Vector6 velocity{};
  for (int i = 0; i < 6; ++i) {
    pose[i] = arm.pose()(i);
    velocity[i] = arm.velocity()(i);
  }
  std::uint16_t status = 0;
  if (arm.faulted()) {
    status |= sa::kStatusFault | sa::kStatusSpeedTrip;
  } else if (protocol_.enabled()) {
    status |= sa::kStatusEnabled;
  }
  (void)protocol_.encode(pose, velocity, status, frame);
}

}  // namespace moth::plant
