#include "hil/space/simulated_rig_backend.h"

namespace moth::hil {

SimulatedRigBackend::SimulatedRigBackend(const SimulatedRigModel& model, const RigParts& parts)
    : model_(model), parts_(parts) {
  limits_.table_max_rate_in_rig << model_.tables.xy_max_speed_mps,
      model_.tables.hexa_max_speed.tail<4>();
  truth_.xy_delay_s = plant::effective_delay_s(model_.tables.xy_response);
  truth_.hexa_delay_s = plant::effective_delay_s(model_.tables.hexa_response);
}

void SimulatedRigBackend::configure(const RigBackendSetup& setup) {
  servo_.configure(model_.tables, setup.period_s);
  servo_.reset(setup.table_home_in_rig);
  if (parts_.slave_arm) {
    rig_.configure(model_.slave_rig, setup.period_s);
    rig_.reset(setup.table_home_in_rig);  // the hand holds the grip where the tables are
    truth_.grip_wrench_W_N = rig_.true_wrench_W();
  }
  fault_.clear();
}

rt::Status SimulatedRigBackend::start(const RigCommand& first) noexcept {
  servo_.reset(first.table_pose_in_rig);
  if (parts_.slave_arm) {
    rig_.reset(first.table_pose_in_rig);
    truth_.grip_wrench_W_N = rig_.true_wrench_W();
  }
  fault_.clear();
  return rt::Status::kOk;
}

rt::Status SimulatedRigBackend::write(const RigCommand& command) noexcept {
  rt::Status status = rt::Status::kOk;
  // The tables move first; the arm and the sensor then see where they now hold the grip.
  if (!servo_.faulted() && servo_.step(command.table_pose_in_rig) != rt::Status::kOk) {
    fault_.set("tables: %s", servo_.fault_reason());
    status = rt::Status::kFault;
  }
  if (parts_.slave_arm && !rig_.arm().faulted()) {
    if (rig_.step(command.arm_velocity_W_mps, servo_.actual_pose(), servo_.actual_velocity()) !=
        rt::Status::kOk) {
      fault_.set("slave rig: %s", rig_.fault_reason());
      status = rt::Status::kFault;
    }
    truth_.grip_wrench_W_N = rig_.true_wrench_W();
  }
  return status;
}

void SimulatedRigBackend::read(RigMeasurement& out) const noexcept {
  out.table_pose_in_rig = servo_.actual_pose();
  out.table_rate_in_rig = servo_.actual_velocity();
  if (parts_.slave_arm) {
    out.arm_pose_W = rig_.arm().pose();
    out.arm_velocity_W_mps = rig_.arm().velocity();
    out.wrench_S_N = rig_.ft_reading_S();
  }
}

RigHealth SimulatedRigBackend::health() const noexcept {
  RigHealth h;
  h.tables_off = servo_.faulted();
  h.arm_off = parts_.slave_arm && rig_.arm().faulted();
  return h;
}

}  // namespace moth::hil
