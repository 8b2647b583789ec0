// QpSolver, part 2: the dual active-set iteration, warm start and the result (part 1, the
// factors, is solver_factors.cc).
#include "control/qp/solver.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace moth::control::qp {

namespace {
constexpr double kNoStep = std::numeric_limits<double>::infinity();
}  // namespace

const char* to_string(QpStatus status) {
  switch (status) {
    case QpStatus::kOptimal:
      return "optimal";
    case QpStatus::kInfeasible:
      return "infeasible";
    case QpStatus::kIterationLimit:
      return "iteration_limit";
    case QpStatus::kNumericallySingular:
      return "numerically_singular";
    case QpStatus::kNonConvex:
      return "non_convex";
    case QpStatus::kInvalidInput:
      return "invalid_input";
  }
  return "unknown";
}

void QpResult::reserve(Eigen::Index n, Eigen::Index m_eq, Eigen::Index m_in) {
  x = Eigen::VectorXd::Zero(n);
  lambda_eq = Eigen::VectorXd::Zero(m_eq);
  lambda_A = Eigen::VectorXd::Zero(m_in);
  lambda_x = Eigen::VectorXd::Zero(n);
  active.assign(static_cast<std::size_t>(m_in + n), 0);
  certificate.assign(static_cast<std::size_t>(n + 1), QpCertificateEntry{});
  certificate_size = 0;
}

void QpSolver::reserve(Eigen::Index n, Eigen::Index m_eq, Eigen::Index m_in) {
  n_cap_ = n;
  m_eq_cap_ = m_eq;
  m_in_cap_ = m_in;
  L_.setZero(n, n);
  J0_.setZero(n, n);
  J_.setZero(n, n);
  R_.setZero(n, n);
  active_.assign(static_cast<std::size_t>(n), Active{0, 0});
  lambda_.setZero(n);
  scale_eq_.setOnes(m_eq);
  scale_A_.setOnes(m_in);
  for (Eigen::VectorXd* v : {&x_, &x_last_, &d_, &z_, &r_, &w_, &c_}) v->setZero(n);
  Ax_.setZero(m_in);
  Aeq_x_.setZero(m_eq);
  state_.assign(static_cast<std::size_t>(m_in + n), 0);
  working_set_.assign(static_cast<std::size_t>(m_in + n), 0);
  have_factor_ = false;
  have_state_ = false;
}

void QpSolver::set_working_set(std::span<const std::int8_t> active) {
  const std::size_t count = std::min(active.size(), working_set_.size());
  std::copy_n(active.begin(), count, working_set_.begin());
  std::fill(working_set_.begin() + static_cast<std::ptrdiff_t>(count), working_set_.end(), 0);
  have_state_ = false;
}

QpStatus QpSolver::fail(QpStatus status, QpResult& result) {
  ++failure_count_;
  have_state_ = false;
  result.status = status;
  if (result.x.size() >= n_) result.x.head(n_) = x_last_.head(n_);
  return status;
}

bool QpSolver::most_violated(const QpProblemView& p, const QpSettings& s, std::int32_t* index,
                             std::int8_t* side) {
  double worst = 0.0;
  bool found = false;
  const double tol = s.primal_tolerance;
  if (m_in_ > 0) {
    auto Ax = Ax_.head(m_in_);
    Ax.noalias() = p.A * x_.head(n_);
    for (Eigen::Index r = 0; r < m_in_; ++r) {
      if (state_[static_cast<std::size_t>(r)] != 0) continue;
      const double k = scale_A_[r];
      const double lo = k * (p.lb_A[r] - Ax[r]);
      const double hi = k * (Ax[r] - p.ub_A[r]);
      // Violation beyond tolerance, measured in units of the tolerance so that rows with
      // large right-hand sides are not starved.
      const double v_lo = lo - tol * (1.0 + std::abs(k * p.lb_A[r]));
      const double v_hi = hi - tol * (1.0 + std::abs(k * p.ub_A[r]));
      if (v_lo > 0.0 && lo > worst) {
        worst = lo;
        *index = static_cast<std::int32_t>(m_eq_ + r);
        *side = -1;
        found = true;
      } else if (v_hi > 0.0 && hi > worst) {
        worst = hi;
        *index = static_cast<std::int32_t>(m_eq_ + r);
        *side = 1;
        found = true;
      }
    }
  }
  if (has_bounds_) {
    for (Eigen::Index j = 0; j < n_; ++j) {
      if (state_[static_cast<std::size_t>(m_in_ + j)] != 0) continue;
      const double lo = p.lb[j] - x_[j];
      const double hi = x_[j] - p.ub[j];
      if (lo - tol * (1.0 + std::abs(p.lb[j])) > 0.0 && lo > worst) {
        worst = lo;
        *index = static_cast<std::int32_t>(m_eq_ + m_in_ + j);
        *side = -1;
        found = true;
      } else if (hi - tol * (1.0 + std::abs(p.ub[j])) > 0.0 && hi > worst) {
        worst = hi;
        *index = static_cast<std::int32_t>(m_eq_ + m_in_ + j);
        *side = 1;
        found = true;
      }
    }
  }
  return found;
}

