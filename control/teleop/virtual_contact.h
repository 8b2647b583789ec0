#pragma once
// The contact between the virtual arm and the virtual massive payload: a spring-damper, thesis
// eq. 2.7 and Fig. 2.6:
//
//   f_vir(t) = K_t B (x_vir(t - dt) - x_t(t - dt)) + D_t (v_vir - v_t(t - dt))
//
// Sign: f_vir is the wrench the virtual arm applies to the payload, the same convention as the
// measured f_s (hil/space/README.md "The HIL loop's signs"): positive when the arm is ahead of the
// payload and pulls it. The thesis prints eq. 2.7 with a leading minus, i.e. the reaction on the
// arm; with that sign eq. 2.5 (-K_s f_vir) and eq. 2.8 (M dv_t/dt = f_vir) would push the payload
// away from the arm and the arm away from the payload, so the printed set cannot be used as is. x_t
// is the pose of the payload's grip point: the spring is relaxed when x_vir = x_t.
//
// Which v_vir the damper sees is the virtual arm's business (virtual_arm.h: the current one,
// solved together with eq. 2.5, because the explicit v_vir(t - dt) makes the 1 kHz loop unstable
// with Table 2.2's gains).
#include "control/math/pose6.h"

namespace moth::control {

struct VirtualContactModel {
  Vector6 stiffness{Vector6::Zero()};  // K_t  [N/m; Nm/rad]   Table 2.2: 746000 (x, y, z)
  Vector6 damping{Vector6::Zero()};    // D_t  [Ns/m; Nms/rad] Table 2.2: 1000 (x, y, z)
};

// Throws std::invalid_argument naming the field on a negative or non-finite entry.
void validate(const VirtualContactModel& model);

// The spring part, K_t B(phi_vir) (x_vir - x_t). RT-safe.
[[nodiscard]] Wrench6 contact_spring_N(const VirtualContactModel& model, const Pose6& arm_pose,
                                       const Pose6& payload_pose) noexcept;

// The whole of eq. 2.7 for the given poses and velocities. RT-safe.
[[nodiscard]] Wrench6 contact_force_N(const VirtualContactModel& model, const Pose6& arm_pose,
                                      const Twist6& arm_velocity, const Pose6& payload_pose,
                                      const Twist6& payload_velocity) noexcept;

}  // namespace moth::control
