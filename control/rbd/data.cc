#include "control/rbd/data.h"

namespace moth::control::rbd {

Data::Data(const Model& model)
    : liMi(static_cast<std::size_t>(model.nbodies)),
      oMi(static_cast<std::size_t>(model.nbodies)),
      oMf(model.frames.size()),
      v(static_cast<std::size_t>(model.nbodies), Vector6::Zero()),
      a(static_cast<std::size_t>(model.nbodies), Vector6::Zero()),
      J(Matrix6X::Zero(6, model.nv)),
      a_gf(static_cast<std::size_t>(model.nbodies), Vector6::Zero()),
      f(static_cast<std::size_t>(model.nbodies), Vector6::Zero()),
      tau(Eigen::VectorXd::Zero(model.nv)),
      nle(Eigen::VectorXd::Zero(model.nv)),
      g(Eigen::VectorXd::Zero(model.nv)),
      Ycrb(static_cast<std::size_t>(model.nbodies)),
      M(Eigen::MatrixXd::Zero(model.nv, model.nv)),
      ddq(Eigen::VectorXd::Zero(model.nv)),
      M_llt(model.nv),
      rhs(Eigen::VectorXd::Zero(model.nv)),
      subtree_mass_kg(static_cast<std::size_t>(model.nbodies), 0.0),
      subtree_h_W(static_cast<std::size_t>(model.nbodies), Vector3::Zero()),
      Jcom(Matrix3X::Zero(3, model.nv)),
      G(Matrix6X::Zero(6, model.njoints)),
      Hstar(Eigen::MatrixXd::Zero(model.njoints, model.njoints)),
      cstar(Eigen::VectorXd::Zero(model.njoints)),
      gstar(Eigen::VectorXd::Zero(model.njoints)),
      v_ff(Eigen::VectorXd::Zero(model.nv)),
      c_ff(Eigen::VectorXd::Zero(model.nv)),
      g_ff(Eigen::VectorXd::Zero(model.nv)),
      K(Matrix6X::Zero(6, model.njoints)),
      v_support(Eigen::VectorXd::Zero(model.nv)),
      v_sup(static_cast<std::size_t>(model.nbodies), Vector6::Zero()),
      a_sup(static_cast<std::size_t>(model.nbodies), Vector6::Zero()),
      J_frame(Matrix6X::Zero(6, model.nv)),
      J_frame2(Matrix6X::Zero(6, model.nv)),
      Jstar_scratch(Matrix6X::Zero(6, model.njoints)) {
  // Factor once so the factorizations own storage of the final size.
  M_llt.compute(Eigen::MatrixXd::Identity(model.nv, model.nv));
  Mbb_llt.compute(Matrix6::Identity());
  JFb_lu.compute(Matrix6::Identity());
}

}  // namespace moth::control::rbd