void QpSolver::fill_certificate(std::int32_t index, std::int8_t side, double sign,
                                QpResult& result) const {
  // Normalised rows: n_p = Σ r_k n_k with every inequality r_k ≤ 0, so y = (1, −r) gives
  // Σ y ñ = 0 and Σ y b̃ = b̃_p − ñ_pᵀx > 0 at the current x (which satisfies the active rows).
  // Unnormalised weights are y·scale.
  auto row_scale = [&](std::int32_t i) {
    if (i < m_eq_) return scale_eq_[i];
    if (i < m_eq_ + m_in_) return scale_A_[i - m_eq_];
    return 1.0;
  };
  int count = 0;
  result.certificate[0] = QpCertificateEntry{index, side, sign * row_scale(index)};
  ++count;
  for (int k = 0; k < q_; ++k) {
    const double y = -sign * r_[k];
    if (y == 0.0) continue;
    const Active& a = active_[static_cast<std::size_t>(k)];
    result.certificate[static_cast<std::size_t>(count++)] =
        QpCertificateEntry{a.index, a.side, y * row_scale(a.index)};
  }
  result.certificate_size = count;
}

int QpSolver::drop_negative_multipliers(const QpProblemView& p, const QpSettings& s) {
  // Dual feasibility of the start: while an inequality multiplier is negative, the set is not
  // the optimal one for its own rows; drop the worst and re-solve (at most q times).
  int drops = 0;
  for (;;) {
    double worst = 0.0;
    int k_worst = -1;
    const double threshold = -s.dual_tolerance * (1.0 + lambda_.head(q_).lpNorm<Eigen::Infinity>());
    for (int k = q_eq_; k < q_; ++k) {
      if (lambda_[k] < threshold && lambda_[k] < worst) {
        worst = lambda_[k];
        k_worst = k;
      }
    }
    if (k_worst < 0) return drops;
    drop_active(k_worst);
    solve_active_system(p);
    ++drops;
  }
}

