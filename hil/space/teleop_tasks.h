#pragma once
// The tasks of the teleoperation scenarios (kind space_hil), thesis Fig. 2.5, one cycle in
// this order:
//   EarthTask       operator f_m(t) -> virtual arm (eq. 2.4-2.6) -> virtual contact (2.7) ->
//                   virtual payload (2.8-2.10)
//   UplinkTask      f_m, x_vir (and f_vir, for the comparison) arrive on orbit t_delay later
//   SlaveLawTask    the slave-arm velocity command, eq. 2.3
//   HilPayloadTask  the measured F/T wrench drives the 6-DOF payload (control/payload)
//   TableCommandTask (rig_tasks.h): the compensated table command
//   RigInterfaceTask (rig_interface.h): the rig, behind its back-end: the tables move, the arm
//                   follows v_s,c, the F/T sensor samples the grip wrench (turned into W)
//   DownlinkTask    the slave's pose, velocity and wrench arrive on earth t_delay later
//   TeleopMetricsTask  the §2.4-2.5 figures of merit
// Only the rig interface touches hardware (or its simulation): the back-end behind it is chosen
// by the scenario's `rig:` key (rig_backend_factory.h), the other tasks do not change.
#include <cstdint>

#include "control/delay/delay_line.h"
#include "control/payload/payload_dynamics.h"
#include "control/teleop/earth_side.h"
#include "control/teleop/operator_script.h"
#include "control/teleop/slave_arm_law.h"
#include "hil/space/rig_interface.h"
#include "hil/space/rig_tasks.h"
#include "hil/space/teleop_config.h"
#include "rt/core/task.h"

namespace moth::hil {

using control::Pose6;
using control::Twist6;
using control::Vector6;
using control::Wrench6;

// W is the one world frame of the teleoperation: the virtual side on earth and the rig share it
// (every pose starts at its origin, teleop_scenario.cc). Twists [m/s; rad/s] and wrenches
// [N; Nm] carry the unit of their linear part.
struct UplinkSample {
  Wrench6 master_force_W_N{Wrench6::Zero()};   // f_m
  Pose6 virtual_pose_W{Pose6::Zero()};         // x_vir
  Wrench6 virtual_force_W_N{Wrench6::Zero()};  // f_vir, only for the §2.5 comparison
};

struct DownlinkSample {
  Pose6 slave_pose_W{Pose6::Zero()};
  Twist6 slave_velocity_W_mps{Twist6::Zero()};
  Wrench6 measured_wrench_W_N{Wrench6::Zero()};
};

// What the teleoperation tasks share in memory, written in task order each cycle.
struct TeleopChannels {
  Wrench6 master_force_W_N{Wrench6::Zero()};  // f_m(t), EarthTask
  control::EarthSideData earth;               // x_vir, v_vir, f_vir, x_t, v_t, EarthTask
  UplinkSample on_orbit;                      // the uplink's output, UplinkTask
  control::SlaveArmLawIn law_in;              // what the law used this cycle, SlaveLawTask
  control::SlaveArmLawOut law;                // v_s,c and its terms, SlaveLawTask
  // The rig's outputs at the end of the cycle, used by the next one (the rig interface).
  Pose6 slave_pose_W{Pose6::Zero()};             // x_s
  Twist6 slave_velocity_W_mps{Twist6::Zero()};   // v_s
  Wrench6 measured_wrench_W_N{Wrench6::Zero()};  // f_s, the F/T reading turned into W
  DownlinkSample on_earth;                       // the downlink's output, DownlinkTask
};

// The rig interface's slave-arm ports on these channels: v_s,c in, x_s, v_s, f_s out.
inline SlaveArmPorts slave_arm_ports(TeleopChannels& channels) {
  return {&channels.law.velocity_command_mps, &channels.slave_pose_W,
          &channels.slave_velocity_W_mps, &channels.measured_wrench_W_N};
}

// Where the operator's f_m comes from: the scenario's script, or the executive's input slot
// kOperatorInput, written from outside the cycle (the operator over DDS, a test).
enum class OperatorSource : std::uint8_t { kScript, kInput };

// What the operator sends through the input slot (trivially copyable: it crosses a triple
// buffer). Until the first value arrives f_m is zero; after that the last value holds.
struct OperatorInput {
  double master_force_N[6]{};  // f_m: force [N] then torque [Nm], the same frame as the script's
};
inline constexpr const char* kOperatorInput = "operator";

class EarthTask final : public rt::Task {
 public:
  EarthTask(const control::OperatorScriptModel& script, const control::EarthSideModel& model,
            TeleopChannels& channels, OperatorSource source = OperatorSource::kScript)
      : script_(script), model_(model), channels_(channels), source_(source) {}
  [[nodiscard]] const char* name() const noexcept override { return "earth"; }
  void configure(rt::TaskSetup& setup) override;
  rt::Status step(const rt::CycleTime& time) noexcept override;

