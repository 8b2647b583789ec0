// control/rbd on the 30-DOF HRP-2-class humanoid (config/robots/hrp2.urdf, or the URDF named
// by $MOTH_RBD_URDF): forward kinematics, the hand and foot Jacobians, J̇ v, CRBA, RNEA, forward
// dynamics, and the full set one QP step needs (H*, c*, g*, J* and J̇* qd of both hands and
// feet, J_FtH and J̇_FtH qd of both hands from the right sole, the foot reactions). The goal for
// the QP set is <= 20 us.
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include "control/rbd/dynamics.h"
#include "control/rbd/free_floating.h"
#include "control/rbd/kinematics.h"
#include "control/rbd/urdf_loader.h"

namespace {

namespace rbd = moth::control::rbd;

std::string urdf_path() {
  if (const char* env = std::getenv("MOTH_RBD_URDF")) return env;
  const std::filesystem::path root =
      std::filesystem::path(__FILE__).parent_path().parent_path().parent_path();
  return (root / "config" / "robots" / "hrp2.urdf").string();
}

struct Fixture {
  rbd::Model model;
  std::vector<int> hands_feet;  // r_sole, l_sole, r_hand, l_hand
  Eigen::VectorXd q, v, a, zero;

  Fixture() {
    model = rbd::load_urdf_file(urdf_path());
    for (const char* name : {"r_sole", "l_sole", "r_hand", "l_hand"}) {
      hands_feet.push_back(rbd::require_frame(model, name));
      rbd::add_virtual_mass(model, name, name[2] == 's' ? 2000.0 : 1000.0);
    }
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    q = Eigen::VectorXd::Zero(model.nq);
    q[6] = 1.0;
    for (int j = 0; j < model.njoints; ++j) {
      const rbd::JointLimits& lim = model.limits[static_cast<std::size_t>(j)];
      q[7 + j] = 0.5 * (lim.lower + lim.upper) + 0.4 * (lim.upper - lim.lower) * unit(rng);
    }
    v = Eigen::VectorXd::NullaryExpr(model.nv, [&] { return unit(rng); });
    a = Eigen::VectorXd::NullaryExpr(model.nv, [&] { return unit(rng); });
    zero = Eigen::VectorXd::Zero(model.nv);
  }
};

const Fixture& fixture() {
  static const Fixture f;
  return f;
}

void BM_ForwardKinematics(benchmark::State& state) {
  const Fixture& f = fixture();
  rbd::Data data(f.model);
  for (auto _ : state) {
    rbd::forward_kinematics(f.model, data, f.q);
    benchmark::DoNotOptimize(data.oMf.back().p.data());
  }
}
BENCHMARK(BM_ForwardKinematics);

void BM_HandFootJacobians(benchmark::State& state) {
  const Fixture& f = fixture();
  rbd::Data data(f.model);
  rbd::Matrix6X J(6, f.model.nv);
  for (auto _ : state) {
    rbd::compute_joint_jacobians(f.model, data, f.q);
    for (int frame : f.hands_feet) {
      rbd::frame_jacobian(f.model, data, frame, rbd::ReferenceFrame::kLocalWorldAligned, J);
      benchmark::DoNotOptimize(J.data());
    }
  }
}
BENCHMARK(BM_HandFootJacobians);

void BM_JdotV(benchmark::State& state) {
  const Fixture& f = fixture();
  rbd::Data data(f.model);
  for (auto _ : state) {
    rbd::forward_kinematics(f.model, data, f.q, f.v, f.zero);
    for (int frame : f.hands_feet) {
      rbd::Vector6 jdot_v = rbd::frame_classical_acceleration(
          f.model, data, frame, rbd::ReferenceFrame::kLocalWorldAligned);
      benchmark::DoNotOptimize(jdot_v.data());
    }
  }
}
BENCHMARK(BM_JdotV);

void BM_Crba(benchmark::State& state) {
  const Fixture& f = fixture();
  rbd::Data data(f.model);
  for (auto _ : state) {
    rbd::crba(f.model, data, f.q);
    benchmark::DoNotOptimize(data.M.data());
  }
}
BENCHMARK(BM_Crba);

void BM_Rnea(benchmark::State& state) {
  const Fixture& f = fixture();
  rbd::Data data(f.model);
  for (auto _ : state) {
    rbd::rnea(f.model, data, f.q, f.v, f.a);
    benchmark::DoNotOptimize(data.tau.data());
  }
}
BENCHMARK(BM_Rnea);

void BM_ForwardDynamics(benchmark::State& state) {
  const Fixture& f = fixture();
  rbd::Data data(f.model);
  for (auto _ : state) {
    benchmark::DoNotOptimize(rbd::forward_dynamics(f.model, data, f.q, f.v, f.a));
    benchmark::DoNotOptimize(data.ddq.data());
  }
}
BENCHMARK(BM_ForwardDynamics);

void BM_FreeFloatingDynamics(benchmark::State& state) {
  const Fixture& f = fixture();
  rbd::Data data(f.model);
  const Eigen::VectorXd qd = f.v.tail(f.model.njoints);
  for (auto _ : state) {
    benchmark::DoNotOptimize(rbd::free_floating_dynamics(f.model, data, f.q, qd));
    benchmark::DoNotOptimize(data.Hstar.data());
  }
}
BENCHMARK(BM_FreeFloatingDynamics);

// Everything one QP step takes from rbd.
void BM_QpStepSet(benchmark::State& state) {
  const Fixture& f = fixture();
  const int n = f.model.njoints;
  rbd::Data data(f.model);
  const Eigen::VectorXd qd = f.v.tail(n);
  std::vector<rbd::Matrix6X> J_star(4, rbd::Matrix6X(6, n));
  std::vector<rbd::Vector6> jdot_star(4);
  rbd::Matrix6X J_FtH[2] = {rbd::Matrix6X(6, n), rbd::Matrix6X(6, n)};
  rbd::Vector6 jdot_FtH[2];
  rbd::Matrix3X A(3, n);
  rbd::Vector3 b;
  for (auto _ : state) {
    benchmark::DoNotOptimize(rbd::free_floating_dynamics(f.model, data, f.q, qd));
    for (std::size_t k = 0; k < 4; ++k) {
      rbd::generalized_jacobian(f.model, data, f.hands_feet[k], J_star[k], jdot_star[k]);
    }
    rbd::support_kinematics(f.model, data, f.hands_feet[0]);
    for (std::size_t k = 0; k < 2; ++k) {
      rbd::support_jacobian(f.model, data, f.hands_feet[2 + k], J_FtH[k], jdot_FtH[k]);
    }
    for (int k = 0; k < 2; ++k) {
      rbd::virtual_mass_reaction(f.model, data, k, 0.5, A, b);
      benchmark::DoNotOptimize(b.data());
    }
    benchmark::DoNotOptimize(J_FtH[1].data());
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_QpStepSet);

}  // namespace

BENCHMARK_MAIN();
