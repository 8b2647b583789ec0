#include "hil/space/teleop_tasks.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "control/math/pose6.h"
#include "rt/core/cycle_clock.h"

namespace moth::hil {
namespace {

constexpr const char* kXyz[3] = {"x", "y", "z"};
constexpr const char* kPose[6] = {"x_m", "y_m", "z_m", "roll_rad", "pitch_rad", "yaw_rad"};

// Registers prefix_<axis>_<unit> for the three translational axes.
void add3(rt::TaskSetup& setup, const std::string& prefix, const char* unit, double* (&slots)[3]) {
  for (int i = 0; i < 3; ++i) {
    slots[i] = setup.signals.add(prefix + "_" + kXyz[i] + "_" + unit);
  }
}

template <class Slots, class V>
void write3(const Slots& slots, const V& v) noexcept {
  for (int i = 0; i < 3; ++i) *slots[i] = v(i);
}

}  // namespace

// ---------------------------------------------------------------------------------- earth
void EarthTask::configure(rt::TaskSetup& setup) {
  control::reset(channels_.earth, Pose6::Zero());
  channels_.master_force_W_N.setZero();
  script_data_ = {};
  add3(setup, "f_m", "N", f_m_);
  add3(setup, "x_vir", "m", x_vir_);
  add3(setup, "v_vir", "mps", v_vir_);
  add3(setup, "f_vir", "N", f_vir_);
  add3(setup, "x_t", "m", x_t_);
  add3(setup, "v_t", "mps", v_t_);
  x_s_earth_ = setup.signals.add("x_s_on_earth_x_m");
  f_s_earth_ = setup.signals.add("f_s_on_earth_x_N");
  if (source_ == OperatorSource::kInput) {
    operator_input_ = setup.input_registry().add<OperatorInput>(kOperatorInput);
    input_sequence_ = setup.signals.add("operator_input_seq");
    input_age_s_ = setup.signals.add("operator_input_age_s");
  }
}

rt::Status EarthTask::step(const rt::CycleTime& time) noexcept {
  if (source_ == OperatorSource::kScript) {
    channels_.master_force_W_N = control::master_force_at(script_, script_data_, time.time_s);
  } else {
    (void)operator_input_.update();  // false: nothing new, the last value holds
    channels_.master_force_W_N = Eigen::Map<const Vector6>(operator_input_.value().master_force_N);
    const bool any = operator_input_.has_value();
    *input_sequence_ = static_cast<double>(operator_input_.stamp().sequence);
    *input_age_s_ =
        any ? 1e-9 * static_cast<double>(operator_input_.age_ns(rt::monotonic_now_ns())) : -1.0;
  }
  if (!control::step_earth_side(model_, channels_.earth, channels_.master_force_W_N,
                                time.period_s)) {
    fault_.set("earth: the virtual arm or payload reached pitch +-90 deg (B(phi) is singular)");
    return rt::Status::kFault;
  }
  write3(f_m_, channels_.master_force_W_N);
  write3(x_vir_, channels_.earth.arm.pose);
  write3(v_vir_, channels_.earth.arm.velocity);
  write3(f_vir_, channels_.earth.arm.contact_force_N);
  write3(x_t_, channels_.earth.payload.pose);
  write3(v_t_, channels_.earth.payload.velocity);
  // What the operator's display shows of the slave: the downlink of the previous cycle.
  *x_s_earth_ = channels_.on_earth.slave_pose_W(0);
  *f_s_earth_ = channels_.on_earth.measured_wrench_W_N(0);
  return rt::Status::kOk;
}

// --------------------------------------------------------------------------- delay lines
void UplinkTask::configure(rt::TaskSetup& setup) {
  UplinkSample initial;  // operator at rest, virtual arm at its start pose
  initial.virtual_pose_W = channels_.earth.arm.pose;
  line_.configure(delay_s_, setup.period_s, initial, "teleop.delay_s");
  channels_.on_orbit = initial;
}

rt::Status UplinkTask::step(const rt::CycleTime&) noexcept {
  UplinkSample sent;
  sent.master_force_W_N = channels_.master_force_W_N;
  sent.virtual_pose_W = channels_.earth.arm.pose;
  sent.virtual_force_W_N = channels_.earth.arm.contact_force_N;
  channels_.on_orbit = line_.push(sent);
  return rt::Status::kOk;
}

void DownlinkTask::configure(rt::TaskSetup& setup) {
  DownlinkSample initial;
  initial.slave_pose_W = channels_.slave_pose_W;
  line_.configure(delay_s_, setup.period_s, initial, "teleop.delay_s");
  channels_.on_earth = initial;
}

rt::Status DownlinkTask::step(const rt::CycleTime&) noexcept {
  DownlinkSample sent;
  sent.slave_pose_W = channels_.slave_pose_W;
  sent.slave_velocity_W_mps = channels_.slave_velocity_W_mps;
  sent.measured_wrench_W_N = channels_.measured_wrench_W_N;
  channels_.on_earth = line_.push(sent);
  return rt::Status::kOk;
}

// ----------------------------------------------------------------------------- orbit
void SlaveLawTask::configure(rt::TaskSetup& setup) {
  control::reset(data_);
  add3(setup, "v_s_r", "mps", v_r_);
  add3(setup, "v_s_c", "mps", v_c_);
  x_vir_delayed_ = setup.signals.add("x_vir_delayed_x_m");
  f_vir_delayed_ = setup.signals.add("f_vir_delayed_x_N");
}

rt::Status SlaveLawTask::step(const rt::CycleTime&) noexcept {
  control::SlaveArmLawIn& in = channels_.law_in;
  in.master_force_delayed_W_N = channels_.on_orbit.master_force_W_N;
  in.virtual_pose_delayed_W = channels_.on_orbit.virtual_pose_W;
  in.slave_pose_W = channels_.slave_pose_W;
  in.slave_velocity_W_mps = channels_.slave_velocity_W_mps;
  in.measured_wrench_W_N = channels_.measured_wrench_W_N;
  control::slave_velocity_command(model_, data_, in, channels_.law);
  write3(v_r_, channels_.law.reference_velocity_mps);
  write3(v_c_, channels_.law.velocity_command_mps);
  *x_vir_delayed_ = in.virtual_pose_delayed_W(0);
  *f_vir_delayed_ = channels_.on_orbit.virtual_force_W_N(0);
  return rt::Status::kOk;
}

// ------------------------------------------------------------------------- HIL payload
void HilPayloadTask::configure(rt::TaskSetup& setup) {
  dt_s_ = setup.period_s;
  payload_channel_.state = control::PayloadState{};
  payload_channel_.applied_wrench = control::Wrench{};
  for (int i = 0; i < 6; ++i) x_[i] = setup.signals.add(std::string("payload_") + kPose[i]);
  for (int i = 0; i < 3; ++i)
    v_[i] = setup.signals.add(std::string("payload_v_") + kXyz[i] + "_mps");
}

rt::Status HilPayloadTask::step(const rt::CycleTime&) noexcept {
  // The grip sits at the centre of mass: the measured force and torque act there unchanged.
  payload_channel_.applied_wrench.force_W_N = channels_.measured_wrench_W_N.head<3>();
  payload_channel_.applied_wrench.torque_W_Nm = channels_.measured_wrench_W_N.tail<3>();
  control::step_payload(model_, payload_channel_.state, payload_channel_.applied_wrench, dt_s_);
  const Pose6 x = control::pose6_of(payload_channel_.state);
  for (int i = 0; i < 6; ++i) *x_[i] = x(i);
  write3(v_, payload_channel_.state.v_WB_W_mps);
  return rt::Status::kOk;
}

// ----------------------------------------------------------------------------- metrics
void TeleopMetricsTask::configure(rt::TaskSetup& setup) { dt_s_ = setup.period_s; }

rt::Status TeleopMetricsTask::step(const rt::CycleTime& time) noexcept {
  const control::SlaveArmLawIn& in = channels_.law_in;
  const double force_N = in.measured_wrench_W_N.head<3>().norm();
  max_force_N_ = std::max(max_force_N_, force_N);
  sum_force_sq_ += force_N * force_N;
  const double position_error_m =
      (in.virtual_pose_delayed_W.head<3>() - in.slave_pose_W.head<3>()).norm();
  max_position_error_m_ = std::max(max_position_error_m_, position_error_m);
  sum_position_error_sq_ += position_error_m * position_error_m;
  const Eigen::Vector3d force_error =
      in.measured_wrench_W_N.head<3>() - channels_.on_orbit.virtual_force_W_N.head<3>();
  sum_force_error_N_ += force_error.norm();
  sum_force_bias_N_ += force_error(0);
  max_virtual_force_N_ =
      std::max(max_virtual_force_N_, channels_.earth.arm.contact_force_N.head<3>().norm());
  ++samples_;

  if (config_.momentum_check) {
    const double v_r = channels_.law.reference_velocity_mps(0);
    const double t = time.time_s;
    const bool in_window = t >= config_.window_start_s - 1e-9 && t < config_.window_end_s - 1e-9;
    if (in_window) {
      if (!window_started_) {
        window_started_ = true;
        reference_before_mps_ = reference_previous_mps_;
        payload_momentum_start_Ns_ = payload_momentum_previous_Ns_;  // before this cycle's step
      }
      impulse_Ns_ += in.measured_wrench_W_N(0) * dt_s_;
      reference_end_mps_ = v_r;
      payload_momentum_end_Ns_ = mass_kg_ * payload_channel_.state.v_WB_W_mps(0);
      const double band = config_.settle_band * std::abs(v_r - reference_before_mps_);
      if (std::abs(in.slave_velocity_W_mps(0) - v_r) > band) {
        last_outside_s_ = t;
        impulse_at_settle_Ns_ = impulse_Ns_;
      }
    }
    reference_previous_mps_ = v_r;
    payload_momentum_previous_Ns_ = mass_kg_ * payload_channel_.state.v_WB_W_mps(0);
  }
  return rt::Status::kOk;
}

void TeleopMetricsTask::report(rt::Metrics& metrics) const {
  const double n = samples_ > 0 ? static_cast<double>(samples_) : 1.0;
  metrics.set("max_force_N", max_force_N_);
  metrics.set("force_mse_N2", sum_force_sq_ / n);
  metrics.set("max_position_error_m", max_position_error_m_);
  metrics.set("mean_force_error_N", sum_force_error_N_ / n);
  metrics.set("mean_force_bias_N", sum_force_bias_N_ / n);
  metrics.set("position_error_rms_m", std::sqrt(sum_position_error_sq_ / n));
  metrics.set("max_virtual_force_N", max_virtual_force_N_);
  if (config_.momentum_check) {
    metrics.set("momentum_required_Ns", mass_kg_ * (reference_end_mps_ - reference_before_mps_));
    metrics.set("impulse_measured_Ns", impulse_Ns_);
    // Settled from the first cycle after the last one outside the band.
    const double settle_s =
        last_outside_s_ < 0.0 ? 0.0 : last_outside_s_ + dt_s_ - config_.window_start_s;
    metrics.set("settle_time_s", settle_s);
    metrics.set("impulse_to_settle_Ns", impulse_at_settle_Ns_);
    metrics.set("payload_momentum_change_Ns",
                payload_momentum_end_Ns_ - payload_momentum_start_Ns_);
  }
}

}  // namespace moth::hil
