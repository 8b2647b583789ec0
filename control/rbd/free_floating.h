#pragma once
// The free-floating robot of the thesis' motion generation (§3.2.3, §4.2.2; eq. 4.1, 4.5,
// 4.11, 4.12) and Umetani & Yoshida's generalized Jacobian (ref. [76]). RT-safe: no allocation.
//
// The robot, with its virtual masses welded at hands and feet, floats free: no external force
// acts, so its momentum is conserved, and zero. With M, c the full inertia matrix and
// velocity-product forces of the robot plus virtual masses (b: base, m: joints, n joints) and g
// the gravity forces of the real links only (the virtual masses float, weightless):
//   base rows:  M_bb a_b + M_bm qdd + c_b + g_b = 0      (nothing pushes the base)
//   joint rows: M_bm^T a_b + M_mm qdd + c_m + g_m = tau
// Eliminating a_b gives eq. 4.1, H* qdd + c* + g* = tau, with
//   H* = M_mm - M_bm^T M_bb^-1 M_bm,  c* = c_m - M_bm^T M_bb^-1 c_b,  g* = g_m - M_bm^T M_bb^-1
//   g_b.
// Zero momentum fixes the base twist, v_b = -M_bb^-1 M_bm qd = -G qd, so any frame moves at
// x_dot = J_b v_b + J_m qd = J* qd with J* = J_m - J_b G. Along that motion (qdd = 0, and
// the gravity-free momentum balance, for which a_b = -M_bb^-1 c_b):
//   J̇* qd = J̇ v - J_b M_bb^-1 c_b,   J̇ v the frame's classical acceleration at a = 0.
// The velocities of all these are world-aligned: [p_dot; w] of the frame in world axes.
#include "control/rbd/data.h"
#include "control/rbd/model.h"

namespace moth::control::rbd {

// H*, c*, g* at (q, qd) -> data.Hstar, data.cstar, data.gstar; also data.G, data.v_ff (the
// momentum-conserving base twist and qd), data.base_bias, data.M (with the virtual masses),
// data.J, data.v and data.a (that motion, at qdd = 0), data.c_ff, data.g_ff. The base twist in
// q's velocity is ignored: it is the one zero momentum implies. qd_joints has size njoints.
[[nodiscard]] Status free_floating_dynamics(const Model& model, Data& data, ConstVectorRef q,
                                            ConstVectorRef qd_joints);

// J* (6 x n) and J̇* qd (6) of a frame, after free_floating_dynamics. p_ddot = J* qdd + J̇* qd
// (eq. 4.12).
void generalized_jacobian(const Model& model, Data& data, int frame, Matrix6XRef J_star,
                          Eigen::Ref<Vector6> Jdot_star_qd);

// J_FtH of eq. 4.5, the Jacobian "from the foot to the hand": the chain from a support frame
// (a sole, held still) to a target (a hand), 6 x n, world-aligned. Its columns are zero for
// joints off the path between the two. First support_kinematics once per support frame, after
// free_floating_dynamics (it uses that q and qd), then support_jacobian per target.
void support_kinematics(const Model& model, Data& data, int support_frame);
void support_jacobian(const Model& model, Data& data, int target_frame, Matrix6XRef J_FtH,
                      Eigen::Ref<Vector6> Jdot_FtH_qd);

// The foot reaction of eq. 4.11, f_F = M_foot(vir) B_P p_ddot_foot + g_part(real), as an affine
// function of qdd: f_F = A qdd + b (A: 3 x n), with p_ddot_foot = J* qdd + J̇* qd (eq. 4.12) at
// the virtual mass's frame and g_part(real) = weight_share * m_real * (-g), the share of the
// real robot's weight that this support carries (1 for the combined force of a double
// support; the virtual masses carry none). Signs are those of eq. 4.11: the gravity part is
// the support force that holds the robot up (+z), the inertial part the force accelerating the
// virtual mass. After free_floating_dynamics.
void virtual_mass_reaction(const Model& model, Data& data, int virtual_mass, double weight_share,
                           Matrix3XRef A, Eigen::Ref<Vector3> b);

}  // namespace moth::control::rbd
