#include "control/qp/random_qp.h"

#include <Eigen/QR>
#include <algorithm>
#include <cmath>
#include <numbers>

#include "control/qp/solver.h"

namespace moth::control::qp {

namespace {
constexpr double kTwoPi = 2.0 * std::numbers::pi;
}  // namespace

RandomQpSequence::RandomQpSequence(const RandomQpShape& shape, std::uint64_t seed) : shape_(shape) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const int n = shape.n;
  const auto gaussian = [&](int rows, int cols) {
    Eigen::MatrixXd M(rows, cols);
    for (Eigen::Index k = 0; k < M.size(); ++k) M.data()[k] = normal(rng);
    return M;
  };

  const Eigen::HouseholderQR<Eigen::MatrixXd> qr(gaussian(n, n));
  U_ = qr.householderQ();
  eig_.resize(n);
  for (int i = 0; i < n; ++i) {
    const double t = n > 1 ? static_cast<double>(i) / (n - 1) : 0.0;
    eig_[i] = std::pow(shape.condition, t);
  }
  const Eigen::MatrixXd E = gaussian(n, n);
  P_ = 0.5 * (E + E.transpose());
  P_ /= P_.norm();  // Frobenius ≥ spectral: |P|₂ ≤ 1

  const auto scaled_rows = [&](int rows) {
    Eigen::MatrixXd M = gaussian(rows, n);
    for (int r = 0; r < rows; ++r) {
      const double spread = shape.row_scale_spread;
      M.row(r) *= std::pow(10.0, spread * (2.0 * unit(rng) - 1.0)) / std::sqrt(n);
    }
    return M;
  };
  A_eq0_ = scaled_rows(shape.m_eq);
  A_eq1_ = 0.05 * gaussian(shape.m_eq, n) / std::sqrt(n);
  A0_ = scaled_rows(shape.m_in);
  A1_ = 0.05 * gaussian(shape.m_in, n) / std::sqrt(n);

  x0_.resize(n);
  x_amp_.resize(n);
  x_freq_.resize(n);
  x_phase_.resize(n);
  for (int j = 0; j < n; ++j) {
    x0_[j] = normal(rng);
    x_amp_[j] = 0.2 * unit(rng);
    x_freq_[j] = kTwoPi / shape.period_ticks * (0.5 + unit(rng));
    x_phase_[j] = kTwoPi * unit(rng);
  }
  lambda_eq0_.resize(shape.m_eq);
  for (int i = 0; i < shape.m_eq; ++i) lambda_eq0_[i] = normal(rng);

  const int m = shape.m_in + (shape.bounds ? n : 0);
  c_.resize(m);
  freq_.resize(m);
  phase_.resize(m);
  width_.resize(m);
  side_.resize(static_cast<std::size_t>(m));
  far_infinite_.resize(static_cast<std::size_t>(m));
  for (int i = 0; i < m; ++i) {
    // P(c + sin θ > 0) = F for uniform θ when c = sin(π(F − ½)).
    const double f =
        std::clamp(i < shape.m_in ? shape.active_fraction : 0.25 * shape.active_fraction, 0.0, 1.0);
    c_[i] = amplitude_ * std::sin(std::numbers::pi * (f - 0.5));
    freq_[i] = kTwoPi / shape.period_ticks * (0.5 + unit(rng));
    phase_[i] = kTwoPi * unit(rng);
    width_[i] = 0.5 + 2.0 * unit(rng);
    side_[static_cast<std::size_t>(i)] = unit(rng) < 0.5 ? -1 : 1;
    far_infinite_[static_cast<std::size_t>(i)] = unit(rng) < 0.3;
  }
}

