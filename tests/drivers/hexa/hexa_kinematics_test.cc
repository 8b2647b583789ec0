#include "drivers/hexa/hexa_kinematics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <vector>

#include "rt/core/alloc_guard.h"

namespace moth::drivers {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

// The pose displaced from home by dp (in B) and the rotation vector dphi (applied in B).
HexaPose displaced(const HexaPose& home, const Eigen::Vector3d& dp_m,
                   const Eigen::Vector3d& dphi_rad) {
  HexaPose pose = home;
  pose.p_BP_m += dp_m;
  const double angle = dphi_rad.norm();
  if (angle > 0.0) pose.R_BP = Eigen::AngleAxisd(angle, dphi_rad / angle) * home.R_BP;
  return pose;
}

// Rotation angle between two rotations from the skew part of R_a R_b^T, |vee| = sin(angle):
// accurate to ~1e-16 rad near zero, where acos((trace - 1) / 2) loses half the digits.
double rotation_error_rad(const Eigen::Matrix3d& R_a, const Eigen::Matrix3d& R_b) {
  const Eigen::Matrix3d E = R_a * R_b.transpose();
  const Eigen::Vector3d vee(E(2, 1) - E(1, 2), E(0, 2) - E(2, 0), E(1, 0) - E(0, 1));
  return 0.5 * vee.norm();
}

// The workspace grid: five levels in each of the six axes (+/-30 mm, +/-5 deg), all 5^6 = 15625
// combinations, so combined translations and rotations are covered, not only single axes.
std::vector<HexaPose> workspace_grid(const HexaPose& home) {
  const double levels[] = {-1.0, -0.5, 0.0, 0.5, 1.0};
  std::vector<HexaPose> poses;
  for (double x : levels)
    for (double y : levels)
      for (double z : levels)
        for (double rx : levels)
          for (double ry : levels)
            for (double rz : levels) {
              poses.push_back(displaced(home, 0.030 * Eigen::Vector3d(x, y, z),
                                        5.0 * kDeg * Eigen::Vector3d(rx, ry, rz)));
            }
  return poses;
}

class HexaKinematics : public ::testing::Test {
 protected:
  HexaGeometry geometry_ = make_symmetric_hexa_geometry();
};

TEST_F(HexaKinematics, InverseKinematicsClosesEveryRod) {
  // Independent check: rebuild each crank tip from the returned angle and measure the rod.
  // 1e-12 m: the IK's rounding is a few ulp of the ~0.35 m lengths (~1e-16 m) amplified by the
  // closed form's conditioning away from the branch boundary; 1e-12 leaves a wide margin.
  for (const HexaPose& pose : workspace_grid(geometry_.home)) {
    CrankAngles angles_rad;
    ASSERT_TRUE(inverse_kinematics(geometry_, pose, angles_rad).ok());
    for (int i = 0; i < kHexaArms; ++i) {
      const HexaArm& arm = geometry_.arms[static_cast<std::size_t>(i)];
      const Eigen::Vector3d joint_B_m = pose.p_BP_m + pose.R_BP * arm.joint_P_m;
      const double rod_m = (crank_tip_B_m(arm, angles_rad[i]) - joint_B_m).norm();
      ASSERT_NEAR(rod_m, arm.rod_length_m, 1e-12) << "arm " << i;
    }
  }
}

TEST_F(HexaKinematics, ForwardKinematicsInvertsInverseKinematicsAcrossTheWorkspace) {
  // FK stops at a rod-length error of 1e-12 m; the pose error is that times |J_x^-1| of the
  // closure (well under 100 here), so 1e-9 m and 1e-9 rad hold with margin.
  int worst_iterations = 0;
  for (const HexaPose& pose : workspace_grid(geometry_.home)) {
    CrankAngles angles_rad;
    ASSERT_TRUE(inverse_kinematics(geometry_, pose, angles_rad).ok());
    HexaPose estimate = geometry_.home;
    const FkResult result = forward_kinematics(geometry_, angles_rad, estimate);
    ASSERT_TRUE(result.status.ok()) << "residual " << result.residual_m;
    ASSERT_LE(result.residual_m, 1e-12);
    ASSERT_LT((estimate.p_BP_m - pose.p_BP_m).norm(), 1e-9);
    ASSERT_LT(rotation_error_rad(estimate.R_BP, pose.R_BP), 1e-9);
    worst_iterations = std::max(worst_iterations, result.iterations);
  }
  // Newton converges quadratically from home to any grid pose: a handful of steps.
  EXPECT_LE(worst_iterations, 8);
}

TEST_F(HexaKinematics, WarmStartedForwardKinematicsTracksAMotionInFewSteps) {
  // One 1 kHz cycle of a 0.1 m/s, 0.5 rad/s motion moves the pose by 1e-4: with quadratic
  // convergence the error goes ~1e-4 -> 1e-8 -> 1e-16, so at most 3 steps per cycle.
  HexaPose estimate = geometry_.home;
  for (int k = 1; k <= 200; ++k) {
    const HexaPose pose = displaced(geometry_.home, Eigen::Vector3d(1e-4 * k, 0, -5e-5 * k),
                                    Eigen::Vector3d(0, 5e-4 * k, 2e-4 * k));
    CrankAngles angles_rad;
    ASSERT_TRUE(inverse_kinematics(geometry_, pose, angles_rad).ok());
    const FkResult result = forward_kinematics(geometry_, angles_rad, estimate);
    ASSERT_TRUE(result.status.ok());
    ASSERT_LE(result.iterations, 3) << "cycle " << k;
    ASSERT_LT((estimate.p_BP_m - pose.p_BP_m).norm(), 1e-9);
  }
}

TEST_F(HexaKinematics, JacobianMatchesFiniteDifferencesOfInverseKinematics) {
  // Central differences with h = 1e-6 (m or rad). Truncation error: h^2 / 6 |theta'''|, with
  // theta varying on the crank's length scale a = 0.1 m, |theta'''| ~ 1 / a^3 = 1e3, so ~2e-10.
  // Rounding: the IK's angle is good to ~1e-15 rad, divided by 2h: ~5e-10. The entries are
  // ~1 / a = 10 rad/m, and a tolerance of 1e-7 keeps a 100x margin over both estimates (the
  // largest difference measured at these poses is 4e-10).
  const double h = 1e-6;
  const HexaPose poses[] = {
      geometry_.home,
      displaced(geometry_.home, {0.02, -0.01, 0.015}, {3 * kDeg, -2 * kDeg, 4 * kDeg}),
      displaced(geometry_.home, {-0.03, 0.03, -0.03}, {-5 * kDeg, 5 * kDeg, -5 * kDeg})};
  for (const HexaPose& pose : poses) {
    CrankAngles angles_rad;
    ASSERT_TRUE(inverse_kinematics(geometry_, pose, angles_rad).ok());
    HexaMatrix6 J;
    ASSERT_TRUE(crank_rate_jacobian(geometry_, pose, angles_rad, J).ok());
    for (int k = 0; k < 6; ++k) {
      Eigen::Vector3d dp = Eigen::Vector3d::Zero();
      Eigen::Vector3d dphi = Eigen::Vector3d::Zero();
      (k < 3 ? dp[k] : dphi[k - 3]) = h;
      CrankAngles plus_rad;
      CrankAngles minus_rad;
      ASSERT_TRUE(inverse_kinematics(geometry_, displaced(pose, dp, dphi), plus_rad).ok());
      ASSERT_TRUE(inverse_kinematics(geometry_, displaced(pose, -dp, -dphi), minus_rad).ok());
      const HexaVector6 column = (plus_rad - minus_rad) / (2.0 * h);
      for (int i = 0; i < 6; ++i) EXPECT_NEAR(J(i, k), column[i], 1e-7) << "row " << i;
    }
  }
}

TEST_F(HexaKinematics, TwistFromCrankRatesInvertsTheJacobian) {
  const HexaPose pose = displaced(geometry_.home, {0.01, 0.02, -0.01}, {0.02, -0.03, 0.05});
  CrankAngles angles_rad;
  ASSERT_TRUE(inverse_kinematics(geometry_, pose, angles_rad).ok());
  HexaMatrix6 J;
  ASSERT_TRUE(crank_rate_jacobian(geometry_, pose, angles_rad, J).ok());
  HexaVector6 twist;
  twist << 0.05, -0.02, 0.01, 0.1, 0.2, -0.3;
  HexaVector6 recovered;
  ASSERT_TRUE(twist_from_crank_rates(J, J * twist, recovered).ok());
  // cond(J) is ~25 at this pose (checked below): the solve's error is ~cond * ulp of the
  // 0.3-sized entries, ~1e-15; 1e-12 leaves a wide margin.
  EXPECT_LT((recovered - twist).norm(), 1e-12);
  const Eigen::JacobiSVD<HexaMatrix6> svd(J);
  EXPECT_LT(svd.singularValues()(0) / svd.singularValues()(5), 100.0);
}

TEST_F(HexaKinematics, UnreachablePoseNamesTheArm) {
  const HexaPose pose = displaced(geometry_.home, {0, 0, 1.0}, Eigen::Vector3d::Zero());
  CrankAngles angles_rad = CrankAngles::Constant(7.0);
  const HexaStatus status = inverse_kinematics(geometry_, pose, angles_rad);
  EXPECT_EQ(status.error, HexaError::kUnreachable);
  EXPECT_EQ(status.arm, 0);       // every arm fails; the first one checked is reported
  EXPECT_EQ(angles_rad[0], 7.0);  // nothing written, in particular no NaN
  rt::FaultText text;
  describe(status, text);
  EXPECT_NE(std::strstr(text.text, "arm 0"), nullptr) << text.text;
  EXPECT_NE(std::strstr(text.text, "unreachable"), nullptr) << text.text;
}

TEST_F(HexaKinematics, CrankLimitViolationNamesTheArm) {
  HexaGeometry geometry = geometry_;
  geometry.arms[3].angle_min_rad = -0.01;
  geometry.arms[3].angle_max_rad = 0.01;
  // 20 mm up turns every crank upwards by well over 0.01 rad.
  const HexaPose pose = displaced(geometry.home, {0, 0, 0.02}, Eigen::Vector3d::Zero());
  CrankAngles angles_rad;
  const HexaStatus status = inverse_kinematics(geometry, pose, angles_rad);
  EXPECT_EQ(status.error, HexaError::kCrankLimit);
  EXPECT_EQ(status.arm, 3);
  EXPECT_GT(angles_rad[0], 0.01);  // arms before 3 were solved
}

TEST_F(HexaKinematics, ForwardKinematicsFromAFarStartConvergesOrSaysSo) {
  const HexaPose target = displaced(geometry_.home, {0.02, -0.02, 0.01}, {0.05, 0.0, -0.05});
  CrankAngles angles_rad;
  ASSERT_TRUE(inverse_kinematics(geometry_, target, angles_rad).ok());
  const HexaPose far_starts[] = {displaced(geometry_.home, {0.15, -0.1, 0.08}, {0.3, -0.2, 0.4}),
                                 displaced(geometry_.home, {-0.2, 0.2, -0.15}, {-0.6, 0.5, 1.0}),
                                 displaced(geometry_.home, {0, 0, -0.3}, {0, 0, 2.5})};
  for (const HexaPose& start : far_starts) {
    HexaPose estimate = start;
    const FkResult result = forward_kinematics(geometry_, angles_rad, estimate);
    ASSERT_TRUE(std::isfinite(result.residual_m));
    ASSERT_TRUE(estimate.p_BP_m.allFinite() && estimate.R_BP.allFinite());
    if (result.status.ok()) {
      // A converged pose closes every rod (it may be another assembly of the platform).
      EXPECT_LE(result.residual_m, 1e-12);
      CrankAngles check_rad;
      if (inverse_kinematics(geometry_, estimate, check_rad).ok() &&
          (estimate.p_BP_m - target.p_BP_m).norm() < 1e-6) {
        EXPECT_LT((check_rad - angles_rad).norm(), 1e-9);
      }
    } else {
      EXPECT_TRUE(result.status.error == HexaError::kNotConverged ||
                  result.status.error == HexaError::kSingular);
      EXPECT_EQ(estimate.p_BP_m, start.p_BP_m);  // a failed solve keeps the warm start
    }
  }
  // With one iteration allowed, the far start cannot converge: reported, pose kept.
  FkOptions options;
  options.max_iterations = 1;
  HexaPose estimate = far_starts[0];
  const FkResult result = forward_kinematics(geometry_, angles_rad, estimate, options);
  EXPECT_EQ(result.status.error, HexaError::kNotConverged);
  EXPECT_EQ(result.iterations, 1);
  EXPECT_GT(result.residual_m, 1e-6);
  EXPECT_EQ(estimate.p_BP_m, far_starts[0].p_BP_m);
}

TEST_F(HexaKinematics, ForwardKinematicsOfAnImpossibleAssemblyIsAnError) {
  // Rod 0 made 2 m long: the crank tips lie on a 0.27 m circle (within 0.54 m of each other),
  // the other rods are 0.35 m and the platform joints within 0.3 m of each other, so
  // |tip_0 - joint_0| <= 0.54 + 0.35 + 0.3 = 1.19 m < 2 m: no pose closes all six rods.
  CrankAngles angles_rad;
  ASSERT_TRUE(inverse_kinematics(geometry_, geometry_.home, angles_rad).ok());
  HexaGeometry geometry = geometry_;
  geometry.arms[0].rod_length_m = 2.0;
  HexaPose estimate = geometry.home;
  const FkResult result = forward_kinematics(geometry, angles_rad, estimate);
  EXPECT_FALSE(result.status.ok());
  EXPECT_TRUE(std::isfinite(result.residual_m));
  EXPECT_GT(result.residual_m, 0.1);
  EXPECT_EQ(estimate.p_BP_m, geometry.home.p_BP_m);
}

TEST_F(HexaKinematics, NothingAllocates) {
  const HexaPose pose = displaced(geometry_.home, {0.01, -0.02, 0.005}, {0.03, 0.02, -0.04});
  CrankAngles angles_rad;
  HexaPose estimate = geometry_.home;
  HexaMatrix6 J;
  HexaVector6 twist;
  rt::AllocationCounter counter;
  const HexaStatus ik = inverse_kinematics(geometry_, pose, angles_rad);
  const FkResult fk = forward_kinematics(geometry_, angles_rad, estimate);
  const HexaStatus jacobian = crank_rate_jacobian(geometry_, estimate, angles_rad, J);
  const HexaStatus solve = twist_from_crank_rates(J, angles_rad, twist);
  rt::FaultText text;
  describe({HexaError::kUnreachable, 2}, text);
  const HexaPose far = displaced(geometry_.home, {0, 0, 1.0}, Eigen::Vector3d::Zero());
  const HexaStatus unreachable = inverse_kinematics(geometry_, far, angles_rad);
  EXPECT_EQ(counter.count(), 0u);
  EXPECT_TRUE(ik.ok() && fk.status.ok() && jacobian.ok() && solve.ok());
  EXPECT_FALSE(unreachable.ok());
}

}  // namespace
}  // namespace moth::drivers
