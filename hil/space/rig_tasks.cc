#include "hil/space/rig_tasks.h"

#include <cmath>

#include "control/math/pose6.h"

namespace moth::hil {
TableCommandTask::TableCommandTask(const control::PayloadModel& payload,
                                   const control::DelayCompensationModel& model,
                                   const PayloadChannel& payload_channel,
                                   TableChannel& table_channel,
                                   const Eigen::Vector3d& payload_home_m,
                                   const control::Pose6& table_home_in_rig)
    : payload_(payload),
      model_(model),
      payload_channel_(payload_channel),
      table_channel_(table_channel),
      payload_home_m_(payload_home_m),
      table_home_in_rig_(table_home_in_rig) {}

void TableCommandTask::configure(rt::TaskSetup& setup) {
  prediction_m_ = setup.signals.add("table_cmd_lead_m");
}

rt::Status TableCommandTask::step(const rt::CycleTime&) noexcept {
  control::TableCommand command;
  control::table_command(model_, payload_, payload_channel_.state, payload_channel_.applied_wrench,
                         command);
  command.pose.head<3>() -= payload_home_m_;
  table_channel_.command_pose_in_rig = command.pose + table_home_in_rig_;
  table_channel_.command_rate_in_rig = command.velocity;
  *prediction_m_ =
      (command.pose.head<3>() - (payload_channel_.state.p_WB_m - payload_home_m_)).norm();
  return rt::Status::kOk;
}

rt::Status TableCommandTask::start(const rt::CycleTime& time) noexcept { return step(time); }

rt::StopProgress TableCommandTask::stopping_step(const rt::CycleTime&) noexcept {
  // The payload no longer moves; the tables' stop is the rig interface's ramp.
  return rt::StopProgress::kDone;
}

}  // namespace moth::hil
