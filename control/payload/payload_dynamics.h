#pragma once
// The virtual massive payload of the hybrid simulator (thesis eq. 2.8-2.10, generalised to a
// full 6-DOF rigid body): Newton's law for the centre of mass, Euler's equations about it, and a
// unit quaternion for the orientation.
//
// It lives in control/ because it is the *virtual* part of the rig: the executive computes it on
// the real rig too, from the measured F/T wrench.
//
// Integrator (one fixed step, the wrench held constant over the step, zero-order hold):
//   translation  semi-implicit (symplectic) Euler, as thesis eq. 2.9/2.10:
//                v += F/m*dt, then p += v_new*dt. The impulse F*dt equals the change of
//                momentum to rounding. Why not the exact parabola p += v*dt + F/(2m)*dt^2: in the
//                closed HIL loop (force measured from where the payload is, then held for a step)
//                that map expands phase-space area by 1 + (w*dt)^2/2 per step, i.e. it acts like an
//                extra dt/2 of delay and raises the CoR of an undamped contact by ~pi*w*dt/4
//                (1.5 % at 3 Hz and 1 kHz). Symplectic Euler preserves the area, so with no table
//                delay the CoR is 1 to O((w*dt)^2). Position error under a constant force:
//                p_N = p_0 + v_0*T + F/(2m)*T*(T + dt).
//   rotation     classical RK4 on (q_WB, w_WB_B) with Euler's equations
//                I*dw/dt = tau_B - w x (I*w) and dq/dt = q (x) (0, w/2); the world torque is
//                rotated into B at each stage. Fourth order: energy and angular-momentum drift of
//                a free body scale with dt^4; q is renormalised after the step.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>

#include "control/math/vector6.h"

namespace moth::control {

struct PayloadModel {  // immutable after configure
  double mass_kg{};
  Eigen::Matrix3d inertia_B_kgm2{Eigen::Matrix3d::Zero()};  // about the COM, body frame B
};

struct PayloadState {
  Eigen::Vector3d p_WB_m{Eigen::Vector3d::Zero()};             // COM position in world
  Eigen::Quaterniond quat_WB{Eigen::Quaterniond::Identity()};  // orientation (unit)
  Eigen::Vector3d v_WB_W_mps{Eigen::Vector3d::Zero()};         // COM velocity, world
  Eigen::Vector3d w_WB_B_radps{Eigen::Vector3d::Zero()};       // angular velocity, body frame
};

struct Wrench {  // applied at the COM, world frame
  Eigen::Vector3d force_W_N{Eigen::Vector3d::Zero()};
  Eigen::Vector3d torque_W_Nm{Eigen::Vector3d::Zero()};
};

// Throws std::invalid_argument on mass <= 0 (or not finite), or an inertia that is not
// symmetric positive definite or violates the triangle inequality of principal moments, naming
// the field ("mass_kg", "inertia_B_kgm2") and the value found.
void validate(const PayloadModel& model);

// Why `inertia` [kg*m^2] cannot be a rigid body's inertia about its COM (not finite, not
// symmetric, not positive definite, or breaking the triangle inequality), or "" if it can. The
// one check behind validate() and hil/config's payload reader.
[[nodiscard]] std::string inertia_problem(const Eigen::Matrix3d& inertia);

// One fixed step of the Newton-Euler equations (see the integrator note above). RT-safe:
// no allocation. The model must have passed validate().
void step_payload(const PayloadModel& model, PayloadState& state, const Wrench& wrench,
                  double dt_s) noexcept;

// Invariants and derived quantities (RT-safe).
[[nodiscard]] double kinetic_energy_J(const PayloadModel& model,
                                      const PayloadState& state) noexcept;
[[nodiscard]] Eigen::Vector3d linear_momentum_W_Ns(const PayloadModel& model,
                                                   const PayloadState& state) noexcept;
// About the COM, world frame: R_WB * I_B * w_B.
[[nodiscard]] Eigen::Vector3d angular_momentum_W_Nms(const PayloadModel& model,
                                                     const PayloadState& state) noexcept;
[[nodiscard]] Eigen::Vector3d angular_velocity_W_radps(const PayloadState& state) noexcept;

// The state as x and v of thesis §2.3.2 (control/math/pose6.h): the pose of the body frame
// [p_WB; roll pitch yaw], and the twist [v_WB_W; w_WB_W] (world frame).
[[nodiscard]] Pose6 pose6_of(const PayloadState& state) noexcept;
[[nodiscard]] Twist6 twist6_of(const PayloadState& state) noexcept;

}  // namespace moth::control
