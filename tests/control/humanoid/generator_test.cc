// The motion generators on HRP-2 and HRP-2A (rbd models only): a robot standing still carries
// its weight on the feet with no tangential force and Cond > 0; the hand equality of eq. 4.8
// holds to 1e-9; a hand reference step accelerates the hand toward it within the bounds; pushed
// hard, the QP keeps the foot force inside the cone where the PD does not.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "control/humanoid/friction.h"
#include "humanoid_test_util.h"

namespace moth::control::humanoid::testing {
namespace {

struct Case {
  const char* robot;
  GeneratorKind kind;
};

std::string case_name(const ::testing::TestParamInfo<Case>& info) {
  std::string s = std::string(info.param.robot) + "_" + generator_kind_name(info.param.kind);
  for (char& c : s) {
    if (c == '-') c = '_';
  }
  return s;
}

double weight_N(const GeneratorModel& m) { return m.robot.mass_kg * 9.81; }

class Generator : public ::testing::TestWithParam<Case> {
 protected:
  void SetUp() override { build(config_of(GetParam().kind)); }
  void build(const GeneratorConfig& config) {
    model_ = std::make_unique<GeneratorModel>(make_model(GetParam().robot, config));
    data_ = std::make_unique<GeneratorData>(*model_);
    in_ = std::make_unique<GeneratorIn>(*model_);
    out_ = std::make_unique<GeneratorOut>(*model_);
    standing_state(*model_, *in_);
  }
  void run(int cycles) {
    KinematicPlant plant(*model_);
    for (int k = 0; k < cycles; ++k) {
      step(*model_, *data_, *in_, *out_);
      ASSERT_EQ(out_->status, qp::QpStatus::kOptimal) << "cycle " << k;
      plant.step(*model_, *out_, *in_);
    }
  }
  bool is_qp() const { return GetParam().kind != GeneratorKind::kPd; }

