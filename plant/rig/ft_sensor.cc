#include "plant/rig/ft_sensor.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace moth::plant {
namespace {
constexpr const char* kAxis[6] = {"Fx", "Fy", "Fz", "Tx", "Ty", "Tz"};
constexpr const char* kUnit[6] = {"N", "N", "N", "Nm", "Nm", "Nm"};

void require(bool ok, const char* field, int i, const char* expected, double got) {
  if (!ok) {
    throw std::invalid_argument(std::string("F/T sensor ") + field + "[" + std::to_string(i) +
                                "]: expected " + expected + ", got " + std::to_string(got));
  }
}
}  // namespace

void validate(const FtSensorModel& model) {
  for (int i = 0; i < 6; ++i) {
    require(std::isfinite(model.bias(i)), "bias", i, "a finite number", model.bias(i));
    require(std::isfinite(model.noise_std(i)) && model.noise_std(i) >= 0.0, "noise_std", i,
            "a number >= 0", model.noise_std(i));
    require(std::isfinite(model.resolution(i)) && model.resolution(i) >= 0.0, "resolution", i,
            "a number >= 0", model.resolution(i));
    require(model.range(i) > 0.0, "range", i, "a positive number", model.range(i));
  }
}

void FtSensor::configure(const FtSensorModel& model) {
  validate(model);
  model_ = model;
  reset();
}

void FtSensor::reset() noexcept {
  noise_.reseed(model_.seed);
  fault_.clear();
}

rt::Status FtSensor::measure(const control::Wrench6& wrench_S,
                             control::Wrench6& reading_S) noexcept {
  for (int i = 0; i < 6; ++i) {
    if (!(std::abs(wrench_S(i)) <= model_.range(i))) {  // also catches NaN
      fault_.set("F/T sensor overload: %s = %.4g %s exceeds the range +-%.4g %s", kAxis[i],
                 wrench_S(i), kUnit[i], model_.range(i), kUnit[i]);
      return rt::Status::kFault;
    }
  }
  for (int i = 0; i < 6; ++i) {
    double value = wrench_S(i) + model_.bias(i);
    // Draw for every axis even with noise_std = 0, so changing one axis' noise leaves the others'
    // sequences unchanged.
    value += model_.noise_std(i) * noise_.normal();
    if (model_.resolution(i) > 0.0)
      value = model_.resolution(i) * std::nearbyint(value / model_.resolution(i));
    reading_S(i) = value;
  }
  return rt::Status::kOk;
}

}  // namespace moth::plant
