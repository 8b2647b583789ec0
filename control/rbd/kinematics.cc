#include "control/rbd/kinematics.h"

#include "control/rbd/passes.h"

namespace moth::control::rbd {
namespace {

inline std::size_t u(int i) { return static_cast<std::size_t>(i); }

// Re-expresses a [linear; angular] pair given in frame axes in world axes.
Vector6 rotate(const Matrix3& R, const Vector6& x) {
  Vector6 out;
  out.head<3>().noalias() = R * x.head<3>();
  out.tail<3>().noalias() = R * x.tail<3>();
  return out;
}

}  // namespace

void forward_kinematics(const Model& model, Data& data, ConstVectorRef q) {
  detail::placements(model, data, q);
}

void forward_kinematics(const Model& model, Data& data, ConstVectorRef q, ConstVectorRef v) {
  detail::placements(model, data, q);
  detail::motion_pass(model, data.liMi, v, nullptr, Vector6::Zero(), data.v, data.a);
}

void forward_kinematics(const Model& model, Data& data, ConstVectorRef q, ConstVectorRef v,
                        ConstVectorRef a) {
  detail::placements(model, data, q);
  detail::motion_pass(model, data.liMi, v, a.data(), Vector6::Zero(), data.v, data.a);
}

void compute_joint_jacobians(const Model& model, Data& data, ConstVectorRef q) {
  detail::placements(model, data, q);
  detail::joint_jacobians_pass(model, data);
}

void frame_jacobian(const Model& model, const Data& data, int frame, ReferenceFrame reference,
                    Matrix6XRef J_out) {
  detail::frame_jacobian_world_aligned(model, data, frame, J_out);
  if (reference == ReferenceFrame::kLocal) {
    const Matrix3 R_FW = data.oMf[u(frame)].R.transpose();
    for (int b = model.frames[u(frame)].body; b > 0; b = model.parent[u(b)]) {
      const int c = model.idx_v(b);
      J_out.col(c).head<3>() = R_FW * J_out.col(c).head<3>();
      J_out.col(c).tail<3>() = R_FW * J_out.col(c).tail<3>();
    }
    J_out.leftCols<6>().topRows<3>() = R_FW * J_out.leftCols<6>().topRows<3>();
    J_out.leftCols<6>().bottomRows<3>() = R_FW * J_out.leftCols<6>().bottomRows<3>();
  }
}

Vector6 frame_velocity(const Model& model, const Data& data, int frame, ReferenceFrame reference) {
  const Frame& f = model.frames[u(frame)];
  const Vector6 v_F = motion_to_child(f.placement, data.v[u(f.body)]);
  return reference == ReferenceFrame::kLocal ? v_F : rotate(data.oMf[u(frame)].R, v_F);
}

Vector6 frame_spatial_acceleration(const Model& model, const Data& data, int frame,
                                   ReferenceFrame reference) {
  const Frame& f = model.frames[u(frame)];
  const Vector6 a_F = motion_to_child(f.placement, data.a[u(f.body)]);
  return reference == ReferenceFrame::kLocal ? a_F : rotate(data.oMf[u(frame)].R, a_F);
}

Vector6 frame_classical_acceleration(const Model& model, const Data& data, int frame,
                                     ReferenceFrame reference) {
  const Vector6 a_W =
      detail::frame_classical_acceleration_world(model, data, data.v, data.a, frame);
  if (reference == ReferenceFrame::kLocalWorldAligned) return a_W;
  const Matrix3 R_FW = data.oMf[u(frame)].R.transpose();
  return rotate(R_FW, a_W);
}

}  // namespace moth::control::rbd
