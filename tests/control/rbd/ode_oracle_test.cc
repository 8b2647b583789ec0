// ODE as an independent oracle for RNEA: the same URDF built as ODE bodies and joints
// (plant/ode's UrdfWorld: maximal coordinates, its own inertia bookkeeping and joint frames),
// put in a random state (q, v), driven by tau = RNEA(q, v, a) for a random a; ODE's resulting
// acceleration must be a. With a floating base, a's base part is the one that needs no base
// wrench (ODE has no actuator there); with a fixed base (the root welded), v_b = a_b = 0.
//
// What ODE's integrator allows. dWorldStep is semi-implicit Euler with the joint constraints
// imposed at the velocity level, linearised at the start of the step: it solves
// J(q_k) v_{k+1} = rhs, where rhs holds only the ERP position correction. The constraints'
// velocity-product term (J̇ v: the centripetal forces the joints must transmit) is missing from
// that step; the next step's projection onto J(q_{k+1}) supplies it. Hence:
//   - the first difference quotient (qd_1 - qd_0) / h is off by O(|v|^2) however small h is.
//     Measured at |v| <= 1: 0.05 (pendulum) to 11 rad/s^2 (hrp2a), the same at h = 1e-3 and
//     1e-6. It is not an acceleration estimate and is not used;
//   - the second one, (qd_2 - qd_1) / h, carries the correction and is first-order accurate:
//     error C h, C set by how fast the acceleration changes under constant torque (measured
//     C = 0.3 to 130 rad/s^3 floating, up to 2300 rad/s^3 for the welded humanoid), until
//     rounding in ODE's dense constraint solve, ~2e-7 rad/s / h, takes over below h ~ 1e-5.
// ODE's constraint softening is switched off (ERP = 0, CFM = 0; the tree has no redundant
// rows), so the truncation error above is all that separates ODE from the exact dynamics. The
// test therefore takes the second quotient at h = 1e-4 (2e-4 welded) and h/2 and requires (a) the
// error to halve, i.e. first order, and (b) the error at h to be within 3 |a(h) - a(h/2)|, the
// a-posteriori (Richardson) estimate of a first-order method's error, which is 2 |a(h) -
// a(h/2)|. An error in RNEA larger than about half of ODE's truncation error at h fails both.
#include <gtest/gtest.h>

#include "control/rbd/dynamics.h"
#include "plant/ode/urdf_world.h"
#include "rbd_test_util.h"

namespace moth::control::rbd::testing {
namespace {

using moth::plant::ode::UrdfWorld;
using moth::plant::ode::UrdfWorldOptions;

// Generalized acceleration in moth's terms, the base part as the classical acceleration of the
// root frame origin and the angular acceleration, world axes.
struct Acceleration {
  Eigen::VectorXd joints;
  Vector3 base_linear_W{Vector3::Zero()};
  Vector3 base_angular_W{Vector3::Zero()};

