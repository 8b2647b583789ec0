#pragma once
// The joint servo of the thesis' eq. 4.13: tau = P (phi_ref - phi), clamped at each joint's
// tau_max (the URDF <limit effort>), as the robot's position-controlled joints do. Gains per
// joint from ServoModel (defaults and name-part groups), resolved once at configure.
#include <Eigen/Core>

#include "control/rbd/model.h"
#include "plant/ode/push_pull_model.h"

namespace moth::plant::ode {

struct JointServo {
  Eigen::VectorXd gain_Nm_per_rad;      // P, per joint
  Eigen::VectorXd damping_Nms_per_rad;  // D, per joint (0: eq. 4.13 as written)
  Eigen::VectorXd tau_max_Nm;           // URDF effort, per joint
};

// Throws std::invalid_argument naming the robot file and the joint or group when a joint has
// no finite positive effort, a gain is negative or not finite, or a group matches no
// joint (a typo would otherwise leave the default gain in place silently).
JointServo make_joint_servo(const control::rbd::Model& model, const ServoModel& servo);

// tau = clamp(P (phi_ref - phi) - D phi_dot, -tau_max, tau_max). No allocation.
void servo_torques(const JointServo& servo, const Eigen::Ref<const Eigen::VectorXd>& phi_ref_rad,
                   const Eigen::Ref<const Eigen::VectorXd>& phi_rad,
                   const Eigen::Ref<const Eigen::VectorXd>& phi_dot_radps,
                   Eigen::Ref<Eigen::VectorXd> tau_Nm);

}  // namespace moth::plant::ode
