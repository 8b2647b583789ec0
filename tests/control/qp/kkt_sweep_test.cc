// Thousands of random problems, 5–120 variables and 0–250 general rows (plus equalities and
// bounds), in four families; each result is checked against the KKT conditions by the test's
// own checker (qp_test_util.h), or, for infeasible ones, through the Farkas certificate.
//
// Tolerances. The solver stops when no normalised row is violated by more than 1e-9·(1+|b|),
// so primal ≤ 1e-8 leaves a decade for the final check's arithmetic. x = J y with
// J = L⁻ᵀQ carries a relative error of O(n·ε·κ(L)) = O(n·ε·√κ(H)); the stationarity residual
// relative to the largest term of Hx + g = Σλn is therefore bounded by ~1e-14·√κ(H) at n ≤ 120,
// and we allow 1e-11 + 1e-13·√κ(H) (1e-8 at κ = 1e10). Multipliers are clamped at 0 by
// construction (dual ≤ 1e-12) and inactive rows carry λ = 0, so complementarity is
// |λ|·(round-off of an active row) ≤ 1e-9 relative.
#include <gtest/gtest.h>

#include <cstdio>

#include "control/qp/solver.h"
#include "problem_families.h"

// The same sweep runs as the `unit` test (scale 1) and, ten times larger with other seeds, as
// the `slow` test (QP_SWEEP_SCALE=10, see CMakeLists.txt).
#ifndef QP_SWEEP_SCALE
#define QP_SWEEP_SCALE 1
#define QP_SWEEP_SUITE QpKktSweep
#else
#define QP_SWEEP_SUITE QpKktSweepSlow
#endif

