// Free-floating simulation with zero torque by the moth forward dynamics: energy and momentum
// are conserved to integrator accuracy.
//
// The integrator is classical RK4 on the ambient state (p_WB, quat_WB, joint positions, v),
// with p_dot = R v_lin and quat_dot = 1/2 quat (x) (0, w); the quaternion is renormalised after
// each step. Its global error is O(dt^4), so an invariant's drift over a fixed time must (a)
// be small and (b) shrink by about 2^4 = 16 when dt is halved. (b) is what separates integrator
// error from a modelling error (a wrong Coriolis term or inertia transform), which gives a
// drift that does not shrink with dt. We require a factor of 8 to allow for the pre-asymptotic
// regime.
#include <gtest/gtest.h>

#include "control/rbd/dynamics.h"
#include "control/rbd/energy.h"
#include "rbd_test_util.h"

namespace moth::control::rbd::testing {
namespace {

struct Drift {
  double energy_J{0.0};
  double linear_Ns{0.0};
  double angular_Nms{0.0};
  double energy_scale_J{0.0};
};

void derivative(const Model& model, Data& data, const Eigen::VectorXd& q, const Eigen::VectorXd& v,
                Eigen::VectorXd& q_dot, Eigen::VectorXd& v_dot) {
  const Eigen::VectorXd tau = Eigen::VectorXd::Zero(model.nv);
  ASSERT_EQ(forward_dynamics(model, data, q, v, tau), Status::kOk);
  v_dot = data.ddq;
  const Eigen::Quaterniond quat(q[6], q[3], q[4], q[5]);
  q_dot.head<3>() = quat.normalized().toRotationMatrix() * v.head<3>();
  const Vector3 w = v.segment<3>(3);
  const Eigen::Quaterniond quat_dot = quat * Eigen::Quaterniond(0.0, w.x(), w.y(), w.z());
  q_dot.segment<4>(3) = 0.5 * quat_dot.coeffs();  // x, y, z, w: the layout of q
  q_dot.tail(model.njoints) = v.tail(model.njoints);
}

Drift simulate(const Model& model, Eigen::VectorXd q, Eigen::VectorXd v, double dt_s,
               double duration_s) {
  Data data(model);
  auto energy = [&](const Eigen::VectorXd& qq, const Eigen::VectorXd& vv) {
    return kinetic_energy(model, data, qq, vv) + potential_energy(model, data, qq);
  };
  const double e0 = energy(q, v);
  const Vector6 h0 = spatial_momentum_world(model, data, q, v);
  Drift drift;
  drift.energy_scale_J = kinetic_energy(model, data, q, v);
  const int nq = model.nq, nv = model.nv;
  Eigen::VectorXd kq[4], kv[4];
  for (int s = 0; s < 4; ++s) {
    kq[s].resize(nq);
    kv[s].resize(nv);
  }
  const int steps = static_cast<int>(std::lround(duration_s / dt_s));
  for (int step = 0; step < steps; ++step) {
    derivative(model, data, q, v, kq[0], kv[0]);
    derivative(model, data, q + 0.5 * dt_s * kq[0], v + 0.5 * dt_s * kv[0], kq[1], kv[1]);
    derivative(model, data, q + 0.5 * dt_s * kq[1], v + 0.5 * dt_s * kv[1], kq[2], kv[2]);
    derivative(model, data, q + dt_s * kq[2], v + dt_s * kv[2], kq[3], kv[3]);
    q += dt_s / 6.0 * (kq[0] + 2.0 * kq[1] + 2.0 * kq[2] + kq[3]);
    v += dt_s / 6.0 * (kv[0] + 2.0 * kv[1] + 2.0 * kv[2] + kv[3]);
    normalize_configuration(model, q);
    const Vector6 h = spatial_momentum_world(model, data, q, v);
    drift.energy_J = std::max(drift.energy_J, std::abs(energy(q, v) - e0));
    drift.linear_Ns = std::max(drift.linear_Ns, (h - h0).head<3>().norm());
    drift.angular_Nms = std::max(drift.angular_Nms, (h - h0).tail<3>().norm());
  }
  return drift;
}

class RbdFreeFloatingSimulation : public ModelTest {};

// Without gravity: energy, linear and angular momentum (about the world origin) are invariants.
TEST_P(RbdFreeFloatingSimulation, ZeroTorqueConservesEnergyAndMomentumWithoutGravity) {
  model_.gravity_W.setZero();
  std::mt19937 rng(41);
  const Eigen::VectorXd q = random_configuration(model_, rng);
  const Eigen::VectorXd v = random_vector(model_.nv, 1.0, rng);
  const Drift coarse = simulate(model_, q, v, 4e-3, 1.0);
  const Drift fine = simulate(model_, q, v, 2e-3, 1.0);
  Data data(model_);
  const Vector6 h = spatial_momentum_world(model_, data, q, v);
  // (a) relative drift below 1e-8 at dt = 2 ms (seen: up to 2e-10); (b) fourth order.
  EXPECT_LT(fine.energy_J, 1e-8 * fine.energy_scale_J);
  EXPECT_LT(fine.linear_Ns, 1e-8 * h.head<3>().norm());
  EXPECT_LT(fine.angular_Nms, 1e-8 * h.norm());
  const double floor = 1e-13;  // below this the drift is rounding, and the ratio means nothing
  if (coarse.energy_J > 1e3 * floor * fine.energy_scale_J) {
    EXPECT_GT(coarse.energy_J / fine.energy_J, 8.0);
  }
  if (coarse.angular_Nms > 1e3 * floor * h.norm()) {
    EXPECT_GT(coarse.angular_Nms / fine.angular_Nms, 8.0);
  }
  std::printf("%s: energy drift %.3g / %.3g J (scale %.3g J), momentum %.3g / %.3g, %.3g / %.3g\n",
              model_.name.c_str(), coarse.energy_J, fine.energy_J, fine.energy_scale_J,
              coarse.linear_Ns, fine.linear_Ns, coarse.angular_Nms, fine.angular_Nms);
}

// With gravity: the total energy (kinetic + potential) is the invariant.
TEST_P(RbdFreeFloatingSimulation, ZeroTorqueConservesEnergyUnderGravity) {
  std::mt19937 rng(42);
  const Eigen::VectorXd q = random_configuration(model_, rng);
  const Eigen::VectorXd v = random_vector(model_.nv, 1.0, rng);
  const Drift coarse = simulate(model_, q, v, 4e-3, 1.0);
  const Drift fine = simulate(model_, q, v, 2e-3, 1.0);
  // The body falls 4.9 m in 1 s: the energy exchanged is m g 4.9, the scale of the check.
  const double scale = model_.mass_kg * 9.81 * 4.9;
  EXPECT_LT(fine.energy_J, 1e-8 * scale);
  if (coarse.energy_J > 1e-10 * scale) {
    EXPECT_GT(coarse.energy_J / fine.energy_J, 8.0);
  }
  std::printf("%s: energy drift under gravity %.3g / %.3g J (scale %.3g J)\n", model_.name.c_str(),
              coarse.energy_J, fine.energy_J, scale);
}

INSTANTIATE_TEST_SUITE_P(Models, RbdFreeFloatingSimulation, ::testing::ValuesIn(all_model_paths()),
                         model_label);

}  // namespace
}  // namespace moth::control::rbd::testing
