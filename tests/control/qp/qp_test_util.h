#pragma once
// Test-side helpers: problem families built independently of control/qp's generator, and an
// independent KKT checker (plain Eigen, long double accumulation, no solver code).
#include <Eigen/Dense>
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "control/qp/instance.h"
#include "control/qp/problem.h"

namespace moth::control::qp::test {

using Rng = std::mt19937_64;

inline Eigen::MatrixXd gaussian(Rng& rng, Eigen::Index rows, Eigen::Index cols) {
  std::normal_distribution<double> normal(0.0, 1.0);
  Eigen::MatrixXd M(rows, cols);
  for (Eigen::Index k = 0; k < M.size(); ++k) M.data()[k] = normal(rng);
  return M;
}

inline double uniform(Rng& rng, double lo, double hi) {
  return std::uniform_real_distribution<double>(lo, hi)(rng);
}

inline int uniform_int(Rng& rng, int lo, int hi) {
  return std::uniform_int_distribution<int>(lo, hi)(rng);
}

// SPD matrix with eigenvalues log-spaced in [scale, scale·cond] and random eigenvectors.
inline Eigen::MatrixXd random_spd(Rng& rng, Eigen::Index n, double cond, double scale = 1.0) {
  const Eigen::HouseholderQR<Eigen::MatrixXd> qr(gaussian(rng, n, n));
  const Eigen::MatrixXd Q = qr.householderQ();
  Eigen::VectorXd eig(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    eig[i] = scale * std::pow(cond, n > 1 ? static_cast<double>(i) / (n - 1) : 0.0);
  }
  Eigen::MatrixXd H = Q * eig.asDiagonal() * Q.transpose();
  return 0.5 * (H + H.transpose());
}

struct Kkt {
  double stationarity{};     // relative to the largest term of the gradient equation
  double primal{};           // largest violation, rows normalised, relative to 1 + |bound|
  double dual{};             // largest wrong-sign multiplier, relative to 1 + max|λ|
  double complementarity{};  // largest |λ|·slack (normalised), relative to (1+max|λ|)(1+max|b|)
  double objective{};
};

// Independent KKT check of (x, λ) in the sign convention of problem.h.
inline Kkt check_kkt(const QpInstance& q, const Eigen::VectorXd& x,
                     const Eigen::VectorXd& lambda_eq, const Eigen::VectorXd& lambda_A,
                     const Eigen::VectorXd& lambda_x) {
  const Eigen::Index n = q.n();
  Kkt k;
  Eigen::Matrix<long double, Eigen::Dynamic, 1> r(n);
  long double biggest = 1.0L;
  for (Eigen::Index i = 0; i < n; ++i) {
    long double hx = 0.0L;
    for (Eigen::Index j = 0; j < n; ++j) hx += static_cast<long double>(q.H(i, j)) * x[j];
    biggest = std::max({biggest, std::abs(hx), std::abs(static_cast<long double>(q.g[i]))});
    r[i] = hx + q.g[i];
  }
  const auto subtract = [&](const Eigen::MatrixXd& A, const Eigen::VectorXd& lambda) {
    for (Eigen::Index row = 0; row < A.rows(); ++row) {
      for (Eigen::Index j = 0; j < n; ++j) {
        const long double t = static_cast<long double>(A(row, j)) * lambda[row];
        r[j] -= t;
        biggest = std::max(biggest, std::abs(t));
      }
    }
  };
  subtract(q.A_eq, lambda_eq);
  subtract(q.A, lambda_A);
  if (q.lb.size() != 0) {
    for (Eigen::Index j = 0; j < n; ++j) r[j] -= lambda_x[j];
  }
  k.stationarity = static_cast<double>(r.cwiseAbs().maxCoeff() / biggest);
  k.objective = 0.5 * x.dot(q.H * x) + q.g.dot(x);

  double lambda_max = 0.0, b_max = 0.0;
  for (Eigen::Index i = 0; i < lambda_eq.size(); ++i)
    lambda_max = std::max(lambda_max, std::abs(lambda_eq[i]));
  for (Eigen::Index i = 0; i < lambda_A.size(); ++i)
    lambda_max = std::max(lambda_max, std::abs(lambda_A[i] * q.A.row(i).norm()));
  for (Eigen::Index i = 0; i < lambda_x.size(); ++i)
    lambda_max = std::max(lambda_max, std::abs(lambda_x[i]));
  const auto row = [&](double value, double lo, double hi, double lambda, double norm) {
    const double kk = norm > 0.0 ? 1.0 / norm : 1.0;
    const double v = kk * value, l = kk * lo, h = kk * hi, lam = lambda * norm;
    if (std::isfinite(l)) b_max = std::max(b_max, std::abs(l));
    if (std::isfinite(h)) b_max = std::max(b_max, std::abs(h));
    if (v < l) k.primal = std::max(k.primal, (l - v) / (1.0 + std::abs(l)));
    if (v > h) k.primal = std::max(k.primal, (v - h) / (1.0 + std::abs(h)));
    if (lam > 0.0) {
      if (!std::isfinite(l))
        k.dual = std::max(k.dual, lam);
      else
        k.complementarity = std::max(k.complementarity, lam * std::abs(v - l));
    } else if (lam < 0.0) {
      if (!std::isfinite(h))
        k.dual = std::max(k.dual, -lam);
      else
        k.complementarity = std::max(k.complementarity, -lam * std::abs(h - v));
    }
  };
  const Eigen::VectorXd ax_eq = q.A_eq * x;
  for (Eigen::Index i = 0; i < q.m_eq(); ++i) {
    const double norm = q.A_eq.row(i).norm();
    const double kk = norm > 0.0 ? 1.0 / norm : 1.0;
    k.primal =
        std::max(k.primal, kk * std::abs(ax_eq[i] - q.b_eq[i]) / (1.0 + kk * std::abs(q.b_eq[i])));
  }
  const Eigen::VectorXd ax = q.A * x;
  for (Eigen::Index i = 0; i < q.m_in(); ++i)
    row(ax[i], q.lb_A[i], q.ub_A[i], lambda_A[i], q.A.row(i).norm());
  if (q.lb.size() != 0) {
    for (Eigen::Index j = 0; j < n; ++j) row(x[j], q.lb[j], q.ub[j], lambda_x[j], 1.0);
  }
  k.dual /= 1.0 + lambda_max;
  k.complementarity /= (1.0 + lambda_max) * (1.0 + b_max);
  return k;
}

// Certificate check: Σ y_i n_i ≈ 0 and Σ y_i b_i > 0, y ≥ 0 on inequality rows. Returns the
// margin Σ y b minus the largest |Σ y n|·(a bound on |x| over the box), so > 0 proves it.
struct CertificateCheck {
  bool signs_ok{true};
  double combination_norm{};  // ‖Σ y_i n_i‖∞ / max‖y_i n_i‖
  double gap{};               // Σ y_i b_i / max|y_i b_i|
};

inline CertificateCheck check_certificate(const QpInstance& q, const QpResult& result) {
  CertificateCheck c;
  const Eigen::Index n = q.n();
  Eigen::VectorXd sum = Eigen::VectorXd::Zero(n);
  double term_max = 0.0, b_sum = 0.0, b_max = 0.0;
  for (int k = 0; k < result.certificate_size; ++k) {
    const QpCertificateEntry& e = result.certificate[static_cast<std::size_t>(k)];
    Eigen::VectorXd normal = Eigen::VectorXd::Zero(n);
    double b = 0.0;
    if (e.index < q.m_eq()) {
      normal = q.A_eq.row(e.index).transpose();
      b = q.b_eq[e.index];
      if (e.side != 0) c.signs_ok = false;
    } else if (e.index < q.m_eq() + q.m_in()) {
      const Eigen::Index r = e.index - q.m_eq();
      normal = (e.side < 0 ? 1.0 : -1.0) * q.A.row(r).transpose();
      b = e.side < 0 ? q.lb_A[r] : -q.ub_A[r];
      if (e.side == 0 || e.weight < 0.0) c.signs_ok = false;
    } else {
      const Eigen::Index j = e.index - q.m_eq() - q.m_in();
      normal[j] = e.side < 0 ? 1.0 : -1.0;
      b = e.side < 0 ? q.lb[j] : -q.ub[j];
      if (e.side == 0 || e.weight < 0.0) c.signs_ok = false;
    }
    sum += e.weight * normal;
    term_max = std::max(term_max, std::abs(e.weight) * normal.lpNorm<Eigen::Infinity>());
    b_sum += e.weight * b;
    b_max = std::max(b_max, std::abs(e.weight * b));
  }
  c.combination_norm = sum.lpNorm<Eigen::Infinity>() / std::max(term_max, 1e-300);
  c.gap = b_sum / std::max(b_max, 1e-300);
  return c;
}

}  // namespace moth::control::qp::test
