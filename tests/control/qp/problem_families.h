#pragma once
// Random problem families for the KKT sweep, built in the test (not with control/qp's own
// generator): well-conditioned, ill-conditioned, degenerate and infeasible.
#include <algorithm>
#include <cmath>

#include "qp_test_util.h"

namespace moth::control::qp::test {

enum class Family { kWell, kIll, kDegenerate, kInfeasible };

struct FamilyProblem {
  QpInstance q;
  double cond{};
  bool known_optimum{};  // x_star is the optimum (degenerate family builds it)
  Eigen::VectorXd x_star;
  Eigen::VectorXd lambda_eq_star, lambda_A_star;  // its multipliers (bounds inactive)
};

inline double row_scale(Rng& rng) { return std::pow(10.0, uniform(rng, -3.0, 3.0)); }

// Feasible problem around x_f with random two-sided rows (±inf sides too), badly scaled rows
// and a gradient strong enough to make many constraints active.
inline FamilyProblem feasible_problem(Rng& rng, int n, int m_eq, int m_in, bool bounds,
                                      double cond) {
  FamilyProblem f;
  f.cond = cond;
  QpInstance& q = f.q;
  q.resize(n, m_eq, m_in, bounds);
  q.H = random_spd(rng, n, cond, std::pow(10.0, uniform(rng, -2.0, 2.0)));
  const Eigen::VectorXd x_f = gaussian(rng, n, 1);
  q.A_eq = gaussian(rng, m_eq, n);
  for (int i = 0; i < m_eq; ++i) q.A_eq.row(i) *= row_scale(rng);
  q.b_eq = q.A_eq * x_f;
  q.A = gaussian(rng, m_in, n);
  for (int i = 0; i < m_in; ++i) {
    q.A.row(i) *= row_scale(rng);
    const double v = q.A.row(i).dot(x_f), norm = q.A.row(i).norm();
    q.lb_A[i] = uniform(rng, 0, 1) < 0.2 ? -kInf : v - uniform(rng, 0.0, 1.0) * norm;
    q.ub_A[i] = uniform(rng, 0, 1) < 0.2 ? kInf : v + uniform(rng, 0.0, 1.0) * norm;
  }
  if (bounds) {
    for (int j = 0; j < n; ++j) {
      q.lb[j] = uniform(rng, 0, 1) < 0.3 ? -kInf : x_f[j] - uniform(rng, 0.0, 2.0);
      q.ub[j] = uniform(rng, 0, 1) < 0.3 ? kInf : x_f[j] + uniform(rng, 0.0, 2.0);
    }
  }
  // Unconstrained minimum far outside: g = −H x_u with |x_u| ~ 10.
  q.g = -q.H * (10.0 * gaussian(rng, n, 1));
  return f;
}

// Degenerate: known optimum x* with weakly active rows (λ = 0 on an active row), duplicated
// and scaled-duplicate rows, dependent rows (combinations of active rows, also active), and
// redundant equalities (combinations of other equalities).
inline FamilyProblem degenerate_problem(Rng& rng, int n, int m_eq, int m_in, bool bounds) {
  FamilyProblem f;
  f.cond = std::pow(10.0, uniform(rng, 0.0, 4.0));
  f.known_optimum = true;
  QpInstance& q = f.q;
  q.resize(n, m_eq, m_in, bounds);
  q.H = random_spd(rng, n, f.cond);
  f.x_star = gaussian(rng, n, 1);
  const Eigen::VectorXd& x = f.x_star;
  // Equalities: the first half independent, the rest combinations of them (redundant).
  const int independent_eq = std::min(m_eq, std::max(1, n / 4));
  Eigen::VectorXd lambda_eq = Eigen::VectorXd::Zero(m_eq);
  for (int i = 0; i < m_eq; ++i) {
    if (i < independent_eq) {
      q.A_eq.row(i) = gaussian(rng, 1, n) * row_scale(rng);
      lambda_eq[i] = gaussian(rng, 1, 1)(0);
    } else {
      const int a = uniform_int(rng, 0, independent_eq - 1),
                b = uniform_int(rng, 0, independent_eq - 1);
      q.A_eq.row(i) = uniform(rng, -2, 2) * q.A_eq.row(a) + uniform(rng, -2, 2) * q.A_eq.row(b);
    }
  }
  q.b_eq = q.A_eq * x;
  // Rows: a base set of independent active rows (some weakly active), copies and combos of
  // them (active too, multiplier 0), and inactive rows.
  const int room = std::max(0, n - independent_eq);
  const int base_active = std::min(room, m_in / 3);
  Eigen::VectorXd lambda_A = Eigen::VectorXd::Zero(m_in);
  for (int i = 0; i < m_in; ++i) {
    const int side = uniform(rng, 0, 1) < 0.5 ? -1 : 1;
    double lambda = 0.0;
    bool active = true;
    if (i < base_active) {
      q.A.row(i) = gaussian(rng, 1, n) * row_scale(rng);
      lambda = uniform(rng, 0, 1) < 0.4 ? 0.0 : uniform(rng, 0.1, 2.0);  // 40 % weakly active
    } else if (i < 2 * base_active && base_active > 0) {
      const int a = uniform_int(rng, 0, base_active - 1), b = uniform_int(rng, 0, base_active - 1);
      if (uniform(rng, 0, 1) < 0.5) {
        q.A.row(i) = uniform(rng, 0.1, 10.0) * q.A.row(a);  // scaled duplicate
      } else {
        q.A.row(i) = uniform(rng, -2, 2) * q.A.row(a) + uniform(rng, -2, 2) * q.A.row(b);
      }
    } else {
      q.A.row(i) = gaussian(rng, 1, n) * row_scale(rng);
      active = false;
    }
    const double v = q.A.row(i).dot(x), norm = q.A.row(i).norm();
    if (active) {
      q.lb_A[i] = side < 0 ? v : v - uniform(rng, 0.5, 2.0) * norm;
      q.ub_A[i] = side < 0 ? v + uniform(rng, 0.5, 2.0) * norm : v;
      lambda_A[i] = side < 0 ? lambda : -lambda;
    } else {
      q.lb_A[i] = v - uniform(rng, 0.1, 2.0) * norm;
      q.ub_A[i] = uniform(rng, 0, 1) < 0.3 ? kInf : v + uniform(rng, 0.1, 2.0) * norm;
    }
  }
  Eigen::VectorXd lambda_x = Eigen::VectorXd::Zero(n);
  if (bounds) {
    for (int j = 0; j < n; ++j) {
      q.lb[j] = x[j] - uniform(rng, 0.1, 2.0);
      q.ub[j] = x[j] + uniform(rng, 0.1, 2.0);
    }
  }
  q.g = q.A_eq.transpose() * lambda_eq + q.A.transpose() * lambda_A + lambda_x - q.H * x;
  f.lambda_eq_star = lambda_eq;
  f.lambda_A_star = lambda_A;
  return f;
}

// Infeasible: a feasible problem with a contradiction injected, of one of four kinds.
inline FamilyProblem infeasible_problem(Rng& rng, int n, int m_eq, int m_in, bool bounds) {
  FamilyProblem f = feasible_problem(rng, n, m_eq, std::max(m_in, 4), bounds,
                                     std::pow(10.0, uniform(rng, 0.0, 3.0)));
  QpInstance& q = f.q;
  const int kind = uniform_int(rng, 0, (m_eq >= 2 ? 3 : 2) + (bounds ? 1 : 0));
  const double gap = uniform(rng, 0.01, 1.0);
  const int last = static_cast<int>(q.m_in()) - 1;
  if (kind == 0) {
    // A scaled copy of row 0 whose lower side lies above row 0's upper side.
    const double s = uniform(rng, 0.1, 10.0);
    q.A.row(last) = s * q.A.row(0);
    if (!std::isfinite(q.ub_A[0])) {
      q.ub_A[0] = (std::isfinite(q.lb_A[0]) ? q.lb_A[0] : 0.0) + q.A.row(0).norm();
    }
    q.lb_A[last] = s * q.ub_A[0] + gap * q.A.row(last).norm();
    q.ub_A[last] = kInf;
  } else if (kind == 1 || kind == 4) {
    // Row 2 = row 0 + row 1 with its lower side above the sum of their upper sides.
    for (int r : {0, 1}) {
      if (!std::isfinite(q.ub_A[r])) {
        q.ub_A[r] = (std::isfinite(q.lb_A[r]) ? q.lb_A[r] : 0.0) + q.A.row(r).norm();
      }
      if (!std::isfinite(q.lb_A[r])) q.lb_A[r] = q.ub_A[r] - q.A.row(r).norm();
    }
    q.A.row(2) = q.A.row(0) + q.A.row(1);
    q.lb_A[2] = q.ub_A[0] + q.ub_A[1] + gap * q.A.row(2).norm();
    q.ub_A[2] = kInf;
    if (kind == 4) {  // plus bounds: Σx ≥ Σ ub + gap
      for (int j = 0; j < n; ++j) {
        if (!std::isfinite(q.ub[j])) q.ub[j] = (std::isfinite(q.lb[j]) ? q.lb[j] : 0.0) + 1.0;
      }
      q.A.row(last).setOnes();
      q.lb_A[last] = q.ub.sum() + gap;
      q.ub_A[last] = kInf;
    }
  } else if (kind == 2) {
    // Upper side of a combination below the sum of the lower sides (the mirror case).
    for (int r : {0, 1}) {
      if (!std::isfinite(q.lb_A[r])) {
        q.lb_A[r] = (std::isfinite(q.ub_A[r]) ? q.ub_A[r] : 0.0) - q.A.row(r).norm();
      }
    }
    q.A.row(2) = 2.0 * q.A.row(0) + 0.5 * q.A.row(1);
    q.ub_A[2] = 2.0 * q.lb_A[0] + 0.5 * q.lb_A[1] - gap * q.A.row(2).norm();
    q.lb_A[2] = -kInf;
  } else {
    // Inconsistent equalities: row 1 = 3·row 0 with b_1 ≠ 3·b_0.
    q.A_eq.row(1) = 3.0 * q.A_eq.row(0);
    q.b_eq[1] = 3.0 * q.b_eq[0] + gap * q.A_eq.row(1).norm();
  }
  return f;
}

}  // namespace moth::control::qp::test
