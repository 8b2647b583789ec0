#include "tools/fit/bounded_minimizer.h"

#include <nlopt.h>

#include <algorithm>
#include <cmath>
#include <exception>
#include <memory>
#include <stdexcept>

namespace moth::tools::fit {
namespace {

// The search runs in [0, 1] per parameter, so one tolerance and one step size mean the same
// for a stiffness in N/m and a lag in s.
struct Problem {
  const Objective* f;
  const std::vector<double>* lower;
  const std::vector<double>* upper;
  std::vector<double> x;  // scratch: the unit point mapped back
  std::size_t evaluations = 0;
  std::exception_ptr error;
};

double unit_objective(unsigned n, const double* u, double* /*grad*/, void* data) {
  auto* p = static_cast<Problem*>(data);
  for (unsigned i = 0; i < n; ++i) {
    p->x[i] = (*p->lower)[i] + u[i] * ((*p->upper)[i] - (*p->lower)[i]);
  }
  ++p->evaluations;
  try {
    const double v = (*p->f)(p->x);
    return std::isfinite(v) ? v : HUGE_VAL;
  } catch (...) {
    // NLopt is C: an exception must not cross it. Keep it and stop the search.
    p->error = std::current_exception();
    return HUGE_VAL;
  }
}

std::string reason(nlopt_result r) {
  switch (r) {
    case NLOPT_SUCCESS:
      return "converged";
    case NLOPT_STOPVAL_REACHED:
      return "objective reached the stop value";
    case NLOPT_FTOL_REACHED:
      return "converged (objective tolerance)";
    case NLOPT_XTOL_REACHED:
      return "converged (parameter tolerance)";
    case NLOPT_MAXEVAL_REACHED:
      return "evaluation budget used";
    case NLOPT_MAXTIME_REACHED:
      return "time budget used";
    case NLOPT_FORCED_STOP:
      return "stopped";
    default:
      return nlopt_result_to_string(r);
  }
}

}  // namespace

MinimizerResult minimize_in_box(const Objective& f, std::vector<double> start,
                                const std::vector<double>& lower, const std::vector<double>& upper,
                                const MinimizerOptions& options) {
  const std::size_t n = start.size();
  if (n == 0 || lower.size() != n || upper.size() != n) {
    throw std::invalid_argument("minimize_in_box: start, lower and upper must have one size > 0");
  }
  std::vector<double> u(n);
  for (std::size_t i = 0; i < n; ++i) {
    if (!(lower[i] < upper[i])) {
      throw std::invalid_argument("minimize_in_box: parameter " + std::to_string(i) +
                                  ": lower bound must be below the upper bound");
    }
    u[i] = std::clamp((start[i] - lower[i]) / (upper[i] - lower[i]), 0.0, 1.0);
  }
  std::unique_ptr<nlopt_opt_s, decltype(&nlopt_destroy)> opt(
      nlopt_create(NLOPT_LN_NELDERMEAD, static_cast<unsigned>(n)), &nlopt_destroy);
  if (!opt) throw std::runtime_error("NLopt: cannot create the Nelder-Mead optimiser");
  Problem problem{&f, &lower, &upper, std::vector<double>(n), 0, nullptr};
  const std::vector<double> zeros(n, 0.0), ones(n, 1.0), step(n, options.initial_step);
  nlopt_set_lower_bounds(opt.get(), zeros.data());
  nlopt_set_upper_bounds(opt.get(), ones.data());
  nlopt_set_initial_step(opt.get(), step.data());
  nlopt_set_ftol_rel(opt.get(), options.relative_tolerance);
  nlopt_set_xtol_abs1(opt.get(), options.x_tolerance);
  nlopt_set_maxeval(opt.get(), static_cast<int>(options.max_evaluations));
  nlopt_set_min_objective(opt.get(), unit_objective, &problem);
  double best = HUGE_VAL;
  const nlopt_result r = nlopt_optimize(opt.get(), u.data(), &best);
  if (problem.error) std::rethrow_exception(problem.error);
  if (r < 0 && r != NLOPT_ROUNDOFF_LIMITED) {
    throw std::runtime_error(std::string("NLopt Nelder-Mead failed: ") + nlopt_result_to_string(r));
  }
  MinimizerResult out;
  out.x.resize(n);
  for (std::size_t i = 0; i < n; ++i) out.x[i] = lower[i] + u[i] * (upper[i] - lower[i]);
  out.value = best;
  out.evaluations = problem.evaluations;
  out.stop_reason = r == NLOPT_ROUNDOFF_LIMITED ? "round-off limited" : reason(r);
  return out;
}

}  // namespace moth::tools::fit
