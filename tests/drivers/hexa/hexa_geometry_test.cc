#include "drivers/hexa/hexa_geometry.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "drivers/hexa/hexa_kinematics.h"

namespace moth::drivers {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

// Expects validate() to throw with a message that starts with `key`.
void expect_rejected(const HexaGeometry& geometry, const std::string& key) {
  try {
    validate(geometry);
    FAIL() << "validate accepted a geometry with a bad " << key;
  } catch (const std::invalid_argument& error) {
    EXPECT_EQ(std::string(error.what()).rfind(key + ": expected", 0), 0u) << error.what();
  }
}

TEST(HexaGeometry, SymmetricDefaultHasHorizontalCranksAtHome) {
  const HexaGeometry geometry = make_symmetric_hexa_geometry();
  CrankAngles angles_rad;
  ASSERT_TRUE(inverse_kinematics(geometry, geometry.home, angles_rad).ok());
  // The builder solves the home height so that every crank is at theta = 0; the IK's closed
  // form reproduces it to rounding (1e-12 rad is ~1e4 ulp of the acos argument).
  for (int i = 0; i < kHexaArms; ++i) EXPECT_NEAR(angles_rad[i], 0.0, 1e-12) << "arm " << i;
  // Level platform centred above the base origin; the height by hand for arm 0: pivot at
  // 0.25 m, -10 deg, crank tip 0.1 m further along -tangent; joint at 0.15 m, -50 deg.
  const double g = -10.0 * kDeg;
  const double tip_x = 0.25 * std::cos(g) + 0.1 * std::sin(g);
  const double tip_y = 0.25 * std::sin(g) - 0.1 * std::cos(g);
  const double dx = tip_x - 0.15 * std::cos(-50.0 * kDeg);
  const double dy = tip_y - 0.15 * std::sin(-50.0 * kDeg);
  // 1e-12 m: the same sums in another order, a few ulp of 0.35 m.
  EXPECT_NEAR(geometry.home.p_BP_m.z(), std::sqrt(0.35 * 0.35 - dx * dx - dy * dy), 1e-12);
  EXPECT_NEAR(geometry.home.p_BP_m.head<2>().norm(), 0.0, 1e-15);
}

TEST(HexaGeometry, PositiveCrankAngleLiftsTheTip) {
  const HexaGeometry geometry = make_symmetric_hexa_geometry();
  for (const HexaArm& arm : geometry.arms) {
    EXPECT_GT(crank_tip_B_m(arm, 0.1).z(), crank_tip_B_m(arm, 0.0).z());
    EXPECT_NEAR((crank_tip_B_m(arm, 0.3) - arm.pivot_B_m).norm(), arm.crank_length_m, 1e-15);
  }
}

TEST(HexaGeometry, ValidateNamesTheBadField) {
  const HexaGeometry good = make_symmetric_hexa_geometry();
  EXPECT_NO_THROW(validate(good));
  HexaGeometry g = good;
  g.arms[2].crank_length_m = -0.1;
  expect_rejected(g, "arms[2].crank_length_m");
  g = good;
  g.arms[4].rod_length_m = 0.0;
  expect_rejected(g, "arms[4].rod_length_m");
  g = good;
  g.arms[1].axis_B *= 2.0;
  expect_rejected(g, "arms[1].axis_B");
  g = good;
  g.arms[3].zero_dir_B = g.arms[3].axis_B;
  expect_rejected(g, "arms[3].zero_dir_B");
  g = good;
  g.arms[5].angle_max_rad = g.arms[5].angle_min_rad;
  expect_rejected(g, "arms[5].angle_max_rad");
  g = good;
  g.arms[0].angle_min_rad = -4.0;
  expect_rejected(g, "arms[0].angle_min_rad");
  g = good;
  g.arms[0].joint_P_m.x() = std::nan("");
  expect_rejected(g, "arms[0].joint_P_m");
  g = good;
  g.home.R_BP(0, 1) = 0.5;
  expect_rejected(g, "home.R_BP");
  g = good;
  g.home.p_BP_m.z() += 1.0;  // rods cannot reach 1 m higher
  expect_rejected(g, "home");
}

TEST(HexaGeometry, BuilderRejectsBadParameters) {
  SymmetricHexaParams params;
  params.rod_length_m = 0.1;  // shorter than the horizontal distance the rod must bridge
  EXPECT_THROW(make_symmetric_hexa_geometry(params), std::invalid_argument);
  params = {};
  params.base_radius_m = 0.0;
  try {
    make_symmetric_hexa_geometry(params);
    FAIL();
  } catch (const std::invalid_argument& error) {
    EXPECT_EQ(std::string(error.what()).rfind("base_radius_m: expected", 0), 0u) << error.what();
  }
}

}  // namespace
}  // namespace moth::drivers