QpStatus QpSolver::solve(const QpProblemView& p, const QpSettings& s, QpResult& result) {
  ++solve_count_;
  result.iterations = 0;
  result.certificate_size = 0;
  result.regularisation = 0.0;
  const Eigen::Index n = p.n();
  const bool fits = n > 0 && n <= n_cap_ && p.m_eq() <= m_eq_cap_ && p.m_in() <= m_in_cap_;
  const bool shape_ok = fits && p.H.cols() == n && p.g.size() == n && p.A_eq.cols() == n &&
                        p.b_eq.size() == p.m_eq() && p.A.cols() == n && p.lb_A.size() == p.m_in() &&
                        p.ub_A.size() == p.m_in() && (p.lb.size() == 0 || p.lb.size() == n) &&
                        p.ub.size() == p.lb.size() && result.x.size() >= n &&
                        result.lambda_eq.size() >= p.m_eq() && result.lambda_A.size() >= p.m_in() &&
                        result.lambda_x.size() >= n &&
                        result.active.size() >= static_cast<std::size_t>(p.m_in() + n) &&
                        result.certificate.size() >= static_cast<std::size_t>(n + 1);
  if (!shape_ok) {
    n_ = std::min(n_, result.x.size());
    return fail(QpStatus::kInvalidInput, result);
  }
  if (n != n_ || p.m_eq() != m_eq_ || p.m_in() != m_in_) {
    have_factor_ = false;
    have_state_ = false;
    x_last_.setZero();
  }
  n_ = n;
  m_eq_ = p.m_eq();
  m_in_ = p.m_in();
  has_bounds_ = p.has_bounds();
  const auto bad_interval = [](const auto& lo, const auto& hi) {
    return !((lo.array() <= hi.array()).all() && (lo.array() < kInf).all() &&
             (hi.array() > -kInf).all());
  };
  // Matrices promised unchanged were checked by the solve that first saw them.
  const bool matrices_known = s.constraints_unchanged && have_state_;
  if (!p.g.allFinite() || !p.b_eq.allFinite() ||
      (!matrices_known && (!p.A_eq.allFinite() || !p.A.allFinite())) ||
      bad_interval(p.lb_A, p.ub_A) || (has_bounds_ && bad_interval(p.lb, p.ub))) {
    return fail(QpStatus::kInvalidInput, result);
  }

  const bool warm = s.warm_start == WarmStart::kFromWorkingSet;
  const bool reuse_factor = s.hessian_unchanged && have_factor_;
  const bool reuse_state = warm && reuse_factor && s.constraints_unchanged && have_state_;
  if (!reuse_factor) {
    have_factor_ = false;
    have_state_ = false;
    const QpStatus st = factorise(p, s, &regularisation_);
    if (st != QpStatus::kOptimal) return fail(st, result);
    have_factor_ = true;
  }
  result.regularisation = regularisation_;
  have_state_ = false;  // until this solve ends optimal

  auto J = J_.topLeftCorner(n, n);
  if (!reuse_state) {
    compute_scales(p);
    J = J0_.topLeftCorner(n, n);
    q_ = 0;
    q_eq_ = 0;
    redundant_eq_ = 0;
    std::fill(state_.begin(), state_.end(), 0);
    for (Eigen::Index i = 0; i < m_eq_; ++i) {
      const auto index = static_cast<std::int32_t>(i);
      const double b = project_normal(p, index, 0);
      bool dependent = false;
      const double d2_norm = null_space_step(s, &dependent);
      if (!dependent) {
        append_active(index, 0, 0.0, d2_norm);
        ++q_eq_;
        continue;
      }
      // A row dependent on earlier ones: a_i = Σ r_k a_k. Redundant if b_i = Σ r_k b_k,
      // otherwise the equalities contradict each other (certificate y = ±(1, −r)).
      r_.head(q_) = d_.head(q_);
      R_.topLeftCorner(q_, q_).triangularView<Eigen::Upper>().solveInPlace(r_.head(q_));
      double combination = 0.0, magnitude = std::abs(b);
      for (int k = 0; k < q_; ++k) {
        const Active& a = active_[static_cast<std::size_t>(k)];
        const double term = r_[k] * rhs(p, a.index, a.side);
        combination += term;
        magnitude += std::abs(term);
      }
      const double gap = b - combination;
      if (std::abs(gap) > s.infeasibility_tolerance * (1.0 + magnitude)) {
        fill_certificate(index, 0, gap > 0.0 ? 1.0 : -1.0, result);
        return fail(QpStatus::kInfeasible, result);
      }
      ++redundant_eq_;
    }
    if (warm) {
      for (Eigen::Index c = 0; c < m_in_ + n && q_ < n; ++c) {
        const std::int8_t side = working_set_[static_cast<std::size_t>(c)];
        if (side == 0) continue;
        const auto index = static_cast<std::int32_t>(m_eq_ + c);
        if (!std::isfinite(rhs(p, index, side))) continue;
        (void)project_normal(p, index, side);
        bool dependent = false;
        const double d2_norm = null_space_step(s, &dependent);
        if (!dependent) append_active(index, side, 0.0, d2_norm);
      }
    }
  }
  solve_active_system(p);
  if (q_ > q_eq_) (void)drop_negative_multipliers(p, s);

  int refinements = 0, releases = 0;
  set_aside_ = 0;
  for (std::int8_t& st : state_) {
    if (st == kSetAside) st = 0;
  }
  for (;;) {
    std::int32_t p_index = 0;
    std::int8_t p_side = 0;
    if (!most_violated(p, s, &p_index, &p_side)) {
      if (release_set_aside(p, s, &releases)) continue;
      if (result.iterations == 0) break;  // x and λ came from solve_active_system: exact
      // x and λ were reached by steps; recompute them from the factors, which removes the
      // drift, and re-check. The last word is always an exact solve (then the KKT check).
      solve_active_system(p);
      if (refinements >= 2) {
        (void)most_violated(p, s, &p_index, &p_side);  // refresh A x for the residuals
        break;
      }
      ++refinements;
      if (q_ > q_eq_ && drop_negative_multipliers(p, s) > 0) continue;
      if (!most_violated(p, s, &p_index, &p_side)) {
        if (release_set_aside(p, s, &releases)) continue;
        break;
      }
    }
    double u = 0.0;  // multiplier of the constraint being added
    for (;;) {
      if (result.iterations >= s.max_iterations) return fail(QpStatus::kIterationLimit, result);
      ++result.iterations;
      const double b_p = project_normal(p, p_index, p_side);
      bool dependent = false;
      const double d2_norm = null_space_step(s, &dependent);
      const int q = q_;
      r_.head(q) = d_.head(q);
      if (q > 0) R_.topLeftCorner(q, q).triangularView<Eigen::Upper>().solveInPlace(r_.head(q));
      double t1 = kNoStep;  // partial step: an active multiplier reaches zero
      int k_block = -1;
      for (int k = q_eq_; k < q; ++k) {
        if (r_[k] > 0.0) {
          const double ratio = lambda_[k] / r_[k];
          if (ratio < t1) {
            t1 = ratio;
            k_block = k;
          }
        }
      }
      const double slack = normal_dot_x(p, p_index, p_side) - b_p;  // < 0 while violated
      const double t2 = dependent ? kNoStep : std::max(0.0, -slack) / (d2_norm * d2_norm);
      if (t1 == kNoStep && t2 == kNoStep) {
        // n_p = Σ r_k n_k with no multiplier able to give way. The gap b_p − Σ r_k b_k equals
        // −slack here; above round-off it proves infeasibility, below it the row is redundant.
        double magnitude = std::abs(b_p);
        for (int k = 0; k < q; ++k) {
          const Active& a = active_[static_cast<std::size_t>(k)];
          magnitude += std::abs(r_[k] * rhs(p, a.index, a.side));
        }
        if (-slack > s.infeasibility_tolerance * (1.0 + magnitude)) {
          fill_certificate(p_index, p_side, 1.0, result);
          return fail(QpStatus::kInfeasible, result);
        }
        state_[static_cast<std::size_t>(p_index - m_eq_)] = kSetAside;
        ++set_aside_;
        if (u > 0.0) {  // x carried p's partial multiplier: return to the active set's optimum
          solve_active_system(p);
          (void)drop_negative_multipliers(p, s);
        }
        break;
      }
      const double t = std::min(t1, t2);
      if (!dependent) x_.head(n) += t * z_.head(n);
      lambda_.head(q) -= t * r_.head(q);
      for (int k = q_eq_; k < q; ++k) lambda_[k] = std::max(lambda_[k], 0.0);
      u += t;
      if (t2 <= t1) {
        append_active(p_index, p_side, u, d2_norm);
        break;
      }
      lambda_[k_block] = 0.0;
      drop_active(k_block);
    }
    if (!x_.head(n).allFinite()) return fail(QpStatus::kNumericallySingular, result);
  }
  return write_result(p, s, result);
}

