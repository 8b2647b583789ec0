// kind: table_calibration — identification of the tables' response delay.
//
//   tables: {file: ../rig/tables.yaml}      # read by the rig back-end (rig: {backend: ...})
//   excitation: {amplitude_m: 0.002, f_start_hz: 0.2, f_end_hz: 8, sweep_s: 20, settle_s: 1}
//   measurement_noise_m: 1.0e-6             # seeded white noise on the recorded actual pose
//   seed: 1
//   fit: {max_delay_ms: 60, denominator_order: 2, numerator_taps: 3}
//   write_delay_to: ../rig/table-delay.yaml # optional, relative to this file
//
// Timeline: settle, chirp on x (the X-Y table), settle, chirp on z (the HEXA), settle. The chirp
// is linear in frequency with a cosine taper over its first and last 10 % so the command starts
// and ends at rest (no speed step). Each sweep records commanded and measured actual, and
// report() fits them (control/dtc/delay_identification.h). It runs on any rig back-end: it
// needs only the commanded and the measured pose. The comparison with the tables' true delay
// (true_delay_s, delay_error_percent and their hexa_ twins) is made only when the back-end has
// ground truth (a simulator).
#include <cmath>
#include <memory>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "control/dtc/delay_identification.h"
#include "hil/config/table_delay_file.h"
#include "hil/space/rig_backend_factory.h"
#include "hil/space/rig_identity.h"
#include "hil/space/rig_interface.h"
#include "hil/space/rig_tasks.h"
#include "hil/space/space_scenarios.h"

namespace moth::hil {
namespace {

struct CalibrationModel {
  double amplitude_m{0.002};
  double f_start_hz{0.2};
  double f_end_hz{8.0};
  double sweep_s{20.0};
  double settle_s{1.0};
  double noise_m{1e-6};
  unsigned seed{1};
  double max_delay_ms{60.0};  // transport delays scanned: 0 .. max_delay_ms
  control::DelayFitOptions fit;
  std::string write_delay_to;  // resolved; empty: do not write
  std::string scenario_file;
  RigIdentity rig;  // recorded with the delay (rig_identity.h)
};

// Which axis the excitation drives at time t: 0 (x), 2 (z), or -1 (settling), and the offset.
struct Excitation {
  int axis{-1};
  double offset_m{};
  long sample{-1};  // index within the sweep
};

Excitation excitation_at(const CalibrationModel& m, double t, double period_s) {
  Excitation e;
  const double t1 = m.settle_s;
  const double t2 = t1 + m.sweep_s + m.settle_s;
  double local = -1.0;
  if (t >= t1 && t < t1 + m.sweep_s) {
    e.axis = 0;
    local = t - t1;
  } else if (t >= t2 && t < t2 + m.sweep_s) {
    e.axis = 2;
    local = t - t2;
  }
  if (e.axis < 0) return e;
  const double rate = (m.f_end_hz - m.f_start_hz) / m.sweep_s;
  const double phase = 2 * std::numbers::pi * (m.f_start_hz * local + 0.5 * rate * local * local);
  const double taper_s = 0.1 * m.sweep_s;
  double taper = 1.0;
  if (local < taper_s) taper = 0.5 * (1 - std::cos(std::numbers::pi * local / taper_s));
  if (local > m.sweep_s - taper_s)
    taper = 0.5 * (1 - std::cos(std::numbers::pi * (m.sweep_s - local) / taper_s));
  e.offset_m = m.amplitude_m * taper * std::sin(phase);
  e.sample = std::lround(local / period_s);
  return e;
}

class ExcitationTask final : public rt::Task {
 public:
  ExcitationTask(const CalibrationModel& model, TableChannel& table_channel)
      : model_(model), table_channel_(table_channel) {}
  const char* name() const noexcept override { return "excitation"; }
  void configure(rt::TaskSetup& setup) override { period_s_ = setup.period_s; }
  rt::Status step(const rt::CycleTime& time) noexcept override {
    // The command is for the end of this cycle (time + period), the servo's convention.
    const Excitation e = excitation_at(model_, time.time_s + period_s_, period_s_);
    table_channel_.command_pose_in_rig.setZero();
    if (e.axis >= 0) table_channel_.command_pose_in_rig(e.axis) = e.offset_m;
    return rt::Status::kOk;
  }

