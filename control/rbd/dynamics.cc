#include "control/rbd/dynamics.h"

#include "control/rbd/passes.h"

namespace moth::control::rbd {
namespace {

// RNEA's gravity: accelerate the base by -g (RBDA §5.3), expressed in base axes.
Vector6 gravity_offset(const Model& model, const Data& data) {
  Vector6 a0 = Vector6::Zero();
  a0.head<3>().noalias() = -(data.oMi[0].R.transpose() * model.gravity_W);
  return a0;
}

// rnea from the current placements, into tau_out.
void rnea_from_placements(const Model& model, Data& data, ConstVectorRef v, const double* a,
                          Eigen::Ref<Eigen::VectorXd> tau_out) {
  detail::motion_pass(model, data.liMi, v, a, gravity_offset(model, data), data.v, data.a_gf);
  detail::force_pass(model, data.liMi, model.inertia, data.v, data.a_gf, data.f, tau_out);
}

}  // namespace

void rnea(const Model& model, Data& data, ConstVectorRef q, ConstVectorRef v, ConstVectorRef a) {
  detail::placements(model, data, q);
  rnea_from_placements(model, data, v, a.data(), data.tau);
}

void nonlinear_effects(const Model& model, Data& data, ConstVectorRef q, ConstVectorRef v) {
  detail::placements(model, data, q);
  rnea_from_placements(model, data, v, nullptr, data.nle);
}

void gravity_vector(const Model& model, Data& data, ConstVectorRef q) {
  detail::placements(model, data, q);
  data.rhs.setZero();  // zero rates
  rnea_from_placements(model, data, data.rhs, nullptr, data.g);
}

void crba(const Model& model, Data& data, ConstVectorRef q, Inertias inertias) {
  detail::placements(model, data, q);
  detail::joint_jacobians_pass(model, data);
  detail::crba_pass(model, data,
                    inertias == Inertias::kReal ? model.inertia : model.inertia_with_virtual);
}

Status forward_dynamics(const Model& model, Data& data, ConstVectorRef q, ConstVectorRef v,
                        ConstVectorRef tau) {
  detail::placements(model, data, q);
  detail::joint_jacobians_pass(model, data);
  detail::crba_pass(model, data, model.inertia);
  rnea_from_placements(model, data, v, nullptr, data.nle);
  data.M_llt.compute(data.M);
  if (data.M_llt.info() != Eigen::Success) return Status::kNotPositiveDefinite;
  data.ddq = tau - data.nle;
  data.M_llt.solveInPlace(data.ddq);
  return Status::kOk;
}

}  // namespace moth::control::rbd
