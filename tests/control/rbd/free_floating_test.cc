// Oracles for the free-floating reduction (H*, c*, g*, J*, J̇* qd), the support Jacobian J_FtH
// and the foot reaction of eq. 4.11. Each is checked against a route that does not use the
// Schur complement: RNEA and CRBA of a model whose links carry the virtual masses, momentum
// sums over bodies, and finite differences along the motion the quantity describes.
#include "control/rbd/free_floating.h"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <set>

#include "control/rbd/dynamics.h"
#include "control/rbd/energy.h"
#include "control/rbd/kinematics.h"
#include "rbd_test_util.h"

namespace moth::control::rbd::testing {
namespace {

double max_abs(const Eigen::MatrixXd& x) { return x.size() == 0 ? 0.0 : x.cwiseAbs().maxCoeff(); }

// Central differences of quantities that pass through the 6 x 6 solve with M_bb: h = 1e-5
// keeps rounding (about 1e-12 in J*, divided by 2h) near 1e-7, truncation h^2/6 |f'''| ~ 1e-10.
constexpr double kStep = 1e-5;
constexpr double kFdTol = 1e-6;

class RbdFreeFloating : public ModelTest {
 protected:
  void SetUp() override {
    ModelTest::SetUp();
    if (IsSkipped() || HasFatalFailure()) return;
    frames_ = end_frames(model_);
    // Thesis scale: 500-4000 kg at the ends of the limbs.
    for (std::size_t k = 0; k < frames_.size(); ++k) {
      const std::string& name = model_.frames[static_cast<std::size_t>(frames_[k])].name;
      add_virtual_mass(model_, name, k % 2 == 0 ? 2000.0 : 1000.0);
    }
    // The same robot with the virtual masses as ordinary weightless links.
    model_v_ = model_;
    model_v_.inertia = model_.inertia_with_virtual;
    model_v_.gravity_W.setZero();
    std::mt19937 rng(31);
    q_ = random_configuration(model_, rng);
    qd_ = random_vector(model_.njoints, 1.0, rng);
    qdd_ = random_vector(model_.njoints, 2.0, rng);
  }

  int support() const { return frames_.front(); }
  int target() const { return frames_.size() > 1 ? frames_.back() : 0; }

