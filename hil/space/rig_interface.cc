#include "hil/space/rig_interface.h"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "control/math/pose6.h"

namespace moth::hil {
namespace {

constexpr const char* kPose[6] = {"x_m", "y_m", "z_m", "roll_rad", "pitch_rad", "yaw_rad"};
constexpr const char* kWrench[6] = {"x_N", "y_N", "z_N", "tx_Nm", "ty_Nm", "tz_Nm"};
constexpr const char* kXyz[3] = {"x", "y", "z"};

}  // namespace

RigInterfaceTask::RigInterfaceTask(RigBackend& backend, TableChannel& table_channel,
                                   const control::Pose6& table_home_in_rig,
                                   const SlaveArmPorts& arm)
    : backend_(backend),
      table_channel_(table_channel),
      table_home_in_rig_(table_home_in_rig),
      arm_(arm),
      has_arm_(backend.parts().slave_arm) {
  if (has_arm_ && (arm_.velocity_command_W_mps == nullptr || arm_.pose_W == nullptr ||
                   arm_.velocity_W_mps == nullptr || arm_.measured_wrench_W_N == nullptr)) {
    throw std::invalid_argument("rig interface: the back-end drives the slave arm, but no ports");
  }
}

void RigInterfaceTask::configure(rt::TaskSetup& setup) {
  period_s_ = setup.period_s;
  RigBackendSetup backend_setup;
  backend_setup.period_s = setup.period_s;
  backend_setup.clock = setup.clock;
  backend_setup.table_home_in_rig = table_home_in_rig_;
  backend_.configure(backend_setup);
  command_ = RigCommand{};
  command_.table_pose_in_rig = table_home_in_rig_;
  table_channel_.command_pose_in_rig = table_home_in_rig_;
  table_channel_.command_rate_in_rig.setZero();
  for (int i = 0; i < 6; ++i) {
    table_command_[i] = setup.signals.add(std::string("table_cmd_") + kPose[i]);
    table_actual_[i] = setup.signals.add(std::string("table_") + kPose[i]);
  }
  if (has_arm_) {
    for (int i = 0; i < 6; ++i) x_s_[i] = setup.signals.add(std::string("x_s_") + kPose[i]);
    for (int i = 0; i < 3; ++i) {
      v_s_[i] = setup.signals.add(std::string("v_s_") + kXyz[i] + "_mps");
    }
    for (int i = 0; i < 6; ++i) f_s_[i] = setup.signals.add(std::string("f_s_") + kWrench[i]);
    f_true_x_ = backend_.ground_truth() != nullptr ? setup.signals.add("f_s_true_x_N") : nullptr;
  }
  backend_.read(measurement_);
  publish();
}

void RigInterfaceTask::publish() noexcept {
  table_channel_.actual_pose_in_rig = measurement_.table_pose_in_rig;
  table_channel_.actual_rate_in_rig = measurement_.table_rate_in_rig;
  for (int i = 0; i < 6; ++i) {
    *table_command_[i] = table_channel_.command_pose_in_rig(i);
    *table_actual_[i] = table_channel_.actual_pose_in_rig(i);
  }
  if (!has_arm_) return;
  *arm_.pose_W = measurement_.arm_pose_W;
  *arm_.velocity_W_mps = measurement_.arm_velocity_W_mps;
  // The sensor frame S is fixed to the grip, which turns with the tables: into W with the
  // orientation the tables report.
  const Eigen::Matrix3d R_WS =
      control::quat_of_rpy(table_channel_.actual_pose_in_rig.tail<3>()).toRotationMatrix();
  control::Wrench6& f_W = *arm_.measured_wrench_W_N;
  f_W.head<3>().noalias() = R_WS * measurement_.wrench_S_N.head<3>();
  f_W.tail<3>().noalias() = R_WS * measurement_.wrench_S_N.tail<3>();
  for (int i = 0; i < 6; ++i) {
    *x_s_[i] = (*arm_.pose_W)(i);
    *f_s_[i] = f_W(i);
  }
  for (int i = 0; i < 3; ++i) *v_s_[i] = (*arm_.velocity_W_mps)(i);
  if (f_true_x_ != nullptr) *f_true_x_ = backend_.ground_truth()->grip_wrench_W_N(0);
}

rt::Status RigInterfaceTask::start(const rt::CycleTime&) noexcept {
  RigCommand first;
  first.table_pose_in_rig = table_channel_.command_pose_in_rig;
  first.table_rate_in_rig = table_channel_.command_rate_in_rig;
  const rt::Status status = backend_.start(first);
  command_ = first;
  command_rate_.setZero();
  table_ramp_ = SafeStopRamp{};
  arm_ramp_ = SafeStopRamp{};
  backend_.read(measurement_);
  publish();
  if (status != rt::Status::kOk) fault_.set("%s", backend_.fault_reason());
  return status;
}

rt::Status RigInterfaceTask::step(const rt::CycleTime&) noexcept {
  RigCommand next;
  next.table_pose_in_rig = table_channel_.command_pose_in_rig;
  next.table_rate_in_rig = table_channel_.command_rate_in_rig;
  if (has_arm_) next.arm_velocity_W_mps = *arm_.velocity_command_W_mps;
  const rt::Status status = backend_.write(next);
  const bool tables_on = !backend_.health().tables_off;
  if (tables_on) {
    // The tables took it: the rate the safe stop ramps down from, if it comes.
    command_rate_ = (next.table_pose_in_rig - command_.table_pose_in_rig) / period_s_;
    command_.table_pose_in_rig = next.table_pose_in_rig;
    command_.table_rate_in_rig = next.table_rate_in_rig;
  }
  command_.arm_velocity_W_mps = next.arm_velocity_W_mps;
  backend_.read(measurement_);
  publish();
  if (tables_on) {
    max_lag_m_ = std::max(max_lag_m_, (table_channel_.command_pose_in_rig.head<3>() -
                                       table_channel_.actual_pose_in_rig.head<3>())
                                          .norm());
  }
  if (status != rt::Status::kOk) fault_.set("%s", backend_.fault_reason());
  return status;
}

rt::StopProgress RigInterfaceTask::stopping_step(const rt::CycleTime& time) noexcept {
  const RigHealth before = backend_.health();
  RigCommand next = command_;
  if (!before.tables_off) {
    if (!table_ramp_.active()) table_ramp_.begin(command_rate_);
    // The rate is linear over the period: the pose advances by its mean times the period.
    const control::PoseRate6 rate_before = table_ramp_.velocity();
    const control::PoseRate6& rate_after = table_ramp_.advance(time.period_s);
    table_channel_.command_pose_in_rig =
        command_.table_pose_in_rig + (0.5 * time.period_s) * (rate_before + rate_after);
    next.table_pose_in_rig = table_channel_.command_pose_in_rig;
    next.table_rate_in_rig = rate_after;
  }
  if (has_arm_ && !before.arm_off) {
    // From the slave law's last command (the law no longer runs).
    if (!arm_ramp_.active()) arm_ramp_.begin(*arm_.velocity_command_W_mps);
    next.arm_velocity_W_mps = arm_ramp_.advance(time.period_s);
  }
  // An F/T overload (or another part's fault) does not end a ramp; only a part that is off is
  // left alone.
  if (backend_.write(next) != rt::Status::kOk) fault_.set("%s", backend_.fault_reason());
  const RigHealth after = backend_.health();
  if (!after.tables_off) command_.table_pose_in_rig = next.table_pose_in_rig;
  command_.table_rate_in_rig = next.table_rate_in_rig;
  command_.arm_velocity_W_mps = next.arm_velocity_W_mps;
  backend_.read(measurement_);
  publish();
  const bool tables_done = after.tables_off || (table_ramp_.finished() &&
                                                table_channel_.actual_rate_in_rig.norm() < 1e-5);
  const bool arm_done = !has_arm_ || after.arm_off ||
                        (arm_ramp_.finished() && measurement_.arm_velocity_W_mps.norm() < 1e-6);
  return tables_done && arm_done ? rt::StopProgress::kDone : rt::StopProgress::kInProgress;
}

void RigInterfaceTask::report(rt::Metrics& metrics) const {
  metrics.set("table_max_lag_m", max_lag_m_);
  backend_.report(metrics);
}

}  // namespace moth::hil
