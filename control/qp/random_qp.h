#pragma once
// Random strictly convex QPs with a known optimum, in slowly varying sequences like a control
// loop's (used by `moth qp random`, the benchmarks and the tests).
//
// Each tick k the generator picks x*(k), and for every row and bound a smooth activity
// s_i(k) = c_i + a·sin(ω_i k + φ_i). s_i > 0: the row is active at its chosen side with
// multiplier s_i·(row scale); s_i ≤ 0: it is inactive with slack −s_i + margin·|s_i| (so slack
// and multiplier both pass through zero when the row changes state, as in a real loop). Then
// g = A_eqᵀλ_eq + Aᵀλ_A + λ_x − H x* makes x* the unique optimum, with a known active set.
#include <Eigen/Core>
#include <cstdint>
#include <random>
#include <vector>

#include "control/qp/instance.h"

namespace moth::control::qp {

struct RandomQpShape {
  int n{36};
  int m_eq{0};
  int m_in{48};
  double active_fraction{0.5};  // of the general rows; bounds use a quarter of it
  bool bounds{true};
  double condition{1e2};          // cond(H) (eigenvalues log-spaced in [1, condition])
  double row_scale_spread{1.0};   // rows scaled by 10^U(-s, s): badly scaled rows if s > 0
  bool fixed_hessian{false};      // H constant over the sequence
  bool fixed_constraints{false};  // A_eq and A constant over the sequence
  double period_ticks{400.0};     // typical period of the activity functions
};

class RandomQpSequence {
 public:
  RandomQpSequence(const RandomQpShape& shape, std::uint64_t seed);

  // Writes tick k's instance into `out` (resized as needed) and its known optimum into
  // `x_star` / `active_star` (layout of QpResult::active).
  void make(int tick, QpInstance& out, Eigen::VectorXd& x_star,
            std::vector<std::int8_t>& active_star) const;

  [[nodiscard]] const RandomQpShape& shape() const { return shape_; }

 private:
  RandomQpShape shape_;
  Eigen::MatrixXd U_;                        // eigenvectors of H
  Eigen::VectorXd eig_;                      // eigenvalues of H
  Eigen::MatrixXd P_;                        // symmetric perturbation, |P| = 1
  Eigen::MatrixXd A_eq0_, A_eq1_, A0_, A1_;  // constraint rows and their drift directions
  Eigen::VectorXd x0_, x_amp_, x_freq_, x_phase_;
  Eigen::VectorXd lambda_eq0_;
  // Per inequality (rows then bounds): offset c, frequency, phase, side (-1/+1), width of the
  // interval, whether the far side is infinite.
  Eigen::VectorXd c_, freq_, phase_, width_;
  std::vector<std::int8_t> side_;
  std::vector<bool> far_infinite_;
  double amplitude_{1.0};
};

// Convenience: ticks 0..count-1 of a sequence, each solved by moth (cold) so that the
// instances carry moth's solution and status, as a dump written by a caller would.
std::vector<QpInstance> random_qp_instances(const RandomQpShape& shape, int count,
                                            std::uint64_t seed);

}  // namespace moth::control::qp
