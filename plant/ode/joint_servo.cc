#include "plant/ode/joint_servo.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace moth::plant::ode {

JointServo make_joint_servo(const control::rbd::Model& model, const ServoModel& servo) {
  const Eigen::Index n = model.njoints;
  JointServo out;
  out.gain_Nm_per_rad = Eigen::VectorXd::Constant(n, servo.default_gain_Nm_per_rad);
  out.damping_Nms_per_rad = Eigen::VectorXd::Constant(n, servo.damping_Nms_per_rad);
  out.tau_max_Nm.resize(n);
  const auto bad_gain = [](double g) { return !std::isfinite(g) || g < 0.0; };
  if (bad_gain(servo.default_gain_Nm_per_rad) || bad_gain(servo.damping_Nms_per_rad)) {
    throw std::invalid_argument(model.source +
                                ": servo: default gain and damping must be finite and >= 0");
  }
  std::vector<std::size_t> matched_prefix(static_cast<std::size_t>(n), 0);
  for (const ServoGroupGain& group : servo.groups) {
    if (bad_gain(group.gain_Nm_per_rad) || bad_gain(group.damping_Nms_per_rad) ||
        group.joint_name_part.empty()) {
      throw std::invalid_argument(model.source + ": servo group '" + group.joint_name_part +
                                  "': expected a non-empty joint prefix and a finite gain >= 0");
    }
    bool any = false;
    for (Eigen::Index j = 0; j < n; ++j) {
      const std::string& name = model.joint_name[static_cast<std::size_t>(j)];
      if (name.find(group.joint_name_part) == std::string::npos) continue;
      any = true;
      std::size_t& best = matched_prefix[static_cast<std::size_t>(j)];
      if (group.joint_name_part.size() >= best) {
        best = group.joint_name_part.size();
        out.gain_Nm_per_rad(j) = group.gain_Nm_per_rad;
        out.damping_Nms_per_rad(j) = group.damping_Nms_per_rad;
      }
    }
    if (!any) {
      throw std::invalid_argument(model.source + ": servo group '" + group.joint_name_part +
                                  "' matches no joint of this robot");
    }
  }
  for (Eigen::Index j = 0; j < n; ++j) {
    const double effort = model.limits[static_cast<std::size_t>(j)].effort;
    if (!std::isfinite(effort) || !(effort > 0.0)) {
      throw std::invalid_argument(model.source + ": joint '" +
                                  model.joint_name[static_cast<std::size_t>(j)] +
                                  "': the servo needs a finite positive <limit effort> (tau_max)");
    }
    out.tau_max_Nm(j) = effort;
  }
  return out;
}

void servo_torques(const JointServo& servo, const Eigen::Ref<const Eigen::VectorXd>& phi_ref_rad,
                   const Eigen::Ref<const Eigen::VectorXd>& phi_rad,
                   const Eigen::Ref<const Eigen::VectorXd>& phi_dot_radps,
                   Eigen::Ref<Eigen::VectorXd> tau_Nm) {
  tau_Nm = servo.gain_Nm_per_rad.cwiseProduct(phi_ref_rad - phi_rad) -
           servo.damping_Nms_per_rad.cwiseProduct(phi_dot_radps);
  tau_Nm = tau_Nm.cwiseMax(-servo.tau_max_Nm).cwiseMin(servo.tau_max_Nm);
}

}  // namespace moth::plant::ode
