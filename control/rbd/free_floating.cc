#include "control/rbd/free_floating.h"

#include <cassert>

#include "control/rbd/passes.h"

namespace moth::control::rbd {
namespace {

inline std::size_t u(int i) { return static_cast<std::size_t>(i); }

// Gravity forces of the real links, g = rnea(q, 0, 0), without a sweep of body accelerations:
// the subtree of body i weighs m_i at its centre of mass c_i, so holding it up takes the world
// wrench [m_i (-g); c_i x m_i (-g)], and rate k of body i does work J_k . wrench against it.
void gravity_from_subtrees(const Model& model, Data& data) {
  detail::subtree_com_pass(model, data);
  const Vector3 up = -model.gravity_W;
  for (int i = 0; i < model.nbodies; ++i) {
    Vector6 W;
    W.head<3>() = data.subtree_mass_kg[u(i)] * up;
    W.tail<3>() = data.subtree_h_W[u(i)].cross(up);
    if (i == 0) {
      data.g_ff.head<6>().noalias() = data.J.leftCols<6>().transpose() * W;
    } else {
      data.g_ff[model.idx_v(i)] = data.J.col(model.idx_v(i)).dot(W);
    }
  }
}

}  // namespace

Status free_floating_dynamics(const Model& model, Data& data, ConstVectorRef q,
                              ConstVectorRef qd_joints) {
  const int n = model.njoints;
  detail::placements(model, data, q);
  detail::joint_jacobians_pass(model, data);
  detail::crba_pass(model, data, model.inertia_with_virtual);

  data.Mbb = data.M.topLeftCorner<6, 6>();
  data.Mbb_llt.compute(data.Mbb);
  if (data.Mbb_llt.info() != Eigen::Success) return Status::kNotPositiveDefinite;
  // Solves, not an explicit inverse: with virtual masses of 1e3 kg on 1 kg links, H* is a
  // small difference of large terms, and the backward-stable solve keeps ~3x more digits.
  data.G = data.M.topRightCorner(6, n);
  data.Mbb_llt.solveInPlace(data.G);
  data.Hstar = data.M.bottomRightCorner(n, n);
  data.Hstar.noalias() -= data.M.topRightCorner(6, n).transpose() * data.G;

  // The zero-momentum motion at qdd = 0: base twist -G qd; velocity-product forces c.
  data.v_ff.head<6>().noalias() = -(data.G * qd_joints);
  data.v_ff.tail(n) = qd_joints;
  detail::motion_pass(model, data.liMi, data.v_ff, nullptr, Vector6::Zero(), data.v, data.a);
  detail::force_pass(model, data.liMi, model.inertia_with_virtual, data.v, data.a, data.f,
                     data.c_ff);
  data.base_bias = data.Mbb_llt.solve(data.c_ff.head<6>());
  data.cstar = data.c_ff.tail(n);
  data.cstar.noalias() -= data.G.transpose() * data.c_ff.head<6>();

  gravity_from_subtrees(model, data);
  data.gstar = data.g_ff.tail(n);
  data.gstar.noalias() -= data.G.transpose() * data.g_ff.head<6>();
  return Status::kOk;
}

void generalized_jacobian(const Model& model, Data& data, int frame, Matrix6XRef J_star,
                          Eigen::Ref<Vector6> Jdot_star_qd) {
  assert(frame >= 0 && u(frame) < model.frames.size());
  const int n = model.njoints;
  detail::frame_jacobian_world_aligned(model, data, frame, data.J_frame);
  J_star = data.J_frame.rightCols(n);
  J_star.noalias() -= data.J_frame.leftCols<6>() * data.G;
  Jdot_star_qd = detail::frame_classical_acceleration_world(model, data, data.v, data.a, frame);
  Jdot_star_qd.noalias() -= data.J_frame.leftCols<6>() * data.base_bias;
}

void support_kinematics(const Model& model, Data& data, int support_frame) {
  assert(support_frame >= 0 && u(support_frame) < model.frames.size());
  const int n = model.njoints;
  data.support_frame = support_frame;
  detail::frame_jacobian_world_aligned(model, data, support_frame, data.J_frame2);
  // J_F,b is the adjoint map of the base twist to the frame's world-aligned twist: invertible.
  data.JFb_lu.compute(data.J_frame2.leftCols<6>());
  data.K = data.JFb_lu.solve(data.J_frame2.rightCols(n));
  const auto qd = data.v_ff.tail(n);
  data.v_support.head<6>().noalias() = -(data.K * qd);
  data.v_support.tail(n) = qd;
  detail::motion_pass(model, data.liMi, data.v_support, nullptr, Vector6::Zero(), data.v_sup,
                      data.a_sup);
  // The base acceleration that keeps the support still at qdd = 0 is -support_bias.
  data.support_bias = data.JFb_lu.solve(detail::frame_classical_acceleration_world(
      model, data, data.v_sup, data.a_sup, support_frame));
}

void support_jacobian(const Model& model, Data& data, int target_frame, Matrix6XRef J_FtH,
                      Eigen::Ref<Vector6> Jdot_FtH_qd) {
  assert(target_frame >= 0 && u(target_frame) < model.frames.size());
  assert(data.support_frame >= 0);
  const int n = model.njoints;
  detail::frame_jacobian_world_aligned(model, data, target_frame, data.J_frame);
  J_FtH = data.J_frame.rightCols(n);
  J_FtH.noalias() -= data.J_frame.leftCols<6>() * data.K;
  Jdot_FtH_qd =
      detail::frame_classical_acceleration_world(model, data, data.v_sup, data.a_sup, target_frame);
  Jdot_FtH_qd.noalias() -= data.J_frame.leftCols<6>() * data.support_bias;
}

void virtual_mass_reaction(const Model& model, Data& data, int virtual_mass, double weight_share,
                           Matrix3XRef A, Eigen::Ref<Vector3> b) {
  assert(virtual_mass >= 0 && u(virtual_mass) < model.virtual_masses.size());
  const VirtualMass& vm = model.virtual_masses[u(virtual_mass)];
  Vector6 Jdot_star_qd;
  generalized_jacobian(model, data, vm.frame, data.Jstar_scratch, Jdot_star_qd);
  A = vm.mass_kg * data.Jstar_scratch.topRows<3>();  // B_P picks the linear rows
  b = vm.mass_kg * Jdot_star_qd.head<3>() - (weight_share * model.mass_kg) * model.gravity_W;
}

}  // namespace moth::control::rbd
