#pragma once
// The slave side of the simulated space-HIL rig (thesis §2.2.3, Fig. 2.3): the slave arm and the
// grip it holds through the F/T sensor. With the X-Y + HEXA tables (TableServo, stepped by its
// own task) it is what stands in for the hardware until the CAN issue puts the same devices
// behind real frames; the control side sees only its outputs (the F/T reading, the arm's pose
// and velocity).
//
// One period, in the order the hardware acts (the tables have already moved this period):
//   1. the arm follows its velocity command (first-order lag, SlaveArm);
//   2. the grip coupling gives the wrench between the hand and where the tables now hold the
//      grip, and the F/T sensor samples it in its own frame (bias, noise, quantisation).
// So the reading a cycle's control uses is the one the sensor took at the end of the previous
// period, as with a sensor latched on SYNC.
#include <Eigen/Core>

#include "control/math/vector6.h"
#include "plant/rig/ft_sensor.h"
#include "plant/rig/grip_coupling.h"
#include "plant/rig/slave_arm.h"
#include "rt/core/status.h"

namespace moth::plant {

struct SlaveRigModel {
  SlaveArmModel arm;
  GripCouplingModel grip;
  FtSensorModel ft;
};

class SlaveRig {
 public:
  // Validates every part. Throws std::invalid_argument naming the field.
  void configure(const SlaveRigModel& model, double period_s);
  // At rest: the hand and the grip at `pose`, the spring relaxed, a first reading taken.
  void reset(const control::Pose6& pose) noexcept;

  // One period. grip_pose / grip_rate: where the tables actually hold the grip now and the time
  // derivative of that pose (TableServo::actual_pose / actual_velocity). kFault: fault_reason().
  [[nodiscard]] rt::Status step(const control::Twist6& arm_velocity_command,
                                const control::Pose6& grip_pose,
                                const control::PoseRate6& grip_rate) noexcept;

  [[nodiscard]] const SlaveArm& arm() const noexcept { return arm_; }
  // The F/T reading, sensor frame (turns with the grip) [N; Nm].
  [[nodiscard]] const control::Wrench6& ft_reading_S() const noexcept { return reading_S_; }
  // The wrench the sensor carries, world frame, before the sensor's errors (for the logs).
  [[nodiscard]] const control::Wrench6& true_wrench_W() const noexcept { return wrench_W_; }
  [[nodiscard]] const char* fault_reason() const noexcept { return fault_.text; }

 private:
  [[nodiscard]] rt::Status sample_sensor(const control::Pose6& grip_pose,
                                         const control::PoseRate6& grip_rate) noexcept;

  GripCouplingModel grip_;
  SlaveArm arm_;
  FtSensor ft_;
  control::Wrench6 wrench_W_{control::Wrench6::Zero()};
  control::Wrench6 reading_S_{control::Wrench6::Zero()};
  rt::FaultText fault_;
};

}  // namespace moth::plant
