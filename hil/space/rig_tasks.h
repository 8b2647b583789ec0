#pragma once
// The channels between the control side and the rig, and the task that commands the tables,
// shared by the space HIL scenarios:
//   TableCommandTask  the table command from the payload state, through the delay-time
//                     compensation (off: the current pose; predict: tau ahead).
// What moves the tables (simulated or real) is behind the rig interface (rig_interface.h).
// Table frame: the table pose is the payload pose relative to the payload's home, added to the
// table's home: [p_WB - p_home + table_home_xyz; rpy(q_WB) + table_home_rpy]. The payload's home
// orientation is the identity (the grip frame is aligned with the payload frame at the start).
#include "control/dtc/delay_compensation.h"
#include "control/payload/payload_dynamics.h"
#include "rt/core/task.h"

namespace moth::hil {

// What the table tasks share in memory each cycle. Poses are the tables' [x y z roll pitch yaw]
// in the rig frame (the X-Y table absolute, the HEXA composed on it),
// rates their time derivatives [m/s; roll-pitch-yaw rad/s].
struct TableChannel {
  // Written by TableCommandTask (or a calibration's excitation).
  control::Pose6 command_pose_in_rig{control::Pose6::Zero()};
  control::PoseRate6 command_rate_in_rig{control::PoseRate6::Zero()};
  // Written by the rig interface (RigInterfaceTask): where the tables actually are.
  control::Pose6 actual_pose_in_rig{control::Pose6::Zero()};
  control::PoseRate6 actual_rate_in_rig{control::PoseRate6::Zero()};
};

struct PayloadChannel {
  control::PayloadState state;     // written by the payload task
  control::Wrench applied_wrench;  // at the COM, world frame: applied this cycle (F/T reading)
};

class TableCommandTask final : public rt::Task {
 public:
  TableCommandTask(const control::PayloadModel& payload,
                   const control::DelayCompensationModel& model,
                   const PayloadChannel& payload_channel, TableChannel& table_channel,
                   const Eigen::Vector3d& payload_home_m, const control::Pose6& table_home_in_rig);
  [[nodiscard]] const char* name() const noexcept override { return "table_command"; }
  void configure(rt::TaskSetup& setup) override;
  // Computes the first command, so that the rig interface's start() can begin there (a payload
  // that starts moving, with compensation on, is commanded v*tau ahead at once).
  rt::Status start(const rt::CycleTime& time) noexcept override;
  rt::Status step(const rt::CycleTime& time) noexcept override;
  // Safe stop: writes no command; the rig interface ramps the tables down from their last one.
  rt::StopProgress stopping_step(const rt::CycleTime& time) noexcept override;

 private:
  const control::PayloadModel& payload_;
  const control::DelayCompensationModel& model_;
  const PayloadChannel& payload_channel_;
  TableChannel& table_channel_;
  Eigen::Vector3d payload_home_m_;
  control::Pose6 table_home_in_rig_;
  double* prediction_m_{};  // |commanded - current| translation (the compensation's lead)
};

}  // namespace moth::hil
