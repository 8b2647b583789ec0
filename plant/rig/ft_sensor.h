#pragma once
// The 6-axis F/T sensor's measurement: what the sensor reports for the wrench it carries.
//
//   reading = quantise(wrench_S + bias + noise),  noise ~ N(0, noise_std^2) per axis, seeded
//
// wrench_S is expressed in the sensor frame S (fixed to the grip, so it turns with the HEXA
// table). The bias is the residual offset left after taring (drift, temperature); the quantum is
// one count of the sensor's converter; the noise is white at the sample rate. A true wrench
// beyond the sensor's range on any axis is an overload fault (the reading would saturate, and a
// real rig stops), never a silent clip.
#include <Eigen/Core>
#include <cstdint>

#include "control/math/vector6.h"
#include "plant/rig/seeded_noise.h"
#include "rt/core/status.h"

namespace moth::plant {

struct FtSensorModel {
  control::Wrench6 bias{control::Wrench6::Zero()};        // [N; Nm]
  control::Vector6 noise_std{control::Vector6::Zero()};   // [N; Nm], standard deviation per sample
  control::Vector6 resolution{control::Vector6::Zero()};  // [N; Nm], one count; 0: not quantised
  control::Vector6 range{
      control::Vector6::Constant(1e9)};  // [N; Nm], |true wrench| above: overload
  std::uint64_t seed{1};
};

// Throws std::invalid_argument naming the field on a negative or non-finite noise or resolution,
// a non-finite bias, or a non-positive range.
void validate(const FtSensorModel& model);

class FtSensor {
 public:
  void configure(const FtSensorModel& model);  // throws on a bad model
  void reset() noexcept;                       // the noise sequence restarts from the seed

  // One sample of `wrench_S` into `reading_S`. kFault (reading untouched) on an overload.
  [[nodiscard]] rt::Status measure(const control::Wrench6& wrench_S,
                                   control::Wrench6& reading_S) noexcept;

  [[nodiscard]] const char* fault_reason() const noexcept { return fault_.text; }

 private:
  FtSensorModel model_;
  SeededNoise noise_;
  rt::FaultText fault_;
};

}  // namespace moth::plant
