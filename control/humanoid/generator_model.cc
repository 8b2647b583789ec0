#include "control/humanoid/generator_model.h"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <utility>

namespace moth::control::humanoid {
namespace {

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("humanoid generator: " + what);
}

void require_positive(double value, const char* key) {
  require(std::isfinite(value) && value > 0.0,
          std::string(key) + " must be a positive number, got " + std::to_string(value));
}

// The two movable joints nearest the sole, walking from its body toward the base.
std::array<int, 2> ankle_joints(const rbd::Model& robot, int sole_frame) {
  std::array<int, 2> out{-1, -1};
  std::size_t found = 0;
  for (int b = robot.frames[static_cast<std::size_t>(sole_frame)].body; b > 0 && found < 2;
       b = robot.parent[static_cast<std::size_t>(b)]) {
    const rbd::JointType type = robot.joint_type[static_cast<std::size_t>(b)];
    if (type == rbd::JointType::kRevolute || type == rbd::JointType::kContinuous) {
      out[found++] = b - 1;
    }
  }
  return out;
}

}  // namespace

const char* generator_kind_name(GeneratorKind kind) {
  switch (kind) {
    case GeneratorKind::kQp:
      return "qp";
    case GeneratorKind::kQpNoJointTorque:
      return "qp-nojt";
    case GeneratorKind::kQpFrictionCone:
      return "qp-cone";
    case GeneratorKind::kPd:
      return "pd";
  }
  return "?";
}

