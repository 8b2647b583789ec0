#pragma once
// The emulated F/T sensor behind CAN frames: plant/rig's FtSensor (bias, seeded noise,
// quantisation, overload) measures the true wrench, and the F/T protocol's device side
// (drivers/ft) answers the host's commands and sends each SYNC's sample as two frames.
//
// Per SYNC, driven by the rig emulator (plant/devices/README.md):
//   on_frame(f)        for every frame received before the SYNC (the host's commands);
//   latch()            at the SYNC: the commands take effect;
//   measure(wrench_S)  after the physics step, with the true wrench in the sensor frame;
//   emit(first, sec)   the sample's two frames (none while the host has not started output).
// The reading is quantised once: FtSensorModel::resolution must be one count of the layout
// (1/counts_per_N, 1/counts_per_Nm) or 0 (then the layout's rounding is the only quantiser);
// configure() refuses anything else, which would quantise twice. A true wrench over the range
// (FtSensor's overload) or beyond int16 sets that axis' overload bit and sends the axis at full
// scale with the wrench's sign. Allocation-free after configure.
#include <cstdint>

#include "control/math/vector6.h"
#include "drivers/can/can_frame.h"
#include "drivers/ft/ft_codec.h"
#include "drivers/ft/ft_device_protocol.h"
#include "drivers/ft/ft_layout.h"
#include "plant/rig/ft_sensor.h"

namespace moth::plant {

// f_S = R_WS^T f_W for torque and force alike, with R_WS the grip's orientation: the sensor
// frame is the grip's, as SlaveRig samples it.
[[nodiscard]] control::Wrench6 wrench_in_sensor_frame(const control::Wrench6& wrench_W,
                                                      const control::Pose6& grip_pose_W) noexcept;

class FtSensorDevice {
 public:
  // Throws std::invalid_argument naming the field: a bad layout or model, a resolution that is
  // not one count of the layout, or a range beyond the layout's int16 full scale.
  void configure(const drivers::ft::FtLayout& layout, const FtSensorModel& model);
  // Stopped, no bias, the noise from its seed, and a first reading of initial_wrench_S taken,
  // as SlaveRig::reset does: a device and a SlaveRig with the same model then draw the same
  // noise sample for sample.
  void reset(const control::Wrench6& initial_wrench_S = control::Wrench6::Zero()) noexcept;

  bool on_frame(const drivers::can::CanFrame& frame) noexcept { return protocol_.on_frame(frame); }
  void latch() noexcept { protocol_.latch(); }
  void measure(const control::Wrench6& true_wrench_S) noexcept;
  // Writes the sample's frames; false (nothing to send) while output is stopped.
  bool emit(drivers::can::CanFrame& first, drivers::can::CanFrame& second) noexcept;

  // The last measurement [N; Nm] (before the device's bias command; held over an overload).
  [[nodiscard]] const control::Wrench6& reading_S() const noexcept { return reading_S_; }
  [[nodiscard]] const drivers::ft::Counts& raw_counts() const noexcept { return counts_; }
  [[nodiscard]] std::uint8_t overloaded_axes() const noexcept { return overloaded_; }
  [[nodiscard]] const drivers::ft::FtDeviceProtocol& protocol() const noexcept { return protocol_; }

 private:
  drivers::ft::FtLayout layout_;
  FtSensorModel model_;
  FtSensor sensor_;
  drivers::ft::FtDeviceProtocol protocol_;
  control::Wrench6 reading_S_{control::Wrench6::Zero()};
  drivers::ft::Counts counts_{};
  std::uint8_t overloaded_ = 0;
};

}  // namespace moth::plant