namespace moth::control::qp {
namespace {

using test::Family;
constexpr int kScale = QP_SWEEP_SCALE;

struct SweepStats {
  int solved{}, optimal{}, infeasible{};
  double worst_stationarity{}, worst_primal{}, worst_dual{}, worst_complementarity{};
  double worst_x_error{};
  long iterations{};
};

void sweep(Family family, int count, std::uint64_t seed, int n_max, int m_max, SweepStats* stats) {
  test::Rng rng(seed);
  QpSolver solver;
  solver.reserve(n_max, n_max, m_max + 4);
  QpResult r;
  r.reserve(n_max, n_max, m_max + 4);
  for (int k = 0; k < count; ++k) {
    // Sizes skewed towards small problems, covering the whole range.
    const int n = 5 + static_cast<int>((n_max - 5) * std::pow(test::uniform(rng, 0, 1), 2.0));
    const int m_in = static_cast<int>(m_max * std::pow(test::uniform(rng, 0, 1), 2.0));
    const int m_eq = test::uniform(rng, 0, 1) < 0.4 ? 0 : test::uniform_int(rng, 0, n / 3);
    const bool bounds = test::uniform(rng, 0, 1) < 0.7;
    test::FamilyProblem f;
    switch (family) {
      case Family::kWell:
        f = test::feasible_problem(rng, n, m_eq, m_in, bounds,
                                   std::pow(10.0, test::uniform(rng, 0, 3)));
        break;
      case Family::kIll:
        f = test::feasible_problem(rng, n, m_eq, m_in, bounds,
                                   std::pow(10.0, test::uniform(rng, 6, 10)));
        break;
      case Family::kDegenerate:
        f = test::degenerate_problem(rng, n, std::max(m_eq, 2), m_in, bounds);
        break;
      case Family::kInfeasible:
        f = test::infeasible_problem(rng, n, std::max(m_eq, 2), m_in, bounds);
        break;
    }
    const QpInstance& q = f.q;
    const QpStatus status = solver.solve(q.view(), QpSettings{}, r);
    ++stats->solved;
    stats->iterations += r.iterations;
    if (family == Family::kInfeasible) {
      ASSERT_EQ(status, QpStatus::kInfeasible)
          << "problem " << k << " n=" << n << " m_in=" << q.m_in();
      ++stats->infeasible;
      const test::CertificateCheck c = test::check_certificate(q, r);
      EXPECT_TRUE(c.signs_ok) << "problem " << k;
      EXPECT_LT(c.combination_norm, 1e-9) << "problem " << k;
      EXPECT_GT(c.gap, 1e-9) << "problem " << k;
      continue;
    }
    ASSERT_EQ(status, QpStatus::kOptimal) << "problem " << k << " n=" << n << " m_eq=" << q.m_eq()
                                          << " m_in=" << q.m_in() << " cond=" << f.cond;
    ++stats->optimal;
    const test::Kkt kkt = test::check_kkt(q, r.x.head(n), r.lambda_eq.head(q.m_eq()),
                                          r.lambda_A.head(q.m_in()), r.lambda_x.head(n));
    const double stationarity_tol = 1e-11 + 1e-13 * std::sqrt(f.cond);
    EXPECT_LT(kkt.stationarity, stationarity_tol) << "problem " << k << " cond " << f.cond;
    EXPECT_LT(kkt.primal, 1e-8) << "problem " << k;
    EXPECT_LT(kkt.dual, 1e-12) << "problem " << k;
    EXPECT_LT(kkt.complementarity, 1e-9) << "problem " << k;
    stats->worst_stationarity =
        std::max(stats->worst_stationarity, kkt.stationarity / stationarity_tol);
    stats->worst_primal = std::max(stats->worst_primal, kkt.primal);
    stats->worst_dual = std::max(stats->worst_dual, kkt.dual);
    stats->worst_complementarity = std::max(stats->worst_complementarity, kkt.complementarity);
    if (f.known_optimum) {
      // Strong convexity (H ⪰ μI, μ = 1 here) around the known optimum x* with multipliers λ*:
      //   f(x) ≥ f(x*) + Σ λ*_i n_iᵀ(x − x*) + ½μ|x − x*|²  and  n_iᵀ(x − x*) ≥ −viol_i(x),
      // so |x − x*|² ≤ 2/μ·(f(x) − f(x*) + Σ λ*_i viol_i(x)). Degenerate rows make x* sensitive
      // to the solver's (tolerated) violations; this bound is what the tolerances allow.
      const Eigen::VectorXd x = r.x.head(n);
      const Eigen::VectorXd ax = q.A * x;
      double slack_term = (q.A_eq * x - q.b_eq).cwiseAbs().dot(f.lambda_eq_star.cwiseAbs());
      for (Eigen::Index i = 0; i < q.m_in(); ++i) {
        const double l = f.lambda_A_star[i];
        if (l > 0.0) slack_term += l * std::max(0.0, q.lb_A[i] - ax[i]);
        if (l < 0.0) slack_term += -l * std::max(0.0, ax[i] - q.ub_A[i]);
      }
      const double f_star = 0.5 * f.x_star.dot(q.H * f.x_star) + q.g.dot(f.x_star);
      const double roundoff = 1e-13 * (1.0 + std::abs(f_star)) * q.n();
      const double bound_sq = 2.0 * (kkt.objective - f_star + slack_term + roundoff);
      const double err_sq = (x - f.x_star).squaredNorm();
      EXPECT_LE(err_sq, bound_sq) << "problem " << k;
      EXPECT_LE(kkt.objective, f_star + slack_term + roundoff) << "problem " << k;
      stats->worst_x_error = std::max(stats->worst_x_error, std::sqrt(err_sq));
    }
  }
}

void print(const char* name, const SweepStats& s) {
  std::printf(
      "%s: %d problems (%d optimal, %d infeasible), %.1f iterations each; worst "
      "stationarity/tol %.2g, primal %.2g, dual %.2g, complementarity %.2g, |x - x*| %.2g\n",
      name, s.solved, s.optimal, s.infeasible,
      static_cast<double>(s.iterations) / std::max(1, s.solved), s.worst_stationarity,
      s.worst_primal, s.worst_dual, s.worst_complementarity, s.worst_x_error);
}

TEST(QP_SWEEP_SUITE, WellConditionedProblemsMeetKkt) {
  SweepStats s;
  sweep(Family::kWell, 1200 * kScale, 101 * kScale, 120, 250, &s);
  print("well-conditioned", s);
}

TEST(QP_SWEEP_SUITE, IllConditionedProblemsMeetKktUpToCond1e10) {
  SweepStats s;
  sweep(Family::kIll, 500 * kScale, 202 * kScale, 120, 250, &s);
  print("ill-conditioned", s);
}

TEST(QP_SWEEP_SUITE, DegenerateProblemsReachTheKnownOptimum) {
  SweepStats s;
  sweep(Family::kDegenerate, 800 * kScale, 303 * kScale, 120, 250, &s);
  print("degenerate", s);
}

TEST(QP_SWEEP_SUITE, InfeasibleProblemsAreReportedWithAValidCertificate) {
  SweepStats s;
  sweep(Family::kInfeasible, 600 * kScale, 404 * kScale, 120, 250, &s);
  print("infeasible", s);
}

}  // namespace
}  // namespace moth::control::qp
