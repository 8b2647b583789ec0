#include "control/rbd/passes.h"

namespace moth::control::rbd::detail {
namespace {

inline std::size_t u(int i) { return static_cast<std::size_t>(i); }

}  // namespace

namespace {

// X.R = P.R * rotation(axis, angle), with a short path for the coordinate axes that URDFs use
// almost always (12 multiplies instead of a Rodrigues matrix and a 3x3 product).
void rotate_placement(const Matrix3& P, const Vector3& axis, double angle, Matrix3& R) {
  const double s = std::sin(angle), c = std::cos(angle);
  if (axis.y() == 0.0 && axis.z() == 0.0) {
    const double sx = axis.x() * s;  // axis is +-x
    R.col(0) = P.col(0);
    R.col(1) = c * P.col(1) + sx * P.col(2);
    R.col(2) = c * P.col(2) - sx * P.col(1);
  } else if (axis.x() == 0.0 && axis.z() == 0.0) {
    const double sy = axis.y() * s;
    R.col(0) = c * P.col(0) - sy * P.col(2);
    R.col(1) = P.col(1);
    R.col(2) = c * P.col(2) + sy * P.col(0);
  } else if (axis.x() == 0.0 && axis.y() == 0.0) {
    const double sz = axis.z() * s;
    R.col(0) = c * P.col(0) + sz * P.col(1);
    R.col(1) = c * P.col(1) - sz * P.col(0);
    R.col(2) = P.col(2);
  } else {
    R.noalias() = P * axis_rotation(axis, angle);
  }
}

}  // namespace

void placements(const Model& model, Data& data, ConstVectorRef q) {
  // The quaternion is stored x, y, z, w (Eigen's coefficient order); normalise so that a
  // slightly drifted q still gives a rotation.
  const Eigen::Quaterniond quat_WB(q[6], q[3], q[4], q[5]);
  data.oMi[0].R = quat_WB.normalized().toRotationMatrix();
  data.oMi[0].p = q.head<3>();
  data.liMi[0] = data.oMi[0];
  for (int i = 1; i < model.nbodies; ++i) {
    const Transform& P = model.joint_placement[u(i)];
    const Vector3& axis = model.joint_axis[u(i)];
    const double qi = q[model.idx_q(i)];
    Transform& X = data.liMi[u(i)];
    if (model.joint_type[u(i)] == JointType::kPrismatic) {
      X.R = P.R;
      X.p.noalias() = P.R * (qi * axis);
      X.p += P.p;
    } else {
      rotate_placement(P.R, axis, qi, X.R);
      X.p = P.p;
    }
    compose(data.oMi[u(model.parent[u(i)])], X, data.oMi[u(i)]);
  }
  for (std::size_t k = 0; k < model.frames.size(); ++k) {
    const Frame& frame = model.frames[k];
    if (frame.at_body_origin) {
      data.oMf[k] = data.oMi[u(frame.body)];
    } else {
      compose(data.oMi[u(frame.body)], frame.placement, data.oMf[k]);
    }
  }
}

void motion_pass(const Model& model, const std::vector<Transform>& liMi, ConstVectorRef v,
                 const double* a, const Vector6& base_acceleration_offset,
                 std::vector<Vector6>& v_out, std::vector<Vector6>& a_out) {
  v_out[0] = v.head<6>();
  a_out[0] = base_acceleration_offset;
  if (a != nullptr) a_out[0] += Eigen::Map<const Vector6>(a);
  for (int i = 1; i < model.nbodies; ++i) {
    const int p = model.parent[u(i)];
    const Transform& X = liMi[u(i)];
    const Vector6& S = model.motion_subspace[u(i)];
    const Vector6 vJ = S * v[model.idx_v(i)];
    v_out[u(i)] = motion_to_child(X, v_out[u(p)]) + vJ;
    a_out[u(i)] = motion_to_child(X, a_out[u(p)]) + cross_motion(v_out[u(i)], vJ);
    if (a != nullptr) a_out[u(i)] += S * a[model.idx_v(i)];
  }
}

void force_pass(const Model& model, const std::vector<Transform>& liMi,
                const std::vector<Inertia>& inertias, const std::vector<Vector6>& v,
                const std::vector<Vector6>& a, std::vector<Vector6>& f,
                Eigen::Ref<Eigen::VectorXd> tau) {
  for (int i = 0; i < model.nbodies; ++i) {
    const Inertia& I = inertias[u(i)];
    f[u(i)] = I * a[u(i)] + cross_force(v[u(i)], I * v[u(i)]);
  }
  for (int i = model.nbodies - 1; i >= 1; --i) {
    tau[model.idx_v(i)] = model.motion_subspace[u(i)].dot(f[u(i)]);
    f[u(model.parent[u(i)])] += force_to_parent(liMi[u(i)], f[u(i)]);
  }
  tau.head<6>() = f[0];
}

void crba_pass(const Model& model, Data& data, const std::vector<Inertia>& inertias) {
  // World-frame composite inertias (Pinocchio's layout): summing them needs no transform, and
  // an entry of M is then one 6-vector dot product with a column of data.J.
  for (int i = 0; i < model.nbodies; ++i) {
    data.Ycrb[u(i)] = inertia_to_parent(data.oMi[u(i)], inertias[u(i)]);
  }
  for (int i = model.nbodies - 1; i >= 1; --i) data.Ycrb[u(model.parent[u(i)])] += data.Ycrb[u(i)];
  Eigen::MatrixXd& M = data.M;
  const Matrix6X& J = data.J;
  M.setZero();  // pairs of joints on different branches stay zero
  for (int i = model.nbodies - 1; i >= 1; --i) {
    const int vi = model.idx_v(i);
    // World momentum of the subtree per unit rate of joint i; pairing it with the column of
    // any joint that moves body i gives their entry of M.
    const Vector6 F = data.Ycrb[u(i)] * J.col(vi);
    M(vi, vi) = J.col(vi).dot(F);
    for (int j = model.parent[u(i)]; j > 0; j = model.parent[u(j)]) {
      const int vj = model.idx_v(j);
      M(vj, vi) = J.col(vj).dot(F);
      M(vi, vj) = M(vj, vi);
    }
    M.block<6, 1>(0, vi).noalias() = J.leftCols<6>().transpose() * F;
    M.block<1, 6>(vi, 0) = M.block<6, 1>(0, vi).transpose();
  }
  // The base block: the whole robot's inertia in base axes. Its I_O is symmetric up to the
  // rounding of R I R^T; store it exactly symmetric.
  const Matrix6 M_bb = inertia_to_parent(inverse(data.oMi[0]), data.Ycrb[0]).matrix();
  M.topLeftCorner<6, 6>() = 0.5 * (M_bb + M_bb.transpose());
}

void joint_jacobians_pass(const Model& model, Data& data) {
  const Transform& X_WB = data.oMi[0];
  for (int k = 0; k < 3; ++k) {
    data.J.col(k).head<3>() = X_WB.R.col(k);
    data.J.col(k).tail<3>().setZero();
    data.J.col(3 + k).head<3>() = X_WB.p.cross(X_WB.R.col(k));
    data.J.col(3 + k).tail<3>() = X_WB.R.col(k);
  }
  for (int i = 1; i < model.nbodies; ++i) {
    data.J.col(model.idx_v(i)) = motion_to_parent(data.oMi[u(i)], model.motion_subspace[u(i)]);
  }
}

void subtree_com_pass(const Model& model, Data& data) {
  for (int i = 0; i < model.nbodies; ++i) {
    const Inertia& I = model.inertia[u(i)];
    const Transform& X = data.oMi[u(i)];
    data.subtree_mass_kg[u(i)] = I.mass;
    data.subtree_h_W[u(i)].noalias() = X.R * I.h;
    data.subtree_h_W[u(i)] += I.mass * X.p;
  }
  for (int i = model.nbodies - 1; i >= 1; --i) {
    const int p = model.parent[u(i)];
    data.subtree_mass_kg[u(p)] += data.subtree_mass_kg[u(i)];
    data.subtree_h_W[u(p)] += data.subtree_h_W[u(i)];
  }
}

void frame_jacobian_world_aligned(const Model& model, const Data& data, int frame,
                                  Matrix6XRef J_out) {
  J_out.setZero();
  const Vector3& p = data.oMf[u(frame)].p;
  // The velocity of the frame origin is v_O + w x p for each supporting column.
  for (int b = model.frames[u(frame)].body; b > 0; b = model.parent[u(b)]) {
    const int c = model.idx_v(b);
    J_out.col(c).tail<3>() = data.J.col(c).tail<3>();
    J_out.col(c).head<3>() = data.J.col(c).head<3>() + data.J.col(c).tail<3>().cross(p);
  }
  for (int c = 0; c < 6; ++c) {
    J_out.col(c).tail<3>() = data.J.col(c).tail<3>();
    J_out.col(c).head<3>() = data.J.col(c).head<3>() + data.J.col(c).tail<3>().cross(p);
  }
}

Vector6 frame_classical_acceleration_world(const Model& model, const Data& data,
                                           const std::vector<Vector6>& v,
                                           const std::vector<Vector6>& a, int frame) {
  const Frame& f = model.frames[u(frame)];
  const Vector6 v_F = motion_to_child(f.placement, v[u(f.body)]);
  const Vector6 a_F = motion_to_child(f.placement, a[u(f.body)]);
  const Matrix3& R_WF = data.oMf[u(frame)].R;
  Vector6 out;
  out.head<3>().noalias() = R_WF * (a_F.head<3>() + v_F.tail<3>().cross(v_F.head<3>()));
  out.tail<3>().noalias() = R_WF * a_F.tail<3>();
  return out;
}

}  // namespace moth::control::rbd::detail
