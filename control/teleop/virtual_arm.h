#pragma once
// The virtual arm on earth, thesis eq. 2.4-2.6: the slave-arm law without the coupling term,
// acting on the virtual payload through the virtual contact (eq. 2.7):
//
//   v_vir,r(t) = v_s,r(t) = K_s G f_m(t)                                              (2.4)
//   v_vir(t)   = v_vir,r(t) - K_s f_vir(t) - D (v_vir(t - dt) - v_vir(t - 2 dt))       (2.5)
//   x_vir(t)   = x_vir(t - dt) + B^-1 v_vir(t) dt                                      (2.6)
//
// v_vir = v_vir,c: the virtual arm is an ideal velocity source (the appendix's approximation for
// high-ratio reduction gears).
//
// Discretisation of the contact damper. With eq. 2.7 read literally (D_t acting on v_vir(t - dt))
// the loop of eq. 2.5 and 2.7 is, per axis, with a = K_s K_t dt, b = K_s D_t:
//   z^3 + (a - 1 + b + D) z^2 - (b + 2D) z + D = 0,
// and Table 2.2 (a = 0.533, b = 0.714, D = 0.3) puts a root at z = -1.53: the virtual arm would
// oscillate at 500 Hz with growing amplitude (at D = 0 the root is at -0.978, barely damped). So
// the damper acts on the *current* v_vir(t), and eq. 2.5 and 2.7 are solved together, per axis
// (all gains are diagonal):
//   v_vir (1 + K_s D_t) = v_vir,r - K_s (K_t B (x_vir - x_t) - D_t v_t) - D (v_vir(t-dt) -
//   v_vir(t-2dt))
// with the spring, x_t and v_t still at t - dt as eq. 2.7 says. The spring and the thesis' D are
// unchanged; the roots become 0.63, 0.47 and -0.59 (tests/control/teleop checks both).
#include "control/teleop/virtual_contact.h"
#include "control/teleop/virtual_payload.h"

namespace moth::control {

struct VirtualArmModel {
  Vector6 force_scale{Vector6::Ones()};          // G
  Vector6 force_feedback_gain{Vector6::Zero()};  // K_s  [m/s/N; rad/s/Nm]
  Vector6 damping{Vector6::Zero()};              // D    [-]
  bool force_feedback{true};                     // false: the -K_s f_vir term is dropped
};

// Throws std::invalid_argument naming the field on a negative or non-finite gain.
void validate(const VirtualArmModel& model);

struct VirtualArmData {
  Pose6 pose{Pose6::Zero()};                  // x_vir(t)   [m; rad]
  Twist6 velocity{Twist6::Zero()};            // v_vir(t)   [m/s; rad/s]
  Twist6 previous_velocity{Twist6::Zero()};   // v_vir(t - dt) (velocity is v_vir(t))
  Twist6 reference_velocity{Twist6::Zero()};  // v_vir,r(t), eq. 2.4
  Wrench6 contact_force_N{Wrench6::Zero()};   // f_vir(t), eq. 2.7 [N; Nm]
};

// At rest at `pose`. RT-safe.
void reset(VirtualArmData& data, const Pose6& pose) noexcept;

// One step of eq. 2.4-2.7 against the payload state at t - dt (the payload is stepped after, with
// data.contact_force_N). False (data untouched) at gimbal lock. RT-safe.
[[nodiscard]] bool step_virtual_arm(const VirtualArmModel& model,
                                    const VirtualContactModel& contact, VirtualArmData& data,
                                    const Wrench6& master_force_N,
                                    const VirtualPayloadState& payload, double dt_s) noexcept;

}  // namespace moth::control
