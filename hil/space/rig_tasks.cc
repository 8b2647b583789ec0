#include "hil/space/rig_tasks.h"

#include <cmath>

#include "control/math/pose6.h"

namespace moth::hil {
namespace {

constexpr const char* kAxis[6] = {"x_m", "y_m", "z_m", "roll_rad", "pitch_rad", "yaw_rad"};

}  // namespace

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
  // The payload no longer moves; the tables' stop is TableServoTask's ramp.
  return rt::StopProgress::kDone;
}

TableServoTask::TableServoTask(const plant::TableServoModel& model, TableChannel& channel,
                               const control::Pose6& home_in_rig)
    : model_(model), table_channel_(channel), home_in_rig_(home_in_rig) {}

void TableServoTask::configure(rt::TaskSetup& setup) {
  servo_.configure(model_, setup.period_s);
  servo_.reset(home_in_rig_);
  period_s_ = setup.period_s;
  table_channel_.command_pose_in_rig = home_in_rig_;
  table_channel_.actual_pose_in_rig = home_in_rig_;
  table_channel_.actual_rate_in_rig.setZero();
  for (int i = 0; i < 6; ++i) {
    command_[i] = setup.signals.add(std::string("table_cmd_") + kAxis[i]);
    actual_[i] = setup.signals.add(std::string("table_") + kAxis[i]);
  }
}

void TableServoTask::publish() noexcept {
  table_channel_.actual_pose_in_rig = servo_.actual_pose();
  table_channel_.actual_rate_in_rig = servo_.actual_velocity();
  for (int i = 0; i < 6; ++i) {
    *command_[i] = table_channel_.command_pose_in_rig(i);
    *actual_[i] = table_channel_.actual_pose_in_rig(i);
  }
}

rt::Status TableServoTask::start(const rt::CycleTime&) noexcept {
  servo_.reset(table_channel_.command_pose_in_rig);
  command_rate_.setZero();
  stop_ramp_ = SafeStopRamp{};
  publish();
  return rt::Status::kOk;
}

rt::Status TableServoTask::step(const rt::CycleTime&) noexcept {
  const control::Pose6 previous = servo_.last_command();
  if (servo_.step(table_channel_.command_pose_in_rig) != rt::Status::kOk) {
    fault_.set("%s", servo_.fault_reason());
    publish();
    return rt::Status::kFault;
  }
  command_rate_ = (table_channel_.command_pose_in_rig - previous) / period_s_;
  publish();
  max_lag_m_ = std::max(max_lag_m_, (table_channel_.command_pose_in_rig.head<3>() -
                                     table_channel_.actual_pose_in_rig.head<3>())
                                        .norm());
  return rt::Status::kOk;
}

rt::StopProgress TableServoTask::stopping_step(const rt::CycleTime& time) noexcept {
  if (servo_.faulted()) return rt::StopProgress::kDone;  // the drives are off; nothing to hold
  if (!stop_ramp_.active()) stop_ramp_.begin(command_rate_);
  // The velocity is linear over the period: the pose advances by its mean times the period.
  const control::PoseRate6 rate_before = stop_ramp_.velocity();
  const control::PoseRate6& rate_after = stop_ramp_.advance(time.period_s);
  table_channel_.command_pose_in_rig =
      servo_.last_command() + (0.5 * time.period_s) * (rate_before + rate_after);
  if (servo_.step(table_channel_.command_pose_in_rig) != rt::Status::kOk) {
    fault_.set("%s", servo_.fault_reason());
    publish();
    return rt::StopProgress::kDone;  // faulted on the way: the drives are off
  }
  publish();
  return stop_ramp_.finished() && table_channel_.actual_rate_in_rig.norm() < 1e-5
             ? rt::StopProgress::kDone
             : rt::StopProgress::kInProgress;
}

void TableServoTask::report(rt::Metrics& metrics) const {
  metrics.set("table_max_lag_m", max_lag_m_);
}

}  // namespace moth::hil
