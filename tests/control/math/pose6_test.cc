// x = [r; phi], v = B(phi) x_dot (thesis §2.3.2) without small-angle shortcuts, and the rotation
// vector helpers the rig plant uses.
#include "control/math/pose6.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "rt/core/alloc_guard.h"

namespace moth::control {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(Pose6, RollPitchYawRoundTrip) {
  for (const Eigen::Vector3d& rpy :
       {Eigen::Vector3d(0.3, -0.4, 1.2), Eigen::Vector3d(-2.5, 1.2, -3.0),
        Eigen::Vector3d(0.0, 0.0, 0.0)}) {
    const Eigen::Vector3d back = rpy_of(quat_of_rpy(rpy));
    EXPECT_LT((back - rpy).norm(), 1e-12) << rpy.transpose();
  }
}

TEST(Pose6, RpyOfNormalisesItsInput) {
  // A quaternion off unit length by 1e-3 (e.g. integrated without renormalising) gives the
  // angles of its direction; without the normalisation R would be scaled by 1.002.
  const Eigen::Vector3d rpy(0.2, 0.5, -1.0);
  Eigen::Quaterniond q = quat_of_rpy(rpy);
  q.coeffs() *= 1.001;
  EXPECT_LT((rpy_of(q) - rpy).norm(), 1e-12);
}

TEST(Pose6, BMatrixMapsRpyRatesToAngularVelocityAtLargeAngles) {
  // Rotate with a constant world angular velocity and compare the finite-difference rate of the
  // roll-pitch-yaw angles with B^-1 v. Central differences at h = 1e-6 s: error ~h^2*x''' plus
  // rounding 1e-16/h ~ 1e-10.
  const Eigen::Vector3d omega_W(0.4, -0.7, 0.9);
  const Eigen::Quaterniond q_WB = quat_of_rpy(Eigen::Vector3d(0.8, -0.6, 2.0));  // not small
  Pose6 x;
  x << 1.0, -2.0, 0.5, rpy_of(q_WB);
  Twist6 v;
  v << 0.1, 0.2, 0.3, omega_W;
  PoseRate6 x_dot;
  ASSERT_TRUE(x_dot_of(x, v, x_dot));

  const double h = 1e-6;
  const auto rotated = [&](double t) {
    const Eigen::Quaterniond dq(Eigen::AngleAxisd(omega_W.norm() * t, omega_W.normalized()));
    return rpy_of(dq * q_WB);
  };
  const Eigen::Vector3d fd = (rotated(h) - rotated(-h)) / (2 * h);
  EXPECT_LT((fd - x_dot.tail<3>()).norm(), 1e-8);
  EXPECT_TRUE(x_dot.head<3>() == v.head<3>());  // E: copied
  // And B maps the rates back to v (a 3x3 product of O(1) terms: rounding ~1e-15).
  EXPECT_LT((b_matrix(x) * x_dot - v).norm(), 1e-12);
  // omega_of_rpy_rate is the same T(phi) product, written out.
  EXPECT_LT((omega_of_rpy_rate(x.tail<3>(), x_dot.tail<3>()) - omega_W).norm(), 1e-12);
}

TEST(Pose6, GimbalLockIsReportedNotDividedThrough) {
  Pose6 x = Pose6::Zero();
  x(4) = kPi / 2;
  PoseRate6 x_dot = PoseRate6::Constant(7.0);
  const Twist6 v = Twist6::Ones();
  EXPECT_FALSE(x_dot_of(x, v, x_dot));
  EXPECT_EQ(x_dot(0), 7.0);  // untouched
}

TEST(RotationVector, DifferenceAndExpAreInverse) {
  // R_a = Exp(theta) R_b for angles from tiny (the first-order branch below 1e-12) to near pi.
  const Eigen::Quaterniond q_b = quat_of_rpy(Eigen::Vector3d(0.3, -0.2, 1.0));
  const Eigen::Vector3d axis = Eigen::Vector3d(1.0, -2.0, 0.5).normalized();
  for (const double angle : {1e-14, 1e-6, 0.3, 2.0, kPi - 1e-3}) {
    const Eigen::Vector3d theta = angle * axis;
    const Eigen::Quaterniond q_a = quat_exp(theta) * q_b;
    const Eigen::Vector3d back = rotation_difference(q_a, q_b);
    // Relative 1e-9: atan2 and the norm near pi lose a few digits of the 1e-16 rounding.
    EXPECT_LT((back - theta).norm(), 1e-9 * std::max(angle, 1e-6)) << angle;
    EXPECT_NEAR(quat_exp(theta).norm(), 1.0, 1e-15);
  }
}

TEST(RotationVector, DifferenceTakesTheShortWayRound) {
  // 3/2 pi about z one way is pi/2 the other: |theta| <= pi.
  const Eigen::Quaterniond q_a(Eigen::AngleAxisd(1.5 * kPi, Eigen::Vector3d::UnitZ()));
  const Eigen::Vector3d theta = rotation_difference(q_a, Eigen::Quaterniond::Identity());
  EXPECT_LT((theta - Eigen::Vector3d(0.0, 0.0, -kPi / 2)).norm(), 1e-12);
}

TEST(Pose6, ConversionsDoNotAllocate) {
  const Eigen::Quaterniond q = quat_of_rpy(Eigen::Vector3d(0.1, 0.2, 0.3));
  Pose6 x;
  x << 0.0, 0.0, 0.0, 0.1, 0.2, 0.3;
  const Twist6 v = Twist6::Constant(0.1);
  rt::AllocationCounter counter;
  const Eigen::Vector3d rpy = rpy_of(q);
  PoseRate6 x_dot;
  const bool ok = x_dot_of(x, v, x_dot);
  const Matrix6 B = b_matrix(x);
  const Eigen::Vector3d theta = rotation_difference(quat_exp(v.tail<3>()), q);
  const Eigen::Vector3d omega = omega_of_rpy_rate(rpy, x_dot.tail<3>());
  EXPECT_EQ(counter.count(), 0u);
  EXPECT_TRUE(ok);
  EXPECT_TRUE(B.allFinite() && theta.allFinite() && omega.allFinite());
}

}  // namespace
}  // namespace moth::control