  std::unique_ptr<GeneratorModel> model_;
  std::unique_ptr<GeneratorData> data_;
  std::unique_ptr<GeneratorIn> in_;
  std::unique_ptr<GeneratorOut> out_;
};

TEST_P(Generator, StandingStillCarriesWeightOnFeet) {
  run(1500);
  const double w = weight_N(*model_);
  const Vector3 total = out_->foot_force_estimate_N[0] + out_->foot_force_estimate_N[1];
  std::printf("standing: f_R %s, f_L %s, weight %.2f N, Cond %.1f %.1f, |tau_n| %.3f\n",
              format(out_->foot_force_estimate_N[0]).c_str(),
              format(out_->foot_force_estimate_N[1]).c_str(), w, out_->cond_estimated_N[0],
              out_->cond_estimated_N[1], out_->tau_n.lpNorm<Eigen::Infinity>());
  EXPECT_NEAR(total.z(), w, 0.01 * w);
  for (int f = 0; f < 2; ++f) {
    EXPECT_LT(out_->foot_force_estimate_N[f].head<2>().norm(), 0.01 * w) << "foot " << f;
    EXPECT_GT(out_->cond_estimated_N[f], 0.3 * model_->config.friction_mu * w) << "foot " << f;
  }
  // The stance is symmetric: each sole carries half the weight to 2 %.
  EXPECT_NEAR(out_->foot_force_estimate_N[0].z(), 0.5 * w, 0.02 * w);
}

TEST_P(Generator, HandEqualityMetTo1e9) {
  if (!is_qp()) GTEST_SKIP() << "the PD has no equality";
  in_->hand_ref_W[0].p += Vector3(0.02, 0.01, -0.01);  // y and orientation demands too
  in_->hand_ref_W[1].R = rbd::axis_rotation(Vector3::UnitZ(), 0.05) * in_->hand_ref_W[1].R;
  KinematicPlant plant(*model_);
  double worst = 0.0;
  for (int k = 0; k < 50; ++k) {
    step(*model_, *data_, *in_, *out_);
    ASSERT_EQ(out_->status, qp::QpStatus::kOptimal);
    for (int h = 0; h < 2; ++h) {
      for (int r : {1, 3, 4, 5}) {
        worst = std::max(worst, std::abs(out_->hand_acc_W[h][r] - out_->hand_acc_desired_W[h][r]));
      }
    }
    plant.step(*model_, *out_, *in_);
  }
  std::printf("equality: worst |B_c (p_ddot_hand - p_ddot_d)| = %.3g\n", worst);
  EXPECT_LE(worst, 1e-9);
}

TEST_P(Generator, HandReferenceStepAcceleratesTowardIt) {
  run(5);
  for (auto& ref : in_->hand_ref_W) ref.p.x() += 0.01;  // 1 cm forward: K_p * 0.01 = 1 m/s^2
  step(*model_, *data_, *in_, *out_);
  ASSERT_EQ(out_->status, qp::QpStatus::kOptimal);
  const GeneratorConfig& c = model_->config;
  for (int h = 0; h < 2; ++h) {
    const double ax = out_->hand_acc_W[h].x();
    std::printf("hand %d: a_x %.4f (desired %.4f), a_z %.4f\n", h, ax,
                out_->hand_acc_desired_W[h].x(), out_->hand_acc_W[h].z());
    EXPECT_GT(ax, 0.02) << "hand " << h;
    EXPECT_LE(ax, c.hand_acc_x_max_m_s2 + 1e-9);
    EXPECT_GE(out_->hand_acc_W[h].z(), c.hand_acc_z_min_m_s2 - 1e-9);
    EXPECT_LE(out_->hand_acc_W[h].z(), c.hand_acc_z_max_m_s2 + 1e-9);
  }
}

// Pulled hard (hands 3 cm behind their reference: K_p 0.03 = 3 m/s^2 demanded), the QP's
// friction rows become active and hold the estimated foot force on the cone (Cond >= 0); the PD
// has no friction constraint and its estimate leaves the cone. Pulling is the hard direction:
// the point virtual masses balance the pull's moment by vertical forces, which unload the feet
// (README.md, "Foot force").
TEST_P(Generator, PulledHardQpStaysInConePdDoesNot) {
  run(5);
  for (auto& ref : in_->hand_ref_W) ref.p.x() -= 0.03;
  KinematicPlant plant(*model_);
  const double w = weight_N(*model_);
  double min_cond = 1e9;
  bool friction_active = false;
  for (int k = 0; k < 30; ++k) {
    step(*model_, *data_, *in_, *out_);
    ASSERT_EQ(out_->status, qp::QpStatus::kOptimal) << "cycle " << k;
    min_cond = std::min({min_cond, out_->cond_estimated_N[0], out_->cond_estimated_N[1]});
    if (GetParam().kind == GeneratorKind::kQp ||
        GetParam().kind == GeneratorKind::kQpNoJointTorque) {
      for (int r = 0; r < 2 * model_->friction_rows_per_foot; ++r)
        friction_active |= data_->result.active[model_->in_friction + r] != 0;
    }
    // Ground on robot: pulling backward, the floor pushes the feet backward too.
    EXPECT_LT(out_->foot_force_estimate_N[0].x(), 0.0);
    plant.step(*model_, *out_, *in_);
  }
  std::printf("pulled hard: min Cond %.2f N, f_R %s\n", min_cond,
              format(out_->foot_force_estimate_N[0]).c_str());
  if (GetParam().kind == GeneratorKind::kPd) {
    EXPECT_LT(min_cond, -0.5 * w);
  } else if (GetParam().kind == GeneratorKind::kQpFrictionCone) {
    // The inscribed pyramid is inside the cone: Cond >= 0 with margin at its faces.
    EXPECT_GE(min_cond, -1e-6 * w);
  } else {
    EXPECT_TRUE(friction_active);
    EXPECT_GE(min_cond, -1e-6 * w);
  }
}

// Pushing forward, the floor pushes the robot forward (f_x > 0): the sign of eq. 4.11 chosen in
// README.md; and the QP's hand acceleration stays within its x bound.
TEST_P(Generator, PushForwardFloorPushesRobotForward) {
  run(5);
  for (auto& ref : in_->hand_ref_W) ref.p.x() += 0.05;
  step(*model_, *data_, *in_, *out_);
  ASSERT_EQ(out_->status, qp::QpStatus::kOptimal);
  for (int f = 0; f < 2; ++f) EXPECT_GT(out_->foot_force_estimate_N[f].x(), 10.0);
  if (is_qp()) {
    EXPECT_LE(out_->hand_acc_W[0].x(), model_->config.hand_acc_x_max_m_s2 + 1e-9);
    EXPECT_NEAR(out_->hand_acc_W[0].x(), model_->config.hand_acc_x_max_m_s2, 1e-6);
  }
}

// hand_load_feedforward: a measured steady hand load (the object pulling each hand forward with
// 150 N, i.e. the robot pulls it back) enters each foot's estimate with its weight share: the
// floor must push the robot back by the same 300 N in total.
TEST_P(Generator, HandLoadFeedforwardShiftsFootEstimate) {
  GeneratorConfig config = config_of(GetParam().kind);
  config.hand_load_feedforward = true;
  build(config);
  run(1500);
  const Vector3 before = out_->foot_force_estimate_N[0] + out_->foot_force_estimate_N[1];
  for (auto& w : in_->hand_wrench_W) w << 150.0, 0.0, 0.0, 0.0, 0.0, 0.0;
  step(*model_, *data_, *in_, *out_);
  ASSERT_EQ(out_->status, qp::QpStatus::kOptimal);
  const Vector3 after = out_->foot_force_estimate_N[0] + out_->foot_force_estimate_N[1];
  std::printf("feedforward: total foot force %s -> %s\n", format(before).c_str(),
              format(after).c_str());
  EXPECT_NEAR(after.x() - before.x(), -300.0, 1.0);
  for (int f = 0; f < 2; ++f) EXPECT_GT(out_->cond_estimated_N[f], 0.0);
}

INSTANTIATE_TEST_SUITE_P(Robots, Generator,
                         ::testing::Values(Case{"hrp2", GeneratorKind::kQp},
                                           Case{"hrp2a", GeneratorKind::kQp},
                                           Case{"hrp2", GeneratorKind::kQpNoJointTorque},
                                           Case{"hrp2", GeneratorKind::kQpFrictionCone},
                                           Case{"hrp2a", GeneratorKind::kQpFrictionCone},
                                           Case{"hrp2", GeneratorKind::kPd},
                                           Case{"hrp2a", GeneratorKind::kPd}),
                         case_name);

}  // namespace
}  // namespace moth::control::humanoid::testing
