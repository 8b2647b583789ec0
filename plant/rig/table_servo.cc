#include "plant/rig/table_servo.h"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace moth::plant {
namespace {

constexpr const char* kAxisName[8] = {"xy table axis x", "xy table axis y", "hexa axis x",
                                      "hexa axis y",     "hexa axis z",     "hexa axis roll",
                                      "hexa axis pitch", "hexa axis yaw"};
constexpr const char* kUnit[8] = {"m", "m", "m", "m", "m", "rad", "rad", "rad"};

void check_range(const char* field, int i, double lo, double hi, double speed) {
  if (!(std::isfinite(lo) && std::isfinite(hi) && lo < hi)) {
    std::ostringstream out;
    out << field << "[" << i << "]: expected min < max, got [" << lo << ", " << hi << "]";
    throw std::invalid_argument(out.str());
  }
  if (!(std::isfinite(speed) && speed > 0.0)) {
    std::ostringstream out;
    out << field << "[" << i << "] max speed: expected a positive number, got " << speed;
    throw std::invalid_argument(out.str());
  }
}

}  // namespace

void validate(const TableServoModel& model) {
  validate(model.xy_response, "xy_response");
  validate(model.hexa_response, "hexa_response");
  for (int i = 0; i < 2; ++i) {
    check_range("xy limits", i, model.xy_min_m(i), model.xy_max_m(i), model.xy_max_speed_mps(i));
  }
  for (int i = 0; i < 6; ++i) {
    check_range("hexa limits", i, model.hexa_min(i), model.hexa_max(i), model.hexa_max_speed(i));
    if (model.hexa_min(i) > 0.0 || model.hexa_max(i) < 0.0) {
      // Home (0) must be inside: the X-Y table carries the HEXA at its home x-y.
      std::ostringstream out;
      out << "hexa limits[" << i << "]: expected the home 0 inside [" << model.hexa_min(i) << ", "
          << model.hexa_max(i) << "]";
      throw std::invalid_argument(out.str());
    }
  }
}

void TableServo::configure(const TableServoModel& model, double period_s) {
  validate(model);
  model_ = model;
  period_s_ = period_s;
  for (int i = 0; i < 2; ++i) axes_[i].configure(model.xy_response, period_s);
  for (int i = 2; i < 8; ++i) axes_[i].configure(model.hexa_response, period_s);
  configured_ = true;
  reset(control::Pose6::Zero());
}

void TableServo::reset(const control::Pose6& pose) noexcept {
  axes_[0].reset(pose(0));
  axes_[1].reset(pose(1));
  axes_[2].reset(0.0);
  axes_[3].reset(0.0);
  for (int i = 2; i < 6; ++i) axes_[i + 2].reset(pose(i));
  command_ = pose;
  actual_pose_ = pose;
  actual_velocity_.setZero();
  xy_actual_m_ = pose.head<2>();
  hexa_actual_.setZero();
  hexa_actual_.tail<4>() = pose.tail<4>();
  steps_ = 0;
  fault_.clear();
}

rt::Status TableServo::step(const control::Pose6& command) noexcept {
  if (!configured_) {
    fault_.set("table servo stepped before configure()");
    return rt::Status::kFault;
  }
  if (!fault_.empty()) return rt::Status::kFault;  // a fault latches until reset()
  // Split: axis targets 0-1 X-Y table, 2-7 HEXA [x y z roll pitch yaw] on the carriage.
  double target[8];
  target[0] = command(0);
  target[1] = command(1);
  target[2] = 0.0;
  target[3] = 0.0;
  for (int i = 2; i < 6; ++i) target[i + 2] = command(i);
  double previous[8];
  previous[0] = command_(0);
  previous[1] = command_(1);
  previous[2] = 0.0;
  previous[3] = 0.0;
  for (int i = 2; i < 6; ++i) previous[i + 2] = command_(i);

  for (int i = 0; i < 8; ++i) {
    const double lo = i < 2 ? model_.xy_min_m(i) : model_.hexa_min(i - 2);
    const double hi = i < 2 ? model_.xy_max_m(i) : model_.hexa_max(i - 2);
    const double vmax = i < 2 ? model_.xy_max_speed_mps(i) : model_.hexa_max_speed(i - 2);
    if (!std::isfinite(target[i])) {
      fault_.set("%s: commanded position is not finite (step %llu)", kAxisName[i],
                 static_cast<unsigned long long>(steps_));
      return rt::Status::kFault;
    }
    if (target[i] < lo || target[i] > hi) {
      fault_.set("%s: commanded position %.6g %s outside the workspace [%.6g, %.6g] %s (step %llu)",
                 kAxisName[i], target[i], kUnit[i], lo, hi, kUnit[i],
                 static_cast<unsigned long long>(steps_));
      return rt::Status::kFault;
    }
    const double speed = std::abs(target[i] - previous[i]) / period_s_;
    if (speed > vmax) {
      fault_.set("%s: commanded speed %.6g %s/s exceeds the limit %.6g %s/s (step %llu)",
                 kAxisName[i], speed, kUnit[i], vmax, kUnit[i],
                 static_cast<unsigned long long>(steps_));
      return rt::Status::kFault;
    }
  }

  for (int i = 0; i < 8; ++i) {
    axes_[i].step(target[i]);
    const double lo = i < 2 ? model_.xy_min_m(i) : model_.hexa_min(i - 2);
    const double hi = i < 2 ? model_.xy_max_m(i) : model_.hexa_max(i - 2);
    const double y = axes_[i].position();
    if (y < lo || y > hi) {  // overshoot of an underdamped response past the workspace
      fault_.set("%s: actual position %.6g %s outside the workspace [%.6g, %.6g] %s (step %llu)",
                 kAxisName[i], y, kUnit[i], lo, hi, kUnit[i],
                 static_cast<unsigned long long>(steps_));
      return rt::Status::kFault;
    }
  }
  command_ = command;
  xy_actual_m_ << axes_[0].position(), axes_[1].position();
  for (int i = 0; i < 6; ++i) hexa_actual_(i) = axes_[i + 2].position();
  actual_pose_ = hexa_actual_;
  actual_pose_.head<2>() += xy_actual_m_;
  actual_velocity_(0) = axes_[0].velocity() + axes_[2].velocity();
  actual_velocity_(1) = axes_[1].velocity() + axes_[3].velocity();
  for (int i = 2; i < 6; ++i) actual_velocity_(i) = axes_[i + 2].velocity();
  ++steps_;
  return rt::Status::kOk;
}

}  // namespace moth::plant
