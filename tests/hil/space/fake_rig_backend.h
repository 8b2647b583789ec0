#pragma once
// A test double of a rig back-end (not a device model): tables that reach their command after a
// whole number of cycles, an arm whose velocity is its command, an F/T wrench the test sets, no
// ground truth. It tests the rig interface and the factory's seams, not a rig.
#include <array>

#include "hil/space/rig_backend.h"

namespace moth::hil::rig_test {

class FakeRigBackend final : public RigBackend {
 public:
  // delay_cycles: the measured table pose is the command of that many writes ago (<= 7).
  explicit FakeRigBackend(bool slave_arm, int delay_cycles = 0, const char* name = "fake")
      : name_(name), delay_cycles_(delay_cycles) {
    parts_.slave_arm = slave_arm;
    limits_.table_max_rate_in_rig.setConstant(0.5);
  }
  [[nodiscard]] const char* name() const noexcept override { return name_; }
  [[nodiscard]] const RigParts& parts() const noexcept override { return parts_; }
  [[nodiscard]] const RigLimits& limits() const noexcept override { return limits_; }
  void configure(const RigBackendSetup& setup) override {
    period_s_ = setup.period_s;
    hold(setup.table_home_in_rig);
    arm_pose_W = setup.table_home_in_rig;
  }
  [[nodiscard]] rt::Status start(const RigCommand& first) noexcept override {
    hold(first.table_pose_in_rig);
    arm_pose_W = first.table_pose_in_rig;
    return rt::Status::kOk;
  }
  [[nodiscard]] rt::Status write(const RigCommand& command) noexcept override {
    last_command = command;
    ++writes;
    if (!tables_off) {
      for (std::size_t i = history_.size() - 1; i > 0; --i) history_[i] = history_[i - 1];
      history_[0] = command.table_pose_in_rig;
      const control::Pose6& now = history_[static_cast<std::size_t>(delay_cycles_)];
      table_rate_ = (now - table_pose_) / period_s_;
      table_pose_ = now;
    }
    if (parts_.slave_arm && !arm_off) {
      arm_velocity_W_mps = command.arm_velocity_W_mps;
      arm_pose_W += arm_velocity_W_mps * period_s_;
    }
    return rt::Status::kOk;
  }
  void read(RigMeasurement& out) const noexcept override {
    out.table_pose_in_rig = reported_table_pose ? *reported_table_pose : table_pose_;
    out.table_rate_in_rig = table_rate_;
    if (!parts_.slave_arm) return;
    out.arm_pose_W = arm_pose_W;
    out.arm_velocity_W_mps = arm_velocity_W_mps;
    out.wrench_S_N = wrench_S_N;
  }
  [[nodiscard]] RigHealth health() const noexcept override { return {tables_off, arm_off}; }
  [[nodiscard]] const char* fault_reason() const noexcept override { return "fake fault"; }

  // Set by the test.
  control::Wrench6 wrench_S_N{control::Wrench6::Zero()};
  const control::Pose6* reported_table_pose{};  // non-null: the tables report this pose
  bool tables_off{};
  bool arm_off{};
  // Seen by the test.
  RigCommand last_command;
  long writes{};
  control::Pose6 arm_pose_W{control::Pose6::Zero()};
  control::Twist6 arm_velocity_W_mps{control::Twist6::Zero()};

 private:
  void hold(const control::Pose6& pose) noexcept {
    history_.fill(pose);
    table_pose_ = pose;
    table_rate_.setZero();
  }
  const char* name_;
  RigParts parts_;
  RigLimits limits_;
  int delay_cycles_;
  double period_s_{0.001};
  std::array<control::Pose6, 8> history_{};
  control::Pose6 table_pose_{control::Pose6::Zero()};
  control::PoseRate6 table_rate_{control::PoseRate6::Zero()};
};

}  // namespace moth::hil::rig_test
