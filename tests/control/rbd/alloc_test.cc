// Every RT-path routine of control/rbd runs without a heap allocation once Data is sized: the
// allocation guard counts this thread's malloc/new calls around each.
#include <gtest/gtest.h>

#include "control/rbd/center_of_mass.h"
#include "control/rbd/configuration.h"
#include "control/rbd/dynamics.h"
#include "control/rbd/energy.h"
#include "control/rbd/free_floating.h"
#include "control/rbd/kinematics.h"
#include "rbd_test_util.h"
#include "rt/core/alloc_guard.h"

namespace moth::control::rbd::testing {
namespace {

class RbdAllocation : public ModelTest {};

TEST_P(RbdAllocation, NoRoutineAllocates) {
  ASSERT_TRUE(moth::rt::allocation_hook_installed());
  const std::vector<int> ends = end_frames(model_);
  for (std::size_t k = 0; k < ends.size(); ++k) {
    add_virtual_mass(model_, model_.frames[static_cast<std::size_t>(ends[k])].name, 1500.0);
  }
  const int n = model_.njoints;
  const int support = ends.front();
  const int target = ends.size() > 1 ? ends.back() : 0;
  std::mt19937 rng(51);
  const Eigen::VectorXd q = random_configuration(model_, rng);
  const Eigen::VectorXd v = random_vector(model_.nv, 1.0, rng);
  const Eigen::VectorXd a = random_vector(model_.nv, 1.0, rng);
  const Eigen::VectorXd tau = random_vector(model_.nv, 1.0, rng);
  const Eigen::VectorXd qd = v.tail(n);
  Eigen::VectorXd q_out(model_.nq);
  Matrix6X J(6, model_.nv), J_star(6, n);
  Eigen::MatrixXd qp_rows(12, n);  // outputs may be blocks of a larger matrix
  Matrix3X A(3, n);
  Vector3 b;
  Vector6 x, jdot;
  double sink = 0.0;
  Data data(model_);

  moth::rt::AllocationCounter counter;
  forward_kinematics(model_, data, q);
  forward_kinematics(model_, data, q, v);
  forward_kinematics(model_, data, q, v, a);
  compute_joint_jacobians(model_, data, q);
  for (ReferenceFrame ref : {ReferenceFrame::kLocal, ReferenceFrame::kLocalWorldAligned}) {
    frame_jacobian(model_, data, target, ref, J);
    x = frame_velocity(model_, data, target, ref);
    x += frame_spatial_acceleration(model_, data, target, ref);
    x += frame_classical_acceleration(model_, data, target, ref);
  }
  rnea(model_, data, q, v, a);
  nonlinear_effects(model_, data, q, v);
  gravity_vector(model_, data, q);
  crba(model_, data, q);
  crba(model_, data, q, Inertias::kWithVirtualMasses);
  EXPECT_EQ(forward_dynamics(model_, data, q, v, tau), Status::kOk);
  center_of_mass(model_, data, q);
  jacobian_center_of_mass(model_, data, q);
  sink += kinetic_energy(model_, data, q, v) + potential_energy(model_, data, q);
  x += spatial_momentum_world(model_, data, q, v);
  integrate(model_, q, v, 1e-3, q_out);
  EXPECT_EQ(free_floating_dynamics(model_, data, q, qd), Status::kOk);
  for (int f : ends) generalized_jacobian(model_, data, f, J_star, jdot);
  generalized_jacobian(model_, data, target, qp_rows.middleRows<6>(6), jdot);
  support_kinematics(model_, data, support);
  support_jacobian(model_, data, target, J_star, jdot);
  support_jacobian(model_, data, target, qp_rows.topRows<6>(), jdot);
  virtual_mass_reaction(model_, data, 0, 1.0, A, b);
  EXPECT_EQ(counter.count(), 0u);
  EXPECT_TRUE(std::isfinite(sink + x.sum() + b.sum() + J_star.sum()));
}

INSTANTIATE_TEST_SUITE_P(Models, RbdAllocation, ::testing::ValuesIn(all_model_paths()),
                         model_label);

}  // namespace
}  // namespace moth::control::rbd::testing
