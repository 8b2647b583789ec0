#include "control/qp/replay.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <stdexcept>

#include "control/qp/solver.h"

namespace moth::control::qp {

ReplayReport replay(const std::vector<QpInstance>& instances, const ReplayOptions& options) {
  if (instances.empty()) throw std::invalid_argument("replay: the dump holds no instance");
  Eigen::Index n = 0, m_eq = 0, m_in = 0;
  for (const QpInstance& q : instances) {
    n = std::max(n, q.n());
    m_eq = std::max(m_eq, q.m_eq());
    m_in = std::max(m_in, q.m_in());
  }
  QpSolver solver;
  solver.reserve(n, m_eq, m_in);
  QpResult result;
  result.reserve(n, m_eq, m_in);
  ReplayReport report;
  report.instances = static_cast<int>(instances.size());
  std::vector<double> times_us;
  times_us.reserve(instances.size() * static_cast<std::size_t>(std::max(1, options.repeat)));
  long iterations = 0;
  for (int pass = 0; pass < std::max(1, options.repeat); ++pass) {
    for (std::size_t k = 0; k < instances.size(); ++k) {
      const QpInstance& q = instances[k];
      QpSettings s = options.settings;
      const bool continues = options.warm && k > 0;
      s.warm_start = continues ? WarmStart::kFromWorkingSet : WarmStart::kCold;
      s.hessian_unchanged = continues && q.hessian_same_as_previous;
      s.constraints_unchanged = continues && q.constraints_same_as_previous;
      const auto t0 = std::chrono::steady_clock::now();
      const QpStatus status = solver.solve(q.view(), s, result);
      const auto t1 = std::chrono::steady_clock::now();
      times_us.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count());
      iterations += result.iterations;
      report.iterations_max = std::max(report.iterations_max, result.iterations);
      report.failures += status != QpStatus::kOptimal;
      if (pass == 0 && q.has_solution) {
        ++report.compared;
        report.status_mismatches += status != q.status;
        if (status == QpStatus::kOptimal && q.status == QpStatus::kOptimal) {
          report.max_deviation = std::max(report.max_deviation,
                                          (result.x.head(q.n()) - q.x).lpNorm<Eigen::Infinity>());
        }
      }
    }
  }
  report.solves = static_cast<int>(times_us.size());
  std::sort(times_us.begin(), times_us.end());
  const auto at = [&](double f) {
    const auto i = static_cast<std::size_t>(f * static_cast<double>(times_us.size()));
    return times_us[std::min(times_us.size() - 1, i)];
  };
  report.median_us = at(0.5);
  report.p99_us = at(0.99);
  report.max_us = times_us.back();
  report.iterations_mean = static_cast<double>(iterations) / report.solves;
  return report;
}

std::string format_report(const ReplayReport& r, const std::string& title) {
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "%s\n"
                "  solves      %d (%d instances)\n"
                "  time        median %.1f us, p99 %.1f us, max %.1f us\n"
                "  iterations  mean %.2f, max %d\n"
                "  failures    %d\n"
                "  recorded    %d compared, max |x - x_recorded| %.3g, status mismatches %d\n",
                title.c_str(), r.solves, r.instances, r.median_us, r.p99_us, r.max_us,
                r.iterations_mean, r.iterations_max, r.failures, r.compared, r.max_deviation,
                r.status_mismatches);
  return buf;
}

}  // namespace moth::control::qp
