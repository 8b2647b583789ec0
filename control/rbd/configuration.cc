#include "control/rbd/configuration.h"

#include <cmath>

namespace moth::control::rbd {

void neutral_configuration(const Model& model, Eigen::Ref<Eigen::VectorXd> q) {
  q.setZero();
  q[6] = 1.0;  // w
  (void)model;
}

Transform exp_twist(const Vector6& twist) {
  const Vector3 v = twist.head<3>();
  const Vector3 w = twist.tail<3>();
  const double theta = w.norm();
  const Matrix3 W = skew(w);
  // R = I + A W + B W^2, p = (I + B W + C W^2) v, with the series below theta = 1e-4 (their
  // truncation error, theta^4 / 120, is under 1e-18 there).
  double A, B, C;
  if (theta < 1e-4) {
    const double t2 = theta * theta;
    A = 1.0 - t2 / 6.0;
    B = 0.5 - t2 / 24.0;
    C = 1.0 / 6.0 - t2 / 120.0;
  } else {
    const double s = std::sin(theta), c = std::cos(theta);
    A = s / theta;
    B = (1.0 - c) / (theta * theta);
    C = (theta - s) / (theta * theta * theta);
  }
  const Matrix3 W2 = W * W;
  Transform X;
  X.R = Matrix3::Identity() + A * W + B * W2;
  X.p = (Matrix3::Identity() + B * W + C * W2) * v;
  return X;
}

void integrate(const Model& model, ConstVectorRef q, ConstVectorRef v, double dt_s,
               Eigen::Ref<Eigen::VectorXd> q_out) {
  const Eigen::Quaterniond quat_WB = Eigen::Quaterniond(q[6], q[3], q[4], q[5]).normalized();
  const Vector3 p_WB = q.head<3>();
  const Transform step = exp_twist(v.head<6>() * dt_s);
  const Eigen::Quaterniond quat_step(step.R);
  const Eigen::Quaterniond quat_new = (quat_WB * quat_step).normalized();
  q_out.head<3>() = p_WB + quat_WB.toRotationMatrix() * step.p;
  q_out[3] = quat_new.x();
  q_out[4] = quat_new.y();
  q_out[5] = quat_new.z();
  q_out[6] = quat_new.w();
  q_out.tail(model.njoints) = q.tail(model.njoints) + dt_s * v.tail(model.njoints);
}

void normalize_configuration(const Model& model, Eigen::Ref<Eigen::VectorXd> q) {
  (void)model;
  q.segment<4>(3).normalize();
}

}  // namespace moth::control::rbd
