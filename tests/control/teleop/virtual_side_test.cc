// The earth side: virtual arm (eq. 2.4-2.6), virtual contact (eq. 2.7), virtual payload
// (eq. 2.8-2.10), with Table 2.2's gains.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "control/teleop/earth_side.h"
#include "rt/core/alloc_guard.h"
#include "table_2_2.h"

namespace moth::control {
namespace {

using ::testing::HasSubstr;
using testing::table_2_2_contact;
using testing::table_2_2_virtual_arm;
using testing::xyz;

constexpr double kDt = 0.001;

EarthSideModel table_2_2_earth(double mass_kg) {
  EarthSideModel m;
  m.arm = table_2_2_virtual_arm();
  m.contact = table_2_2_contact();
  m.payload =
      make_virtual_payload_model(mass_kg, Eigen::Vector3d(44.82, 45.61, 45.64).asDiagonal());
  return m;
}

TEST(VirtualContact, IsTheSpringDamperOfEq2_7PullingThePayloadTowardTheArm) {
  const VirtualContactModel contact = table_2_2_contact();
  Pose6 arm = xyz(0.0);
  arm(0) = 1e-5;  // the arm 10 um ahead of the payload's grip point, moving 1 mm/s faster
  const Vector6 f = contact_force_N(contact, arm, xyz(0.001), Pose6::Zero(), Vector6::Zero());
  EXPECT_NEAR(f(0), 746000.0 * 1e-5 + 1000.0 * 0.001, 1e-9);  // 7.46 + 1 N, toward the arm
  EXPECT_NEAR(f(1), 1000.0 * 0.001, 1e-12);
  EXPECT_EQ(f.tail<3>(), Eigen::Vector3d::Zero());
}

TEST(VirtualArm, LiteralExplicitContactWithTable2_2GainsWouldDiverge) {
  // Why virtual_arm.h solves the contact damper implicitly: eq. 2.5 with eq. 2.7 taken at
  // t - dt, per axis, against a payload that does not move. The error grows at 500 Hz by the
  // root |z| = 1.53 each cycle; 200 cycles are far beyond any rounding.
  const double ks = 1.0 / 1400.0, kt = 746000.0, dt_c = 1000.0, d = 0.3;
  double x = 0.0, v = 0.0, v_prev = 0.0;
  for (int k = 0; k < 200; ++k) {
    const double f = kt * x + dt_c * v;                     // eq. 2.7 at t - dt
    const double v_new = 0.01 - ks * f - d * (v - v_prev);  // eq. 2.5
    v_prev = v;
    v = v_new;
    x += v * kDt;  // eq. 2.6
  }
  EXPECT_GT(std::abs(v), 1e10);
}

TEST(VirtualArm, HoldsAnImmovablePayloadWithoutOscillating) {
  // Against a payload that cannot move, the arm pushes until K_s f_vir balances v_r: the
  // spring settles at v_r / (K_s K_t) = 0.01 * 1400 / 746000 = 18.8 um, f_vir -> 14 N. The
  // implicit damper makes this converge (slowest root 0.63: 1e-12 after ~60 cycles; 500 given).
  const VirtualArmModel arm = table_2_2_virtual_arm();
  const VirtualContactModel contact = table_2_2_contact();
  VirtualArmData data;
  reset(data, Pose6::Zero());
  const VirtualPayloadState wall;  // at the origin, at rest, never stepped
  for (int k = 0; k < 500; ++k) {
    ASSERT_TRUE(step_virtual_arm(arm, contact, data, xyz(1.4), wall, kDt));
  }
  EXPECT_NEAR(data.contact_force_N(0), 14.0, 1e-9);
  EXPECT_NEAR(data.pose(0), 0.01 * 1400.0 / 746000.0, 1e-12);
  EXPECT_NEAR(data.velocity(0), 0.0, 1e-12);
}

TEST(EarthSide, ImpulseOfTheContactEqualsTheVirtualPayloadsMomentum) {
  // Eq. 2.9 adds f_vir/m dt to v_t each cycle, so sum(f_vir) dt = m v_t exactly up to rounding
  // (20 000 additions of ~1e-6: relative 1e-12 is ample).
  const EarthSideModel model = table_2_2_earth(3000.0);
  EarthSideData data;
  reset(data, Pose6::Zero());
  double impulse_Ns = 0.0;
  for (int k = 0; k < 20000; ++k) {
    ASSERT_TRUE(step_earth_side(model, data, xyz(1.4), kDt));
    impulse_Ns += data.arm.contact_force_N(0) * kDt;
  }
  EXPECT_NEAR(impulse_Ns, 3000.0 * data.payload.velocity(0), 1e-9 * impulse_Ns);
}

TEST(EarthSide, ThePayloadReachesTheReferenceSpeedWithTimeConstantMKs) {
  // A stiff contact makes arm and payload one body pushed through the admittance K_s:
  // m dv/dt = (v_r - v) / K_s, tau = m K_s = 3000 / 1400 = 2.143 s, peak force v_r / K_s = 14 N.
  // The contact spring and D add lags of ~K_s D_t dt-scale, far below tau: 1 % on v(tau).
  const EarthSideModel model = table_2_2_earth(3000.0);
  EarthSideData data;
  reset(data, Pose6::Zero());
  const double tau_s = 3000.0 / 1400.0;
  double peak_N = 0.0;
  const int n_tau = static_cast<int>(std::lround(tau_s / kDt));
  for (int k = 0; k < 6 * n_tau; ++k) {
    ASSERT_TRUE(step_earth_side(model, data, xyz(1.4), kDt));
    peak_N = std::max(peak_N, data.arm.contact_force_N(0));
    if (k + 1 == n_tau) {
      EXPECT_NEAR(data.payload.velocity(0), 0.01 * (1.0 - std::exp(-1.0)), 0.01 * 0.01);
    }
  }
  EXPECT_NEAR(peak_N, 14.0, 0.14);
  EXPECT_NEAR(data.payload.velocity(0), 0.01 * (1.0 - std::exp(-6.0)), 0.01 * 0.01);
  EXPECT_NEAR(data.arm.velocity(0), data.payload.velocity(0), 1e-6);
}

TEST(EarthSide, WithoutForceFeedbackTheArmMovesAtTheReferenceSpeed) {
  EarthSideModel model = table_2_2_earth(500.0);
  model.arm.force_feedback = false;
  EarthSideData data;
  reset(data, Pose6::Zero());
  for (int k = 0; k < 1000; ++k) ASSERT_TRUE(step_earth_side(model, data, xyz(1.4), kDt));
  EXPECT_NEAR(data.arm.velocity(0), 0.01, 1e-12);
  // The D term telescopes: sum_k (v_k - v_r) = -D sum_k (v_{k-1} - v_{k-2}) = -D v_r, so the arm
  // ends D v_r dt = 3 um behind v_r t (0.3^1000 of the transient is left: rounding only).
  EXPECT_NEAR(data.arm.pose(0), 0.01 * 1.0 - 0.3 * 0.01 * kDt, 1e-12);
}

TEST(VirtualPayload, TurnsThroughBInverse) {
  // A constant body rate about world z at pitch 0.3: roll-pitch-yaw rates are T^-1 omega, so
  // only yaw changes (T's third column is e_z). Torque 6.846 Nm on I_zz = 68.46 gives 0.1 rad/s^2.
  const VirtualPayloadModel model =
      make_virtual_payload_model(4500.0, Eigen::Vector3d(67.22, 68.42, 68.46).asDiagonal());
  VirtualPayloadState state;
  state.pose << 0, 0, 0, 0.0, 0.3, 0.0;
  Vector6 torque = Vector6::Zero();
  torque(5) = 6.846;
  ASSERT_TRUE(step_virtual_payload(model, state, torque, kDt));
  EXPECT_NEAR(state.velocity(5), 0.1 * kDt, 1e-15);
  EXPECT_NEAR(state.pose(5), 0.1 * kDt * kDt, 1e-18);
  EXPECT_NEAR(state.pose(3), 0.0, 1e-18);
  EXPECT_NEAR(state.pose(4), 0.3, 1e-15);
  // At gimbal lock B is singular: reported, not integrated.
  state.pose(4) = std::numbers::pi / 2;
  const VirtualPayloadState before = state;
  EXPECT_FALSE(step_virtual_payload(model, state, torque, kDt));
  EXPECT_EQ(state.pose, before.pose);
}

TEST(VirtualPayload, BadMassOrInertiaIsAClearError) {
  EXPECT_THROW((void)make_virtual_payload_model(-4500.0, Eigen::Matrix3d::Identity()),
               std::invalid_argument);
  try {
    (void)make_virtual_payload_model(4500.0, Eigen::Vector3d(1.0, -2.0, 3.0).asDiagonal());
    FAIL() << "an inertia that is not positive definite was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), HasSubstr("inertia"));
  }
}

TEST(EarthSide, StepDoesNotAllocate) {
  const EarthSideModel model = table_2_2_earth(4500.0);
  EarthSideData data;
  reset(data, Pose6::Zero());
  rt::AllocationCounter counter;
  bool ok = true;
  for (int k = 0; k < 2000; ++k) ok = ok && step_earth_side(model, data, xyz(1.4), kDt);
  EXPECT_EQ(counter.count(), 0u);
  EXPECT_TRUE(ok);
}

}  // namespace
}  // namespace moth::control
