#pragma once
// Replays a dump (instance.h) through QpSolver, timing each solve: what `moth qp bench` runs.
#include <string>
#include <vector>

#include "control/qp/instance.h"
#include "control/qp/problem.h"

namespace moth::control::qp {

struct ReplayOptions {
  bool warm{true};  // warm start from the previous instance's active set; with "H same" in the
                    // dump, the factorisation is reused too (and with "A same", the active-set
                    // factors)
  int repeat{1};    // passes over the whole sequence (timings of all passes are pooled)
  QpSettings settings{};
};

struct ReplayReport {
  int instances{};
  int solves{};
  double median_us{}, p99_us{}, max_us{};
  double iterations_mean{};
  int iterations_max{};
  // Against the recorded solutions (instances without one are skipped):
  int compared{};
  double max_deviation{};   // max over instances of |x − x_recorded|∞
  int status_mismatches{};  // solves whose status differs from the recorded one
  int failures{};           // solves that did not end optimal
};

// Throws std::invalid_argument if the instances are empty.
ReplayReport replay(const std::vector<QpInstance>& instances, const ReplayOptions& options);

std::string format_report(const ReplayReport& report, const std::string& title);

}  // namespace moth::control::qp
