// kind: cor_collision — the payload thrown against a stiff undamped contact through the tables.
//
//   payload: {mass_kg: 300, inertia_kgm2: [...]}   # or {file: ../payloads/...}
//   tables:  {file: ../rig/tables.yaml}  # read by the rig back-end (rig: {backend: simulated})
//   contact: {axis: x, natural_frequency_hz: 3, gap_m: 0.01}   # or stiffness_N_per_m
//   throw_speed_mps: 0.05
//   compensation: {mode: off}        # or {mode: predict, delay_from: ../rig/table-delay.yaml}
//
// The loop (task order): the contact spring pushes on the grip where the tables *actually* are
// (the F/T reading, ideal here: no bias or noise, so the CoR measures the delay alone) -> the
// payload integrates that wrench -> the table command (compensated or not) -> the rig interface
// (the tables, behind the scenario's rig back-end). The contact is a virtual environment on the
// tables' measured pose, so it runs on any back-end; cor_predicted needs the tables' true delay,
// which only a simulated back-end knows (require_ground_truth).
// With no table delay the loop's own sampling adds no energy (semi-implicit Euler, see
// control/payload/payload_dynamics.h), so cor_ideal = 1 for an undamped contact. With the
// response delay tau the measured force lags the motion by tau, a negative damping k*tau, and
// the CoR becomes exp(pi*wn*tau/2) (control/dtc/README.md, "Table response delay and the CoR").
#include <cmath>
#include <memory>
#include <numbers>
#include <string>

#include "control/math/pose6.h"
#include "hil/config/compensation_reader.h"
#include "hil/config/payload_reader.h"
#include "hil/space/rig_backend_factory.h"
#include "hil/space/rig_identity.h"
#include "hil/space/rig_interface.h"
#include "hil/space/rig_tasks.h"
#include "hil/space/space_scenarios.h"

namespace moth::hil {
namespace {

struct CorModel {
  control::PayloadModel payload;
  control::DelayCompensationModel compensation;
  int axis{0};  // 0 x, 1 y, 2 z
  double stiffness_N_per_m{};
  double gap_m{0.01};
  double throw_speed_mps{0.05};
};

// The rig's stiff environment: a one-sided undamped spring at wall = home + gap along the axis.
class ContactTask final : public rt::Task {
 public:
  ContactTask(const CorModel& model, const TableChannel& table_channel,
              PayloadChannel& payload_channel)
      : model_(model), table_channel_(table_channel), payload_channel_(payload_channel) {}
  const char* name() const noexcept override { return "contact"; }
  void configure(rt::TaskSetup& setup) override {
    force_ = setup.signals.add("f_s_N");
    penetration_ = setup.signals.add("penetration_m");
  }
  rt::Status step(const rt::CycleTime&) noexcept override {
    const double penetration = table_channel_.actual_pose_in_rig(model_.axis) - model_.gap_m;
    const double force = penetration > 0.0 ? -model_.stiffness_N_per_m * penetration : 0.0;
    payload_channel_.applied_wrench.force_W_N.setZero();
    payload_channel_.applied_wrench.torque_W_Nm.setZero();
    payload_channel_.applied_wrench.force_W_N(model_.axis) = force;
    *force_ = force;
    *penetration_ = std::max(penetration, 0.0);
    return rt::Status::kOk;
  }

 private:
  const CorModel& model_;
  const TableChannel& table_channel_;
  PayloadChannel& payload_channel_;
  double* force_{};
  double* penetration_{};
};

class PayloadTask final : public rt::Task {
 public:
  PayloadTask(const CorModel& model, PayloadChannel& channel)
      : model_(model), payload_channel_(channel) {}
  const char* name() const noexcept override { return "payload"; }
  void configure(rt::TaskSetup& setup) override {
    dt_s_ = setup.period_s;
    payload_channel_.state = control::PayloadState{};
    payload_channel_.state.v_WB_W_mps(model_.axis) = model_.throw_speed_mps;
    x_ = setup.signals.add("x_t_m");
    v_ = setup.signals.add("v_t_mps");
  }
  rt::Status step(const rt::CycleTime&) noexcept override {
    control::step_payload(model_.payload, payload_channel_.state, payload_channel_.applied_wrench,
                          dt_s_);
    *x_ = payload_channel_.state.p_WB_m(model_.axis);
    *v_ = payload_channel_.state.v_WB_W_mps(model_.axis);
    return rt::Status::kOk;
  }

