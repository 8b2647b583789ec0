#pragma once
// The fit of the slave rig to published figures (fit_config.h): one evaluation runs every
// scenario of the fit (stepped, deterministic) with the free parameters set, reads the metrics
// and scores them:
//   residual = sum over figures   w_i ((value_i - thesis_i) / thesis_i)^2
//            + sum over relations w_j (how far it is broken, relative to its right side)^2
// so a figure 10 % off with weight 1 costs 0.01, and a broken criterion with weight 100 costs as
// much as a figure off by as many tens of percent as the relation is broken by percent.
// The search is NLopt's Nelder-Mead in the parameters' box (log scale where asked), from the
// config's start: same config, same evaluations, same result.
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "plant/rig/slave_rig.h"
#include "tools/fit/fit_config.h"

namespace moth::tools::fit {

struct Evaluation {
  std::vector<double> parameters;                                // in the config's order and units
  std::map<std::string, std::map<std::string, double>> metrics;  // scenario -> metric -> value
  std::vector<double> figure_values;
  std::vector<double> figure_terms;  // each figure's share of the residual
  std::vector<double> relation_left;
  std::vector<double> relation_right;
  std::vector<bool> relation_holds;
  std::vector<double> relation_terms;
  double residual = 0.0;
  std::string failure;  // a scenario that faulted or could not run: the residual is huge
};

struct FitResult {
  Evaluation today;   // the scenarios as their files are
  Evaluation start;   // the config's start point
  Evaluation fitted;  // the best point found
  MinimizerResult search;
};

class RigFit {
 public:
  // Reads every scenario's rig and the base rig; throws ConfigError on a bad file or a metric a
  // scenario does not report (checked on the first evaluation).
  RigFit(FitConfig config, int jobs);

  [[nodiscard]] const FitConfig& config() const noexcept { return config_; }

  // Runs the scenarios with the free parameters at `values` (config order, physical units).
  [[nodiscard]] Evaluation evaluate(const std::vector<double>& values) const;
  // Runs the scenarios as their files are.
  [[nodiscard]] Evaluation evaluate_today() const;

  // The base rig with the free parameters at `values`: what moth fit writes.
  [[nodiscard]] plant::SlaveRigModel fitted_rig(const std::vector<double>& values) const;

  // The search. `progress` is called after each evaluation (number, evaluation, best so far).
  using Progress = std::function<void(std::size_t, const Evaluation&, const Evaluation&)>;
  FitResult run(const Progress& progress) const;

 private:
  Evaluation evaluate_with(const std::vector<double>* values) const;
  void score(Evaluation& e) const;

  FitConfig config_;
  int jobs_;
  plant::SlaveRigModel base_rig_;
  std::vector<plant::SlaveRigModel> scenario_rigs_;
};

// The table of a fit: what fitted it, the parameters, each figure and criterion with thesis and
// fitted values (and, with `with_today`, the values of today's files beside them: what moth fit
// prints). The rig file's header is the table without today's values, so that the same fit
// writes the same file whatever rig the files held before.
std::vector<std::string> fit_report_lines(const FitConfig& config, const FitResult& result,
                                          bool with_today);

}  // namespace moth::tools::fit
