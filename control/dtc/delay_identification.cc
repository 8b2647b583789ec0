#include "control/dtc/delay_identification.h"

#include <Eigen/Dense>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace moth::control {

DelayFit identify_delay(const std::vector<double>& commanded, const std::vector<double>& actual,
                        double period_s, const DelayFitOptions& options) {
  const int na = options.denominator_order;
  const int nb = options.numerator_taps;
  const int dmax = options.max_delay_samples;
  if (na < 0 || na > 4 || nb < 1 || nb > 6 || dmax < 0) {
    throw std::invalid_argument(
        "identify_delay: expected 0 <= denominator_order <= 4, 1 <= numerator_taps <= 6 and "
        "max_delay_samples >= 0");
  }
  if (!(period_s > 0.0)) {
    throw std::invalid_argument("identify_delay: expected a positive period_s");
  }
  if (commanded.size() != actual.size()) {
    std::ostringstream out;
    out << "identify_delay: commanded and actual records differ in length (" << commanded.size()
        << " vs " << actual.size() << ")";
    throw std::invalid_argument(out.str());
  }
  const int n = static_cast<int>(actual.size());
  const int first = std::max({options.skip_samples, na, dmax + nb - 1});
  const int params = na + nb + 1;
  if (n - first < 20 * params) {
    std::ostringstream out;
    out << "identify_delay: record of " << n << " samples is too short for a fit of " << params
        << " parameters with delays up to " << dmax << " samples";
    throw std::invalid_argument(out.str());
  }
  double mean_y = 0.0;
  for (int k = first; k < n; ++k) mean_y += actual[k];
  mean_y /= (n - first);
  double var_y = 0.0;
  double var_u = 0.0;
  double mean_u = 0.0;
  for (int k = first; k < n; ++k) mean_u += commanded[k];
  mean_u /= (n - first);
  for (int k = first; k < n; ++k) {
    var_y += (actual[k] - mean_y) * (actual[k] - mean_y);
    var_u += (commanded[k] - mean_u) * (commanded[k] - mean_u);
  }
  if (!(var_u > 0.0) || !(var_y > 0.0)) {
    throw std::invalid_argument(
        "identify_delay: the record has no excitation (commanded or actual is constant)");
  }

  DelayFit best;
  double best_sse = std::numeric_limits<double>::infinity();
  Eigen::VectorXd phi(params);
  for (int d = 0; d <= dmax; ++d) {
    // Normal equations, centred on the means so that the constant is well conditioned.
    Eigen::MatrixXd ata = Eigen::MatrixXd::Zero(params, params);
    Eigen::VectorXd aty = Eigen::VectorXd::Zero(params);
    double yty = 0.0;
    for (int k = first; k < n; ++k) {
      for (int i = 1; i <= na; ++i) phi(i - 1) = actual[k - i] - mean_y;
      for (int j = 0; j < nb; ++j) phi(na + j) = commanded[k - d - j] - mean_u;
      phi(params - 1) = 1.0;
      const double y = actual[k] - mean_y;
      ata.selfadjointView<Eigen::Lower>().rankUpdate(phi);
      aty += y * phi;
      yty += y * y;
    }
    ata = ata.selfadjointView<Eigen::Lower>();
    // Scale columns so the rank decision is not fooled by units (m vs 1).
    Eigen::VectorXd scale = ata.diagonal().cwiseSqrt().cwiseMax(1e-300).cwiseInverse();
    const Eigen::MatrixXd scaled = scale.asDiagonal() * ata * scale.asDiagonal();
    Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd> cod(scaled);
    cod.setThreshold(1e-12);
    const Eigen::VectorXd theta = scale.asDiagonal() * cod.solve(scale.asDiagonal() * aty);
    const double sse = yty - 2.0 * theta.dot(aty) + theta.dot(ata * theta);
    if (sse < best_sse * (1.0 - 1e-9)) {
      best_sse = sse;
      best.transport_samples = d;
      best.a.assign(theta.data(), theta.data() + na);
      best.b.assign(theta.data() + na, theta.data() + na + nb);
    }
  }
  double sum_a = 0.0, moment_a = 0.0, sum_b = 0.0, moment_b = 0.0;
  for (int i = 0; i < na; ++i) {
    sum_a += best.a[i];
    moment_a += (i + 1) * best.a[i];
  }
  for (int j = 0; j < nb; ++j) {
    sum_b += best.b[j];
    moment_b += j * best.b[j];
  }
  const double samples = best.transport_samples + moment_b / sum_b + moment_a / (1.0 - sum_a);
  best.delay_s = samples * period_s;
  const double sse = std::max(best_sse, 0.0);
  best.residual_rms = std::sqrt(sse / (n - first));
  best.fit_percent = 100.0 * (1.0 - std::sqrt(sse / var_y));
  return best;
}

}  // namespace moth::control
