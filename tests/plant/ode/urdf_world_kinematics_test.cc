// set_state / link_state / joint read-back against hand-written chain products and finite
// differences.
#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "plant/ode/urdf_world.h"
#include "tests/plant/ode/test_support.h"

namespace moth::plant::ode {
namespace {

using testing::robot_urdf;
using testing::test_urdf;
using testing::urdf_origin;

struct BaseState {
  Eigen::Vector3d p{0.4, -0.3, 1.2};
  Eigen::Quaterniond quat{Eigen::AngleAxisd(0.9, Eigen::Vector3d(1, -2, 0.5).normalized())};
  Eigen::Vector3d v{0.3, -0.5, 0.2};
  Eigen::Vector3d w{0.7, 0.4, -1.1};
};

// two_link.urdf written out by hand: T_W<link> for base, arm, slider, tip, marker.
std::array<Eigen::Isometry3d, 5> two_link_chain(const Eigen::Isometry3d& T_WB, double q_hinge,
                                                double q_slide) {
  std::array<Eigen::Isometry3d, 5> T;
  T[0] = T_WB;
  T[1] = T[0] * urdf_origin(0.1, 0.2, 0.3, 0.4, 0.1, -0.3) *
         Eigen::AngleAxisd(q_hinge, Eigen::Vector3d(0, 0.6, 0.8));
  T[2] = T[1] * urdf_origin(0.4, 0, 0, 0, 0, 0.7) * Eigen::Translation3d(q_slide, 0, 0);
  T[3] = T[2] * urdf_origin(0.1, 0.05, -0.02, 0.2, 0.3, 0.1);
  T[4] = T[3] * urdf_origin(0, 0, 0.05, 0, -0.4, 0);
  return T;
}

// The chain at time t along the state's velocities (base twist integrated exactly).
std::array<Eigen::Isometry3d, 5> chain_at(const BaseState& base, const Eigen::Vector2d& q,
                                          const Eigen::Vector2d& qd, double t) {
  Eigen::Isometry3d T_WB = Eigen::Isometry3d::Identity();
  const double w_norm = base.w.norm();
  T_WB.linear() = Eigen::AngleAxisd(w_norm * t, base.w / w_norm) * base.quat.toRotationMatrix();
  T_WB.translation() = base.p + base.v * t;
  return two_link_chain(T_WB, q(0) + qd(0) * t, q(1) + qd(1) * t);
}

TEST(UrdfWorldKinematics, LinkPosesMatchTheHandWrittenChainProduct) {
  UrdfWorld world(test_urdf("two_link.urdf"), UrdfWorldOptions{});
  ASSERT_EQ(world.joint_count(), 2u);
  ASSERT_EQ(world.link_count(), 5u);
  EXPECT_EQ(world.joint_name(0), "hinge");
  EXPECT_EQ(world.joint_name(1), "slide");
  const BaseState base;
  const Eigen::Vector2d q(0.7, 0.15), qd(-1.3, 0.4);
  world.set_state(base.p, base.quat, base.v, base.w, q, qd);
  const auto T = chain_at(base, q, qd, 0.0);
  for (std::size_t i = 0; i < 5; ++i) {
    Eigen::Vector3d p, v, w;
    Eigen::Quaterniond quat;
    world.link_state(i, p, quat, v, w);
    SCOPED_TRACE(world.link_name(i));
    // Exact algebra in both, in different order: rounding only.
    EXPECT_LT((p - T[i].translation()).norm(), 1e-12);
    EXPECT_LT((quat.toRotationMatrix() - T[i].linear()).norm(), 1e-12);
  }
}

TEST(UrdfWorldKinematics, LinkVelocitiesMatchFiniteDifferencesOfTheChain) {
  UrdfWorld world(test_urdf("two_link.urdf"), UrdfWorldOptions{});
  const BaseState base;
  const Eigen::Vector2d q(-0.4, -0.1), qd(0.9, -0.6);
  world.set_state(base.p, base.quat, base.v, base.w, q, qd);
  // Central differences with h = 1e-5 s: truncation ~ h^2 |d3x/dt3| ~ 1e-10 m/s for the
  // rates here, rounding ~ 1e-16 / h = 1e-11; 1e-8 leaves margin for both.
  const double h = 1e-5;
  const auto T_plus = chain_at(base, q, qd, h);
  const auto T_minus = chain_at(base, q, qd, -h);
  for (std::size_t i = 0; i < 5; ++i) {
    Eigen::Vector3d p, v, w;
    Eigen::Quaterniond quat;
    world.link_state(i, p, quat, v, w);
    SCOPED_TRACE(world.link_name(i));
    const Eigen::Vector3d v_fd = (T_plus[i].translation() - T_minus[i].translation()) / (2 * h);
    const Eigen::AngleAxisd dR(T_plus[i].linear() * T_minus[i].linear().transpose());
    const Eigen::Vector3d w_fd = dR.axis() * dR.angle() / (2 * h);
    EXPECT_LT((v - v_fd).norm(), 1e-8);
    EXPECT_LT((w - w_fd).norm(), 1e-8);
  }
}

TEST(UrdfWorldKinematics, StateReadsBackAsSet) {
  // Hinge angles come back through ODE's relative quaternion (atan2), slider positions and
  // all rates through dot products: rounding only.
  for (const char* file : {"hrp2.urdf", "hrp2a.urdf"}) {
    UrdfWorld world(robot_urdf(file), UrdfWorldOptions{});
    Eigen::VectorXd q, qd;
    testing::random_joint_state(world, 0.9, 2.0, 7, q, qd);
    const BaseState base;
    world.set_state(base.p, base.quat, base.v, base.w, q, qd);
    EXPECT_LT((world.joint_positions() - q).cwiseAbs().maxCoeff(), 1e-12) << file;
    EXPECT_LT((world.joint_velocities() - qd).cwiseAbs().maxCoeff(), 1e-12) << file;
    Eigen::Vector3d p, v, w;
    Eigen::Quaterniond quat;
    world.base_state(p, quat, v, w);
    EXPECT_LT((p - base.p).norm(), 1e-12);
    EXPECT_LT(quat.angularDistance(base.quat), 1e-12);
    EXPECT_LT((v - base.v).norm(), 1e-12);
    EXPECT_LT((w - base.w).norm(), 1e-12);
  }
  UrdfWorld two_link(test_urdf("two_link.urdf"), UrdfWorldOptions{});
  const BaseState base;
  const Eigen::Vector2d q(1.2, -0.17), qd(-0.8, 0.35);
  two_link.set_state(base.p, base.quat, base.v, base.w, q, qd);
  EXPECT_LT((two_link.joint_positions() - q).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT((two_link.joint_velocities() - qd).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(UrdfWorldKinematics, ReadBackStateRebuildsTheSameLinkFramesAfterDynamics) {
  // Let HRP-2 move freely (base twist ~1.4 rad/s, joints up to 1 rad/s), read base state and
  // joints back, put them into a second world, and compare every link frame. They differ by
  // ODE's joint constraint error only: dWorldStep makes the new velocities satisfy the
  // constraints of the configuration at the start of the step and then moves the bodies, so
  // the residual is ~ dt^2 w^2 L in position and ~ dt w^2 L in velocity, with w ~ 3 rad/s and
  // L ~ 1 m the chain length: 9e-6 m (rad) and 9e-3 m/s (rad/s). Bounds: 3x and 1x those.
  const UrdfWorldOptions options{.gravity_mps2 = 9.81};
  UrdfWorld world(robot_urdf("hrp2.urdf"), options);
  UrdfWorld replica(robot_urdf("hrp2.urdf"), options);
  Eigen::VectorXd q, qd;
  testing::random_joint_state(world, 0.5, 1.0, 11, q, qd);
  const BaseState base;
  world.set_state(base.p, base.quat, base.v, base.w, q, qd);
  const double dt = 1e-3;
  for (int k = 0; k < 100; ++k) world.step(dt);

  Eigen::Vector3d p, v, w;
  Eigen::Quaterniond quat;
  world.base_state(p, quat, v, w);
  replica.set_state(p, quat, v, w, world.joint_positions(), world.joint_velocities());
  double worst_m = 0.0, worst_rad = 0.0, worst_mps = 0.0, worst_radps = 0.0;
  for (std::size_t i = 0; i < world.link_count(); ++i) {
    Eigen::Vector3d p1, v1, w1, p2, v2, w2;
    Eigen::Quaterniond quat1, quat2;
    world.link_state(i, p1, quat1, v1, w1);
    replica.link_state(i, p2, quat2, v2, w2);
    worst_m = std::max(worst_m, (p1 - p2).norm());
    worst_rad = std::max(worst_rad, quat1.angularDistance(quat2));
    worst_mps = std::max(worst_mps, (v1 - v2).norm());
    worst_radps = std::max(worst_radps, (w1 - w2).norm());
  }
  const double w2L = 3.0 * 3.0 * 1.0;
  EXPECT_LT(worst_m, 3.0 * dt * dt * w2L);
  EXPECT_LT(worst_rad, 3.0 * dt * dt * w2L);
  EXPECT_LT(worst_mps, dt * w2L);
  EXPECT_LT(worst_radps, dt * w2L);
}

}  // namespace
}  // namespace moth::plant::ode
