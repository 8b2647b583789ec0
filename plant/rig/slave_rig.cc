#include "plant/rig/slave_rig.h"

#include "control/math/pose6.h"

namespace moth::plant {

void SlaveRig::configure(const SlaveRigModel& model, double period_s) {
  validate(model.grip);
  grip_ = model.grip;
  arm_.configure(model.arm, period_s);
  ft_.configure(model.ft);
  reset(control::Pose6::Zero());
}

void SlaveRig::reset(const control::Pose6& pose) noexcept {
  arm_.reset(pose);
  ft_.reset();
  fault_.clear();
  (void)sample_sensor(pose,
                      control::PoseRate6::Zero());  // at rest the wrench is zero: within any range
}

rt::Status SlaveRig::sample_sensor(const control::Pose6& grip_pose,
                                   const control::PoseRate6& grip_rate) noexcept {
  wrench_W_ = grip_wrench_W(grip_, arm_.position_m(), arm_.orientation(), arm_.velocity(),
                            grip_pose, grip_rate);
  // Into the sensor frame S = the grip's frame: f_S = R_WS^T f_W.
  const Eigen::Matrix3d R_WS = control::quat_of_rpy(grip_pose.tail<3>()).toRotationMatrix();
  control::Wrench6 wrench_S;
  wrench_S.head<3>().noalias() = R_WS.transpose() * wrench_W_.head<3>();
  wrench_S.tail<3>().noalias() = R_WS.transpose() * wrench_W_.tail<3>();
  if (ft_.measure(wrench_S, reading_S_) != rt::Status::kOk) {
    fault_.set("%s", ft_.fault_reason());
    return rt::Status::kFault;
  }
  return rt::Status::kOk;
}

rt::Status SlaveRig::step(const control::Twist6& arm_velocity_command,
                          const control::Pose6& grip_pose,
                          const control::PoseRate6& grip_rate) noexcept {
  if (arm_.step(arm_velocity_command) != rt::Status::kOk) {
    fault_.set("%s", arm_.fault_reason());
    return rt::Status::kFault;
  }
  return sample_sensor(grip_pose, grip_rate);
}

}  // namespace moth::plant