 private:
  const CorModel& model_;
  PayloadChannel& payload_channel_;
  double dt_s_{0.001};
  double* x_{};
  double* v_{};
};

// Measures the CoR: v_in just before the first contact force, v_out once it has ended.
class CorMonitorTask final : public rt::Task {
 public:
  CorMonitorTask(const CorModel& model, const PayloadChannel& payload_channel,
                 const RigGroundTruth& truth)
      : model_(model), payload_channel_(payload_channel), truth_(truth) {}
  const char* name() const noexcept override { return "cor_monitor"; }
  void configure(rt::TaskSetup& setup) override { dt_s_ = setup.period_s; }
  rt::Status start(const rt::CycleTime&) noexcept override {
    v_prev_ = payload_channel_.state.v_WB_W_mps(model_.axis);
    return rt::Status::kOk;
  }
  rt::Status step(const rt::CycleTime&) noexcept override {
    const double force = payload_channel_.applied_wrench.force_W_N(model_.axis);
    const double v = payload_channel_.state.v_WB_W_mps(model_.axis);
    const bool touching = force != 0.0;
    if (touching && !touching_prev_) {
      ++contacts_;
      if (contacts_ == 1) v_in_ = v_prev_;
    }
    if (touching) {
      contact_cycles_ += contacts_ == 1 ? 1 : 0;
      max_force_N_ = std::max(max_force_N_, std::abs(force));
    }
    if (!touching && contacts_ == 1) v_out_ = v;
    touching_prev_ = touching;
    v_prev_ = v;
    return rt::Status::kOk;
  }
  void report(rt::Metrics& metrics) const override {
    const double wn = std::sqrt(model_.stiffness_N_per_m / model_.payload.mass_kg);
    const double tau = model_.axis < 2 ? truth_.xy_delay_s : truth_.hexa_delay_s;
    const double predicted = std::exp(std::numbers::pi * wn * tau / 2.0);
    const double ideal = 1.0;  // undamped contact, no delay
    const bool complete = contacts_ >= 1 && !touching_prev_;
    const double cor = complete ? std::abs(v_out_) / std::abs(v_in_) : std::nan("");
    metrics.set("cor", cor);
    metrics.set("cor_predicted", predicted);
    metrics.set("cor_ideal", ideal);
    metrics.set("cor_vs_predicted_percent", 100.0 * (cor - predicted) / predicted);
    metrics.set("cor_vs_ideal_percent", 100.0 * (cor - ideal) / ideal);
    metrics.set("v_in_mps", v_in_);
    metrics.set("v_out_mps", v_out_);
    metrics.set("contacts", contacts_);
    metrics.set("contact_time_s", contact_cycles_ * dt_s_);
    metrics.set("contact_time_theory_s", std::numbers::pi / wn);
    metrics.set("max_force_N", max_force_N_);
    metrics.set("true_delay_s", tau);
    metrics.set("compensation_delay_s",
                model_.compensation.enabled
                    ? (model_.axis < 2 || model_.compensation.hexa_delay_s < 0.0
                           ? model_.compensation.delay_s
                           : model_.compensation.hexa_delay_s)
                    : 0.0);
    metrics.set("contact_natural_frequency_hz", wn / (2 * std::numbers::pi));
  }

 private:
  const CorModel& model_;
  const PayloadChannel& payload_channel_;
  const RigGroundTruth& truth_;  // the tables' true delay, for cor_predicted
  double dt_s_{0.001};
  double v_prev_{};
  double v_in_{};
  double v_out_{};
  bool touching_prev_{};
  int contacts_{};
  long contact_cycles_{};
  double max_force_N_{};
};

}  // namespace

void build_cor_collision_scenario(config::Map& root, const config::Document& doc, Scenario& out) {
  using config::Range;
  auto model = std::make_shared<CorModel>();
  config::Map payload = root.map("payload");
  model->payload = config::read_payload(payload, doc);
  payload.done();
  std::shared_ptr<RigBackend> rig = make_rig_backend(root, doc, RigBackendRequest{});
  const RigGroundTruth* truth =
      rig ? require_ground_truth(*rig, "cor_predicted", "the tables' true response delay", root)
          : nullptr;
  config::Map compensation = root.map("compensation");
  config::DelayFileRead delay_file;
  model->compensation = config::read_compensation(compensation, doc, &delay_file);
  compensation.done();
  if (rig && model->compensation.enabled && delay_file.present) {
    const double period_s = static_cast<double>(out.executive.period_ns) * 1e-9;
    check_delay_record(delay_file.record, delay_file.path, rig_identity(*rig, period_s), out);
  }

  config::Map contact = root.map("contact");
  const std::string axis = contact.choice_or("axis", "x", {"x", "y", "z"});
  model->axis = axis == "x" ? 0 : axis == "y" ? 1 : 2;
  const bool has_f = contact.has("natural_frequency_hz");
  const bool has_k = contact.has("stiffness_N_per_m");
  if (has_f && has_k) {
    contact.where("stiffness_N_per_m")
        .error("give natural_frequency_hz or stiffness_N_per_m, not both");
  } else if (!has_f && !has_k) {
    contact.missing("natural_frequency_hz", "or stiffness_N_per_m: the contact's stiffness");
  }
  if (has_f) {
    const double f = contact.number("natural_frequency_hz", Range::closed(0.01, 100.0));
    model->stiffness_N_per_m = model->payload.mass_kg * std::pow(2 * std::numbers::pi * f, 2);
  }
  if (has_k) model->stiffness_N_per_m = contact.number("stiffness_N_per_m", Range::positive());
  model->gap_m = contact.number_or("gap_m", model->gap_m, Range::positive());
  contact.done();
  model->throw_speed_mps =
      root.number_or("throw_speed_mps", model->throw_speed_mps, Range::closed(1e-4, 1.0));
  if (doc.has_errors()) return;  // the models may be half-read; load_scenario reports it all

  auto payload_channel = std::make_shared<PayloadChannel>();
  auto table_channel = std::make_shared<TableChannel>();
  out.tasks.push_back(std::make_unique<ContactTask>(*model, *table_channel, *payload_channel));
  out.tasks.push_back(std::make_unique<PayloadTask>(*model, *payload_channel));
  out.tasks.push_back(std::make_unique<TableCommandTask>(
      model->payload, model->compensation, *payload_channel, *table_channel,
      Eigen::Vector3d::Zero(), control::Pose6::Zero()));
  out.tasks.push_back(
      std::make_unique<RigInterfaceTask>(*rig, *table_channel, control::Pose6::Zero()));
  out.tasks.push_back(std::make_unique<CorMonitorTask>(*model, *payload_channel, *truth));
  out.shared.push_back(model);
  out.shared.push_back(rig);
  out.shared.push_back(payload_channel);
  out.shared.push_back(table_channel);
}

}  // namespace moth::hil