 private:
  const CalibrationModel& model_;
  TableChannel& table_channel_;
  double period_s_{0.001};
};

class CalibrationRecorderTask final : public rt::Task {
 public:
  // `truth` null: no comparison with the true delay (a back-end without ground truth).
  CalibrationRecorderTask(const CalibrationModel& model, const TableChannel& table_channel,
                          const RigGroundTruth* truth)
      : model_(model),
        table_channel_(table_channel),
        truth_(truth),
        rng_(model.seed),
        noise_(0.0, model.noise_m) {}
  const char* name() const noexcept override { return "calibration"; }

  void configure(rt::TaskSetup& setup) override {
    period_s_ = setup.period_s;
    const std::size_t n = static_cast<std::size_t>(std::lround(model_.sweep_s / period_s_)) + 1;
    for (int i = 0; i < 2; ++i) {
      commanded_[i].assign(n, 0.0);
      measured_[i].assign(n, 0.0);
      count_[i] = 0;
    }
    measured_signal_ = setup.signals.add("table_measured_m");
  }

  rt::Status step(const rt::CycleTime& time) noexcept override {
    const Excitation e = excitation_at(model_, time.time_s + period_s_, period_s_);
    double measured = 0.0;
    if (e.axis >= 0) {
      const int slot = e.axis == 0 ? 0 : 1;
      measured =
          table_channel_.actual_pose_in_rig(e.axis) + (model_.noise_m > 0.0 ? noise_(rng_) : 0.0);
      std::size_t& count = count_[slot];
      if (count < commanded_[slot].size()) {  // a longer run than the file's: keep the first
        commanded_[slot][count] = table_channel_.command_pose_in_rig(e.axis);
        measured_[slot][count] = measured;
        ++count;
      }
    }
    *measured_signal_ = measured;
    return rt::Status::kOk;
  }

  void report(rt::Metrics& metrics) const override {
    const double truth[2] = {truth_ != nullptr ? truth_->xy_delay_s : 0.0,
                             truth_ != nullptr ? truth_->hexa_delay_s : 0.0};
    const char* prefix[2] = {"", "hexa_"};
    control::DelayFit fits[2];
    bool ok[2] = {false, false};
    for (int i = 0; i < 2; ++i) {
      if (count_[i] < commanded_[i].size() / 2) continue;  // run too short for this sweep
      const std::vector<double> u(commanded_[i].begin(), commanded_[i].begin() + count_[i]);
      const std::vector<double> y(measured_[i].begin(), measured_[i].begin() + count_[i]);
      fits[i] = control::identify_delay(u, y, period_s_, model_.fit);
      ok[i] = true;
      const std::string p = prefix[i];
      metrics.set("identified_" + p + "delay_s", fits[i].delay_s);
      if (truth_ != nullptr) {
        metrics.set("true_" + p + "delay_s", truth[i]);
        metrics.set(p + "delay_error_percent", 100.0 * (fits[i].delay_s - truth[i]) / truth[i]);
      }
      metrics.set(p + "fit_percent", fits[i].fit_percent);
      metrics.set(p + "transport_samples", fits[i].transport_samples);
    }
    if (ok[0] && ok[1] && !model_.write_delay_to.empty()) {
      config::TableDelayRecord record;
      record.xy_delay_s = fits[0].delay_s;
      record.hexa_delay_s = fits[1].delay_s;
      record.identified_by = model_.scenario_file;
      record.xy_fit_percent = fits[0].fit_percent;
      record.hexa_fit_percent = fits[1].fit_percent;
      stamp_rig(model_.rig, record);
      config::write_table_delay_file(model_.write_delay_to, record);
    }
  }

