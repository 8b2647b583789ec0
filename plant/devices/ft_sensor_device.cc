#include "plant/devices/ft_sensor_device.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "control/math/pose6.h"

namespace moth::plant {

control::Wrench6 wrench_in_sensor_frame(const control::Wrench6& wrench_W,
                                        const control::Pose6& grip_pose_W) noexcept {
  const Eigen::Matrix3d R_WS = control::quat_of_rpy(grip_pose_W.tail<3>()).toRotationMatrix();
  control::Wrench6 wrench_S;
  wrench_S.head<3>().noalias() = R_WS.transpose() * wrench_W.head<3>();
  wrench_S.tail<3>().noalias() = R_WS.transpose() * wrench_W.tail<3>();
  return wrench_S;
}

void FtSensorDevice::configure(const drivers::ft::FtLayout& layout, const FtSensorModel& model) {
  drivers::ft::validate(layout);
  validate(model);
  for (int i = 0; i < drivers::ft::kAxes; ++i) {
    const double count = 1.0 / drivers::ft::counts_per_unit(layout, i);
    const char* unit = drivers::ft::axis_unit(i);
    if (model.resolution(i) != 0.0 && std::abs(model.resolution(i) / count - 1.0) > 1e-9) {
      throw std::invalid_argument("F/T device ft_sensor.resolution[" + std::to_string(i) +
                                  "]: expected 0 or one count " + "of the CAN layout (" +
                                  std::to_string(count) + " " + unit + "), got " +
                                  std::to_string(model.resolution(i)) + " " + unit +
                                  " (the reading would be quantised twice)");
    }
    if (model.range(i) > 32767.0 * count) {
      throw std::invalid_argument("F/T device ft_sensor.range[" + std::to_string(i) +
                                  "]: expected at most the layout's int16 full scale " +
                                  std::to_string(32767.0 * count) + " " + unit + ", got " +
                                  std::to_string(model.range(i)) + " " + unit);
    }
  }
  layout_ = layout;
  model_ = model;
  sensor_.configure(model);
  protocol_.configure(layout);
  reset();
}

void FtSensorDevice::reset(const control::Wrench6& initial_wrench_S) noexcept {
  sensor_.reset();
  protocol_.reset();
  reading_S_.setZero();
  counts_.fill(0);
  overloaded_ = 0;
  measure(initial_wrench_S);
}

void FtSensorDevice::measure(const control::Wrench6& true_wrench_S) noexcept {
  overloaded_ = 0;
  if (sensor_.measure(true_wrench_S, reading_S_) != rt::Status::kOk) {
    for (int i = 0; i < drivers::ft::kAxes; ++i) {
      if (!(std::abs(true_wrench_S(i)) <= model_.range(i)))
        overloaded_ |= static_cast<std::uint8_t>(1u << i);
    }
  }
  drivers::ft::Wrench reading{};
  for (int i = 0; i < drivers::ft::kAxes; ++i) reading[i] = reading_S_(i);
  overloaded_ |= drivers::ft::counts_of(layout_, reading, counts_);
  for (int i = 0; i < drivers::ft::kAxes; ++i) {
    if ((overloaded_ >> i) & 1u)
      counts_[i] = true_wrench_S(i) < 0.0 ? std::int16_t{-32767} : std::int16_t{32767};
  }
}

bool FtSensorDevice::emit(drivers::can::CanFrame& first, drivers::can::CanFrame& second) noexcept {
  return protocol_.encode(counts_, overloaded_, first, second);
}

}  // namespace moth::plant
