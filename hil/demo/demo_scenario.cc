#include "hil/demo/demo_scenario.h"

#include <cmath>
#include <memory>
#include <numbers>

#include "rt/core/cycle_clock.h"

namespace moth::hil {
namespace {

struct DemoModel {
  double mass_kg = 2.0;
  double damping_Ns_per_m = 0.5;
  double kp_N_per_m = 400.0;
  double kd_Ns_per_m = 40.0;
  double amplitude_m = 0.1;
  double frequency_hz = 0.5;
  double busy_us = 0.0;
  double fault_at_s = -1.0;      // < 0: never
  double rest_speed_mps = 1e-3;  // the safe stop is done below this speed
};

// Signals shared by the three tasks, written in task order each cycle.
struct DemoChannel {
  double x_ref_m = 0.0;
  double v_ref_mps = 0.0;
  double force_N = 0.0;
  double x_m = 0.0;
  double v_mps = 0.0;
};

class ReferenceTask final : public rt::Task {
 public:
  ReferenceTask(const DemoModel& model, DemoChannel& channel) : model_(model), channel_(channel) {}
  const char* name() const noexcept override { return "reference"; }
  void configure(rt::TaskSetup& setup) override {
    x_ref_ = setup.signals.add("x_ref_m");
    v_ref_ = setup.signals.add("v_ref_mps");
  }
  rt::Status step(const rt::CycleTime& t) noexcept override {
    const double w = 2.0 * std::numbers::pi * model_.frequency_hz;
    channel_.x_ref_m = model_.amplitude_m * std::sin(w * t.time_s);
    channel_.v_ref_mps = model_.amplitude_m * w * std::cos(w * t.time_s);
    publish();
    return rt::Status::kOk;
  }
  // Safe stop: hold where the mass is now, with zero reference speed. The plant says when the
  // mass is at rest.
  rt::StopProgress stopping_step(const rt::CycleTime&) noexcept override {
    if (!holding_) {
      holding_ = true;
      hold_m_ = channel_.x_m;
    }
    channel_.x_ref_m = hold_m_;
    channel_.v_ref_mps = 0.0;
    publish();
    return rt::StopProgress::kDone;
  }

 private:
  void publish() noexcept {
    *x_ref_ = channel_.x_ref_m;
    *v_ref_ = channel_.v_ref_mps;
  }
  const DemoModel& model_;
  DemoChannel& channel_;
  double* x_ref_ = nullptr;
  double* v_ref_ = nullptr;
  bool holding_ = false;
  double hold_m_ = 0.0;
};

class ControllerTask final : public rt::Task {
 public:
  ControllerTask(const DemoModel& model, DemoChannel& channel) : model_(model), channel_(channel) {}
  const char* name() const noexcept override { return "controller"; }
  void configure(rt::TaskSetup& setup) override { force_ = setup.signals.add("force_N"); }
  rt::Status step(const rt::CycleTime& t) noexcept override {
    if (model_.fault_at_s >= 0.0 && t.time_s >= model_.fault_at_s) {
      fault_.set("injected fault (fault_at_s: %.3f)", model_.fault_at_s);
      return rt::Status::kFault;
    }
    compute();
    return rt::Status::kOk;
  }
  rt::StopProgress stopping_step(const rt::CycleTime&) noexcept override {
    compute();
    return rt::StopProgress::kDone;
  }