bool QpSolver::release_set_aside(const QpProblemView& p, const QpSettings& s, int* releases) {
  // Rows set aside as redundant were combinations of the active rows of their time. If one of
  // them is now violated beyond the infeasibility tolerance, put them all back in play.
  if (set_aside_ == 0 || *releases >= 3) return false;
  bool violated = false;
  for (std::size_t c = 0; c < state_.size() && !violated; ++c) {
    if (state_[c] != kSetAside) continue;
    const auto index = static_cast<std::int32_t>(m_eq_ + static_cast<Eigen::Index>(c));
    for (const std::int8_t side : {std::int8_t{-1}, std::int8_t{1}}) {
      const double b = rhs(p, index, side);
      if (!std::isfinite(b)) continue;
      const double slack = normal_dot_x(p, index, side) - b;
      violated = violated || -slack > s.infeasibility_tolerance * (1.0 + std::abs(b));
    }
  }
  for (std::int8_t& st : state_) {
    if (st == kSetAside && violated) st = 0;
  }
  if (violated) {
    set_aside_ = 0;
    ++*releases;
  }
  return violated;
}

QpStatus QpSolver::write_result(const QpProblemView& p, const QpSettings& s, QpResult& result) {
  const Eigen::Index n = n_;
  result.x.head(n) = x_.head(n);
  result.lambda_eq.head(m_eq_).setZero();
  result.lambda_A.head(m_in_).setZero();
  result.lambda_x.head(n).setZero();
  std::fill(result.active.begin(), result.active.begin() + (m_in_ + n), 0);
  for (int k = 0; k < q_; ++k) {
    const Active& a = active_[static_cast<std::size_t>(k)];
    const auto i = static_cast<Eigen::Index>(a.index);
    const double sign = a.side > 0 ? -1.0 : 1.0;
    if (i < m_eq_) {
      result.lambda_eq[i] = lambda_[k] * scale_eq_[i];
    } else if (i < m_eq_ + m_in_) {
      result.lambda_A[i - m_eq_] = sign * lambda_[k] * scale_A_[i - m_eq_];
      result.active[static_cast<std::size_t>(i - m_eq_)] = a.side;
    } else {
      result.lambda_x[i - m_eq_ - m_in_] = sign * lambda_[k];
      result.active[static_cast<std::size_t>(i - m_eq_)] = a.side;
    }
  }
  result.active_count = q_ - q_eq_;
  result.redundant_equalities = redundant_eq_;
  // KKT residuals from what the loop already holds: A x (Ax_, computed for the last violation
  // scan at this x), the active list and the row scales. O(n² + q·n + m).
  auto grad = c_.head(n);
  grad.noalias() = p.H.selfadjointView<Eigen::Lower>() * x_.head(n);
  result.objective = 0.5 * x_.head(n).dot(grad) + p.g.dot(x_.head(n));
  double scale = std::max({1.0, grad.lpNorm<Eigen::Infinity>(), p.g.lpNorm<Eigen::Infinity>()});
  grad += p.g;
  double dual = 0.0, complementarity = 0.0;
  for (int k = 0; k < q_; ++k) {
    const Active& a = active_[static_cast<std::size_t>(k)];
    const auto i = static_cast<Eigen::Index>(a.index);
    double lambda = 0.0, slack = 0.0;
    if (i < m_eq_) {
      lambda = result.lambda_eq[i];
      grad -= lambda * p.A_eq.row(i).transpose();
      scale = std::max(scale, std::abs(lambda) / scale_eq_[i]);
    } else if (i < m_eq_ + m_in_) {
      const Eigen::Index r = i - m_eq_;
      lambda = result.lambda_A[r];
      grad -= lambda * p.A.row(r).transpose();
      scale = std::max(scale, std::abs(lambda) / scale_A_[r]);
      slack = a.side < 0 ? Ax_[r] - p.lb_A[r] : p.ub_A[r] - Ax_[r];
    } else {
      const Eigen::Index j = i - m_eq_ - m_in_;
      lambda = result.lambda_x[j];
      grad[j] -= lambda;
      scale = std::max(scale, std::abs(lambda));
      slack = a.side < 0 ? x_[j] - p.lb[j] : p.ub[j] - x_[j];
    }
    if (a.side != 0) {
      dual = std::max(dual, a.side < 0 ? -lambda : lambda);
      complementarity = std::max(complementarity, std::abs(lambda * slack));
    }
  }
  double primal = 0.0, primal_relative = 0.0;
  const auto violation = [&](double v, double lo, double hi, double k) {
    const double e = std::max({0.0, lo - v, v - hi});
    if (e > 0.0) {
      primal = std::max(primal, e);
      const double bound = v < lo ? lo : hi;
      primal_relative = std::max(primal_relative, k * e / (1.0 + k * std::abs(bound)));
    }
  };
  if (m_eq_ > 0) {
    auto v = Aeq_x_.head(m_eq_);
    v.noalias() = p.A_eq * x_.head(n);
    for (Eigen::Index i = 0; i < m_eq_; ++i) violation(v[i], p.b_eq[i], p.b_eq[i], scale_eq_[i]);
  }
  for (Eigen::Index r = 0; r < m_in_; ++r) violation(Ax_[r], p.lb_A[r], p.ub_A[r], scale_A_[r]);
  if (has_bounds_) {
    for (Eigen::Index j = 0; j < n; ++j) violation(x_[j], p.lb[j], p.ub[j], 1.0);
  }
  result.stationarity = grad.lpNorm<Eigen::Infinity>();
  result.primal = primal;
  result.dual = dual;
  result.complementarity = complementarity;
  const double lambda_scale = 1.0 + lambda_.head(q_).lpNorm<Eigen::Infinity>();
  double dual_normalised = 0.0;
  for (int k = q_eq_; k < q_; ++k) dual_normalised = std::max(dual_normalised, -lambda_[k]);
  const bool accurate = result.stationarity <= s.kkt_check_tolerance * scale &&
                        primal_relative <= s.kkt_check_tolerance &&
                        dual_normalised <= s.kkt_check_tolerance * lambda_scale;
  if (!accurate) return fail(QpStatus::kNumericallySingular, result);
  result.status = QpStatus::kOptimal;
  x_last_.head(n) = x_.head(n);
  std::copy_n(result.active.begin(), m_in_ + n, working_set_.begin());
  have_state_ = true;
  return QpStatus::kOptimal;
}

}  // namespace moth::control::qp
