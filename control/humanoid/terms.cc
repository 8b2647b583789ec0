#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>

#include "control/humanoid/generator_detail.h"
#include "control/rbd/free_floating.h"
#include "control/rbd/kinematics.h"

namespace moth::control::humanoid::detail {
namespace {

inline std::size_t u(int i) { return static_cast<std::size_t>(i); }

// [p_r - p; rotation vector of R_r R^T] in world axes: the error of eq. 4.4.
Vector6 pose_error(const rbd::Transform& ref, const rbd::Transform& now) {
  Vector6 e;
  e.head<3>() = ref.p - now.p;
  const Eigen::AngleAxisd aa(rbd::Matrix3(ref.R * now.R.transpose()));
  e.tail<3>() = aa.angle() * aa.axis();
  return e;
}

// p_r = FK(phi_ref) + p_hand,off (§4.3.1): the hands of the commanded posture, placed on the
// measured support sole, shifted by the offset.
void hand_refs_from_command(const GeneratorModel& model, GeneratorData& data, const GeneratorIn& in,
                            GeneratorOut& out) {
  data.q_ref = in.q;
  data.q_ref.tail(model.n) = data.phi_ref;
  rbd::forward_kinematics(model.robot, data.rbd_ref, data.q_ref);
  const int sole = model.sole_frame[u(model.support)];
  const rbd::Transform ref_sole_inv = rbd::inverse(data.rbd_ref.oMf[u(sole)]);
  for (int h = 0; h < 2; ++h) {
    const rbd::Transform sole_hand =
        rbd::compose(ref_sole_inv, data.rbd_ref.oMf[u(model.hand_frame[u(h)])]);
    out.hand_ref_W[u(h)] = rbd::compose(data.rbd.oMf[u(sole)], sole_hand);
    out.hand_ref_W[u(h)].p += model.config.hand_ref_offset_m;
    if (model.config.hold_constrained_hand_rows) {
      if (data.cycle == 0) data.hand_grasp_W[u(h)] = data.rbd.oMf[u(model.hand_frame[u(h)])];
      out.hand_ref_W[u(h)].p.y() = data.hand_grasp_W[u(h)].p.y();
      out.hand_ref_W[u(h)].R = data.hand_grasp_W[u(h)].R;
    }
  }
}

// Share of the real robot's weight each sole carries: the centre of mass projected on the line
// between the soles (statics of a rigid body on two supports), clamped to [0, 1].
void weight_shares(const GeneratorModel& model, const GeneratorData& data, double share[2]) {
  const rbd::Vector3 com = data.rbd.subtree_h_W[0] / data.rbd.subtree_mass_kg[0];
  const Eigen::Vector2d a = data.rbd.oMf[u(model.sole_frame[kRight])].p.head<2>();
  const Eigen::Vector2d b = data.rbd.oMf[u(model.sole_frame[kLeft])].p.head<2>();
  const Eigen::Vector2d ab = b - a;
  const double len2 = ab.squaredNorm();
  const double s_left =
      len2 > 1e-12 ? std::clamp((com.head<2>() - a).dot(ab) / len2, 0.0, 1.0) : 0.5;
  share[kLeft] = s_left;
  share[kRight] = 1.0 - s_left;
}

// Gain of a first-order low-pass with cut-off f_c sampled at dt: y += a (x - y).
double low_pass_gain(double cutoff_hz, double dt_s) {
  return 1.0 - std::exp(-2.0 * std::numbers::pi * cutoff_hz * dt_s);
}

}  // namespace

bool compute_terms(const GeneratorModel& model, GeneratorData& data, const GeneratorIn& in,
                   GeneratorOut& out) {
  const rbd::Model& robot = model.robot;
  const GeneratorConfig& cfg = model.config;
  const int n = model.n;
  // One velocity for every term (dynamics, J_dot phi_dot, p_ddot_d, the foot estimate): the
  // measured one, low-passed if configured (the P servo's vibration is not the motion).
  if (cfg.velocity_filter_hz > 0.0) {
    const double a = low_pass_gain(cfg.velocity_filter_hz, cfg.dt_s);
    data.qd_filtered += a * (in.v.tail(n) - data.qd_filtered);
    data.qd = data.qd_filtered;
  } else {
    data.qd = in.v.tail(n);
  }
  if (rbd::free_floating_dynamics(robot, data.rbd, in.q, data.qd) != rbd::Status::kOk) {
    return false;
  }
  data.tau_bias = data.rbd.cstar + data.rbd.gstar;

  // Foot forces (before support_kinematics, which reuses the frame scratch): f = A phi_ddot + b,
  // the force of the ground on the robot, g_part - M_vir B_P p_ddot_foot (README.md).
  double share[2];
  weight_shares(model, data, share);
  const rbd::Vector3 up_weight = -robot.mass_kg * robot.gravity_W;
  rbd::Vector3 hand_load = rbd::Vector3::Zero();
  if (cfg.hand_load_feedforward) {
    hand_load = in.hand_wrench_W[0].head<3>() + in.hand_wrench_W[1].head<3>();
  }
  for (int f = 0; f < 2; ++f) {
    Vector6 jdot;
    rbd::generalized_jacobian(robot, data.rbd, model.sole_frame[u(f)], data.J_scratch, jdot);
    const double m_vir = robot.virtual_masses[u(model.foot_vm[u(f)])].mass_kg;
    data.A_foot[u(f)] = -m_vir * data.J_scratch.topRows<3>();
    Vector3& jdot_qd = data.foot_bias_filtered[u(f)];
    if (cfg.foot_bias_filter_hz > 0.0 && data.cycle > 0) {
      jdot_qd += low_pass_gain(cfg.foot_bias_filter_hz, cfg.dt_s) * (jdot.head<3>() - jdot_qd);
    } else {
      jdot_qd = jdot.head<3>();
    }
    data.b_foot[u(f)] = share[f] * (up_weight - hand_load) - m_vir * jdot_qd;
  }

  rbd::support_kinematics(robot, data.rbd, model.sole_frame[u(model.support)]);
  for (int h = 0; h < 2; ++h) {
    rbd::support_jacobian(robot, data.rbd, model.hand_frame[u(h)], data.J_hand[u(h)],
                          data.Jdot_hand_qd[u(h)]);
    data.hand_vel[u(h)].noalias() = data.J_hand[u(h)] * data.qd;
  }
  rbd::support_jacobian(robot, data.rbd, model.sole_frame[u(model.other)], data.J_foot,
                        data.Jdot_foot_qd);

  if (cfg.hand_ref_from_command) {
    hand_refs_from_command(model, data, in, out);
  } else {
    out.hand_ref_W = in.hand_ref_W;
  }
  for (int h = 0; h < 2; ++h) {
    const Vector6 e = pose_error(out.hand_ref_W[u(h)], data.rbd.oMf[u(model.hand_frame[u(h)])]);
    data.p_ddot_d[u(h)] =
        cfg.hand_kp_per_s2.cwiseProduct(e) - cfg.hand_kv_per_s.cwiseProduct(data.hand_vel[u(h)]);
  }
  return true;
}

}  // namespace moth::control::humanoid::detail