GeneratorModel make_generator_model(rbd::Model robot, const GeneratorConfig& config) {
  GeneratorModel m;
  m.config = config;
  require_positive(config.dt_s, "dt_s");
  require_positive(config.hand_virtual_mass_kg, "hand_virtual_mass_kg");
  require_positive(config.foot_virtual_mass_kg, "foot_virtual_mass_kg");
  require(config.torque_weight >= 0.0, "torque_weight must be >= 0");
  require_positive(config.hand_weight, "hand_weight");
  require(config.posture_weight >= 0.0, "posture_weight must be >= 0");
  require_positive(config.friction_mu, "friction_mu");
  require_positive(config.limit_position_gain_per_s2, "limit_position_gain_per_s2");
  require_positive(config.limit_velocity_gain_per_s, "limit_velocity_gain_per_s");
  require(config.relaxed_slack_weight >= 0.0,
          "relaxed_slack_weight must be >= 0 (0: no relaxed solve)");
  require(
      config.fallback_damping_per_s >= 0.0 && config.fallback_damping_per_s * config.dt_s <= 1.0,
      "fallback_damping_per_s must be in [0, 1 / dt_s]");
  require(config.command_latency_s >= 0.0 && config.command_latency_s <= 1.0,
          "command_latency_s must be in [0, 1] s");
  require(config.velocity_filter_hz >= 0.0 && config.foot_bias_filter_hz >= 0.0,
          "velocity_filter_hz and foot_bias_filter_hz must be >= 0 (0: unfiltered)");
  require(config.friction_side_fraction >= 0.0 && config.friction_side_fraction < 1.0,
          "friction_side_fraction must be in [0, 1)");
  require(config.support_foot == kRight || config.support_foot == kLeft,
          "support_foot must be 0 (right) or 1 (left)");
  require(config.cone_edges >= 3 && config.cone_edges <= 16, "cone_edges must be in [3, 16]");
  require(config.hand_acc_x_min_m_s2 <= 0.0 && config.hand_acc_x_max_m_s2 >= 0.0 &&
              config.hand_acc_z_min_m_s2 <= 0.0 && config.hand_acc_z_max_m_s2 >= 0.0,
          "hand acceleration bounds must contain 0");
  if (config.kind == GeneratorKind::kQpNoJointTorque) {
    require_positive(config.no_torque_regularisation, "no_torque_regularisation");
  }
  if (config.kind == GeneratorKind::kQpFrictionCone) {
    require_positive(config.cone_regularisation, "cone_regularisation");
  }

  clear_virtual_masses(robot);
  for (int h = 0; h < 2; ++h) {
    m.hand_frame[h] = rbd::require_frame(robot, config.hand_frames[h]);
    m.sole_frame[h] = rbd::require_frame(robot, config.sole_frames[h]);
  }
  for (int h = 0; h < 2; ++h) {
    m.hand_vm[h] = rbd::add_virtual_mass(robot, config.hand_frames[h], config.hand_virtual_mass_kg);
    m.foot_vm[h] = rbd::add_virtual_mass(robot, config.sole_frames[h], config.foot_virtual_mass_kg);
  }
  m.n = robot.njoints;
  const int n = m.n;
  m.support = config.support_foot;
  m.other = 1 - config.support_foot;

  m.tau_max_Nm.resize(n);
  m.position_min.resize(n);
  m.position_max.resize(n);
  m.velocity_max.resize(n);
  for (int j = 0; j < n; ++j) {
    const rbd::JointLimits& lim = robot.limits[static_cast<std::size_t>(j)];
    const std::string& name = robot.joint_name[static_cast<std::size_t>(j)];
    require(std::isfinite(lim.effort) && lim.effort > 0.0,
            "joint '" + name + "' of " + robot.source + " has no positive <limit effort>");
    require(lim.velocity > 0.0, "joint '" + name + "' has a non-positive velocity limit");
    m.tau_max_Nm[j] = lim.effort;
    m.position_min[j] = lim.lower;
    m.position_max[j] = lim.upper;
    m.velocity_max[j] = lim.velocity;
  }
  m.inv_tau_max = m.tau_max_Nm.cwiseInverse();
  m.tau_min_Nm = -m.tau_max_Nm;
  require_positive(config.cop_min_normal_force_N, "cop_min_normal_force_N");
  require(!config.ankle_cop_window || config.sole_support_set,
          "ankle_cop_window needs the soles' support rectangles (sole_support)");
  require(std::isfinite(config.cop_margin_m) && config.cop_margin_m >= 0.0,
          "cop_margin_m must be >= 0");
  if (config.sole_support_set) {
    const double margin = config.ankle_cop_window ? config.cop_margin_m : 0.0;
    for (int f = 0; f < 2; ++f) {
      const SoleRectangle& r = config.sole_support[static_cast<std::size_t>(f)];
      require(r.x_max_m - r.x_min_m > 2.0 * margin && r.y_max_m - r.y_min_m > 2.0 * margin,
              "sole '" + config.sole_frames[static_cast<std::size_t>(f)] +
                  "': its support rectangle is empty or not wider than twice cop_margin_m");
    }
  }
  if (config.ankle_cop_window) {
    for (int f = 0; f < 2; ++f) {
      m.ankle_joint[static_cast<std::size_t>(f)] = ankle_joints(robot, m.sole_frame[f]);
    }
  }
  if (config.servo_gain_Nm_per_rad.size() == 0) {
    m.servo_gain = m.tau_max_Nm / 0.05;
  } else {
    require(config.servo_gain_Nm_per_rad.size() == n,
            "servo_gain_Nm_per_rad has " + std::to_string(config.servo_gain_Nm_per_rad.size()) +
                " entries, the robot has " + std::to_string(n) + " joints");
    for (int j = 0; j < n; ++j) require_positive(config.servo_gain_Nm_per_rad[j], "servo gain");
    m.servo_gain = config.servo_gain_Nm_per_rad;
  }
  if (config.servo_damping_Nms_per_rad.size() == 0) {
    m.servo_damping = Eigen::VectorXd::Zero(n);
  } else {
    require(config.servo_damping_Nms_per_rad.size() == n,
            "servo_damping_Nms_per_rad has " +
                std::to_string(config.servo_damping_Nms_per_rad.size()) +
                " entries, the robot has " + std::to_string(n) + " joints");
    require(config.servo_damping_Nms_per_rad.allFinite() &&
                config.servo_damping_Nms_per_rad.minCoeff() >= 0.0,
            "servo_damping_Nms_per_rad must be finite and >= 0");
    m.servo_damping = config.servo_damping_Nms_per_rad;
  }

  const int hand_eq = 8;  // B_c: 4 rows per hand
  const int foot_eq = config.hold_other_foot ? 6 : 0;
  m.eq_hand = 0;
  m.eq_foot = hand_eq;
  m.in_hand = 0;
  m.in_friction = 4;
  switch (config.kind) {
    case GeneratorKind::kQp:
    case GeneratorKind::kQpNoJointTorque:
      m.nx = n;
      m.m_eq = hand_eq + foot_eq;
      m.friction_rows_per_foot = config.friction_side_fraction > 0.0 ? 4 : 2;
      m.m_in = 4 + 2 * m.friction_rows_per_foot;
      break;
    case GeneratorKind::kQpFrictionCone:
      m.nx = n + 2 * config.cone_edges;
      m.eq_cone = hand_eq + foot_eq;
      m.m_eq = hand_eq + foot_eq + 6;  // f_foot = sum rho_i beta_i, 3 rows per foot
      m.m_in = 4;
      break;
    case GeneratorKind::kPd:
      m.nx = 0;
      break;
  }
  // Edges on the cone (the pyramid is inscribed: every combination is inside the true cone).
  const int e = config.cone_edges;
  m.cone_basis.resize(3, e);
  for (int i = 0; i < e; ++i) {
    const double a = 2.0 * std::numbers::pi * i / e;
    Vector3 beta(config.friction_mu * std::cos(a), config.friction_mu * std::sin(a), 1.0);
    m.cone_basis.col(i) = beta.normalized();
  }
  m.robot = std::move(robot);
  return m;
}

}  // namespace moth::control::humanoid