void RandomQpSequence::make(int tick, QpInstance& q, Eigen::VectorXd& x_star,
                            std::vector<std::int8_t>& active_star) const {
  const RandomQpShape& s = shape_;
  const int n = s.n;
  const double k = static_cast<double>(tick);
  q.resize(n, s.m_eq, s.m_in, s.bounds);
  const double h_wave = s.fixed_hessian ? 0.0 : std::sin(kTwoPi * k / s.period_ticks);
  q.H = U_ * eig_.asDiagonal() * U_.transpose() + (0.3 * h_wave) * P_;
  q.H = 0.5 * (q.H + q.H.transpose()).eval();
  const double a_wave = s.fixed_constraints ? 0.0 : std::sin(kTwoPi * k / (1.3 * s.period_ticks));
  q.A_eq = A_eq0_ + a_wave * A_eq1_;
  q.A = A0_ + a_wave * A1_;

  x_star = x0_ + x_amp_.cwiseProduct((x_freq_ * k + x_phase_).array().sin().matrix());
  active_star.assign(static_cast<std::size_t>(s.m_in + n), 0);

  const int m = static_cast<int>(c_.size());
  Eigen::VectorXd activity(m);
  for (int i = 0; i < m; ++i) activity[i] = c_[i] + amplitude_ * std::sin(freq_[i] * k + phase_[i]);
  // At most n − m_eq active rows, or the optimum would not be a vertex of independent rows:
  // keep the strongest.
  const int room = std::max(0, n - s.m_eq);
  std::vector<int> order;
  for (int i = 0; i < m; ++i) {
    if (activity[i] > 0.0) order.push_back(i);
  }
  if (static_cast<int>(order.size()) > room) {
    std::sort(order.begin(), order.end(), [&](int a, int b) { return activity[a] > activity[b]; });
    for (std::size_t r = static_cast<std::size_t>(room); r < order.size(); ++r) {
      activity[order[r]] = -0.05;  // pushed off, just inactive
    }
  }

  Eigen::VectorXd lambda_A = Eigen::VectorXd::Zero(s.m_in);
  Eigen::VectorXd lambda_x = Eigen::VectorXd::Zero(n);
  const Eigen::VectorXd v = q.A * x_star;
  for (int i = 0; i < m; ++i) {
    const bool is_row = i < s.m_in;
    const double rho = is_row ? q.A.row(i).norm() : 1.0;
    const double value = is_row ? v[i] : x_star[i - s.m_in];
    const double a = activity[i];
    const int side = side_[static_cast<std::size_t>(i)];
    const double far = far_infinite_[static_cast<std::size_t>(i)] ? kInf : width_[i] * rho;
    double lo = 0.0, hi = 0.0, lambda = 0.0;
    if (a > 0.0) {
      lambda = (side < 0 ? 1.0 : -1.0) * a / rho;
      lo = side < 0 ? value : value - far;
      hi = side < 0 ? value + far : value;
      active_star[static_cast<std::size_t>(i)] = static_cast<std::int8_t>(side);
    } else {
      const double slack = -a * rho;
      lo = side < 0 ? value - slack : value - far - slack;
      hi = side < 0 ? value + far + slack : value + slack;
    }
    if (is_row) {
      q.lb_A[i] = lo;
      q.ub_A[i] = hi;
      lambda_A[i] = lambda;
    } else {
      q.lb[i - s.m_in] = lo;
      q.ub[i - s.m_in] = hi;
      lambda_x[i - s.m_in] = lambda;
    }
  }
  Eigen::VectorXd lambda_eq(s.m_eq);
  for (int i = 0; i < s.m_eq; ++i) {
    lambda_eq[i] = lambda_eq0_[i] * (1.0 + 0.3 * std::sin(kTwoPi * k / s.period_ticks + i));
  }
  q.b_eq = q.A_eq * x_star;
  q.g = q.A_eq.transpose() * lambda_eq + q.A.transpose() * lambda_A + lambda_x - q.H * x_star;
  q.has_solution = false;
}

std::vector<QpInstance> random_qp_instances(const RandomQpShape& shape, int count,
                                            std::uint64_t seed) {
  const RandomQpSequence sequence(shape, seed);
  std::vector<QpInstance> out(static_cast<std::size_t>(std::max(0, count)));
  QpSolver solver;
  solver.reserve(shape.n, shape.m_eq, shape.m_in);
  QpResult result;
  result.reserve(shape.n, shape.m_eq, shape.m_in);
  Eigen::VectorXd x_star;
  std::vector<std::int8_t> active_star;
  for (int k = 0; k < count; ++k) {
    QpInstance& q = out[static_cast<std::size_t>(k)];
    sequence.make(k, q, x_star, active_star);
    const QpStatus status = solver.solve(q.view(), QpSettings{}, result);
    q.has_solution = true;
    q.status = status;
    q.iterations = result.iterations;
    q.objective = result.objective;
    q.x = result.x;
    q.active = result.active;
  }
  return out;
}

}  // namespace moth::control::qp
