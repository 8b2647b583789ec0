#include "control/teleop/virtual_contact.h"

#include "control/teleop/gain_check.h"
#include "control/teleop/pose_difference.h"

namespace moth::control {

void validate(const VirtualContactModel& model) {
  detail::require_non_negative(model.stiffness, "contact stiffness (K_t)");
  detail::require_non_negative(model.damping, "contact damping (D_t)");
}

Wrench6 contact_spring_N(const VirtualContactModel& model, const Pose6& arm_pose,
                         const Pose6& payload_pose) noexcept {
  const Vector6 dx = pose_difference(arm_pose, payload_pose);
  Vector6 b_dx;
  b_dx.head<3>() = dx.head<3>();
  b_dx.tail<3>().noalias() = rpy_rate_to_omega(arm_pose.tail<3>()) * dx.tail<3>();
  return model.stiffness.cwiseProduct(b_dx);
}

Wrench6 contact_force_N(const VirtualContactModel& model, const Pose6& arm_pose,
                        const Twist6& arm_velocity, const Pose6& payload_pose,
                        const Twist6& payload_velocity) noexcept {
  return contact_spring_N(model, arm_pose, payload_pose) +
         model.damping.cwiseProduct(arm_velocity - payload_velocity);
}

}  // namespace moth::control
