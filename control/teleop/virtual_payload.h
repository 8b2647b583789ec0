#pragma once
// The massive payload of the earth-side virtual environment, thesis eq. 2.8-2.10, as the thesis
// writes it:
//
//   dv_t/dt = M^-1 f_vir,  M = diag(m E, I)                       (2.8)
//   v_t(t)  = v_t(t - dt) + dv_t/dt dt                             (2.9)
//   x_t(t)  = x_t(t - dt) + B^-1 v_t(t) dt                         (2.10)
//
// This is the operator's *prediction* model (§2.3.3: "the dynamics of the massive payload was
// only considered"), deliberately the thesis' simple one: no gyroscopic term, explicit Euler.
// The HIL payload that the F/T wrench drives on the rig is the full rigid body of
// control/payload/; the difference between the two is part of what the coupling term of eq. 2.2
// corrects.
#include "control/payload/payload_dynamics.h"

namespace moth::control {

struct VirtualPayloadModel {
  double mass_kg{};                                              // m
  Eigen::Matrix3d inertia_kgm2{Eigen::Matrix3d::Identity()};     // I (Tables 2.1, 2.3)
  Eigen::Matrix3d inverse_inertia{Eigen::Matrix3d::Identity()};  // I^-1, set by make_...
};

// Validates (control::validate(PayloadModel): positive mass, symmetric positive-definite inertia)
// and precomputes I^-1. Throws std::invalid_argument naming the field.
[[nodiscard]] VirtualPayloadModel make_virtual_payload_model(double mass_kg,
                                                             const Eigen::Matrix3d& inertia_kgm2);

struct VirtualPayloadState {
  Pose6 pose{Pose6::Zero()};        // x_t: the grip point of the payload [m; rad]
  Twist6 velocity{Twist6::Zero()};  // v_t = [r_dot; omega]             [m/s; rad/s]
};

// One step of eq. 2.8-2.10. False (state untouched) at gimbal lock. RT-safe.
[[nodiscard]] bool step_virtual_payload(const VirtualPayloadModel& model,
                                        VirtualPayloadState& state, const Wrench6& force_N,
                                        double dt_s) noexcept;

}  // namespace moth::control
