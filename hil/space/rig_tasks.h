#pragma once
// Tasks that connect the virtual payload to the (simulated) tables, shared by the space HIL
// scenarios:
//   TableCommandTask  control side: the table command from the payload state, through the
//                     delay-time compensation (off: the current pose; predict: tau ahead).
//   TableServoTask    plant side: the X-Y + HEXA servo; on the real rig the table drivers take
//                     its place, with the same channel.
// Table frame: the table pose is the payload pose relative to the payload's home, added to the
// table's home: [p_WB - p_home + table_home_xyz; rpy(q_WB) + table_home_rpy]. The payload's home
// orientation is the identity (the grip frame is aligned with the payload frame at the start).
#include "control/dtc/delay_compensation.h"
#include "control/payload/payload_dynamics.h"
#include "hil/space/safe_stop_ramp.h"
#include "plant/rig/table_servo.h"
#include "rt/core/task.h"

namespace moth::hil {

// What the table tasks share in memory each cycle. Poses are the tables' [x y z roll pitch yaw]
// in the rig frame (the X-Y table absolute, the HEXA composed on it: TableServo::actual_pose),
// rates their time derivatives [m/s; roll-pitch-yaw rad/s].
struct TableChannel {
  // Written by TableCommandTask (or a calibration's excitation).
  control::Pose6 command_pose_in_rig{control::Pose6::Zero()};
  control::PoseRate6 command_rate_in_rig{control::PoseRate6::Zero()};
  // Written by TableServoTask: where the tables actually are.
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
  // Computes the first command, so that TableServoTask::start() can begin there (a payload
  // that starts moving, with compensation on, is commanded v*tau ahead at once).
  rt::Status start(const rt::CycleTime& time) noexcept override;
  rt::Status step(const rt::CycleTime& time) noexcept override;
  // Safe stop: writes no command; TableServoTask ramps the tables down from their last one.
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

class TableServoTask final : public rt::Task {
 public:
  TableServoTask(const plant::TableServoModel& model, TableChannel& channel,
                 const control::Pose6& home_in_rig);
  [[nodiscard]] const char* name() const noexcept override { return "tables"; }
  void configure(rt::TaskSetup& setup) override;
  // The tables start at rest at the first command (the channel's command written by the commanding
  // task's start(), else the home pose). Must come after the commanding task.
  rt::Status start(const rt::CycleTime& time) noexcept override;
  rt::Status step(const rt::CycleTime& time) noexcept override;
  // Safe stop: the command rate of the last cycle ramps to zero over kSafeStopRamp_s (the tables
  // coast to a stop along their path, never a held pose, which would be a velocity step); done
  // when the ramp is over and the tables are at rest, or at once when the servo has faulted
  // (its drives are off). A workspace or speed limit reached on the way faults as always.
  rt::StopProgress stopping_step(const rt::CycleTime& time) noexcept override;
  void report(rt::Metrics& metrics) const override;
  [[nodiscard]] const plant::TableServo& servo() const noexcept { return servo_; }

 private:
  void publish() noexcept;
  const plant::TableServoModel& model_;
  TableChannel& table_channel_;
  control::Pose6 home_in_rig_;
  plant::TableServo servo_;
  double period_s_{};
  control::PoseRate6 command_rate_{control::PoseRate6::Zero()};  // d/dt of the last command
  SafeStopRamp stop_ramp_;
  double* command_[6]{};
  double* actual_[6]{};
  double max_lag_m_{};  // max |command - actual| translation over the run
};

}  // namespace moth::hil
