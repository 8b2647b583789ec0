#include "control/payload/payload_dynamics.h"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "control/math/pose6.h"

namespace moth::control {
namespace {

// d/dt of (q, w_B) for the rotation (Euler's equations plus quaternion kinematics), with the
// torque fixed in the world frame over the step (zero-order hold of the measured wrench).
struct RotationRate {
  Eigen::Vector4d q_dot;  // in Eigen's coeffs() order (x, y, z, w)
  Eigen::Vector3d w_dot;
};

RotationRate rotation_rate(const Eigen::Matrix3d& inertia, const Eigen::Matrix3d& inertia_inv,
                           const Eigen::Vector4d& q_xyzw, const Eigen::Vector3d& w_B,
                           const Eigen::Vector3d& torque_W) noexcept {
  // The stage quaternion is not exactly unit inside RK4; normalising it for the torque rotation
  // only keeps tau_B a rotation of tau_W (the kinematics below use the raw q, as RK4 needs).
  const Eigen::Quaterniond q(q_xyzw(3), q_xyzw(0), q_xyzw(1), q_xyzw(2));
  const Eigen::Vector3d torque_B = q.normalized().conjugate() * torque_W;
  RotationRate rate;
  rate.w_dot.noalias() = inertia_inv * (torque_B - w_B.cross(inertia * w_B));
  // q_dot = 1/2 q (x) (0, w): with q = (v, s): v_dot = 1/2 (s w + v x w), s_dot = -1/2 v.w
  const Eigen::Vector3d v = q_xyzw.head<3>();
  const double s = q_xyzw(3);
  rate.q_dot.head<3>() = 0.5 * (s * w_B + v.cross(w_B));
  rate.q_dot(3) = -0.5 * v.dot(w_B);
  return rate;
}

std::string matrix_text(const Eigen::Matrix3d& m) {
  std::ostringstream out;
  out << "[[" << m(0, 0) << ", " << m(0, 1) << ", " << m(0, 2) << "], [" << m(1, 0) << ", "
      << m(1, 1) << ", " << m(1, 2) << "], [" << m(2, 0) << ", " << m(2, 1) << ", " << m(2, 2)
      << "]]";
  return out.str();
}

}  // namespace

std::string inertia_problem(const Eigen::Matrix3d& inertia) {
  if (!inertia.allFinite()) return "expected finite entries, got " + matrix_text(inertia);
  // Symmetric to a relative 1e-9 of its largest entry (YAML round-off is far below that).
  const double scale = inertia.cwiseAbs().maxCoeff();
  if ((inertia - inertia.transpose()).cwiseAbs().maxCoeff() > 1e-9 * scale) {
    return "expected a symmetric matrix, got " + matrix_text(inertia);
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(inertia);
  const Eigen::Vector3d moments = eigen.eigenvalues();  // ascending
  std::ostringstream out;
  if (!(moments(0) > 0.0)) {
    out << "expected a positive definite matrix, got " << matrix_text(inertia)
        << " (smallest principal moment " << moments(0) << " kg*m^2)";
    return out.str();
  }
  // A real body has I1 + I2 >= I3 for its principal moments (equality: a flat lamina).
  if (moments(0) + moments(1) < moments(2) * (1.0 - 1e-9)) {
    out << "principal moments " << moments(0) << ", " << moments(1) << ", " << moments(2)
        << " kg*m^2 violate the triangle inequality I1 + I2 >= I3 (no real body has them)";
    return out.str();
  }
  return {};
}

void validate(const PayloadModel& model) {
  if (!(std::isfinite(model.mass_kg) && model.mass_kg > 0.0)) {
    std::ostringstream out;
    out << "mass_kg: expected a positive number, got " << model.mass_kg;
    throw std::invalid_argument(out.str());
  }
  const std::string problem = inertia_problem(model.inertia_B_kgm2);
  if (!problem.empty()) throw std::invalid_argument("inertia_B_kgm2: " + problem);
}

void step_payload(const PayloadModel& model, PayloadState& state, const Wrench& wrench,
                  double dt_s) noexcept {
  // Translation: semi-implicit Euler (eq. 2.9/2.10; why, see the header).
  state.v_WB_W_mps += (dt_s / model.mass_kg) * wrench.force_W_N;
  state.p_WB_m += dt_s * state.v_WB_W_mps;

  // Rotation: RK4 on (q, w_B).
  const Eigen::Matrix3d& inertia = model.inertia_B_kgm2;
  const Eigen::Matrix3d inertia_inv = inertia.inverse();  // fixed-size 3x3: no allocation
  const Eigen::Vector4d q0 = state.quat_WB.coeffs();      // (x, y, z, w)
  const Eigen::Vector3d w0 = state.w_WB_B_radps;
  const Eigen::Vector3d& tau = wrench.torque_W_Nm;

  const RotationRate k1 = rotation_rate(inertia, inertia_inv, q0, w0, tau);
  const RotationRate k2 = rotation_rate(inertia, inertia_inv, q0 + 0.5 * dt_s * k1.q_dot,
                                        w0 + 0.5 * dt_s * k1.w_dot, tau);
  const RotationRate k3 = rotation_rate(inertia, inertia_inv, q0 + 0.5 * dt_s * k2.q_dot,
                                        w0 + 0.5 * dt_s * k2.w_dot, tau);
  const RotationRate k4 =
      rotation_rate(inertia, inertia_inv, q0 + dt_s * k3.q_dot, w0 + dt_s * k3.w_dot, tau);

  const Eigen::Vector4d q1 =
      q0 + (dt_s / 6.0) * (k1.q_dot + 2.0 * k2.q_dot + 2.0 * k3.q_dot + k4.q_dot);
  state.w_WB_B_radps = w0 + (dt_s / 6.0) * (k1.w_dot + 2.0 * k2.w_dot + 2.0 * k3.w_dot + k4.w_dot);
  state.quat_WB.coeffs() = q1 / q1.norm();
}

double kinetic_energy_J(const PayloadModel& model, const PayloadState& state) noexcept {
  const Eigen::Vector3d& w = state.w_WB_B_radps;
  return 0.5 * model.mass_kg * state.v_WB_W_mps.squaredNorm() +
         0.5 * w.dot(model.inertia_B_kgm2 * w);
}

Eigen::Vector3d linear_momentum_W_Ns(const PayloadModel& model,
                                     const PayloadState& state) noexcept {
  return model.mass_kg * state.v_WB_W_mps;
}

Eigen::Vector3d angular_momentum_W_Nms(const PayloadModel& model,
                                       const PayloadState& state) noexcept {
  return state.quat_WB * (model.inertia_B_kgm2 * state.w_WB_B_radps);
}

Eigen::Vector3d angular_velocity_W_radps(const PayloadState& state) noexcept {
  return state.quat_WB * state.w_WB_B_radps;
}

Pose6 pose6_of(const PayloadState& state) noexcept {
  Pose6 x;
  x.head<3>() = state.p_WB_m;
  x.tail<3>() = rpy_of(state.quat_WB);
  return x;
}

Twist6 twist6_of(const PayloadState& state) noexcept {
  Twist6 v;
  v.head<3>() = state.v_WB_W_mps;
  v.tail<3>() = angular_velocity_W_radps(state);
  return v;
}

}  // namespace moth::control
