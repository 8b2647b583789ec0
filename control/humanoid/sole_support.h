#pragma once
// What a sole can pass to the floor before it rolls onto an edge (moth's addition; README.md
// "Soles: centre of pressure and the ankles' window"). RT-safe: no allocation.
//
// With the floor's force f and moment M on the sole (about the sole origin, sole axes), the
// centre of pressure is (-M_y / f_z, M_x / f_z). It cannot leave the sole: when the load asks
// for more, the foot rolls onto the edge (and the sole origin moves: what the thesis' "slip"
// metric then reads is the foot tipping). Eq. 4.14 keeps a joint's servo torque within its
// effort limit; at the ankles this is the limit that binds first. An ankle joint at p (sole
// frame) with axis a carries tau = -a . (M - p x f) (the foot's statics about the joint, its
// own weight neglected), so the moments that keep the centre of pressure cop_margin_m inside
// the sole's rectangle are an interval of each ankle's torque.
#include <array>

#include "control/humanoid/generator_model.h"
#include "control/humanoid/joint_limits.h"
#include "control/rbd/data.h"

namespace moth::control::humanoid {

// The centre of pressure (sole frame, x y) and its distance to the nearest edge of the sole's
// rectangle (0 on the edge). NaN for both when the foot carries less than
// config.cop_min_normal_force_N or the rectangle is not known (config.sole_support_set).
void centre_of_pressure(const GeneratorConfig& config, int foot, const Vector6& foot_wrench_sole,
                        Eigen::Vector2d& cop_m, double& edge_margin_m);

// Sets [tau_lo, tau_hi] to the effort window, then, with config.ankle_cop_window, narrows the
// ankles' entries (model.ankle_joint) from the measured foot wrenches. `kinematics` holds the
// measured state's placements (oMi, oMf); phi_dot is the measured joint velocity (the servo's
// -D phi_dot is added to P (phi_ref - phi), so the window on the P part is shifted by it).
void ankle_torque_window(const GeneratorModel& model, const rbd::Data& kinematics,
                         const std::array<Vector6, 2>& foot_wrench_sole, ConstVecRef phi_dot,
                         VecRef tau_lo_Nm, VecRef tau_hi_Nm);

}  // namespace moth::control::humanoid
