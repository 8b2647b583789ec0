#pragma once
// A fit of the simulated slave rig to published figures: config/fits/NAME.yaml.
//
//   name: ch2-slave-rig
//   description: ...
//   base: ../rig/slave-rig.yaml          # the rig the free parameters are set in
//   output: ../rig/slave-rig.yaml        # where moth fit writes the fitted rig
//   scenarios: [../scenarios/ff-off.yaml, ...]   # each runs once per evaluation; known by
//                                                # its file's stem (ff-off)
//   parameters:                          # the free ones, set in every scenario's slave rig
//     - {name: grip_stiffness_N_per_m, key: grip.stiffness, axes: [0, 1, 2],
//        min: 3.0e3, max: 5.0e4, start: 1.1e4, scale: log}
//   figures:                             # what the residual compares: (value - thesis) / thesis
//     - {name: "§2.4.2 no feedback: max force [N]", value: ff-off:max_force_N, thesis: 23,
//        weight: 1}
//   relations:                           # criteria: penalised when broken
//     - {name: "HILS 1 <= HILS 2", left: hils1:max_position_error_m, op: "<=",
//        right: hils2:max_position_error_m, weight: 100}
//     - {name: "impulse = m dv", left: hils-validity:impulse_measured_Ns, op: within,
//        right: hils-validity:momentum_required_Ns, tolerance: 0.01, weight: 100}
//     - {name: "HILS 2 <= 2 mm", left: hils2:max_position_error_m, op: "<=", right_value: 0.002}
//   search: {max_evaluations: 200, relative_tolerance: 1e-4, initial_step: 0.1}
//
// A value is SCENARIO:METRIC (a key of summary.json's "metrics" of that scenario's run); a
// relation's other side is `right` (SCENARIO:METRIC) or `right_value` (a number). Paths are
// relative to the fit file. Errors name file:line:col and key.
#include <string>
#include <vector>

#include "tools/fit/bounded_minimizer.h"

namespace moth::tools::fit {

struct MetricRef {
  std::string scenario;  // a key of FitConfig::scenarios
  std::string metric;
  [[nodiscard]] std::string text() const { return scenario + ":" + metric; }
};

struct FreeParameter {
  std::string name;
  std::string key;        // rig_parameters.h
  std::vector<int> axes;  // components of a vector key
  double min = 0.0;
  double max = 0.0;
  double start = 0.0;
  bool log_scale = false;  // searched in log(value): for a stiffness spanning a decade
};

struct Figure {
  std::string name;
  MetricRef value;
  double thesis = 0.0;
  double weight = 1.0;
};

enum class RelationOp { kAtMost, kAtLeast, kWithin };

struct Relation {
  std::string name;
  MetricRef left;
  RelationOp op = RelationOp::kAtMost;
  bool right_is_number = false;
  MetricRef right;
  double right_number = 0.0;
  double tolerance = 0.0;  // kWithin: |left - right| <= tolerance |right|
  double weight = 100.0;
};

struct ScenarioEntry {
  std::string key;   // the file's stem, e.g. "ff-off"
  std::string path;  // resolved
};

struct FitConfig {
  std::string file;
  std::string name;
  std::string description;
  std::string base_rig;  // resolved
  std::string output;    // resolved
  std::vector<ScenarioEntry> scenarios;
  std::vector<FreeParameter> parameters;
  std::vector<Figure> figures;
  std::vector<Relation> relations;
  MinimizerOptions search;
};

// Reads and checks a fit file; throws hil::config::ConfigError listing every problem.
FitConfig read_fit_config(const std::string& path);

}  // namespace moth::tools::fit
