#pragma once
// Joint limits of the motion generators (thesis eq. 4.13-4.16). RT-safe: no allocation.
//
// The servo is tau = P (phi_ref - phi) (eq. 4.13), so a reference within phi +- tau_max / P keeps
// the torque within its limit (eq. 4.14). That torque window intersected with the structural
// range is [phi_min, phi_max] (eq. 4.15), and eq. 4.16 maps it into joint-acceleration bounds
//   lb = max(mu_p (phi_min - phi), mu_v (-v_max - phi_dot)),
//   ub = min(mu_p (phi_max - phi), mu_v ( v_max - phi_dot)).
// Inside the structural range and the velocity limits every term of lb is <= 0 and every term
// of ub >= 0, so phi_ddot = 0 is always feasible there. Outside them the two bounds can cross;
// they are then ordered (the interval between the two demands), which keeps the QP feasible and
// still points both sides back toward the limits.
#include <Eigen/Core>

#include "control/humanoid/generator_model.h"

namespace moth::control::humanoid {

using ConstVecRef = Eigen::Ref<const Eigen::VectorXd>;
using VecRef = Eigen::Ref<Eigen::VectorXd>;

void joint_acceleration_bounds(const GeneratorModel& model, ConstVecRef phi, ConstVecRef phi_dot,
                               VecRef lb, VecRef ub);

// Eq. 4.16 on the state phi_ddot actually integrates: the reference (phi_ref, phi_dot_ref),
// against the same window of eq. 4.14-4.15 around the measured phi. The limit of eq. 4.14 is on
// phi_ref, so the distance left is window - phi_ref: with the reference at the window's edge
// (the servo at full torque) the bound toward more torque is 0, where the measured form still
// allowed mu_p tau_max / P and left the clamp to cut the QP's answer. Every interval is
// non-empty (ordered when the state is outside), and it holds phi_ddot = 0 whenever the
// reference is inside its window and speed limit, whatever the measured phi_dot does.
void reference_acceleration_bounds(const GeneratorModel& model, ConstVecRef phi,
                                   ConstVecRef phi_ref, ConstVecRef phi_dot_ref, VecRef lb,
                                   VecRef ub);
// The same with a torque window [tau_lo, tau_hi] per joint in place of +-tau_max (sole_support.h).
void reference_acceleration_bounds(const GeneratorModel& model, ConstVecRef phi,
                                   ConstVecRef phi_ref, ConstVecRef phi_dot_ref,
                                   ConstVecRef tau_lo_Nm, ConstVecRef tau_hi_Nm, VecRef lb,
                                   VecRef ub);

// Integrates phi_ddot twice into the servo reference (semi-implicit Euler) and clamps the
// reference into the window of eq. 4.14-4.15; a clamped joint's reference velocity becomes the
// clamped step over dt (no wind-up). phi is the measured position.
void integrate_reference(const GeneratorModel& model, ConstVecRef phi, ConstVecRef phi_ddot,
                         VecRef phi_ref, VecRef phi_dot_ref);
void integrate_reference(const GeneratorModel& model, ConstVecRef phi, ConstVecRef phi_ddot,
                         ConstVecRef tau_lo_Nm, ConstVecRef tau_hi_Nm, VecRef phi_ref,
                         VecRef phi_dot_ref);

}  // namespace moth::control::humanoid
