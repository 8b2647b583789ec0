// What keeps the generator's phi_ddot defined every cycle (control/humanoid/README.md,
// "Feasibility"): eq. 4.16 on the reference holds phi_ddot = 0 whenever the reference is inside
// its window, and its intervals are never empty; a hand reference the joints cannot follow makes
// the exact QP infeasible, and the relaxed QP then answers (friction rows kept); with no QP
// answer at all, the fallback brakes the reference velocity instead of keeping it.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "control/humanoid/joint_limits.h"
#include "humanoid_test_util.h"

namespace moth::control::humanoid::testing {
namespace {

TEST(ReferenceBounds, HoldZeroInsideTheWindowAndNeverCross) {
  const GeneratorModel m = make_model("hrp2", config_of(GeneratorKind::kQp));
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  Eigen::VectorXd phi(m.n), phi_ref(m.n), phi_dot_ref(m.n), lb(m.n), ub(m.n);
  for (int trial = 0; trial < 2000; ++trial) {
    const bool inside = trial % 2 == 0;
    for (int j = 0; j < m.n; ++j) {
      phi[j] = m.position_min[j] + unit(rng) * (m.position_max[j] - m.position_min[j]);
      const double reach = m.tau_max_Nm[j] / m.servo_gain[j];
      const double lo = std::max(phi[j] - reach, m.position_min[j]);
      const double hi = std::min(phi[j] + reach, m.position_max[j]);
      const double spread = inside ? 1.0 : 3.0;  // outside: up to a window beyond either edge
      phi_ref[j] = lo + (hi - lo) * (0.5 + spread * (unit(rng) - 0.5));
      phi_dot_ref[j] = (2.0 * unit(rng) - 1.0) * m.velocity_max[j] * (inside ? 1.0 : 3.0);
    }
    reference_acceleration_bounds(m, phi, phi_ref, phi_dot_ref, lb, ub);
    for (int j = 0; j < m.n; ++j) {
      ASSERT_LE(lb[j], ub[j]) << "joint " << j << " trial " << trial;
      if (inside) {
        ASSERT_LE(lb[j], 0.0) << "joint " << j << " trial " << trial;
        ASSERT_GE(ub[j], 0.0) << "joint " << j << " trial " << trial;
      }
    }
  }
}

class Feasibility : public ::testing::Test {
 protected:
  void build(const GeneratorConfig& config) {
    model_ = std::make_unique<GeneratorModel>(make_model("hrp2", config));
    data_ = std::make_unique<GeneratorData>(*model_);
    in_ = std::make_unique<GeneratorIn>(*model_);
    out_ = std::make_unique<GeneratorOut>(*model_);
    standing_state(*model_, *in_);
    step(*model_, *data_, *in_, *out_);
    ASSERT_FALSE(out_->fallback);
    // A hand orientation 3 rad off: eq. 4.8 asks K_p * 3 = 300 rad/s^2 of the hand, more than the
    // torque windows of eq. 4.16 allow the arm.
    in_->hand_ref_W[0].R =
        rbd::Matrix3(Eigen::AngleAxisd(3.0, Vector3::UnitZ())) * in_->hand_ref_W[0].R;
  }
  std::unique_ptr<GeneratorModel> model_;
  std::unique_ptr<GeneratorData> data_;
  std::unique_ptr<GeneratorIn> in_;
  std::unique_ptr<GeneratorOut> out_;
};

TEST_F(Feasibility, RelaxedQpAnswersWhereTheExactOneIsInfeasible) {
  build(config_of(GeneratorKind::kQp));
  step(*model_, *data_, *in_, *out_);
  EXPECT_EQ(data_->result.status, qp::QpStatus::kInfeasible);
  EXPECT_TRUE(out_->relaxed);
  EXPECT_FALSE(out_->fallback);
  EXPECT_EQ(out_->status, qp::QpStatus::kOptimal);
  EXPECT_EQ(out_->relaxed_count, 1u);
  EXPECT_GT(out_->hand_equality_residual, 1.0);  // the rows it could not meet
  const double w = model_->robot.mass_kg * 9.81;
  for (int f = 0; f < 2; ++f) EXPECT_GE(out_->cond_estimated_N[f], -1e-6 * w);
}

TEST_F(Feasibility, FallbackBrakesTheReferenceVelocity) {
  GeneratorConfig c = config_of(GeneratorKind::kQp);
  c.relaxed_slack_weight = 0.0;  // no relaxed solve: the fallback answers
  build(c);
  data_->phi_dot_ref.setConstant(0.1);
  step(*model_, *data_, *in_, *out_);
  ASSERT_TRUE(out_->fallback);
  EXPECT_EQ(out_->failures, 1u);
  // phi_ddot = -k phi_dot_ref (inside eq. 4.16 here): one step takes k dt off the speed.
  const double expected = 0.1 * (1.0 - c.fallback_damping_per_s * c.dt_s);
  for (int j = 0; j < model_->n; ++j) EXPECT_NEAR(out_->phi_dot_ref[j], expected, 1e-12) << j;
}

TEST_F(Feasibility, ZeroDampingIsTheOldHold) {
  GeneratorConfig c = config_of(GeneratorKind::kQp);
  c.relaxed_slack_weight = 0.0;
  c.fallback_damping_per_s = 0.0;
  build(c);
  data_->phi_dot_ref.setConstant(0.1);
  step(*model_, *data_, *in_, *out_);
  ASSERT_TRUE(out_->fallback);
  for (int j = 0; j < model_->n; ++j) EXPECT_NEAR(out_->phi_dot_ref[j], 0.1, 1e-12) << j;
}

// command_latency_s: the reference acts that much later, so eq. 4.14's window is taken around
// phi + latency * phi_dot. A reference pushed far up is clamped to that window's top, not to the
// measured angle's; with no latency, to the measured one's.
TEST_F(Feasibility, TheTorqueWindowIsTakenWhereTheReferenceActs) {
  for (const double latency_s : {0.0, 0.001}) {
    GeneratorConfig c = config_of(GeneratorKind::kQp);
    c.relaxed_slack_weight = 0.0;
    c.fallback_damping_per_s = 0.0;  // the hold: phi_ddot = 0, the reference coasts
    c.command_latency_s = latency_s;
    build(c);
    const int n = model_->n;
    in_->v.tail(n).setConstant(2.0);         // every joint turning at 2 rad/s
    data_->phi_dot_ref.setConstant(1000.0);  // a reference that would leave any window
    step(*model_, *data_, *in_, *out_);
    for (int j = 0; j < n; ++j) {
      const double phi = in_->q.tail(n)[j] + latency_s * 2.0;
      const double top =
          std::min(phi + model_->tau_max_Nm[j] / model_->servo_gain[j], model_->position_max[j]);
      if (phi > model_->position_max[j]) continue;  // the pull-back case, not this test's
      EXPECT_NEAR(out_->phi_ref[j], top, 1e-12) << latency_s << " s, joint " << j;
    }
  }
}

}  // namespace
}  // namespace moth::control::humanoid::testing
