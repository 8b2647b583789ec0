#pragma once
// The dense strictly convex QP solved by QpSolver, its settings and its result.
//
//   minimise    ½ xᵀ H x + gᵀ x
//   subject to  A_eq x = b_eq                 (m_eq rows)
//               lb_A ≤ A x ≤ ub_A             (m_in rows, two-sided, ±inf allowed)
//               lb ≤ x ≤ ub                   (n simple bounds, ±inf allowed; or none)
//
// Multiplier convention (one signed vector per constraint kind):
//   H x + g = A_eqᵀ λ_eq + Aᵀ λ_A + λ_x,
//   λ_A[i] > 0 only when row i is at its lower side, < 0 only at its upper side, 0 when inactive;
//   the same for λ_x and the bounds. λ_eq has any sign.
#include <Eigen/Core>
#include <cstdint>
#include <limits>
#include <vector>

namespace moth::control::qp {

inline constexpr double kInf = std::numeric_limits<double>::infinity();

// How the caller describes H's factorisation (see README.md, "Structured Hessians").
enum class HessianForm : std::uint8_t {
  kDense,          // the solver factorises H itself (Cholesky)
  kCholeskyUpper,  // H_factor = R, upper triangular, H = Rᵀ R
  kInverseFactor,  // H_factor = J0, any invertible n×n with J0 J0ᵀ = H⁻¹
};

// A non-owning view of caller-owned, column-major storage. Nothing is copied by solve().
// Binding a Ref to storage of another layout (row-major, strided) makes Eigen copy it: don't.
struct QpProblemView {
  using MatRef = Eigen::Ref<const Eigen::MatrixXd>;
  using VecRef = Eigen::Ref<const Eigen::VectorXd>;

  QpProblemView(MatRef H_in, VecRef g_in, MatRef A_eq_in, VecRef b_eq_in, MatRef A_in,
                VecRef lb_A_in, VecRef ub_A_in, VecRef lb_in, VecRef ub_in)
      : QpProblemView(H_in, g_in, A_eq_in, b_eq_in, A_in, lb_A_in, ub_A_in, lb_in, ub_in,
                      HessianForm::kDense, H_in) {}

  // With a caller-supplied factorisation of H (H itself is still read for the objective and the
  // KKT residuals).
  QpProblemView(MatRef H_in, VecRef g_in, MatRef A_eq_in, VecRef b_eq_in, MatRef A_in,
                VecRef lb_A_in, VecRef ub_A_in, VecRef lb_in, VecRef ub_in, HessianForm form,
                MatRef factor)
      : H(H_in),
        g(g_in),
        A_eq(A_eq_in),
        b_eq(b_eq_in),
        A(A_in),
        lb_A(lb_A_in),
        ub_A(ub_A_in),
        lb(lb_in),
        ub(ub_in),
        hessian_form(form),
        H_factor(factor) {}

  [[nodiscard]] Eigen::Index n() const { return H.rows(); }
  [[nodiscard]] Eigen::Index m_eq() const { return A_eq.rows(); }
  [[nodiscard]] Eigen::Index m_in() const { return A.rows(); }
  [[nodiscard]] bool has_bounds() const { return lb.size() != 0; }

