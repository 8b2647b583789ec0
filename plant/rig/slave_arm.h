#pragma once
// The slave arm of the rig as a velocity-command device (thesis Appendix: with high-ratio
// reduction gears and a velocity-servoed actuator, v_c - v = J G_r^-1 K_va^-1 G_r^-T (...), which
// is small, so v ~ v_c), seen at its end effector: the hand's twist follows the commanded twist
// through a first-order lag of time constant T (the velocity servo's bandwidth), or exactly
// (T = 0, the appendix's approximation).
//
//   T dv/dt + v = v_c
//
// Discretised exactly for a command held over each period (zero-order hold, as a servo drive
// latches its set-point on SYNC): v_{k+1} = v_c + (v_k - v_c) a, a = exp(-h/T), and the position
// advances by the exact integral v_c h + (v_k - v_c) T (1 - a). The orientation turns by that
// integral of the angular velocity (world frame), applied as a rotation vector.
//
// A command faster than max_speed on any axis is a fault (with the axis and the value), never a
// clamp: a real arm's drive would trip.
#include <Eigen/Core>
#include <Eigen/Geometry>

#include "control/math/vector6.h"
#include "rt/core/status.h"

namespace moth::plant {

struct SlaveArmModel {
  double time_constant_s{0.01};  // T of the velocity servo; 0: v = v_c exactly
  control::Vector6 max_speed{
      (control::Vector6() << 0.25, 0.25, 0.25, 1.0, 1.0, 1.0).finished()};  // m/s, rad/s
};

// Throws std::invalid_argument naming the field on a negative or non-finite time constant or a
// non-positive speed limit.
void validate(const SlaveArmModel& model);

class SlaveArm {
 public:
  void configure(const SlaveArmModel& model, double period_s);  // throws on a bad model/period
  // At rest at `pose` ([x y z roll pitch yaw]), fault cleared. RT-safe.
  void reset(const control::Pose6& pose) noexcept;

  // One period with the command v_c = [v; omega] (world frame) held. kFault: fault_reason().
  [[nodiscard]] rt::Status step(const control::Twist6& velocity_command) noexcept;

  // x_s: [p; roll pitch yaw] and the hand's orientation.
  [[nodiscard]] const control::Pose6& pose() const noexcept { return pose_; }
  [[nodiscard]] const Eigen::Vector3d& position_m() const noexcept { return position_m_; }
  [[nodiscard]] const Eigen::Quaterniond& orientation() const noexcept { return orientation_; }
  // v_s = [v; omega], world frame.
  [[nodiscard]] const control::Twist6& velocity() const noexcept { return velocity_; }
  [[nodiscard]] const char* fault_reason() const noexcept { return fault_.text; }
  [[nodiscard]] bool faulted() const noexcept { return !fault_.empty(); }

 private:
  SlaveArmModel model_;
  double period_s_{0.001};
  double decay_{0.0};           // a = exp(-h/T); 0 for T = 0
  double lag_integral_s_{0.0};  // T (1 - a)
  Eigen::Vector3d position_m_{Eigen::Vector3d::Zero()};
  Eigen::Quaterniond orientation_{Eigen::Quaterniond::Identity()};
  control::Pose6 pose_{control::Pose6::Zero()};
  control::Twist6 velocity_{control::Twist6::Zero()};
  rt::FaultText fault_;
};

}  // namespace moth::plant
