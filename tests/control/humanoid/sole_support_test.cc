// The soles' centre of pressure and the ankles' torque window (control/humanoid/sole_support.h)
// against the statics of a flat foot written out by hand: HRP-2's ankle axes meet 0.105 m above
// the sole origin, pitch along the sole's y and roll along its x when the sole is flat, so
//   tau_pitch = -M_y + h f_x,   tau_roll = -M_x - h f_y   (h = 0.105 m),
// and the centre of pressure (x, y) = (-M_y, M_x) / f_z kept inside [x_min + m, x_max - m] x
// [y_min + m, y_max - m] is the interval of each. (That the plant's foot obeys the same statics
// is checked on ODE in tests/hil/humanoid/push_pull_scenario_test.cc.)
#include "control/humanoid/sole_support.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "control/rbd/kinematics.h"
#include "humanoid_test_util.h"

namespace moth::control::humanoid::testing {
namespace {

constexpr double kAnkleHeight_m = 0.105;  // hrp2.urdf: <joint name="*_sole_joint"> z
// hrp2.urdf's sole boxes (0.24 x 0.14 m, centred 0.015 m forward and 0.015 m outward).
const SoleRectangle kRightSole{-0.105, 0.135, -0.085, 0.055};
const SoleRectangle kLeftSole{-0.105, 0.135, -0.055, 0.085};

GeneratorConfig window_config(double margin_m) {
  GeneratorConfig c = config_of(GeneratorKind::kQp);
  c.sole_support_set = true;
  c.sole_support = {kRightSole, kLeftSole};
  c.ankle_cop_window = true;
  c.cop_margin_m = margin_m;
  return c;
}

struct Standing {
  explicit Standing(const GeneratorModel& m) : in(m), kinematics(m.robot) {
    standing_state(m, in);
    rbd::forward_kinematics(m.robot, kinematics, in.q);
  }
  GeneratorIn in;
  rbd::Data kinematics;
};

int joint(const GeneratorModel& m, const char* name) { return rbd::joint_index(m.robot, name); }

TEST(SoleSupport, CentreOfPressureAndItsEdgeMargin) {
  const GeneratorConfig c = window_config(0.02);
  Vector6 w;
  w << 10.0, -5.0, 300.0, 0.02 * 300.0, -0.05 * 300.0, 1.0;  // CoP at (0.05, 0.02)
  Eigen::Vector2d cop;
  double margin = 0.0;
  centre_of_pressure(c, kRight, w, cop, margin);
  EXPECT_NEAR(cop.x(), 0.05, 1e-12);
  EXPECT_NEAR(cop.y(), 0.02, 1e-12);
  EXPECT_NEAR(margin, 0.035, 1e-12);  // to the right sole's inner edge y = 0.055
  centre_of_pressure(c, 1, w, cop, margin);
  EXPECT_NEAR(margin, 0.065, 1e-12);  // the left sole: the toe (0.135 - 0.05) is nearer than y
  w[4] = 0.105 * 300.0;               // CoP on the heel edge
  centre_of_pressure(c, 0, w, cop, margin);
  EXPECT_NEAR(margin, 0.0, 1e-12);
  w[2] = 10.0;  // below cop_min_normal_force_N: unloaded
  centre_of_pressure(c, 0, w, cop, margin);
  EXPECT_TRUE(std::isnan(margin));
  EXPECT_TRUE(std::isnan(cop.x()));
  GeneratorConfig unknown = c;
  unknown.sole_support_set = false;
  w[2] = 300.0;
  centre_of_pressure(unknown, 0, w, cop, margin);
  EXPECT_TRUE(std::isnan(margin));
}

TEST(SoleSupport, AnkleJointsAreTheTwoNearestEachSole) {
  const GeneratorModel m = make_model("hrp2", window_config(0.02));
  EXPECT_EQ(m.ankle_joint[kRight][0], joint(m, "r_ankle_roll"));
  EXPECT_EQ(m.ankle_joint[kRight][1], joint(m, "r_ankle_pitch"));
  EXPECT_EQ(m.ankle_joint[kLeft][0], joint(m, "l_ankle_roll"));
  EXPECT_EQ(m.ankle_joint[kLeft][1], joint(m, "l_ankle_pitch"));
}

TEST(SoleSupport, AnkleWindowIsTheFlatFootStatics) {
  const double margin = 0.02;
  const GeneratorModel m = make_model("hrp2", window_config(margin));
  Standing s(m);
  std::array<Vector6, 2> w;
  w[0] << 40.0, -10.0, 300.0, 1.0, 2.0, 0.5;
  w[1] << -25.0, 15.0, 150.0, -3.0, -1.0, -0.2;
  const Eigen::VectorXd phi_dot = Eigen::VectorXd::Zero(m.n);
  Eigen::VectorXd lo(m.n), hi(m.n);
  ankle_torque_window(m, s.kinematics, w, phi_dot, lo, hi);
  const SoleRectangle rect[2] = {kRightSole, kLeftSole};
  const char* side[2] = {"r_", "l_"};
  for (int f = 0; f < 2; ++f) {
    const SoleRectangle& r = rect[f];
    const double fx = w[f][0], fy = w[f][1], fz = w[f][2];
    const int pitch = joint(m, (std::string(side[f]) + "ankle_pitch").c_str());
    const int roll = joint(m, (std::string(side[f]) + "ankle_roll").c_str());
    EXPECT_NEAR(lo[pitch], (r.x_min_m + margin) * fz + kAnkleHeight_m * fx, 1e-9) << side[f];
    EXPECT_NEAR(hi[pitch], (r.x_max_m - margin) * fz + kAnkleHeight_m * fx, 1e-9) << side[f];
    EXPECT_NEAR(lo[roll], -(r.y_max_m - margin) * fz - kAnkleHeight_m * fy, 1e-9) << side[f];
    EXPECT_NEAR(hi[roll], -(r.y_min_m + margin) * fz - kAnkleHeight_m * fy, 1e-9) << side[f];
  }
  // Every other joint keeps its effort window.
  for (int j = 0; j < m.n; ++j) {
    const std::string& name = m.robot.joint_name[static_cast<std::size_t>(j)];
    if (name.find("ankle") != std::string::npos) continue;
    EXPECT_EQ(lo[j], -m.tau_max_Nm[j]) << name;
    EXPECT_EQ(hi[j], m.tau_max_Nm[j]) << name;
  }
}

TEST(SoleSupport, AnkleWindowLeavesRoomForTheServoDampingAndStaysInTheEffort) {
  GeneratorConfig c = window_config(0.02);
  const GeneratorModel plain = make_model("hrp2", c);
  c.servo_damping_Nms_per_rad = Eigen::VectorXd::Constant(plain.n, 10.0);
  const GeneratorModel damped = make_model("hrp2", c);
  Standing s(plain);
  std::array<Vector6, 2> w;
  w[0] << 0.0, 0.0, 300.0, 0.0, 0.0, 0.0;
  w[1] = w[0];
  const int pitch = joint(plain, "r_ankle_pitch");
  Eigen::VectorXd phi_dot = Eigen::VectorXd::Zero(plain.n);
  phi_dot[pitch] = 0.5;
  Eigen::VectorXd lo0(plain.n), hi0(plain.n), lo(plain.n), hi(plain.n);
  ankle_torque_window(plain, s.kinematics, w, phi_dot, lo0, hi0);
  ankle_torque_window(damped, s.kinematics, w, phi_dot, lo, hi);
  // tau = P (phi_ref - phi) - D phi_dot: the P part's window moves up by D phi_dot = 5 N m.
  EXPECT_NEAR(lo[pitch] - lo0[pitch], 5.0, 1e-9);
  EXPECT_NEAR(hi[pitch] - hi0[pitch], 5.0, 1e-9);
  // A load far beyond what the ankle can give: the window is the effort window.
  w[0][2] = 1e5;
  ankle_torque_window(plain, s.kinematics, w, Eigen::VectorXd::Zero(plain.n), lo, hi);
  EXPECT_EQ(lo[pitch], -plain.tau_max_Nm[pitch]);
  EXPECT_EQ(hi[pitch], plain.tau_max_Nm[pitch]);
  // An unloaded foot holds its ankle with the window of cop_min_normal_force_N.
  w[0][2] = 0.0;
  ankle_torque_window(plain, s.kinematics, w, Eigen::VectorXd::Zero(plain.n), lo, hi);
  EXPECT_NEAR(hi[pitch] - lo[pitch], (0.24 - 0.04) * 20.0, 1e-9);
}

TEST(SoleSupport, AWrenchThatIsNotFiniteLeavesTheEffortWindowAndNoCentreOfPressure) {
  const GeneratorModel m = make_model("hrp2", window_config(0.02));
  Standing s(m);
  std::array<Vector6, 2> w;
  w[0] << 0.0, 0.0, 300.0, std::nan(""), 0.0, 0.0;
  w[1] << 0.0, 0.0, 300.0, 0.0, 0.0, 0.0;
  Eigen::VectorXd lo(m.n), hi(m.n);
  ankle_torque_window(m, s.kinematics, w, Eigen::VectorXd::Zero(m.n), lo, hi);
  const int right = joint(m, "r_ankle_roll"), left = joint(m, "l_ankle_roll");
  EXPECT_EQ(lo[right], -m.tau_max_Nm[right]);
  EXPECT_EQ(hi[right], m.tau_max_Nm[right]);
  EXPECT_LT(hi[left], m.tau_max_Nm[left]);  // the other foot keeps its window
  Eigen::Vector2d cop;
  double margin = 0.0;
  centre_of_pressure(m.config, kRight, w[0], cop, margin);
  EXPECT_TRUE(std::isnan(margin));
}

TEST(SoleSupport, WithoutTheWindowEveryJointHasItsEffortWindow) {
  GeneratorConfig c = window_config(0.02);
  c.ankle_cop_window = false;
  const GeneratorModel m = make_model("hrp2", c);
  Standing s(m);
  std::array<Vector6, 2> w;
  w[0] << 40.0, -10.0, 300.0, 1.0, 2.0, 0.5;
  w[1] = w[0];
  Eigen::VectorXd lo(m.n), hi(m.n);
  ankle_torque_window(m, s.kinematics, w, Eigen::VectorXd::Zero(m.n), lo, hi);
  EXPECT_EQ(lo, -m.tau_max_Nm);
  EXPECT_EQ(hi, m.tau_max_Nm);
}

TEST(SoleSupport, ConfigurationMistakesAreRefused) {
  GeneratorConfig c = window_config(0.2);  // wider than half the sole's 0.14 m
  EXPECT_THROW((void)make_model("hrp2", c), std::invalid_argument);
  c = window_config(0.02);
  c.sole_support_set = false;  // a window without the rectangles
  EXPECT_THROW((void)make_model("hrp2", c), std::invalid_argument);
  c = window_config(0.02);
  c.servo_damping_Nms_per_rad = Eigen::VectorXd::Constant(3, 1.0);  // not one per joint
  EXPECT_THROW((void)make_model("hrp2", c), std::invalid_argument);
}

}  // namespace
}  // namespace moth::control::humanoid::testing