 private:
  const CalibrationModel& model_;
  const TableChannel& table_channel_;
  const RigGroundTruth* truth_;
  double period_s_{0.001};
  std::vector<double> commanded_[2];  // 0: x (X-Y table), 1: z (HEXA)
  std::vector<double> measured_[2];
  std::size_t count_[2]{};
  std::mt19937 rng_;
  std::normal_distribution<double> noise_;
  double* measured_signal_{};
};

}  // namespace

void build_table_calibration_scenario(config::Map& root, const config::Document& doc,
                                      Scenario& out) {
  using config::Range;
  auto model = std::make_shared<CalibrationModel>();
  model->scenario_file = doc.file();
  const std::size_t errors_before = root.error_count();
  std::shared_ptr<RigBackend> rig = make_rig_backend(root, doc, RigBackendRequest{});
  if (auto e = root.map_if("excitation")) {
    const std::size_t before = e->error_count();
    model->amplitude_m = e->number_or("amplitude_m", model->amplitude_m, Range::closed(1e-6, 0.05));
    model->f_start_hz = e->number_or("f_start_hz", model->f_start_hz, Range::positive());
    model->f_end_hz = e->number_or("f_end_hz", model->f_end_hz, Range::positive());
    model->sweep_s = e->number_or("sweep_s", model->sweep_s, Range::closed(1.0, 600.0));
    model->settle_s = e->number_or("settle_s", model->settle_s, Range::closed(0.1, 60.0));
    if (e->error_count() == before && model->f_end_hz <= model->f_start_hz) {
      e->where("f_end_hz").error("expected f_end_hz > f_start_hz");
    }
    e->done();
  }
  model->noise_m = root.number_or("measurement_noise_m", model->noise_m, Range::closed(0.0, 1e-3));
  model->seed = static_cast<unsigned>(root.integer_or("seed", model->seed, 0, 0xffffffffL));
  if (auto f = root.map_if("fit")) {
    model->max_delay_ms =
        f->number_or("max_delay_ms", model->max_delay_ms, Range::closed(0.0, 500.0));
    model->fit.denominator_order =
        static_cast<int>(f->integer_or("denominator_order", model->fit.denominator_order, 0, 4));
    model->fit.numerator_taps =
        static_cast<int>(f->integer_or("numerator_taps", model->fit.numerator_taps, 1, 6));
    f->done();
  }
  model->fit.max_delay_samples = static_cast<int>(
      std::ceil(model->max_delay_ms * 1e-3 * 1e9 / static_cast<double>(out.executive.period_ns)));
  if (root.has("write_delay_to")) {
    const std::string written = root.string("write_delay_to");
    if (!written.empty()) model->write_delay_to = doc.resolve(written);
  }
  // The cross-field checks below need every input read without an error (no cascade).
  if (root.error_count() != errors_before) return;

  const double needed_s = 3 * model->settle_s + 2 * model->sweep_s;
  // duration_s is 0 when the common keys rejected it (reported there, once).
  if (out.executive.duration_s > 0.0 && out.executive.duration_s < needed_s) {
    root.where("duration_s")
        .error("expected at least " + std::to_string(needed_s) +
               " s (3 settles + 2 sweeps of the excitation)");
  }
  // Peak speed of the chirp (amplitude * 2 pi f_end, plus the taper) must be inside the limits
  // that the servo enforces; say so here rather than fault at the end of a sweep.
  const double peak_speed = model->amplitude_m * 2 * std::numbers::pi * model->f_end_hz * 1.1;
  const control::PoseRate6& max_rate = rig->limits().table_max_rate_in_rig;
  if (peak_speed > max_rate(0) || peak_speed > max_rate(2)) {
    root.where("excitation")
        .error("peak chirp speed ~" + std::to_string(peak_speed) +
               " m/s exceeds a table speed limit; lower amplitude_m or f_end_hz");
  }
  if (doc.has_errors()) return;
  model->rig = rig_identity(*rig, static_cast<double>(out.executive.period_ns) * 1e-9);

  auto table_channel = std::make_shared<TableChannel>();
  out.tasks.push_back(std::make_unique<ExcitationTask>(*model, *table_channel));
  out.tasks.push_back(
      std::make_unique<RigInterfaceTask>(*rig, *table_channel, control::Pose6::Zero()));
  out.tasks.push_back(
      std::make_unique<CalibrationRecorderTask>(*model, *table_channel, rig->ground_truth()));
  out.shared.push_back(model);
  out.shared.push_back(rig);
  out.shared.push_back(table_channel);
}

}  // namespace moth::hil
