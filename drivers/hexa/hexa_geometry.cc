#include "drivers/hexa/hexa_geometry.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "drivers/hexa/hexa_kinematics.h"

namespace moth::drivers {
namespace {

constexpr double kPi = 3.14159265358979323846;
// Unit vectors and orthonormal rotations are checked to 1e-9: tight enough that the kinematics'
// 1e-12 m closure is not spoiled by the model, loose enough for values typed with 10 digits.
constexpr double kUnitTolerance = 1e-9;

[[noreturn]] void fail(const std::string& key, const std::string& expected,
                       const std::string& got) {
  throw std::invalid_argument(key + ": expected " + expected + ", got " + got);
}

std::string number(double value) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.9g", value);
  return text;
}

void require_positive(const std::string& key, double value) {
  if (!(value > 0.0) || !std::isfinite(value)) fail(key, "a finite value > 0", number(value));
}

void require_finite(const std::string& key, const Eigen::Vector3d& v) {
  if (!v.allFinite()) fail(key, "finite coordinates", "a non-finite value");
}

void require_unit(const std::string& key, const Eigen::Vector3d& v) {
  require_finite(key, v);
  if (std::abs(v.norm() - 1.0) > kUnitTolerance)
    fail(key, "a unit vector", "norm " + number(v.norm()));
}

}  // namespace

void validate(const HexaGeometry& geometry) {
  for (int i = 0; i < kHexaArms; ++i) {
    const HexaArm& arm = geometry.arms[static_cast<std::size_t>(i)];
    const std::string key = "arms[" + std::to_string(i) + "].";
    require_finite(key + "pivot_B_m", arm.pivot_B_m);
    require_unit(key + "axis_B", arm.axis_B);
    require_unit(key + "zero_dir_B", arm.zero_dir_B);
    if (std::abs(arm.axis_B.dot(arm.zero_dir_B)) > kUnitTolerance) {
      fail(key + "zero_dir_B", "a direction perpendicular to axis_B",
           "dot product " + number(arm.axis_B.dot(arm.zero_dir_B)));
    }
    require_positive(key + "crank_length_m", arm.crank_length_m);
    require_positive(key + "rod_length_m", arm.rod_length_m);
    require_finite(key + "joint_P_m", arm.joint_P_m);
    if (!(arm.angle_min_rad >= -kPi))
      fail(key + "angle_min_rad", ">= -pi", number(arm.angle_min_rad));
    if (!(arm.angle_max_rad <= kPi))
      fail(key + "angle_max_rad", "<= pi", number(arm.angle_max_rad));
    if (!(arm.angle_min_rad < arm.angle_max_rad)) {
      fail(key + "angle_max_rad", "> angle_min_rad (" + number(arm.angle_min_rad) + ")",
           number(arm.angle_max_rad));
    }
  }
  require_finite("home.p_BP_m", geometry.home.p_BP_m);
  const Eigen::Matrix3d& R = geometry.home.R_BP;
  if (!R.allFinite() ||
      (R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() > kUnitTolerance ||
      R.determinant() < 0.0) {
    fail("home.R_BP", "a rotation (orthonormal, determinant +1)", "another matrix");
  }
  CrankAngles angles_rad = CrankAngles::Zero();
  const HexaStatus status = inverse_kinematics(geometry, geometry.home, angles_rad);
  if (!status.ok()) {
    fail("home", "a pose every arm reaches within its limits",
         "arm " + std::to_string(status.arm) + " " + to_string(status.error));
  }
}

HexaGeometry make_symmetric_hexa_geometry(const SymmetricHexaParams& params) {
  require_positive("base_radius_m", params.base_radius_m);
  require_positive("platform_radius_m", params.platform_radius_m);
  require_positive("crank_length_m", params.crank_length_m);
  require_positive("rod_length_m", params.rod_length_m);
  require_positive("crank_limit_rad", params.crank_limit_rad);
  if (params.crank_limit_rad > kPi)
    fail("crank_limit_rad", "<= pi", number(params.crank_limit_rad));

  HexaGeometry geometry;
  double height_m = 0.0;
  for (int i = 0; i < kHexaArms; ++i) {
    HexaArm& arm = geometry.arms[static_cast<std::size_t>(i)];
    const double pair_angle_rad = 2.0 * kPi / 3.0 * (i / 2);
    const double side = (i % 2 == 0) ? -1.0 : 1.0;
    const double base_angle_rad = pair_angle_rad + side * params.base_half_spacing_rad;
    const double platform_angle_rad = pair_angle_rad + side * params.platform_half_spacing_rad;
    const Eigen::Vector3d radial_B(std::cos(base_angle_rad), std::sin(base_angle_rad), 0.0);
    const Eigen::Vector3d tangent_B(-std::sin(base_angle_rad), std::cos(base_angle_rad), 0.0);
    arm.pivot_B_m = params.base_radius_m * radial_B;
    // Tangential cranks pointing away from the pair partner: with the platform pairs turned by
    // 60 deg this keeps the Jacobian well conditioned (cond < 40 over +/-30 mm, +/-5 deg; radial
    // cranks on the same circles reach cond ~400 and lose reach at the corners).
    arm.zero_dir_B = side * tangent_B;
    // axis = zero_dir x z, so that axis x zero_dir = +z: positive theta lifts the crank tip.
    arm.axis_B = arm.zero_dir_B.cross(Eigen::Vector3d::UnitZ());
    arm.crank_length_m = params.crank_length_m;
    arm.rod_length_m = params.rod_length_m;
    arm.joint_P_m = params.platform_radius_m *
                    Eigen::Vector3d(std::cos(platform_angle_rad), std::sin(platform_angle_rad), 0);
    // By symmetry every arm gives the same height; arm 0's defines it.
    if (i == 0) {
      const Eigen::Vector3d horizontal = crank_tip_B_m(arm, 0.0) - arm.joint_P_m;
      const double height_sq = params.rod_length_m * params.rod_length_m - horizontal.squaredNorm();
      if (!(height_sq > 0.0)) {
        fail("rod_length_m", "longer than the horizontal crank-tip-to-joint distance",
             number(params.rod_length_m) + " m <= " + number(horizontal.norm()) + " m");
      }
      height_m = std::sqrt(height_sq);
    }
  }
  geometry.home.p_BP_m = Eigen::Vector3d(0.0, 0.0, height_m);
  geometry.home.R_BP = Eigen::Matrix3d::Identity();
  // The assembly mode is the branch that puts the crank at theta = 0 at home (the other one is
  // the crank mirrored about the line from its pivot to the rod's platform joint).
  for (HexaArm& arm : geometry.arms) {
    arm.angle_min_rad = -kPi;
    arm.angle_max_rad = kPi;
    const Eigen::Vector3d joint_B_m = geometry.home.p_BP_m + arm.joint_P_m;
    double plus_rad = kPi;
    double minus_rad = kPi;
    arm.branch = CrankBranch::kMinus;
    (void)solve_crank_angle(arm, joint_B_m, minus_rad);
    arm.branch = CrankBranch::kPlus;
    (void)solve_crank_angle(arm, joint_B_m, plus_rad);
    arm.branch =
        std::abs(plus_rad) <= std::abs(minus_rad) ? CrankBranch::kPlus : CrankBranch::kMinus;
    arm.angle_min_rad = -params.crank_limit_rad;
    arm.angle_max_rad = params.crank_limit_rad;
  }
  validate(geometry);
  return geometry;
}

}  // namespace moth::drivers
