#include "hil/space/rig_tasks.h"

#include <cmath>

#include "control/payload/pose6.h"

namespace moth::hil {
namespace {

constexpr const char* kAxis[6] = {"x_m", "y_m", "z_m", "roll_rad", "pitch_rad", "yaw_rad"};

}  // namespace

TableCommandTask::TableCommandTask(const control::PayloadModel& payload,
                                   const control::DelayCompensationModel& model,
                                   const PayloadBus& payload_bus, TableBus& table_bus,
                                   const Eigen::Vector3d& payload_home_m,
                                   const plant::Pose6& table_home)
    : payload_(payload),
      model_(model),
      payload_bus_(payload_bus),
      table_bus_(table_bus),
      payload_home_m_(payload_home_m),
      table_home_(table_home) {}

void TableCommandTask::configure(rt::TaskSetup& setup) {
  control::validate(model_);
  prediction_m_ = setup.signals.add("table_cmd_lead_m");
}

rt::Status TableCommandTask::step(const rt::CycleTime&) noexcept {
  control::TableCommand command;
  control::table_command(model_, payload_, payload_bus_.state, payload_bus_.wrench, command);
  command.pose.head<3>() -= payload_home_m_;
  table_bus_.command = command.pose + table_home_;
  table_bus_.command_velocity = command.velocity;
  *prediction_m_ = (command.pose.head<3>() - (payload_bus_.state.p_WB_m - payload_home_m_)).norm();
  return rt::Status::kOk;
}

rt::Status TableCommandTask::start(const rt::CycleTime& time) noexcept { return step(time); }

rt::StopProgress TableCommandTask::stopping_step(const rt::CycleTime&) noexcept {
  // The payload no longer moves; the tables' stop is TableServoTask's ramp.
  return rt::StopProgress::kDone;
}

TableServoTask::TableServoTask(const plant::TableServoModel& model, TableBus& bus,
                               const plant::Pose6& home)
    : model_(model), bus_(bus), home_(home) {}

void TableServoTask::configure(rt::TaskSetup& setup) {
  servo_.configure(model_, setup.period_s);
  servo_.reset(home_);
  period_s_ = setup.period_s;
  bus_.command = home_;
  bus_.actual = home_;
  bus_.actual_velocity.setZero();
  for (int i = 0; i < 6; ++i) {
    command_[i] = setup.signals.add(std::string("table_cmd_") + kAxis[i]);
    actual_[i] = setup.signals.add(std::string("table_") + kAxis[i]);
  }
}

void TableServoTask::publish() noexcept {
  bus_.actual = servo_.actual_pose();
  bus_.actual_velocity = servo_.actual_velocity();
  for (int i = 0; i < 6; ++i) {
    *command_[i] = bus_.command(i);
    *actual_[i] = bus_.actual(i);
  }
}

rt::Status TableServoTask::start(const rt::CycleTime&) noexcept {
  servo_.reset(bus_.command);
  command_rate_.setZero();
  stop_ramp_ = SafeStopRamp{};
  publish();
  return rt::Status::kOk;
}

rt::Status TableServoTask::step(const rt::CycleTime&) noexcept {
  const plant::Pose6 previous = servo_.last_command();
  if (servo_.step(bus_.command) != rt::Status::kOk) {
    fault_.set("%s", servo_.fault_reason());
    publish();
    return rt::Status::kFault;
  }
  command_rate_ = (bus_.command - previous) / period_s_;
  publish();
  max_lag_m_ = std::max(max_lag_m_, (bus_.command.head<3>() - bus_.actual.head<3>()).norm());
  return rt::Status::kOk;
}

rt::StopProgress TableServoTask::stopping_step(const rt::CycleTime& time) noexcept {
  if (servo_.faulted()) return rt::StopProgress::kDone;  // the drives are off; nothing to hold
  if (!stop_ramp_.active()) stop_ramp_.begin(command_rate_);
  // The velocity is linear over the period: the pose advances by its mean times the period.
  const plant::Vector6 rate_before = stop_ramp_.velocity();
  const plant::Vector6& rate_after = stop_ramp_.advance(time.period_s);
  bus_.command = servo_.last_command() + (0.5 * time.period_s) * (rate_before + rate_after);
  if (servo_.step(bus_.command) != rt::Status::kOk) {
    fault_.set("%s", servo_.fault_reason());
    publish();
    return rt::StopProgress::kDone;  // faulted on the way: the drives are off
  }
  publish();
  return stop_ramp_.finished() && bus_.actual_velocity.norm() < 1e-5
             ? rt::StopProgress::kDone
             : rt::StopProgress::kInProgress;
}

void TableServoTask::report(rt::Metrics& metrics) const {
  metrics.set("table_max_lag_m", max_lag_m_);
}

}  // namespace moth::hil