 private:
  void compute() noexcept {
    if (model_.busy_us > 0.0) {
      const std::int64_t until =
          rt::monotonic_now_ns() + static_cast<std::int64_t>(model_.busy_us * 1e3);
      while (rt::monotonic_now_ns() < until) {
      }
    }
    channel_.force_N = model_.kp_N_per_m * (channel_.x_ref_m - channel_.x_m) +
                       model_.kd_Ns_per_m * (channel_.v_ref_mps - channel_.v_mps);
    *force_ = channel_.force_N;
  }
  const DemoModel& model_;
  DemoChannel& channel_;
  double* force_ = nullptr;
};

class PlantTask final : public rt::Task {
 public:
  PlantTask(const DemoModel& model, DemoChannel& channel) : model_(model), channel_(channel) {}
  const char* name() const noexcept override { return "plant"; }
  [[nodiscard]] bool stands_in_for_hardware() const noexcept override { return true; }
  void configure(rt::TaskSetup& setup) override {
    dt_s_ = setup.period_s;
    x_ = setup.signals.add("x_m");
    v_ = setup.signals.add("v_mps");
    energy_ = setup.signals.add("kinetic_energy_J");
  }
  rt::Status step(const rt::CycleTime&) noexcept override {
    integrate();
    const double error = channel_.x_ref_m - channel_.x_m;
    sum_sq_error_ += error * error;
    max_abs_error_m_ = std::max(max_abs_error_m_, std::abs(error));
    ++samples_;
    return rt::Status::kOk;
  }
  rt::StopProgress stopping_step(const rt::CycleTime&) noexcept override {
    integrate();
    ++stopping_cycles_;
    return std::abs(channel_.v_mps) < model_.rest_speed_mps ? rt::StopProgress::kDone
                                                            : rt::StopProgress::kInProgress;
  }
  void report(rt::Metrics& metrics) const override {
    metrics.set("tracking_rms_m",
                samples_ ? std::sqrt(sum_sq_error_ / static_cast<double>(samples_)) : 0.0);
    metrics.set("tracking_max_error_m", max_abs_error_m_);
    metrics.set("final_speed_mps", channel_.v_mps);
    metrics.set("safe_stop_s", static_cast<double>(stopping_cycles_) * dt_s_);
  }

 private:
  // Semi-implicit Euler: symplectic, so the undamped oscillator's energy does not drift.
  void integrate() noexcept {
    const double a = (channel_.force_N - model_.damping_Ns_per_m * channel_.v_mps) / model_.mass_kg;
    channel_.v_mps += a * dt_s_;
    channel_.x_m += channel_.v_mps * dt_s_;
    *x_ = channel_.x_m;
    *v_ = channel_.v_mps;
    *energy_ = 0.5 * model_.mass_kg * channel_.v_mps * channel_.v_mps;
  }
  const DemoModel& model_;
  DemoChannel& channel_;
  double dt_s_ = 0.001;
  double* x_ = nullptr;
  double* v_ = nullptr;
  double* energy_ = nullptr;
  double sum_sq_error_ = 0.0;
  double max_abs_error_m_ = 0.0;
  std::uint64_t samples_ = 0;
  std::uint64_t stopping_cycles_ = 0;
};

}  // namespace

void build_demo_scenario(config::Map& root, const config::Document& /*doc*/, Scenario& out) {
  using config::Range;
  auto model = std::make_shared<DemoModel>();
  if (auto p = root.map_if("plant")) {
    model->mass_kg = p->number_or("mass_kg", model->mass_kg, Range::positive());
    model->damping_Ns_per_m =
        p->number_or("damping_Ns_per_m", model->damping_Ns_per_m, Range::non_negative());
    p->done();
  }
  if (auto c = root.map_if("controller")) {
    model->kp_N_per_m = c->number_or("kp_N_per_m", model->kp_N_per_m, Range::non_negative());
    model->kd_Ns_per_m = c->number_or("kd_Ns_per_m", model->kd_Ns_per_m, Range::non_negative());
    c->done();
  }
  if (auto r = root.map_if("reference")) {
    model->amplitude_m = r->number_or("amplitude_m", model->amplitude_m, Range::any());
    model->frequency_hz = r->number_or("frequency_hz", model->frequency_hz, Range::non_negative());
    r->done();
  }
  if (auto l = root.map_if("load")) {
    model->busy_us = l->number_or("busy_us", 0.0, Range::closed(0.0, 1e5));
    l->done();
  }
  model->fault_at_s = root.number_or("fault_at_s", -1.0, Range::any());

  auto channel = std::make_shared<DemoChannel>();
  out.tasks.push_back(std::make_unique<ReferenceTask>(*model, *channel));
  out.tasks.push_back(std::make_unique<ControllerTask>(*model, *channel));
  out.tasks.push_back(std::make_unique<PlantTask>(*model, *channel));
  out.shared.push_back(model);
  out.shared.push_back(channel);
}

}  // namespace moth::hil
