#pragma once
// QpSolver: Goldfarb–Idnani dual active-set method for dense strictly convex QPs (problem.h).
//
// Factor representation (Goldfarb & Idnani 1983; Powell's J/R form as in quadprog/eiquadprog):
//   J = L⁻ᵀ Q with H = L Lᵀ, so J Jᵀ = H⁻¹;  Jᵀ N = [R; 0] for the q active normals N (n×q),
//   R upper triangular. J1 = first q columns, J2 = the rest (a basis of the null space of Nᵀ in
//   the H metric). Adding a constraint is one Householder reflection on J2; dropping one is a
//   chain of Givens rotations on R and J. Every step is O(n²); no step refactorises.
// Bounds never become rows: their normal is ±e_j, so Jᵀ n is a row of J (O(n)).
// Rows are normalised (|a_i| = 1) on the fly, through per-row scale factors.
//
// Usage (RT path after reserve):
//   QpSolver solver;  solver.reserve(n, m_eq, m_in);  result.reserve(n, m_eq, m_in);
//   QpStatus s = solver.solve(problem, settings, result);   // allocation-free
#include <Eigen/Core>
#include <cstdint>
#include <span>

#include "control/qp/problem.h"

namespace moth::control::qp {

class QpSolver {
 public:
  // Sizes every scratch buffer for problems of up to n variables, m_eq equalities and m_in
  // general rows (smaller problems are fine). Not RT: allocates. Resets the warm-start state.
  void reserve(Eigen::Index n, Eigen::Index m_eq, Eigen::Index m_in);

  // Solves `problem`; writes x, multipliers, active set, residuals and status into `result`
  // (which must be reserved for at least the problem's size). On any status but kOptimal,
  // result.x is the last optimal solution (zero before the first) and failure_count() grows.
  [[nodiscard]] QpStatus solve(const QpProblemView& problem, const QpSettings& settings,
                               QpResult& result);

  // Sets the working set used by WarmStart::kFromWorkingSet: m_in + n entries in the layout of
  // QpResult::active (-1 lower, +1 upper, 0 inactive). Invalidates reusable factors.
  void set_working_set(std::span<const std::int8_t> active);
  [[nodiscard]] std::span<const std::int8_t> working_set() const {
    return {working_set_.data(), working_set_.size()};
  }

  [[nodiscard]] std::uint64_t failure_count() const { return failure_count_; }
  [[nodiscard]] std::uint64_t solve_count() const { return solve_count_; }

 private:
  struct Active {
    std::int32_t index;  // unified constraint index (problem.h)
    std::int8_t side;    // -1 lower, +1 upper, 0 equality
  };

  QpStatus factorise(const QpProblemView& p, const QpSettings& s, double* regularisation);
  void compute_scales(const QpProblemView& p);
  // Normalised "≥" row of constraint (index, side): writes d = Jᵀn into d_ and returns b.
  double project_normal(const QpProblemView& p, std::int32_t index, std::int8_t side);
  double normal_dot_x(const QpProblemView& p, std::int32_t index, std::int8_t side) const;
  double rhs(const QpProblemView& p, std::int32_t index, std::int8_t side) const;
  // With d_ = Jᵀn current: ‖d2‖, and z_ = J2 d2 when not dependent.
  double null_space_step(const QpSettings& s, bool* dependent);
  void append_active(std::int32_t index, std::int8_t side, double lambda, double d2_norm);
  void drop_active(int k);
  // x_ and lambda_ of the equality-constrained problem on the active set (exact, O(n²)).
  void solve_active_system(const QpProblemView& p);
  // Finds the most violated inactive constraint (normalised); false when none exceeds tol.
  bool most_violated(const QpProblemView& p, const QpSettings& s, std::int32_t* index,
                     std::int8_t* side);
  // Drops the most negative inequality multiplier and re-solves until none is negative.
  int drop_negative_multipliers(const QpProblemView& p, const QpSettings& s);
  void fill_certificate(std::int32_t index, std::int8_t side, double sign, QpResult& result) const;
  // At the end: re-admits the set-aside rows if one is violated; true if it did.
  bool release_set_aside(const QpProblemView& p, const QpSettings& s, int* releases);
  QpStatus write_result(const QpProblemView& p, const QpSettings& s, QpResult& result);
  QpStatus fail(QpStatus status, QpResult& result);

  Eigen::Index n_cap_{}, m_eq_cap_{}, m_in_cap_{};
  Eigen::Index n_{}, m_eq_{}, m_in_{};
  bool has_bounds_{};

  // Factors (n_cap × n_cap): Cholesky workspace, J0 = L⁻ᵀ, current J, R (upper, q×q used).
  Eigen::MatrixXd L_, J0_, J_, R_;
  bool have_factor_{};       // J0_ belongs to the last solve's H
  bool have_state_{};        // J_, R_, active_ belong to the last (optimal) solve's active set
  double regularisation_{};  // δ used by the factorisation in J0_

  std::vector<Active> active_;  // capacity n: equalities first, then inequalities
  Eigen::VectorXd lambda_;      // normalised multipliers of active_ (≥ 0 for inequalities)
  int q_{};                     // active count
  int q_eq_{};                  // of which equalities
  int redundant_eq_{};

  Eigen::VectorXd scale_eq_, scale_A_;  // 1/|row|
  Eigen::VectorXd x_, x_last_, d_, z_, r_, w_, c_;
  Eigen::VectorXd Ax_;                         // m_in: A x at the last violation scan
  Eigen::VectorXd Aeq_x_;                      // m_eq
  static constexpr std::int8_t kSetAside = 2;  // state_: redundant row, skipped for now
  std::vector<std::int8_t> state_;  // m_in + n: side of each active inequality, 0, or kSetAside
  int set_aside_{};
  std::vector<std::int8_t> working_set_;  // m_in + n: warm-start set

  std::uint64_t failure_count_{};
  std::uint64_t solve_count_{};
};

}  // namespace moth::control::qp