 private:
  const control::OperatorScriptModel& script_;
  const control::EarthSideModel& model_;
  TeleopChannels& channels_;
  control::OperatorScriptData script_data_;
  OperatorSource source_;
  rt::InputReader<OperatorInput> operator_input_;  // source kInput only
  double* input_sequence_{};                       // operator_input_seq: 0 until the first value
  double* input_age_s_{};                          // operator_input_age_s: -1 until then
  double* f_m_[3]{};
  double* x_vir_[3]{};
  double* v_vir_[3]{};
  double* f_vir_[3]{};
  double* x_t_[3]{};
  double* v_t_[3]{};
  double* x_s_earth_{};
  double* f_s_earth_{};
};

class UplinkTask final : public rt::Task {
 public:
  UplinkTask(double delay_s, TeleopChannels& channels) : delay_s_(delay_s), channels_(channels) {}
  [[nodiscard]] const char* name() const noexcept override { return "uplink"; }
  void configure(rt::TaskSetup& setup) override;
  rt::Status step(const rt::CycleTime& time) noexcept override;

 private:
  double delay_s_;
  TeleopChannels& channels_;
  control::DelayLine<UplinkSample> line_;
};

class SlaveLawTask final : public rt::Task {
 public:
  SlaveLawTask(const control::SlaveArmLawModel& model, TeleopChannels& channels)
      : model_(model), channels_(channels) {}
  [[nodiscard]] const char* name() const noexcept override { return "slave_law"; }
  void configure(rt::TaskSetup& setup) override;
  rt::Status step(const rt::CycleTime& time) noexcept override;

 private:
  const control::SlaveArmLawModel& model_;
  TeleopChannels& channels_;
  control::SlaveArmLawData data_;
  double* v_r_[3]{};
  double* v_c_[3]{};
  double* x_vir_delayed_{};
  double* f_vir_delayed_{};
};

// The HIL payload: M dv/dt = f_s, f_s the wrench the arm applies to the grip (hil/space/README.md
// "The HIL loop's signs"), the full rigid body of control/payload with the grip at the centre of
// mass.
class HilPayloadTask final : public rt::Task {
 public:
  HilPayloadTask(const control::PayloadModel& model, const TeleopChannels& channels,
                 PayloadChannel& payload_channel)
      : model_(model), channels_(channels), payload_channel_(payload_channel) {}
  [[nodiscard]] const char* name() const noexcept override { return "hil_payload"; }
  void configure(rt::TaskSetup& setup) override;
  rt::Status step(const rt::CycleTime& time) noexcept override;

 private:
  const control::PayloadModel& model_;
  const TeleopChannels& channels_;
  PayloadChannel& payload_channel_;
  double dt_s_{};
  double* x_[6]{};
  double* v_[3]{};
};

class DownlinkTask final : public rt::Task {
 public:
  DownlinkTask(double delay_s, TeleopChannels& channels) : delay_s_(delay_s), channels_(channels) {}
  [[nodiscard]] const char* name() const noexcept override { return "downlink"; }
  void configure(rt::TaskSetup& setup) override;
  rt::Status step(const rt::CycleTime& time) noexcept override;

 private:
  double delay_s_;
  TeleopChannels& channels_;
  control::DelayLine<DownlinkSample> line_;
};

// Metrics (summary.json), all from what the orbit side saw each cycle:
//   max_force_N            max |f_s| (force part)                     §2.4.2, §2.5.4
//   force_mse_N2           (1/N) sum |f_s|^2, eq. 2.11                §2.4.2
//   max_position_error_m   max |x_vir(t - t_d) - x_s(t)| (translation) §2.5.3, §2.5.5
//   mean_force_error_N     mean |f_s(t) - f_vir(t - t_d)| (force part) §2.5.2, §2.5.4
// and with metrics.momentum_window_s = [t0, t1] (§2.4.1):
//   momentum_required_Ns   m * (v_s,r,x(t1) - v_s,r,x(t0-))
//   impulse_measured_Ns    sum f_s,x dt over [t0, t1)
//   settle_time_s          from t0 until v_s,x stays within settle_band of the step
// plus diagnostics (mean_force_bias_N, position_error_rms_m, impulse_to_settle_Ns, ...).
class TeleopMetricsTask final : public rt::Task {
 public:
  TeleopMetricsTask(const TeleopMetricsConfig& config, double mass_kg,
                    const TeleopChannels& channels, const PayloadChannel& payload_channel)
      : config_(config),
        mass_kg_(mass_kg),
        channels_(channels),
        payload_channel_(payload_channel) {}
  [[nodiscard]] const char* name() const noexcept override { return "teleop_metrics"; }
  void configure(rt::TaskSetup& setup) override;
  rt::Status step(const rt::CycleTime& time) noexcept override;
  void report(rt::Metrics& metrics) const override;

 private:
  TeleopMetricsConfig config_;
  double mass_kg_;
  const TeleopChannels& channels_;
  const PayloadChannel& payload_channel_;
  double dt_s_{};
  std::uint64_t samples_{};
  double max_force_N_{};
  double sum_force_sq_{};
  double max_position_error_m_{};
  double sum_position_error_sq_{};
  double sum_force_error_N_{};
  double sum_force_bias_N_{};
  double max_virtual_force_N_{};
  // Momentum window.
  bool window_started_{};
  double reference_before_mps_{};  // v_s,r,x the cycle before t0
  double reference_end_mps_{};
  double impulse_Ns_{};
  double payload_momentum_start_Ns_{};
  double payload_momentum_end_Ns_{};
  double last_outside_s_{-1.0};  // last time v_s,x was outside the settle band; < 0: never
  double impulse_at_settle_Ns_{};
  double reference_previous_mps_{};
  double payload_momentum_previous_Ns_{};
};

}  // namespace moth::hil
