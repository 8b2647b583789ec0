#include "plant/rig/slave_arm.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "control/math/pose6.h"

namespace moth::plant {
namespace {
constexpr const char* kAxis[6] = {"x", "y", "z", "roll", "pitch", "yaw"};
constexpr const char* kUnit[6] = {"m/s", "m/s", "m/s", "rad/s", "rad/s", "rad/s"};
}  // namespace

void validate(const SlaveArmModel& model) {
  if (!std::isfinite(model.time_constant_s) || model.time_constant_s < 0.0) {
    throw std::invalid_argument("slave arm time_constant_s: expected a number >= 0, got " +
                                std::to_string(model.time_constant_s));
  }
  for (int i = 0; i < 6; ++i) {
    if (!std::isfinite(model.max_speed(i)) || model.max_speed(i) <= 0.0) {
      throw std::invalid_argument("slave arm max_speed[" + std::to_string(i) +
                                  "]: expected a positive number, got " +
                                  std::to_string(model.max_speed(i)));
    }
  }
}

void SlaveArm::configure(const SlaveArmModel& model, double period_s) {
  validate(model);
  if (!std::isfinite(period_s) || period_s <= 0.0) {
    throw std::invalid_argument("slave arm: the period must be positive, got " +
                                std::to_string(period_s));
  }
  model_ = model;
  period_s_ = period_s;
  if (model.time_constant_s > 0.0) {
    decay_ = std::exp(-period_s / model.time_constant_s);
    lag_integral_s_ = model.time_constant_s * (1.0 - decay_);
  } else {
    decay_ = 0.0;
    lag_integral_s_ = 0.0;
  }
  reset(control::Pose6::Zero());
}

void SlaveArm::reset(const control::Pose6& pose) noexcept {
  position_m_ = pose.head<3>();
  orientation_ = control::quat_of_rpy(pose.tail<3>());
  pose_ = pose;
  velocity_.setZero();
  fault_.clear();
}

rt::Status SlaveArm::step(const control::Twist6& velocity_command) noexcept {
  if (faulted()) return rt::Status::kFault;
  for (int i = 0; i < 6; ++i) {
    if (!(std::abs(velocity_command(i)) <= model_.max_speed(i))) {  // also catches NaN
      fault_.set("slave arm: commanded %s speed %.4g %s exceeds the limit %.4g %s", kAxis[i],
                 velocity_command(i), kUnit[i], model_.max_speed(i), kUnit[i]);
      return rt::Status::kFault;
    }
  }
  // Exact integral of v over the period, then the velocity at its end.
  const control::Vector6 travelled =  // [m; rad], rotation vector
      velocity_command * period_s_ + (velocity_ - velocity_command) * lag_integral_s_;
  velocity_ = velocity_command + (velocity_ - velocity_command) * decay_;
  position_m_ += travelled.head<3>();
  orientation_ = (control::quat_exp(travelled.tail<3>()) * orientation_).normalized();
  pose_.head<3>() = position_m_;
  pose_.tail<3>() = control::rpy_of(orientation_);
  return rt::Status::kOk;
}

}  // namespace moth::plant
