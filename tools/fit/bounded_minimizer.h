#pragma once
// Minimises a function of a few bounded parameters without derivatives: NLopt's Nelder-Mead
// simplex (NLOPT_LN_NELDERMEAD, Debian libnlopt-dev) on the box [lower, upper]. A fit's residual
// comes from whole scenario runs, with peaks and thresholds in it: not smooth enough for a
// gradient method, cheap enough in 3-5 parameters for a simplex. NLopt's Nelder-Mead is
// deterministic: the same start, step and bounds give the same evaluations in the same order.
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

namespace moth::tools::fit {

struct MinimizerOptions {
  std::size_t max_evaluations = 200;
  // Stop when one step changes the objective by less than this, relatively.
  double relative_tolerance = 1e-4;
  // Stop when a step moves every parameter by less than this fraction of its range.
  double x_tolerance = 1e-4;
  // The initial simplex's size per parameter, as a fraction of its range.
  double initial_step = 0.1;
};

struct MinimizerResult {
  std::vector<double> x;
  double value = 0.0;
  std::size_t evaluations = 0;
  std::string stop_reason;  // e.g. "converged (objective)", "evaluation budget used"
};

using Objective = std::function<double(const std::vector<double>& x)>;

// Minimises `f` from `start` (clamped into the box). Bounds must satisfy lower < upper; throws
// std::invalid_argument otherwise, and std::runtime_error when NLopt fails (its reason).
MinimizerResult minimize_in_box(const Objective& f, std::vector<double> start,
                                const std::vector<double>& lower, const std::vector<double>& upper,
                                const MinimizerOptions& options);

}  // namespace moth::tools::fit
