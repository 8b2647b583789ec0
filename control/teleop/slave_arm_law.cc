#include "control/teleop/slave_arm_law.h"

#include "control/teleop/gain_check.h"
#include "control/teleop/pose_difference.h"

namespace moth::control {

void validate(const SlaveArmLawModel& model) {
  detail::require_non_negative(model.force_scale, "force_scale (G)");
  detail::require_non_negative(model.force_feedback_gain, "force_feedback_gain (K_s)");
  detail::require_non_negative(model.coupling_gain, "coupling_gain (K_c)");
  detail::require_non_negative(model.damping, "damping (D)");
}

Twist6 reference_velocity(const SlaveArmLawModel& model, const Wrench6& master_force_N) noexcept {
  return model.force_feedback_gain.cwiseProduct(model.force_scale).cwiseProduct(master_force_N);
}

void reset(SlaveArmLawData& data, const Twist6& velocity_mps) noexcept {
  data.previous_velocity_W_mps[0] = velocity_mps;
  data.previous_velocity_W_mps[1] = velocity_mps;
}

void slave_velocity_command(const SlaveArmLawModel& model, SlaveArmLawData& data,
                            const SlaveArmLawIn& in, SlaveArmLawOut& out) noexcept {
  out.reference_velocity_mps = reference_velocity(model, in.master_force_delayed_W_N);
  if (model.force_feedback) {
    out.feedback_mps = -model.force_feedback_gain.cwiseProduct(in.measured_wrench_W_N);
  } else {
    out.feedback_mps.setZero();
  }
  // K_c B(phi_s) (x_vir - x_s): B maps the pose-difference rate to a twist. B is block-diagonal
  // (identity for the translation), so only the rotational block needs the product.
  const Vector6 dx = pose_difference(in.virtual_pose_delayed_W, in.slave_pose_W);
  Vector6 b_dx;
  b_dx.head<3>() = dx.head<3>();
  b_dx.tail<3>().noalias() = rpy_rate_to_omega(in.slave_pose_W.tail<3>()) * dx.tail<3>();
  out.coupling_mps = model.coupling_gain.cwiseProduct(b_dx);
  out.damping_mps = -model.damping.cwiseProduct(data.previous_velocity_W_mps[0] -
                                                data.previous_velocity_W_mps[1]);
  out.velocity_command_mps =
      out.reference_velocity_mps + out.feedback_mps + out.coupling_mps + out.damping_mps;

  data.previous_velocity_W_mps[1] = data.previous_velocity_W_mps[0];
  data.previous_velocity_W_mps[0] = in.slave_velocity_W_mps;
}

}  // namespace moth::control
