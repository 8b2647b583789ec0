#pragma once
// Velocity command of the slave arm, thesis eq. 2.1 and 2.3 (2.2 with 2.1 substituted):
//
//   v_s,r(t) = K_s G f_m(t)                                                     (2.1)
//   v_s,c(t) = K_s (G f_m(t - t_d) - f_s(t)) + K_c B (x_vir(t - t_d) - x_s(t))
//              - D (v_s(t - dt) - v_s(t - 2 dt))                                (2.3)
//
// f_m and x_vir come up from earth through the delay line, so the caller passes them already
// delayed; f_s is the F/T wrench the arm applies to the grip (positive along the direction the
// arm pulls, hil/space/README.md "The HIL loop's signs"), in the world frame. B = B(phi_s) at the
// slave's orientation, applied to the pose difference with its angles wrapped.
//
// Gains are diagonal (6-vectors) and read from Table 2.2. Table 2.2 calls the coupling gain K_v;
// it is this K_c (config/teleop/thesis-table-2.2.yaml says why).
//
// "Without force feedback" (§2.4.2) drops the -K_s f_s term only: the reference v_s,r = K_s G f_m
// keeps its scale, so the same operator input asks for the same speed.
#include "control/math/pose6.h"

namespace moth::control {

struct SlaveArmLawModel {
  Vector6 force_scale{Vector6::Ones()};          // G, diagonal [-]
  Vector6 force_feedback_gain{Vector6::Zero()};  // K_s  [m/s/N; rad/s/Nm]
  Vector6 coupling_gain{Vector6::Zero()};        // K_c  [1/s]  (Table 2.2: K_v)
  Vector6 damping{Vector6::Zero()};              // D    [-]
  bool force_feedback{true};                     // false: the -K_s f_s term is dropped
};

// Throws std::invalid_argument naming the field on a negative or non-finite gain.
void validate(const SlaveArmLawModel& model);

struct SlaveArmLawData {
  Twist6 previous_velocity_W_mps[2]{Twist6::Zero(), Twist6::Zero()};  // v_s(t-dt), v_s(t-2dt)
};

struct SlaveArmLawIn {
  Wrench6 master_force_delayed_W_N{Wrench6::Zero()};  // f_m(t - t_delay)          [N; Nm]
  Pose6 virtual_pose_delayed_W{Pose6::Zero()};        // x_vir(t - t_delay)        [m; rad]
  Pose6 slave_pose_W{Pose6::Zero()};                  // x_s(t)                    [m; rad]
  Twist6 slave_velocity_W_mps{Twist6::Zero()};        // v_s(t), measured          [m/s; rad/s]
  Wrench6 measured_wrench_W_N{Wrench6::Zero()};       // f_s(t)                    [N; Nm]
};

// The command and its four terms (for the logs and Fig. 2.8).
struct SlaveArmLawOut {
  Twist6 velocity_command_mps{Twist6::Zero()};    // v_s,c(t)
  Twist6 reference_velocity_mps{Twist6::Zero()};  // v_s,r(t - t_delay) = K_s G f_m(t - t_d)
  Twist6 feedback_mps{Twist6::Zero()};            // -K_s f_s(t)  (zero without feedback)
  Twist6 coupling_mps{Twist6::Zero()};            // K_c B (x_vir(t - t_d) - x_s(t))
  Twist6 damping_mps{Twist6::Zero()};             // -D (v_s(t - dt) - v_s(t - 2dt))
};

// Eq. 2.1: the reference velocity an operator force asks for. RT-safe.
[[nodiscard]] Twist6 reference_velocity(const SlaveArmLawModel& model,
                                        const Wrench6& master_force_N) noexcept;

// Both velocity samples set to `velocity` (the arm at rest: zero). RT-safe.
void reset(SlaveArmLawData& data, const Twist6& velocity_mps = Twist6::Zero()) noexcept;

// Eq. 2.3. Writes `out`, then shifts in.slave_velocity_W_mps into the history, so the next cycle's
// D term sees it as v_s(t - dt). RT-safe: no allocation.
void slave_velocity_command(const SlaveArmLawModel& model, SlaveArmLawData& data,
                            const SlaveArmLawIn& in, SlaveArmLawOut& out) noexcept;

}  // namespace moth::control