  [[nodiscard]] double distance(const Acceleration& o) const {
    return std::max({(joints - o.joints).lpNorm<Eigen::Infinity>(),
                     (base_linear_W - o.base_linear_W).lpNorm<Eigen::Infinity>(),
                     (base_angular_W - o.base_angular_W).lpNorm<Eigen::Infinity>()});
  }
};

struct OdeRates {
  Eigen::VectorXd qd;
  Vector3 v_W{Vector3::Zero()}, w_W{Vector3::Zero()};
};

OdeRates read(const UrdfWorld& world) {
  OdeRates s;
  s.qd = world.joint_velocities();
  Vector3 p;
  Eigen::Quaterniond quat;
  world.base_state(p, quat, s.v_W, s.w_W);
  return s;
}

// Puts ODE in (q, v), applies the joint torques, takes `steps` steps of h and returns the
// difference quotient of the last one.
Acceleration ode_acceleration(UrdfWorld& world, const Model& model, const Eigen::VectorXd& q,
                              const Eigen::VectorXd& v, const Eigen::VectorXd& tau_joints, double h,
                              int steps) {
  const int n = model.njoints;
  const Eigen::Quaterniond quat = Eigen::Quaterniond(q[6], q[3], q[4], q[5]).normalized();
  const Matrix3 R = quat.toRotationMatrix();
  world.set_state(q.head<3>(), quat, R * v.head<3>(), R * v.segment<3>(3), q.tail(n), v.tail(n));
  world.set_joint_torques(tau_joints);
  OdeRates before = read(world), after = before;
  for (int k = 0; k < steps; ++k) {
    before = after;
    world.step(h);
    after = read(world);
  }
  Acceleration a;
  a.joints = (after.qd - before.qd) / h;
  a.base_linear_W = (after.v_W - before.v_W) / h;
  a.base_angular_W = (after.w_W - before.w_W) / h;
  return a;
}

struct Case {
  Eigen::VectorXd q, v, a, tau_joints;
  Acceleration expected;
};

// A random state and acceleration, and the torques RNEA asks for.
Case make_case(const Model& model, bool fixed_base, std::mt19937& rng) {
  Data data(model);
  const int n = model.njoints;
  Case c;
  c.q = random_configuration(model, rng);
  c.v = random_vector(model.nv, 1.0, rng);
  c.a = random_vector(model.nv, 2.0, rng);
  if (fixed_base) {
    c.v.head<6>().setZero();
    c.a.head<6>().setZero();
  } else {
    crba(model, data, c.q);
    const Matrix6 Mbb = data.M.topLeftCorner<6, 6>();
    nonlinear_effects(model, data, c.q, c.v);
    c.a.head<6>() =
        -Mbb.llt().solve(Vector6(data.M.topRightCorner(6, n) * c.a.tail(n) + data.nle.head<6>()));
  }
  rnea(model, data, c.q, c.v, c.a);
  if (!fixed_base) {
    EXPECT_LT(data.tau.head<6>().norm(), 1e-9 * (1.0 + data.tau.norm()));
  }
  c.tau_joints = data.tau.tail(n);
  const Matrix3 R = Eigen::Quaterniond(c.q[6], c.q[3], c.q[4], c.q[5]).toRotationMatrix();
  c.expected.joints = c.a.tail(n);
  c.expected.base_linear_W = R * (c.a.head<3>() + c.v.segment<3>(3).cross(c.v.head<3>()));
  c.expected.base_angular_W = R * c.a.segment<3>(3);
  return c;
}

std::unique_ptr<UrdfWorld> make_world(const std::string& param, bool fixed_base) {
  UrdfWorldOptions options;
  options.fixed_base = fixed_base;
  options.urdf = model_options(param);
  auto world = std::make_unique<UrdfWorld>(model_file(param), options);
  dWorldSetERP(world->world(), 0.0);
  dWorldSetCFM(world->world(), 0.0);
  return world;
}

class RbdOdeOracle : public ModelTest {};

TEST_P(RbdOdeOracle, JointsComeInTheSameOrder) {
  const auto world = make_world(GetParam(), false);
  ASSERT_EQ(static_cast<int>(world->joint_count()), model_.njoints);
  for (int j = 0; j < model_.njoints; ++j) {
    EXPECT_EQ(world->joint_name(static_cast<std::size_t>(j)),
              model_.joint_name[static_cast<std::size_t>(j)]);
  }
}

TEST_P(RbdOdeOracle, RneaTorquesProduceTheRequestedAcceleration) {
  for (const bool fixed : {false, true}) {
    // The welded base carries the robot's weight through the weld, and ODE's solve rounds
    // ~1e3 times worse there: a coarser h keeps truncation, not rounding, in front.
    const double h = fixed ? 2e-4 : 1e-4;
    const auto world = make_world(GetParam(), fixed);
    std::mt19937 rng(fixed ? 62 : 61);
    for (int trial = 0; trial < 3; ++trial) {
      const Case c = make_case(model_, fixed, rng);
      const Acceleration coarse = ode_acceleration(*world, model_, c.q, c.v, c.tau_joints, h, 2);
      const Acceleration fine = ode_acceleration(*world, model_, c.q, c.v, c.tau_joints, h / 2, 2);
      const double e_coarse = coarse.distance(c.expected);
      const double e_fine = fine.distance(c.expected);
      const double richardson = coarse.distance(fine);
      const std::string where = std::string(fixed ? "welded" : "floating") + " base, trial " +
                                std::to_string(trial) + ": error " + std::to_string(e_coarse) +
                                " at h, " + std::to_string(e_fine) + " at h/2";
      EXPECT_LT(e_fine, 0.65 * e_coarse) << where;
      EXPECT_LT(e_coarse, 3.0 * richardson) << where;
      std::printf("%s %s\n", model_.name.c_str(), where.c_str());
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Models, RbdOdeOracle, ::testing::ValuesIn(ode_model_paths()), model_label);

}  // namespace
}  // namespace moth::control::rbd::testing
