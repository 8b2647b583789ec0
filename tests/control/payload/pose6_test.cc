// x = [r; phi], v = B(phi) x_dot (thesis §2.3.2) without small-angle shortcuts.
#include "control/payload/pose6.h"

#include <gtest/gtest.h>

#include <cmath>

#include "rt/core/alloc_guard.h"

namespace moth::control {
namespace {

TEST(Pose6, RollPitchYawRoundTrip) {
  for (const Eigen::Vector3d& rpy :
       {Eigen::Vector3d(0.3, -0.4, 1.2), Eigen::Vector3d(-2.5, 1.2, -3.0),
        Eigen::Vector3d(0.0, 0.0, 0.0)}) {
    const Eigen::Vector3d back = rpy_of(quat_of_rpy(rpy));
    EXPECT_LT((back - rpy).norm(), 1e-12) << rpy.transpose();
  }
}

TEST(Pose6, BMatrixMapsRpyRatesToAngularVelocityAtLargeAngles) {
  // Rotate with a constant world angular velocity and compare the finite-difference rate of the
  // roll-pitch-yaw angles with B^-1 v. Central differences at h = 1e-6 s: error ~h^2*x''' plus
  // rounding 1e-16/h ~ 1e-10.
  const Eigen::Vector3d omega_W(0.4, -0.7, 0.9);
  PayloadState state;
  state.quat_WB = quat_of_rpy(Eigen::Vector3d(0.8, -0.6, 2.0));  // far from small angles
  state.w_WB_B_radps = state.quat_WB.conjugate() * omega_W;
  state.v_WB_W_mps << 0.1, 0.2, 0.3;
  const Pose6 x = pose6_of(state);
  Vector6 x_dot;
  ASSERT_TRUE(x_dot_of(x, twist6_of(state), x_dot));

  const double h = 1e-6;
  const auto rotated = [&](double t) {
    const Eigen::Quaterniond dq(Eigen::AngleAxisd(omega_W.norm() * t, omega_W.normalized()));
    return rpy_of(dq * state.quat_WB);
  };
  const Eigen::Vector3d fd = (rotated(h) - rotated(-h)) / (2 * h);
  EXPECT_LT((fd - x_dot.tail<3>()).norm(), 1e-8);
  EXPECT_LT((x_dot.head<3>() - state.v_WB_W_mps).norm(), 1e-15);
  // And B maps the rates back to v.
  const Vector6 v = b_matrix(x) * x_dot;
  EXPECT_LT((v - twist6_of(state)).norm(), 1e-12);
}

TEST(Pose6, GimbalLockIsReportedNotDividedThrough) {
  Pose6 x = Pose6::Zero();
  x(4) = M_PI / 2;
  Vector6 x_dot = Vector6::Constant(7.0);
  Vector6 v = Vector6::Ones();
  EXPECT_FALSE(x_dot_of(x, v, x_dot));
  EXPECT_EQ(x_dot(0), 7.0);  // untouched
}

TEST(Pose6, ConversionsDoNotAllocate) {
  PayloadState state;
  state.quat_WB = quat_of_rpy(Eigen::Vector3d(0.1, 0.2, 0.3));
  state.w_WB_B_radps << 0.1, 0.2, 0.3;
  rt::AllocationCounter counter;
  const Pose6 x = pose6_of(state);
  Vector6 x_dot;
  const bool ok = x_dot_of(x, twist6_of(state), x_dot);
  const Eigen::Matrix<double, 6, 6> B = b_matrix(x);
  EXPECT_EQ(counter.count(), 0u);
  EXPECT_TRUE(ok);
  EXPECT_TRUE(B.allFinite());
}

}  // namespace
}  // namespace moth::control