  MatRef H;     // n×n, symmetric positive definite; only the lower triangle is read
  VecRef g;     // n
  MatRef A_eq;  // m_eq×n (m_eq may be 0)
  VecRef b_eq;  // m_eq
  MatRef A;     // m_in×n (m_in may be 0)
  VecRef lb_A;  // m_in, -inf: no lower side
  VecRef ub_A;  // m_in, +inf: no upper side
  VecRef lb;    // n, or size 0: no bounds at all
  VecRef ub;    // n, or size 0
  HessianForm hessian_form{HessianForm::kDense};
  MatRef H_factor;  // meaning set by hessian_form; unused for kDense
};

enum class QpStatus : std::uint8_t {
  kOptimal,
  kInfeasible,  // result.certificate proves it (Farkas), see QpResult
  kIterationLimit,
  kNumericallySingular,  // factorisation or final KKT check lost accuracy
  kNonConvex,            // H is not positive definite (and regularisation is off or too small)
  kInvalidInput,         // sizes differ from reserve(), NaN, lb > ub
};

const char* to_string(QpStatus status);

enum class WarmStart : std::uint8_t {
  kCold,            // start from the unconstrained minimum (plus equalities)
  kFromWorkingSet,  // start from the solver's working set: the last solve's active set, or the
                    // one given with QpSolver::set_working_set()
};

struct QpSettings {
  int max_iterations{1000};           // add/drop steps of the dual active-set loop
  double primal_tolerance{1e-12};     // on normalised rows: |a|=1, scaled by (1 + |b|)
  double dependency_tolerance{1e-9};  // sin of the angle below which a row counts as dependent
  double dual_tolerance{1e-12};       // multipliers above -tol count as non-negative
  // A violated row that is a combination of the active ones (Σ y n = 0) proves infeasibility
  // only if its gap Σ y b exceeds this, relative to 1 + Σ|y b|; below, the gap is round-off and
  // the row is set aside as redundant (re-checked at the end).
  double infeasibility_tolerance{1e-9};
  // Regularisation δ added to diag(H) when the Cholesky factorisation meets a pivot ≤ 0 that
  // is small (|pivot| ≤ δ·max diag). 0 disables it; result.regularisation reports what was used.
  double regularisation{0.0};
  // After the loop, the KKT residuals are checked; a relative stationarity residual above this
  // (relative to ‖Hx‖∞ + ‖g‖∞ + 1) is reported as kNumericallySingular instead of optimal.
  double kkt_check_tolerance{1e-6};
  WarmStart warm_start{WarmStart::kCold};
  // Caller's promises, for the fast paths. hessian_unchanged: H (and its factor) equal the last
  // solve's, so the factorisation is reused. constraints_unchanged: A_eq and A equal the last
  // solve's as well, so with warm start the active-set factors are reused too.
  bool hessian_unchanged{false};
  bool constraints_unchanged{false};
};

// Constraint indices in results and certificates: [0, m_eq) equality rows, [m_eq, m_eq+m_in)
// general rows, [m_eq+m_in, m_eq+m_in+n) bounds. Side: -1 lower (a x ≥ lb), +1 upper (a x ≤ ub),
// 0 equality.
struct QpCertificateEntry {
  std::int32_t index{};
  std::int8_t side{};
  double weight{};  // y ≥ 0 (any sign for equality rows)
};

// Caller-owned result, sized once by reserve() (QpSolver::reserve does not size it).
struct QpResult {
  void reserve(Eigen::Index n, Eigen::Index m_eq, Eigen::Index m_in);

  QpStatus status{QpStatus::kInvalidInput};
  Eigen::VectorXd x;          // n: the solution; on failure, the solver's last optimal solution
  Eigen::VectorXd lambda_eq;  // m_eq
  Eigen::VectorXd lambda_A;   // m_in (sign convention above)
  Eigen::VectorXd lambda_x;   // n (zero when there are no bounds)
  // Active set: m_in + n entries, general rows first then bounds; -1 lower, +1 upper, 0 inactive.
  std::vector<std::int8_t> active;
  int iterations{};            // add/drop steps in this solve
  int active_count{};          // inequality constraints active (rows + bounds)
  int redundant_equalities{};  // equality rows dropped as linearly dependent (and consistent)
  double objective{};
  double regularisation{};  // δ added to diag(H) in this solve, 0 if none
  // KKT residuals of the returned x and multipliers (∞-norms, unnormalised units).
  double stationarity{};     // ‖Hx + g − A_eqᵀλ_eq − Aᵀλ_A − λ_x‖
  double primal{};           // largest constraint violation
  double dual{};             // largest multiplier of the wrong sign
  double complementarity{};  // largest |λ_i · slack_i|
  // Infeasibility certificate (status kInfeasible): with each row in "≥" form (n_i, b_i) —
  // lower side (a, lb), upper side (−a, −ub), equality (a, b_eq) —
  //   Σ y_i n_i = 0  and  Σ y_i b_i > 0,
  // which no x can satisfy. Empty when the method cannot say (e.g. iteration limit).
  std::vector<QpCertificateEntry> certificate;
  int certificate_size{};
};

}  // namespace moth::control::qp
