#pragma once
// All per-evaluation state and scratch of the rigid-body algorithms, sized once by the
// constructor from a Model (configure time). The algorithms never allocate after that. Fields
// are grouped by the function that writes them; each field says what it holds and its size.
// Body quantities are per body (size nbodies), in the body's own frame unless the name says W.
#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/LU>
#include <vector>

#include "control/rbd/model.h"
#include "control/rbd/spatial.h"

namespace moth::control::rbd {

struct Data {
  explicit Data(const Model& model);

  // forward_kinematics(q): placements.
  std::vector<Transform> liMi;  // X_parent,body(q)
  std::vector<Transform> oMi;   // X_W,body
  std::vector<Transform> oMf;   // X_W,frame (size model.frames)

  // forward_kinematics(q, v[, a]): body twists and spatial accelerations (no gravity). With
  // a = 0, a[i] holds the velocity-product (bias) accelerations, i.e. J̇·v of body i.
  std::vector<Vector6> v;
  std::vector<Vector6> a;

  // compute_joint_jacobians: 6 x nv; column k is the twist (at the world origin, world axes)
  // of the body moved by rate k per unit rate. The base columns map the local base twist.
  Matrix6X J;

  // rnea: body accelerations offset by -gravity, body wrenches transmitted by the parent joint,
  // and the generalized forces tau (nv) = [base wrench in base axes [f; n]; joint torques].
  std::vector<Vector6> a_gf;
  std::vector<Vector6> f;
  Eigen::VectorXd tau;

  Eigen::VectorXd nle;  // nonlinear_effects: h(q, v) = rnea(q, v, 0)   (nv)
  Eigen::VectorXd g;    // gravity_vector: g(q) = rnea(q, 0, 0)          (nv)

  // crba: composite inertias (of each subtree, world frame) and the joint-space inertia matrix
  // M (nv x nv, both triangles filled).
  std::vector<Inertia> Ycrb;
  Eigen::MatrixXd M;

  // forward_dynamics: accelerations (nv) and the Cholesky factor of M.
  Eigen::VectorXd ddq;
  Eigen::LLT<Eigen::MatrixXd> M_llt;
  Eigen::VectorXd rhs;  // scratch (nv)

  // center_of_mass / jacobian_center_of_mass: per body, the mass and first moment (sum of
  // m * c, world) of its subtree; the centre of mass and its Jacobian (3 x nv). Real links.
  std::vector<double> subtree_mass_kg;
  std::vector<Vector3> subtree_h_W;
  Vector3 com_W{Vector3::Zero()};
  Matrix3X Jcom;

  // free_floating_dynamics (thesis eq. 4.1; virtual masses included, gravity on the real links
  // only). n = njoints. data.M then holds M with the virtual masses, data.v and data.a the
  // motion with the momentum-conserving base twist and zero joint acceleration.
  Matrix6 Mbb{Matrix6::Zero()};  // M_bb, base block of M (base axes)
  Eigen::LLT<Matrix6> Mbb_llt;
  Matrix6X G;                          // M_bb^-1 M_bm (6 x n): base twist per joint rate, negated
  Eigen::MatrixXd Hstar;               // H* = M_mm - M_bm^T M_bb^-1 M_bm   (n x n)
  Eigen::VectorXd cstar;               // c* = c_m - M_bm^T M_bb^-1 c_b     (n)
  Eigen::VectorXd gstar;               // g* = g_m - M_bm^T M_bb^-1 g_b     (n)
  Eigen::VectorXd v_ff;                // [v_b; qd] with v_b = -G qd        (nv)
  Eigen::VectorXd c_ff;                // C(q, v_ff) v_ff with the virtual masses, no gravity (nv)
  Eigen::VectorXd g_ff;                // gravity on the real links, rnea(q, 0, 0)            (nv)
  Vector6 base_bias{Vector6::Zero()};  // M_bb^-1 c_b: minus the base acceleration at qdd = 0

  // support_kinematics / support_jacobian (J_FtH, thesis eq. 4.5): the motion in which the
  // support frame F stays still. v_support = [v_b'; qd] with v_b' = -J_F,b^-1 J_F,m qd.
  int support_frame{-1};
  Eigen::PartialPivLU<Matrix6> JFb_lu;    // J_F,b (6 x 6), always invertible
  Matrix6X K;                             // J_F,b^-1 J_F,m (6 x n)
  Eigen::VectorXd v_support;              // (nv)
  std::vector<Vector6> v_sup;             // body twists in that motion
  std::vector<Vector6> a_sup;             // body bias accelerations in that motion
  Vector6 support_bias{Vector6::Zero()};  // J_F,b^-1 J̇_F v_support

  // Scratch for frame Jacobians (6 x nv each) and a generalized Jacobian (6 x n).
  Matrix6X J_frame;
  Matrix6X J_frame2;
  Matrix6X Jstar_scratch;
};

}  // namespace moth::control::rbd