  std::vector<int> frames_;
  Model model_v_;
  Eigen::VectorXd q_, qd_, qdd_;
};

TEST_P(RbdFreeFloating, BaseTwistGivesZeroMomentum) {
  Data data(model_), data_v(model_v_);
  ASSERT_EQ(free_floating_dynamics(model_, data, q_, qd_), Status::kOk);
  Eigen::VectorXd v0 = Eigen::VectorXd::Zero(model_.nv);
  v0.tail(model_.njoints) = qd_;
  const double scale = spatial_momentum_world(model_v_, data_v, q_, v0).norm();
  EXPECT_LT(spatial_momentum_world(model_v_, data_v, q_, data.v_ff).norm(), 1e-12 * scale);
}

// H*^-1 is the joint block of M^-1 (the inverse of a Schur complement). Both sides lose the
// digits that M's conditioning costs (kappa up to ~1e6 with tonne-sized virtual masses on light
// links): the product is the identity to a few kappa eps, and 1000 kappa eps leaves margin.
TEST_P(RbdFreeFloating, HstarIsTheSchurComplementOfM) {
  Data data(model_);
  ASSERT_EQ(free_floating_dynamics(model_, data, q_, qd_), Status::kOk);
  const int n = model_.njoints;
  const Eigen::MatrixXd Minv = data.M.inverse();
  const Eigen::VectorXd eig = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(data.M).eigenvalues();
  const double cond = eig.maxCoeff() / eig.minCoeff();
  EXPECT_LT(max_abs(Minv.bottomRightCorner(n, n) * data.Hstar - Eigen::MatrixXd::Identity(n, n)),
            1e3 * cond * 1e-16)
      << "cond(M) = " << cond;
  EXPECT_LT(max_abs(data.Hstar - data.Hstar.transpose()), 1e-12 * (1.0 + max_abs(data.Hstar)));
}

// Eq. 4.1 against RNEA: pick qdd, find the base acceleration that needs no base wrench from
// RNEA and CRBA of the robot with its virtual masses (gravity on the real links only), and the
// joint torques must be H* qdd + c* + g*.
TEST_P(RbdFreeFloating, EquationOfMotionNeedsNoBaseWrench) {
  Data data(model_), data_v(model_v_), data_real(model_);
  ASSERT_EQ(free_floating_dynamics(model_, data, q_, qd_), Status::kOk);
  const int n = model_.njoints;
  Model real = model_;
  clear_virtual_masses(real);
  gravity_vector(real, data_real, q_);
  const Eigen::VectorXd g_real = data_real.g;

  Eigen::VectorXd a = Eigen::VectorXd::Zero(model_.nv);
  a.tail(n) = qdd_;
  crba(model_v_, data_v, q_);
  const Matrix6 Mbb = data_v.M.topLeftCorner<6, 6>();
  rnea(model_v_, data_v, q_, data.v_ff, a);
  a.head<6>() = -Mbb.llt().solve(data_v.tau.head<6>() + g_real.head<6>());
  rnea(model_v_, data_v, q_, data.v_ff, a);
  const Eigen::VectorXd tau = data_v.tau + g_real;

  const double scale = 1.0 + max_abs(tau) + max_abs(data_v.M);
  EXPECT_LT(max_abs(tau.head<6>()), 1e-10 * scale);
  const Eigen::VectorXd expected = data.Hstar * qdd_ + data.cstar + data.gstar;
  EXPECT_LT(max_abs(tau.tail(n) - expected), 1e-10 * scale);
  // The gravity of free_floating_dynamics (from subtree centres of mass) is RNEA's.
  EXPECT_LT(max_abs(data.g_ff - g_real), 1e-12 * (1.0 + max_abs(g_real)));
}

// J* qd is the frame velocity of the zero-momentum motion, J* e_k the finite difference of the
// frame placement along it, and J̇* qd the finite difference of J* qd along it.
TEST_P(RbdFreeFloating, GeneralizedJacobianMatchesFiniteDifferences) {
  Data data(model_), data_fd(model_);
  ASSERT_EQ(free_floating_dynamics(model_, data, q_, qd_), Status::kOk);
  const int n = model_.njoints;
  Matrix6X J_star(6, n), J_fd(6, n);
  Vector6 jdot, jdot_fd;
  Data data_k(model_);
  const Eigen::VectorXd v_ff = data.v_ff;
  for (int f : frames_) {
    generalized_jacobian(model_, data, f, J_star, jdot);
    const std::string& name = model_.frames[static_cast<std::size_t>(f)].name;
    forward_kinematics(model_, data_k, q_, v_ff);
    EXPECT_LT((frame_velocity(model_, data_k, f, ReferenceFrame::kLocalWorldAligned) - J_star * qd_)
                  .norm(),
              1e-10)
        << name;
    for (int k = 0; k < n; ++k) {
      Eigen::VectorXd v = Eigen::VectorXd::Zero(model_.nv);
      v.head<6>() = -data.G.col(k);
      v[6 + k] = 1.0;
      forward_kinematics(model_, data_k, integrated(model_, q_, v, kStep));
      const Transform Xp = data_k.oMf[static_cast<std::size_t>(f)];
      forward_kinematics(model_, data_k, integrated(model_, q_, v, -kStep));
      const Transform& Xm = data_k.oMf[static_cast<std::size_t>(f)];
      EXPECT_LT((J_star.col(k).head<3>() - (Xp.p - Xm.p) / (2 * kStep)).norm(), kFdTol) << name;
      EXPECT_LT((J_star.col(k).tail<3>() - log3(Xp.R * Xm.R.transpose()) / (2 * kStep)).norm(),
                kFdTol)
          << name;
    }
    ASSERT_EQ(free_floating_dynamics(model_, data_fd, integrated(model_, q_, v_ff, kStep), qd_),
              Status::kOk);
    generalized_jacobian(model_, data_fd, f, J_fd, jdot_fd);
    const Vector6 plus = J_fd * qd_;
    ASSERT_EQ(free_floating_dynamics(model_, data_fd, integrated(model_, q_, v_ff, -kStep), qd_),
              Status::kOk);
    generalized_jacobian(model_, data_fd, f, J_fd, jdot_fd);
    const Vector6 minus = J_fd * qd_;
    // Relative: truncation scales with the quantity (J̇* qd reaches ~150 on the 2 kg hand carrying
    // tonne-sized virtual masses, where the light fingers drag the base hard).
    EXPECT_LT((jdot - (plus - minus) / (2 * kStep)).norm(), kFdTol * (1.0 + jdot.norm())) << name;
  }
}

// Eq. 4.11 and 4.12: the foot acceleration of the gravity-free momentum balance (base
// acceleration from CRBA and RNEA of the robot with its virtual masses) is J* qdd + J̇* qd, and
// the reaction is M_vir times its linear part plus the weight share.
TEST_P(RbdFreeFloating, FootReactionIsVirtualMassForcePlusWeight) {
  Data data(model_), data_v(model_v_), data_k(model_);
  ASSERT_EQ(free_floating_dynamics(model_, data, q_, qd_), Status::kOk);
  const int n = model_.njoints;
  Eigen::VectorXd a = Eigen::VectorXd::Zero(model_.nv);
  a.tail(n) = qdd_;
  crba(model_v_, data_v, q_);
  const Matrix6 Mbb = data_v.M.topLeftCorner<6, 6>();
  rnea(model_v_, data_v, q_, data.v_ff, a);
  a.head<6>() = -Mbb.llt().solve(Vector6(data_v.tau.head<6>()));
  forward_kinematics(model_, data_k, q_, data.v_ff, a);

  Matrix6X J_star(6, n);
  Vector6 jdot;
  Matrix3X A(3, n);
  Vector3 b;
  for (int k = 0; k < static_cast<int>(model_.virtual_masses.size()); ++k) {
    const VirtualMass& vm = model_.virtual_masses[static_cast<std::size_t>(k)];
    const Vector6 p_ddot =
        frame_classical_acceleration(model_, data_k, vm.frame, ReferenceFrame::kLocalWorldAligned);
    generalized_jacobian(model_, data, vm.frame, J_star, jdot);
    EXPECT_LT((J_star * qdd_ + jdot - p_ddot).norm(), 1e-9 * (1.0 + p_ddot.norm()));
    const double share = 0.5;
    virtual_mass_reaction(model_, data, k, share, A, b);
    const Vector3 expected =
        vm.mass_kg * p_ddot.head<3>() + share * model_.mass_kg * Vector3(0.0, 0.0, 9.81);
    EXPECT_LT((A * qdd_ + b - expected).norm(), 1e-9 * vm.mass_kg * (1.0 + p_ddot.norm()));
  }
}

std::set<int> supporting_bodies(const Model& model, int body) {
  std::set<int> out;
  for (int b = body; b > 0; b = model.parent[static_cast<std::size_t>(b)]) out.insert(b);
  return out;
}

// J_FtH qd is the target's velocity when the base moves so as to hold the support still; its
// columns vanish off the path between the two; J̇_FtH qd is the derivative of J_FtH qd along
// that motion.
TEST_P(RbdFreeFloating, SupportJacobianHoldsTheSupportStill) {
  Data data(model_), data_k(model_), data_fd(model_);
  const int n = model_.njoints;
  ASSERT_EQ(free_floating_dynamics(model_, data, q_, qd_), Status::kOk);
  support_kinematics(model_, data, support());
  Matrix6X J(6, n), J_fd(6, n);
  Vector6 jdot, jdot_fd;
  support_jacobian(model_, data, target(), J, jdot);

  forward_kinematics(model_, data_k, q_, data.v_support);
  EXPECT_LT(frame_velocity(model_, data_k, support(), ReferenceFrame::kLocalWorldAligned).norm(),
            1e-12);
  EXPECT_LT((frame_velocity(model_, data_k, target(), ReferenceFrame::kLocalWorldAligned) - J * qd_)
                .norm(),
            1e-10);

  const std::set<int> s =
      supporting_bodies(model_, model_.frames[static_cast<std::size_t>(support())].body);
  const std::set<int> t =
      supporting_bodies(model_, model_.frames[static_cast<std::size_t>(target())].body);
  for (int j = 0; j < n; ++j) {
    const bool on_support = s.count(j + 1) != 0;
    const bool on_target = t.count(j + 1) != 0;
    if (!on_support && !on_target) {
      EXPECT_EQ(J.col(j).norm(), 0.0) << model_.joint_name[static_cast<std::size_t>(j)];
    } else if (on_support && on_target) {
      // A joint below both (the hand's wrist carries the support finger and the target jaw):
      // its column is the target's minus the base's share, two equal products that round
      // differently, so zero to rounding of |J|.
      EXPECT_LT(J.col(j).norm(), 1e-12 * (1.0 + J.norm()))
          << model_.joint_name[static_cast<std::size_t>(j)];
    }
  }

  const Eigen::VectorXd v_s = data.v_support;
  Vector6 plus = Vector6::Zero(), minus = Vector6::Zero();
  for (double sign : {1.0, -1.0}) {
    ASSERT_EQ(
        free_floating_dynamics(model_, data_fd, integrated(model_, q_, v_s, sign * kStep), qd_),
        Status::kOk);
    support_kinematics(model_, data_fd, support());
    support_jacobian(model_, data_fd, target(), J_fd, jdot_fd);
    (sign > 0 ? plus : minus) = J_fd * qd_;
  }
  EXPECT_LT((jdot - (plus - minus) / (2 * kStep)).norm(), kFdTol);
}

// A support mass that dwarfs the robot (1e7 kg, 1e7 kg m^2) pins the support, so J* of the
// target tends to J_FtH, with a gap of the order of robot inertia / virtual inertia (~1e-5).
TEST_P(RbdFreeFloating, HeavySupportTurnsJstarIntoTheSupportJacobian) {
  Model heavy = model_;
  clear_virtual_masses(heavy);
  add_virtual_mass(heavy, model_.frames[static_cast<std::size_t>(support())].name, 1e7,
                   1e7 * Matrix3::Identity());
  Data data(heavy);
  const int n = heavy.njoints;
  ASSERT_EQ(free_floating_dynamics(heavy, data, q_, qd_), Status::kOk);
  Matrix6X J_star(6, n), J_FtH(6, n);
  Vector6 jdot_star, jdot_FtH;
  generalized_jacobian(heavy, data, target(), J_star, jdot_star);
  support_kinematics(heavy, data, support());
  support_jacobian(heavy, data, target(), J_FtH, jdot_FtH);
  EXPECT_LT(max_abs(J_star - J_FtH), 1e-4 * (1.0 + max_abs(J_FtH)));
  EXPECT_LT((jdot_star - jdot_FtH).norm(), 1e-4 * (1.0 + jdot_FtH.norm()));
}

INSTANTIATE_TEST_SUITE_P(Models, RbdFreeFloating, ::testing::ValuesIn(all_model_paths()),
                         model_label);

TEST(RbdVirtualMasses, RejectUnknownFramesAndNonPositiveMasses) {
  Model model = load_urdf_file(test_urdf("pendulum"));
  EXPECT_THROW(add_virtual_mass(model, "no_such_frame", 10.0), std::invalid_argument);
  EXPECT_THROW(add_virtual_mass(model, "rod", 0.0), std::invalid_argument);
  EXPECT_THROW(add_virtual_mass(model, "rod", -5.0), std::invalid_argument);
  EXPECT_EQ(add_virtual_mass(model, "rod", 500.0), 0);
  EXPECT_NEAR(model.inertia_with_virtual[1].mass, 502.0, 1e-12);
  EXPECT_NEAR(model.mass_kg, 3.0, 1e-12);  // the real mass is unchanged
}

}  // namespace
}  // namespace moth::control::rbd::testing
