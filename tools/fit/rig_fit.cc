#include "tools/fit/rig_fit.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>
#include <limits>
#include <thread>

#include "hil/catalog/catalog.h"
#include "hil/config/reader.h"
#include "hil/config/slave_rig_reader.h"
#include "hil/scenario/runner.h"
#include "rt/core/state_machine.h"
#include "tools/fit/rig_parameters.h"
#include "tools/fit/scenario_variant.h"

namespace moth::tools::fit {
namespace {

// A failed evaluation still has to rank below every real one without breaking the simplex.
constexpr double kFailedResidual = 1e12;

plant::SlaveRigModel read_rig_file(const std::string& path) {
  hil::config::Document doc = hil::config::Document::load(path);
  hil::config::Map root = doc.root();
  plant::SlaveRigModel model = hil::config::read_slave_rig(root, doc);
  root.done();
  doc.throw_if_errors();
  return model;
}

double value_of(const Evaluation& e, const MetricRef& ref) {
  const auto s = e.metrics.find(ref.scenario);
  if (s == e.metrics.end()) return std::numeric_limits<double>::quiet_NaN();
  const auto m = s->second.find(ref.metric);
  if (m == s->second.end()) return std::numeric_limits<double>::quiet_NaN();
  return m->second;
}

// Search coordinate of a physical value, and back.
double to_search(const FreeParameter& p, double v) { return p.log_scale ? std::log(v) : v; }
double from_search(const FreeParameter& p, double s) { return p.log_scale ? std::exp(s) : s; }

std::string fmt(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.5g", v);
  return b;
}

}  // namespace

RigFit::RigFit(FitConfig config, int jobs) : config_(std::move(config)), jobs_(std::max(1, jobs)) {
  base_rig_ = read_rig_file(config_.base_rig);
  for (const auto& s : config_.scenarios) scenario_rigs_.push_back(scenario_slave_rig(s.path));
}

plant::SlaveRigModel RigFit::fitted_rig(const std::vector<double>& values) const {
  plant::SlaveRigModel rig = base_rig_;
  for (std::size_t i = 0; i < config_.parameters.size(); ++i) {
    const FreeParameter& p = config_.parameters[i];
    set_rig_parameter(rig, p.key, p.axes, values[i]);
  }
  return rig;
}

Evaluation RigFit::evaluate(const std::vector<double>& values) const {
  return evaluate_with(&values);
}
Evaluation RigFit::evaluate_today() const { return evaluate_with(nullptr); }

Evaluation RigFit::evaluate_with(const std::vector<double>* values) const {
  Evaluation e;
  if (values != nullptr) e.parameters = *values;
  const std::size_t n = config_.scenarios.size();
  std::vector<std::map<std::string, double>> metrics(n);
  std::vector<std::string> failures(n);
  // Each scenario is its own executive and model data: runs are independent, and the result of
  // a stepped run does not depend on which thread runs it.
  auto run_one = [&](std::size_t i) {
    try {
      const ScenarioEntry& entry = config_.scenarios[i];
      hil::Scenario scenario;
      if (values == nullptr) {
        scenario = hil::load_scenario(entry.path);
      } else {
        plant::SlaveRigModel rig = scenario_rigs_[i];
        for (std::size_t k = 0; k < config_.parameters.size(); ++k) {
          const FreeParameter& p = config_.parameters[k];
          set_rig_parameter(rig, p.key, p.axes, (*values)[k]);
        }
        scenario = load_with_slave_rig(entry.path, rig);
      }
      hil::RunOptions options;
      options.clock = rt::ClockKind::kStepped;
      const hil::RunOutcome out = hil::run_scenario(scenario, options);
      if (out.result.state != rt::State::kStopped || !out.result.fault.empty()) {
        failures[i] = entry.key + ": the run ended in a fault: " + out.result.fault;
      }
      for (const auto& [key, v] : out.metrics.entries()) metrics[i][key] = v;
    } catch (const std::exception& ex) {
      failures[i] = config_.scenarios[i].key + ": " + ex.what();
    }
  };
  std::size_t next = 0;
  while (next < n) {
    std::vector<std::thread> workers;
    for (int j = 0; j < jobs_ && next < n; ++j) workers.emplace_back(run_one, next++);
    for (auto& w : workers) w.join();
  }
  for (std::size_t i = 0; i < n; ++i) {
    e.metrics[config_.scenarios[i].key] = std::move(metrics[i]);
    if (!failures[i].empty()) e.failure += (e.failure.empty() ? "" : "; ") + failures[i];
  }
  score(e);
  return e;
}

void RigFit::score(Evaluation& e) const {
  e.residual = 0.0;
  for (const Figure& f : config_.figures) {
    const double v = value_of(e, f.value);
    const double rel = (v - f.thesis) / f.thesis;
    e.figure_values.push_back(v);
    e.figure_terms.push_back(f.weight * rel * rel);
  }
  for (const Relation& r : config_.relations) {
    const double left = value_of(e, r.left);
    const double right = r.right_is_number ? r.right_number : value_of(e, r.right);
    const double scale = std::max(std::abs(right), std::numeric_limits<double>::min());
    double broken = 0.0;  // relative to the right side
    switch (r.op) {
      case RelationOp::kAtMost:
        broken = std::max(0.0, (left - right) / scale);
        break;
      case RelationOp::kAtLeast:
        broken = std::max(0.0, (right - left) / scale);
        break;
      case RelationOp::kWithin:
        broken = std::max(0.0, std::abs(left - right) / scale - r.tolerance);
        break;
    }
    e.relation_left.push_back(left);
    e.relation_right.push_back(right);
    e.relation_holds.push_back(std::isfinite(left) && std::isfinite(right) && broken == 0.0);
    e.relation_terms.push_back(r.weight * broken * broken);
  }
  for (double t : e.figure_terms) e.residual += t;
  for (double t : e.relation_terms) e.residual += t;
  if (!e.failure.empty() || !std::isfinite(e.residual)) {
    if (e.failure.empty()) e.failure = "a figure's metric is missing or not finite";
    e.residual = kFailedResidual;
  }
}

FitResult RigFit::run(const Progress& progress) const {
  FitResult result;
  result.today = evaluate_today();
  // A metric name no scenario reports is a mistake in the fit file: stop before searching.
  std::vector<std::string> missing;
  auto check = [&](const MetricRef& ref) {
    const auto s = result.today.metrics.find(ref.scenario);
    if (s != result.today.metrics.end() && s->second.count(ref.metric) == 0) {
      missing.push_back(config_.file + ": " + ref.text() + ": scenario '" + ref.scenario +
                        "' reports no metric '" + ref.metric + "'");
    }
  };
  for (const Figure& f : config_.figures) check(f.value);
  for (const Relation& r : config_.relations) {
    check(r.left);
    if (!r.right_is_number) check(r.right);
  }
  if (!missing.empty()) throw hil::config::ConfigError(missing);

  const std::size_t n = config_.parameters.size();
  std::vector<double> start(n), lower(n), upper(n);
  for (std::size_t i = 0; i < n; ++i) {
    const FreeParameter& p = config_.parameters[i];
    start[i] = to_search(p, p.start);
    lower[i] = to_search(p, p.min);
    upper[i] = to_search(p, p.max);
  }
  std::vector<double> physical(n);
  std::size_t count = 0;
  bool have_best = false;
  Evaluation best;
  auto objective = [&](const std::vector<double>& s) {
    for (std::size_t i = 0; i < n; ++i) physical[i] = from_search(config_.parameters[i], s[i]);
    Evaluation e = evaluate(physical);
    ++count;
    if (count == 1) result.start = e;
    if (!have_best || e.residual < best.residual) {
      best = e;
      have_best = true;
    }
    if (progress) progress(count, e, best);
    return e.residual;
  };
  result.search = minimize_in_box(objective, start, lower, upper, config_.search);
  for (std::size_t i = 0; i < n; ++i) {
    result.search.x[i] = from_search(config_.parameters[i], result.search.x[i]);
  }
  result.fitted = best;
  return result;
}

std::vector<std::string> fit_report_lines(const FitConfig& config, const FitResult& r,
                                          bool with_today) {
  std::vector<std::string> out;
  out.push_back("Fitted by `moth fit " + config.file + "`: " + config.description);
  out.push_back("Search: NLopt Nelder-Mead, " + std::to_string(r.search.evaluations) +
                " evaluations, " + r.search.stop_reason + "; residual " + fmt(r.fitted.residual) +
                " (start " + fmt(r.start.residual) + ")" +
                (with_today ? ", today's files " + fmt(r.today.residual) : std::string()));
  out.push_back("");
  out.push_back("Free parameters (fitted, start, bounds):");
  for (std::size_t i = 0; i < config.parameters.size(); ++i) {
    const FreeParameter& p = config.parameters[i];
    out.push_back("  " + p.name + " (" + p.key + "): " + fmt(r.fitted.parameters[i]) + ", start " +
                  fmt(p.start) + ", [" + fmt(p.min) + ", " + fmt(p.max) + "]" +
                  (p.log_scale ? " log" : ""));
  }
  out.push_back("");
  out.push_back(
      with_today ? "Figures: thesis | fitted (diff) | today's files (diff) | residual term, weight:"
                 : "Figures: thesis | fitted (diff) | residual term, weight:");
  for (std::size_t i = 0; i < config.figures.size(); ++i) {
    const Figure& f = config.figures[i];
    auto diff = [&](double v) {
      char b[24];
      std::snprintf(b, sizeof b, "%+.1f %%", 100.0 * (v - f.thesis) / f.thesis);
      return std::string(b);
    };
    const double fitted = r.fitted.figure_values[i];
    std::string line =
        "  " + f.name + ": " + fmt(f.thesis) + " | " + fmt(fitted) + " (" + diff(fitted) + ")";
    if (with_today) {
      const double today = r.today.figure_values[i];
      line += " | " + fmt(today) + " (" + diff(today) + ")";
    }
    out.push_back(line + " | " + fmt(r.fitted.figure_terms[i]) + ", w " + fmt(f.weight));
  }
  out.push_back("");
  out.push_back(with_today ? "Criteria (fitted | today's files):" : "Criteria (fitted):");
  for (std::size_t i = 0; i < config.relations.size(); ++i) {
    const Relation& rel = config.relations[i];
    const char* op = rel.op == RelationOp::kAtMost    ? "<="
                     : rel.op == RelationOp::kAtLeast ? ">="
                                                      : "~";
    auto side = [&](const Evaluation& e) {
      return fmt(e.relation_left[i]) + " " + op + " " + fmt(e.relation_right[i]) +
             (e.relation_holds[i] ? " holds" : " BROKEN");
    };
    out.push_back("  " + rel.name + ": " + side(r.fitted) +
                  (with_today ? " | " + side(r.today) : std::string()));
  }
  return out;
}

}  // namespace moth::tools::fit
