#pragma once
// The rig interface: the control side of the space HIL rig, one task, whatever stands behind it
// (a RigBackend: simulated devices, or drivers on CAN). ros2_control's read()/write() split, and
// Drake's "same ports" swap of a plant for hardware: the control tasks (EarthTask, SlaveLawTask,
// HilPayloadTask, TableCommandTask, the delay lines, the compensation) see only the channels.
//
// Each cycle, at its place in the task order (after the commanding tasks):
//   1. takes the commands from the channels (TableChannel's command pose and rate; the slave
//      law's v_s,c) and write()s them to the back-end;
//   2. read()s the measurement and publishes it: the tables' actual pose and rate into
//      TableChannel; x_s, v_s, and the F/T wrench turned from the sensor frame S into W with the
//      orientation the tables report, into the slave-arm ports;
//   3. logs the rig's signals (below) and keeps the tables' lag for summary.json.
// Safe stop (kSafeStopRamp_s, safe_stop_ramp.h): the tables' command rate of the last cycle and
// the arm's last velocity command ramp linearly to zero, then hold, so nothing sees a velocity
// step; the tables' ramped command is written to TableChannel (the commanding task writes none
// during the stop). Done when both ramps are over and the tables and the arm are at rest, or, per
// part, at once when its drives are off (RigHealth). An F/T overload does not end the arm's
// ramp: the arm still has to be brought to rest.
//
// Signals, in this order: table_cmd_<axis> and table_<axis> for x_m y_m z_m roll_rad pitch_rad
// yaw_rad (interleaved); with the slave arm x_s_<axis> (the same six), v_s_{x,y,z}_mps,
// f_s_{x,y,z}_N, f_s_{tx,ty,tz}_Nm (in W); and, only when the back-end has ground truth,
// f_s_true_x_N (the grip wrench before the sensor's errors). Metric: table_max_lag_m.
#include "hil/space/rig_backend.h"
#include "hil/space/rig_tasks.h"
#include "hil/space/safe_stop_ramp.h"
#include "rt/core/task.h"

namespace moth::hil {

// Where the slave arm's command comes from and its measurement goes (TeleopChannels' fields:
// slave_arm_ports() in teleop_tasks.h). All four point into memory that outlives the task.
struct SlaveArmPorts {
  const control::Twist6* velocity_command_W_mps{};  // v_s,c, written by SlaveLawTask
  control::Pose6* pose_W{};                         // x_s
  control::Twist6* velocity_W_mps{};                // v_s
  control::Wrench6* measured_wrench_W_N{};          // f_s, the F/T reading in W
};

class RigInterfaceTask final : public rt::Task {
 public:
  // `arm` is required when backend.parts().slave_arm (and ignored otherwise).
  RigInterfaceTask(RigBackend& backend, TableChannel& table_channel,
                   const control::Pose6& table_home_in_rig, const SlaveArmPorts& arm = {});
  [[nodiscard]] const char* name() const noexcept override { return "rig"; }
  void configure(rt::TaskSetup& setup) override;
  // The tables start at rest at the first command (the channel's command written by the
  // commanding task's start(), else the home pose): must come after the commanding task.
  rt::Status start(const rt::CycleTime& time) noexcept override;
  rt::Status step(const rt::CycleTime& time) noexcept override;
  rt::StopProgress stopping_step(const rt::CycleTime& time) noexcept override;
  void report(rt::Metrics& metrics) const override;

 private:
  void publish() noexcept;
  RigBackend& backend_;
  TableChannel& table_channel_;
  control::Pose6 table_home_in_rig_;
  SlaveArmPorts arm_;
  bool has_arm_{};
  double period_s_{};
  RigCommand command_;  // what was last written (accepted by the tables)
  RigMeasurement measurement_;
  control::PoseRate6 command_rate_{control::PoseRate6::Zero()};  // d/dt of the last command
  SafeStopRamp table_ramp_;
  SafeStopRamp arm_ramp_;
  double* table_command_[6]{};
  double* table_actual_[6]{};
  double* x_s_[6]{};
  double* v_s_[3]{};
  double* f_s_[6]{};
  double* f_true_x_{};  // null without ground truth
  double max_lag_m_{};  // max |command - actual| translation over the run
};

}  // namespace moth::hil
