// Kinematics oracles: finite differences of the frame placements give the Jacobians, finite
// differences of J v along a trajectory give J̇ v, and the centre-of-mass Jacobian.
//
// Tolerances. Central differences with step h: truncation h^2/6 |f'''| and rounding
// eps |f| / h. With h = 1e-6, lengths of order 1 m and rates of order 1 rad/s the two are
// about 1e-13 and 2e-10; 1e-7 leaves three orders of margin for the larger derivatives of the
// humanoid (|f'''| up to ~1e3). Identities that involve no difference quotient (J v against
// the frame velocity) are checked at 1e-11, a few hundred roundings of O(1) numbers.
#include "control/rbd/kinematics.h"

#include <gtest/gtest.h>

#include "control/rbd/center_of_mass.h"
#include "control/rbd/energy.h"
#include "rbd_test_util.h"

namespace moth::control::rbd::testing {
namespace {

constexpr double kStep = 1e-6;
constexpr double kFdTol = 1e-7;
constexpr double kExactTol = 1e-11;

class RbdKinematics : public ModelTest {};

TEST_P(RbdKinematics, FrameJacobiansMatchFiniteDifferencesOfPlacements) {
  std::mt19937 rng(11);
  Data data(model_);
  Data data_p(model_), data_m(model_);
  const int nv = model_.nv;
  Matrix6X J_world(6, nv), J_local(6, nv);
  for (int trial = 0; trial < 3; ++trial) {
    const Eigen::VectorXd q = random_configuration(model_, rng);
    compute_joint_jacobians(model_, data, q);
    for (int k = 0; k < nv; ++k) {
      const Eigen::VectorXd e = Eigen::VectorXd::Unit(nv, k);
      forward_kinematics(model_, data_p, integrated(model_, q, e, kStep));
      forward_kinematics(model_, data_m, integrated(model_, q, e, -kStep));
      for (int f = 0; f < static_cast<int>(model_.frames.size()); ++f) {
        const std::size_t fu = static_cast<std::size_t>(f);
        const Transform& Xp = data_p.oMf[fu];
        const Transform& Xm = data_m.oMf[fu];
        const Matrix3& R = data.oMf[fu].R;
        const Vector3 lin_W = (Xp.p - Xm.p) / (2.0 * kStep);
        const Vector3 ang_W = log3(Xp.R * Xm.R.transpose()) / (2.0 * kStep);
        const Vector3 ang_F = log3(Xm.R.transpose() * Xp.R) / (2.0 * kStep);
        frame_jacobian(model_, data, f, ReferenceFrame::kLocalWorldAligned, J_world);
        frame_jacobian(model_, data, f, ReferenceFrame::kLocal, J_local);
        const std::string where = model_.frames[fu].name + ", column " + std::to_string(k);
        EXPECT_LT((J_world.col(k).head<3>() - lin_W).norm(), kFdTol) << where;
        EXPECT_LT((J_world.col(k).tail<3>() - ang_W).norm(), kFdTol) << where;
        EXPECT_LT((J_local.col(k).head<3>() - R.transpose() * lin_W).norm(), kFdTol) << where;
        EXPECT_LT((J_local.col(k).tail<3>() - ang_F).norm(), kFdTol) << where;
      }
    }
  }
}

TEST_P(RbdKinematics, FrameVelocityIsJacobianTimesV) {
  std::mt19937 rng(12);
  Data data(model_);
  Matrix6X J(6, model_.nv);
  const Eigen::VectorXd q = random_configuration(model_, rng);
  const Eigen::VectorXd v = random_vector(model_.nv, 1.0, rng);
  forward_kinematics(model_, data, q, v);
  compute_joint_jacobians(model_, data, q);
  for (int f = 0; f < static_cast<int>(model_.frames.size()); ++f) {
    for (ReferenceFrame ref : {ReferenceFrame::kLocal, ReferenceFrame::kLocalWorldAligned}) {
      frame_jacobian(model_, data, f, ref, J);
      EXPECT_LT((frame_velocity(model_, data, f, ref) - J * v).norm(), kExactTol)
          << model_.frames[static_cast<std::size_t>(f)].name;
    }
  }
}

// d/dt (J(q(t)) v) along q(t) = q (+) t v, by central differences, for every frame.
Matrix6X finite_difference_jdot_v(const Model& model, const Eigen::VectorXd& q,
                                  const Eigen::VectorXd& v, int frame, ReferenceFrame ref) {
  Data data(model);
  Matrix6X J(6, model.nv);
  compute_joint_jacobians(model, data, integrated(model, q, v, kStep));
  frame_jacobian(model, data, frame, ref, J);
  const Vector6 plus = J * v;
  compute_joint_jacobians(model, data, integrated(model, q, v, -kStep));
  frame_jacobian(model, data, frame, ref, J);
  const Vector6 minus = J * v;
  return (plus - minus) / (2.0 * kStep);
}

TEST_P(RbdKinematics, ClassicalAccelerationIsTheDerivativeOfWorldAlignedJv) {
  std::mt19937 rng(13);
  Data data(model_);
  for (int trial = 0; trial < 3; ++trial) {
    const Eigen::VectorXd q = random_configuration(model_, rng);
    const Eigen::VectorXd v = random_vector(model_.nv, 1.0, rng);
    forward_kinematics(model_, data, q, v, Eigen::VectorXd::Zero(model_.nv));
    for (int f = 0; f < static_cast<int>(model_.frames.size()); ++f) {
      const Vector6 fd_world =
          finite_difference_jdot_v(model_, q, v, f, ReferenceFrame::kLocalWorldAligned);
      const Vector6 fd_local = finite_difference_jdot_v(model_, q, v, f, ReferenceFrame::kLocal);
      const std::string& name = model_.frames[static_cast<std::size_t>(f)].name;
      EXPECT_LT((frame_classical_acceleration(model_, data, f, ReferenceFrame::kLocalWorldAligned) -
                 fd_world)
                    .norm(),
                kFdTol)
          << name;
      EXPECT_LT(
          (frame_spatial_acceleration(model_, data, f, ReferenceFrame::kLocal) - fd_local).norm(),
          kFdTol)
          << name;
    }
  }
}

// The pitfall: the linear part of the spatial acceleration is not p_ddot. It misses w x v,
// which is large whenever the frame both turns and moves.
TEST_P(RbdKinematics, SpatialLinearAccelerationMissesTheCentripetalTerm) {
  std::mt19937 rng(14);
  Data data(model_);
  const Eigen::VectorXd q = random_configuration(model_, rng);
  const Eigen::VectorXd v = random_vector(model_.nv, 1.0, rng);
  forward_kinematics(model_, data, q, v, Eigen::VectorXd::Zero(model_.nv));
  double largest_gap = 0.0;
  for (int f = 0; f < static_cast<int>(model_.frames.size()); ++f) {
    const Vector6 fd =
        finite_difference_jdot_v(model_, q, v, f, ReferenceFrame::kLocalWorldAligned);
    const Vector6 spatial =
        frame_spatial_acceleration(model_, data, f, ReferenceFrame::kLocalWorldAligned);
    const Vector6 twist = frame_velocity(model_, data, f, ReferenceFrame::kLocalWorldAligned);
    const Vector3 w_cross_v = twist.tail<3>().cross(twist.head<3>());
    EXPECT_LT((fd.head<3>() - spatial.head<3>() - w_cross_v).norm(), kFdTol);
    largest_gap = std::max(largest_gap, (fd.head<3>() - spatial.head<3>()).norm());
  }
  EXPECT_GT(largest_gap, 1e-2);  // random rates of 1 rad/s: w x v is of order 0.1 m/s^2
}

TEST_P(RbdKinematics, AccelerationIsJaPlusJdotV) {
  std::mt19937 rng(15);
  Data data(model_), data0(model_);
  Matrix6X J(6, model_.nv);
  const Eigen::VectorXd q = random_configuration(model_, rng);
  const Eigen::VectorXd v = random_vector(model_.nv, 1.0, rng);
  const Eigen::VectorXd a = random_vector(model_.nv, 2.0, rng);
  forward_kinematics(model_, data, q, v, a);
  forward_kinematics(model_, data0, q, v, Eigen::VectorXd::Zero(model_.nv));
  compute_joint_jacobians(model_, data, q);
  for (int f = 0; f < static_cast<int>(model_.frames.size()); ++f) {
    for (ReferenceFrame ref : {ReferenceFrame::kLocal, ReferenceFrame::kLocalWorldAligned}) {
      frame_jacobian(model_, data, f, ref, J);
      const Vector6 expected = J * a + frame_classical_acceleration(model_, data0, f, ref);
      EXPECT_LT((frame_classical_acceleration(model_, data, f, ref) - expected).norm(), kExactTol);
    }
  }
}

TEST_P(RbdKinematics, CenterOfMassJacobianMatchesFiniteDifferences) {
  std::mt19937 rng(16);
  Data data(model_), data_pm(model_);
  const Eigen::VectorXd q = random_configuration(model_, rng);
  jacobian_center_of_mass(model_, data, q);
  // The centre of mass from the bodies' first moments (h = m c, also for a massless body),
  // without the subtree sums.
  Vector3 sum = Vector3::Zero();
  for (int b = 0; b < model_.nbodies; ++b) {
    const std::size_t bu = static_cast<std::size_t>(b);
    sum += data.oMi[bu].R * model_.inertia[bu].h + model_.inertia[bu].mass * data.oMi[bu].p;
  }
  EXPECT_LT((data.com_W - sum / model_.mass_kg).norm(), kExactTol);
  for (int k = 0; k < model_.nv; ++k) {
    const Eigen::VectorXd e = Eigen::VectorXd::Unit(model_.nv, k);
    center_of_mass(model_, data_pm, integrated(model_, q, e, kStep));
    const Vector3 plus = data_pm.com_W;
    center_of_mass(model_, data_pm, integrated(model_, q, e, -kStep));
    EXPECT_LT((data.Jcom.col(k) - (plus - data_pm.com_W) / (2.0 * kStep)).norm(), kFdTol) << k;
  }
  // Linear momentum, summed over bodies, is m_total * Jcom v.
  const Eigen::VectorXd v = random_vector(model_.nv, 1.0, rng);
  const Vector6 h = spatial_momentum_world(model_, data_pm, q, v);
  EXPECT_LT((h.head<3>() - model_.mass_kg * data.Jcom * v).norm(), kExactTol * model_.mass_kg);
}

INSTANTIATE_TEST_SUITE_P(Models, RbdKinematics, ::testing::ValuesIn(all_model_paths()),
                         model_label);

// Analytic forward kinematics of the double pendulum: the tip is 0.6 m along link 1 and 0.5 m
// along link 2, both hanging along -z at zero and turned about +y.
TEST(RbdKinematicsAnalytic, DoublePendulumTipPosition) {
  const Model model = load_urdf_file(test_urdf("double_pendulum"));
  Data data(model);
  Eigen::VectorXd q(model.nq);
  neutral_configuration(model, q);
  const double t1 = 0.7, t2 = -1.1;
  q[7] = t1;
  q[8] = t2;
  forward_kinematics(model, data, q);
  const Vector3 expected(-0.6 * std::sin(t1) - 0.5 * std::sin(t1 + t2), 0.0,
                         -0.6 * std::cos(t1) - 0.5 * std::cos(t1 + t2));
  EXPECT_LT((data.oMf[static_cast<std::size_t>(frame_index(model, "tip"))].p - expected).norm(),
            1e-14);
}

}  // namespace
}  // namespace moth::control::rbd::testing
