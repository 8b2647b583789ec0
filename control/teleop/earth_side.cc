#include "control/teleop/earth_side.h"

#include <stdexcept>

namespace moth::control {

void validate(const EarthSideModel& model) {
  validate(model.arm);
  validate(model.contact);
  if (!(model.payload.mass_kg > 0.0)) {
    throw std::invalid_argument("virtual payload mass_kg: expected a positive number, got " +
                                std::to_string(model.payload.mass_kg));
  }
}

void reset(EarthSideData& data, const Pose6& arm_pose) noexcept {
  reset(data.arm, arm_pose);
  data.payload.pose = arm_pose;
  data.payload.velocity.setZero();
}

bool step_earth_side(const EarthSideModel& model, EarthSideData& data,
                     const Wrench6& master_force_N, double dt_s) noexcept {
  if (!step_virtual_arm(model.arm, model.contact, data.arm, master_force_N, data.payload, dt_s)) {
    return false;
  }
  return step_virtual_payload(model.payload, data.payload, data.arm.contact_force_N, dt_s);
}

}  // namespace moth::control
