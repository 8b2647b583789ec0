#include "control/teleop/virtual_arm.h"

#include "control/teleop/gain_check.h"
#include "control/teleop/pose_difference.h"

namespace moth::control {

void validate(const VirtualArmModel& model) {
  detail::require_non_negative(model.force_scale, "force_scale (G)");
  detail::require_non_negative(model.force_feedback_gain, "force_feedback_gain (K_s)");
  detail::require_non_negative(model.damping, "damping (D)");
}

void reset(VirtualArmData& data, const Pose6& pose) noexcept {
  data.pose = pose;
  data.velocity.setZero();
  data.previous_velocity.setZero();
  data.reference_velocity.setZero();
  data.contact_force_N.setZero();
}

bool step_virtual_arm(const VirtualArmModel& model, const VirtualContactModel& contact,
                      VirtualArmData& data, const Wrench6& master_force_N,
                      const VirtualPayloadState& payload, double dt_s) noexcept {
  // Eq. 2.4.
  const Twist6 reference =
      model.force_feedback_gain.cwiseProduct(model.force_scale).cwiseProduct(master_force_N);
  // D (v_vir(t - dt) - v_vir(t - 2 dt)): data.velocity is still v_vir(t - dt) here.
  const Vector6 damping_term = model.damping.cwiseProduct(data.velocity - data.previous_velocity);
  // Spring of eq. 2.7 at t - dt.
  const Wrench6 spring = contact_spring_N(contact, data.pose, payload.pose);

  Twist6 velocity;
  if (model.force_feedback) {
    // Eq. 2.5 with f_vir = spring + D_t (v_vir(t) - v_t), solved for v_vir(t) (see the header).
    const Vector6 ks = model.force_feedback_gain;
    velocity =
        (reference - ks.cwiseProduct(spring - contact.damping.cwiseProduct(payload.velocity)) -
         damping_term)
            .cwiseQuotient(Vector6::Ones() + ks.cwiseProduct(contact.damping));
  } else {
    velocity = reference - damping_term;
  }

  Pose6 pose = data.pose;
  if (!advance_pose(pose, velocity, dt_s)) return false;  // eq. 2.6

  data.contact_force_N = spring + contact.damping.cwiseProduct(velocity - payload.velocity);
  data.reference_velocity = reference;
  data.previous_velocity = data.velocity;
  data.velocity = velocity;
  data.pose = pose;
  return true;
}

}  // namespace moth::control
