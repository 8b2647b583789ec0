// Dynamics oracles: RNEA columns give M, Lagrange's equations (by finite differences of M)
// give the velocity terms, the analytic pendulum and double pendulum give everything, and
// forward dynamics inverts RNEA.
#include "control/rbd/dynamics.h"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include "control/rbd/energy.h"
#include "control/rbd/kinematics.h"
#include "rbd_test_util.h"

namespace moth::control::rbd::testing {
namespace {

double max_abs(const Eigen::MatrixXd& x) { return x.cwiseAbs().maxCoeff(); }

class RbdDynamics : public ModelTest {};

// RNEA is linear in a, so M e_i = rnea(q, 0, e_i) - rnea(q, 0, 0) holds to rounding: a sweep
// of ~nbodies products of O(|M|) numbers, 1e-12 |M| with a margin of 100.
TEST_P(RbdDynamics, CrbaEqualsDifferencesOfRnea) {
  std::mt19937 rng(21);
  Data data(model_);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(model_.nv);
  for (int trial = 0; trial < 3; ++trial) {
    const Eigen::VectorXd q = random_configuration(model_, rng);
    crba(model_, data, q);
    const Eigen::MatrixXd M = data.M;
    const double tol = 1e-12 * (1.0 + max_abs(M));
    rnea(model_, data, q, zero, zero);
    const Eigen::VectorXd tau0 = data.tau;
    for (int i = 0; i < model_.nv; ++i) {
      rnea(model_, data, q, zero, Eigen::VectorXd::Unit(model_.nv, i));
      EXPECT_LT(max_abs(data.tau - tau0 - M.col(i)), tol) << "column " << i;
    }
  }
}

TEST_P(RbdDynamics, MassMatrixIsSymmetricPositiveDefinite) {
  std::mt19937 rng(22);
  Data data(model_);
  crba(model_, data, random_configuration(model_, rng));
  EXPECT_EQ(max_abs(data.M - data.M.transpose()), 0.0);
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(data.M);
  EXPECT_GT(eig.eigenvalues().minCoeff(), 0.0);
  // The base block is the whole robot's spatial inertia: its mass is the total.
  EXPECT_NEAR(data.M(0, 0), model_.mass_kg, 1e-12 * model_.mass_kg);
}

TEST_P(RbdDynamics, RneaIsMaPlusNonlinearEffects) {
  std::mt19937 rng(23);
  Data data(model_);
  const Eigen::VectorXd q = random_configuration(model_, rng);
  const Eigen::VectorXd v = random_vector(model_.nv, 1.0, rng);
  const Eigen::VectorXd a = random_vector(model_.nv, 2.0, rng);
  crba(model_, data, q);
  nonlinear_effects(model_, data, q, v);
  gravity_vector(model_, data, q);
  rnea(model_, data, q, v, a);
  const double tol = 1e-12 * (1.0 + max_abs(data.M)) * model_.nv;
  EXPECT_LT(max_abs(data.tau - data.M * a - data.nle), tol);
  rnea(model_, data, q, Eigen::VectorXd::Zero(model_.nv), Eigen::VectorXd::Zero(model_.nv));
  EXPECT_LT(max_abs(data.tau - data.g), tol);
  // Kinetic energy by bodies equals 1/2 v^T M v.
  EXPECT_NEAR(kinetic_energy(model_, data, q, v), 0.5 * v.dot(data.M * v), tol);
}

// The velocity terms against Lagrange's equations, with M differentiated numerically:
//   joint rows:  (h - g)_j = (Mdot v)_j - 1/2 v^T (dM/dq_j) v
//   base rows:   (h - g)_b = (Mdot v)_b + v_b x* (M v)_b    (Euler-Poincare: the base twist is
//                expressed in the moving base frame, and M does not depend on the base pose)
// Mdot is taken along q (+) t v. Central differences with h = 1e-5 on M: rounding
// eps |M| / h ~ 2e-11 |M| per entry, summed over nv entries of v; 1e-6 (1 + |M|) has margin.
TEST_P(RbdDynamics, VelocityTermsSatisfyLagrangesEquations) {
  constexpr double h = 1e-5;
  std::mt19937 rng(24);
  Data data(model_);
  const int nv = model_.nv;
  const Eigen::VectorXd q = random_configuration(model_, rng);
  const Eigen::VectorXd v = random_vector(nv, 1.0, rng);
  crba(model_, data, q);
  const Eigen::MatrixXd M = data.M;
  nonlinear_effects(model_, data, q, v);
  gravity_vector(model_, data, q);
  const Eigen::VectorXd coriolis = data.nle - data.g;

  crba(model_, data, integrated(model_, q, v, h));
  Eigen::MatrixXd Mdot = data.M;
  crba(model_, data, integrated(model_, q, v, -h));
  Mdot = (Mdot - data.M) / (2.0 * h);

  Eigen::VectorXd expected = Mdot * v;
  const Eigen::VectorXd Mv = M * v;
  expected.head<6>() += cross_force(v.head<6>(), Mv.head<6>());
  for (int j = 0; j < model_.njoints; ++j) {
    Eigen::VectorXd qp = q, qm = q;
    qp[7 + j] += h;
    qm[7 + j] -= h;
    crba(model_, data, qp);
    const double Tp = 0.5 * v.dot(data.M * v);
    crba(model_, data, qm);
    const double Tm = 0.5 * v.dot(data.M * v);
    expected[6 + j] -= (Tp - Tm) / (2.0 * h);
  }
  EXPECT_LT(max_abs(coriolis - expected), 1e-6 * (1.0 + max_abs(M)))
      << "rnea:     " << coriolis.transpose() << "\nLagrange: " << expected.transpose();
}

// Forward dynamics solves M a = tau - h; with tau = rnea(q, v, a) it must return a, to the
// conditioning of M (up to ~1e5 for the light hand links) times rounding.
TEST_P(RbdDynamics, ForwardDynamicsInvertsRnea) {
  std::mt19937 rng(25);
  Data data(model_);
  const Eigen::VectorXd q = random_configuration(model_, rng);
  const Eigen::VectorXd v = random_vector(model_.nv, 1.0, rng);
  const Eigen::VectorXd a = random_vector(model_.nv, 2.0, rng);
  rnea(model_, data, q, v, a);
  const Eigen::VectorXd tau = data.tau;
  ASSERT_EQ(forward_dynamics(model_, data, q, v, tau), Status::kOk);
  EXPECT_LT(max_abs(data.ddq - a), 1e-8 * (1.0 + max_abs(a)));
}

INSTANTIATE_TEST_SUITE_P(Models, RbdDynamics, ::testing::ValuesIn(all_model_paths()), model_label);

// The pendulum with its base held still at the world origin (v_b = a_b = 0): rod of m = 2 kg,
// centre of mass l = 0.5 m from the hinge, I = 0.167 kg m^2 about it; c = (-l sin t, 0, -l cos t).
//   tau = (I + m l^2) tdd + m g l sin t
//   base force = m_base (-g) + m (c_ddot - g), base torque about the hinge = c x m (c_ddot - g)
//                + I tdd y.
TEST(RbdDynamicsAnalytic, PendulumJointTorqueAndBaseWrench) {
  const Model model = load_urdf_file(test_urdf("pendulum"));
  Data data(model);
  const double m = 2.0, l = 0.5, I = 0.167, g = 9.81, m_base = 1.0;
  for (const double t : {0.0, 0.4, -1.3, 2.5}) {
    const double td = 1.7, tdd = -0.9;
    Eigen::VectorXd q(model.nq), v = Eigen::VectorXd::Zero(model.nv), a = v;
    neutral_configuration(model, q);
    q[7] = t;
    v[6] = td;
    a[6] = tdd;
    rnea(model, data, q, v, a);
    EXPECT_NEAR(data.tau[6], (I + m * l * l) * tdd + m * g * l * std::sin(t), 1e-12);
    const Vector3 c(-l * std::sin(t), 0.0, -l * std::cos(t));
    const Vector3 c_ddot(-l * (std::cos(t) * tdd - std::sin(t) * td * td), 0.0,
                         l * (std::sin(t) * tdd + std::cos(t) * td * td));
    const Vector3 up(0.0, 0.0, g);
    const Vector3 force = m_base * up + m * (c_ddot + up);
    const Vector3 torque = c.cross(m * (c_ddot + up)) + Vector3(0.0, I * tdd, 0.0);
    EXPECT_LT((data.tau.head<3>() - force).norm(), 1e-12);
    EXPECT_LT((data.tau.segment<3>(3) - torque).norm(), 1e-12);
    crba(model, data, q);
    EXPECT_NEAR(data.M(6, 6), I + m * l * l, 1e-14);
  }
}

// The double pendulum with its base held still: the textbook M, C and g of a planar two-link
// arm (joint angles about +y, links hanging along -z at zero; the mirror image of the usual
// drawing, which leaves the Lagrangian unchanged).
TEST(RbdDynamicsAnalytic, DoublePendulumMatchesTextbookEquations) {
  const Model model = load_urdf_file(test_urdf("double_pendulum"));
  Data data(model);
  const double m1 = 1.5, m2 = 1.0, l1 = 0.6, lc1 = 0.3, lc2 = 0.25, I1 = 0.05, I2 = 0.03;
  const double g = 9.81;
  std::mt19937 rng(26);
  for (int trial = 0; trial < 5; ++trial) {
    const Eigen::VectorXd r = random_vector(6, 2.0, rng);
    const double t1 = r[0], t2 = r[1], d1 = r[2], d2 = r[3], a1 = r[4], a2 = r[5];
    Eigen::VectorXd q(model.nq), v = Eigen::VectorXd::Zero(model.nv), a = v;
    neutral_configuration(model, q);
    q[7] = t1;
    q[8] = t2;
    v[6] = d1;
    v[7] = d2;
    a[6] = a1;
    a[7] = a2;
    const double c2 = std::cos(t2), s2 = std::sin(t2);
    const double M11 = I1 + I2 + m1 * lc1 * lc1 + m2 * (l1 * l1 + lc2 * lc2 + 2 * l1 * lc2 * c2);
    const double M12 = I2 + m2 * (lc2 * lc2 + l1 * lc2 * c2);
    const double M22 = I2 + m2 * lc2 * lc2;
    const double h1 = -m2 * l1 * lc2 * s2 * (2 * d1 * d2 + d2 * d2);
    const double h2 = m2 * l1 * lc2 * s2 * d1 * d1;
    const double g1 = (m1 * lc1 + m2 * l1) * g * std::sin(t1) + m2 * lc2 * g * std::sin(t1 + t2);
    const double g2 = m2 * lc2 * g * std::sin(t1 + t2);
    crba(model, data, q);
    EXPECT_NEAR(data.M(6, 6), M11, 1e-13);
    EXPECT_NEAR(data.M(6, 7), M12, 1e-13);
    EXPECT_NEAR(data.M(7, 7), M22, 1e-13);
    rnea(model, data, q, v, a);
    EXPECT_NEAR(data.tau[6], M11 * a1 + M12 * a2 + h1 + g1, 1e-12);
    EXPECT_NEAR(data.tau[7], M12 * a1 + M22 * a2 + h2 + g2, 1e-12);
  }
}

}  // namespace
}  // namespace moth::control::rbd::testing
