#include "control/teleop/virtual_payload.h"

#include "control/teleop/pose_difference.h"

namespace moth::control {

VirtualPayloadModel make_virtual_payload_model(double mass_kg,
                                               const Eigen::Matrix3d& inertia_kgm2) {
  PayloadModel check;
  check.mass_kg = mass_kg;
  check.inertia_B_kgm2 = inertia_kgm2;
  validate(check);  // throws, naming mass_kg or inertia_B_kgm2
  VirtualPayloadModel model;
  model.mass_kg = mass_kg;
  model.inertia_kgm2 = inertia_kgm2;
  model.inverse_inertia = inertia_kgm2.inverse();
  return model;
}

bool step_virtual_payload(const VirtualPayloadModel& model, VirtualPayloadState& state,
                          const Wrench6& force_N, double dt_s) noexcept {
  Twist6 velocity = state.velocity;
  velocity.head<3>() += force_N.head<3>() * (dt_s / model.mass_kg);
  velocity.tail<3>().noalias() += model.inverse_inertia * force_N.tail<3>() * dt_s;
  Pose6 pose = state.pose;
  if (!advance_pose(pose, velocity, dt_s)) return false;
  state.velocity = velocity;
  state.pose = pose;
  return true;
}

}  // namespace moth::control
