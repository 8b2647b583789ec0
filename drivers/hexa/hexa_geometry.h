#pragma once
// The HEXA table's geometry: a 6-RSS parallel mechanism (six rotary cranks on the base, each
// driving a rod with a spherical joint at both ends to the moving platform). The rig's HEXA-type
// motion table carries the F/T sensor and the grip on the X-Y table ("Massive Object
// Transportation by Robots", ch. 2, §2.2).
//
// Frames: B is the base frame (fixed to the X-Y table's carriage, z up); P is the platform
// frame. A pose is p_BP_m (the platform origin in B) and R_BP (P's axes in B).
//
// Crank angle convention, per arm: the crank's unit direction at angle theta is
//   u(theta) = cos(theta) * zero_dir_B + sin(theta) * (axis_B x zero_dir_B),
// i.e. theta is a right-handed rotation about axis_B, measured from zero_dir_B.
//
// The model is immutable once validated (configure time); the kinematics read it on the RT path.
#include <Eigen/Core>
#include <array>
#include <cstdint>

namespace moth::drivers {

inline constexpr int kHexaArms = 6;

using HexaVector6 = Eigen::Matrix<double, 6, 1>;
using HexaMatrix6 = Eigen::Matrix<double, 6, 6>;
using CrankAngles = HexaVector6;  // rad, arm order

// Which of the two closed-form crank solutions an arm is assembled in. The two solutions of
// M cos(theta) + N sin(theta) = K are theta = atan2(N, M) +/- acos(K / sqrt(M^2 + N^2)):
// kPlus takes "+", kMinus takes "-".
enum class CrankBranch : std::uint8_t { kPlus, kMinus };

struct HexaArm {
  Eigen::Vector3d pivot_B_m = Eigen::Vector3d::Zero();    // crank pivot (on the crank axis), in B
  Eigen::Vector3d axis_B = Eigen::Vector3d::UnitY();      // unit crank rotation axis, in B
  Eigen::Vector3d zero_dir_B = Eigen::Vector3d::UnitX();  // unit crank direction at theta = 0
  double crank_length_m = 0.0;                            // pivot to the crank's spherical joint
  double rod_length_m = 0.0;                              // between the rod's two spherical joints
  Eigen::Vector3d joint_P_m = Eigen::Vector3d::Zero();    // rod's platform joint, in P
  double angle_min_rad = 0.0;                             // crank travel limits
  double angle_max_rad = 0.0;
  CrankBranch branch = CrankBranch::kPlus;  // assembly mode of this arm
};

struct HexaPose {
  Eigen::Vector3d p_BP_m = Eigen::Vector3d::Zero();
  Eigen::Matrix3d R_BP = Eigen::Matrix3d::Identity();
};

struct HexaGeometry {
  std::array<HexaArm, kHexaArms> arms{};
  HexaPose home;  // the platform pose the table starts from (and FK's first warm start)
};

// Parameters of the symmetric default: pivots in three pairs on a circle of base_radius_m at
// 120 deg * k -/+ base_half_spacing_rad (arms 2k and 2k+1), platform joints in the same way at
// platform_half_spacing_rad on platform_radius_m. Each crank turns about a horizontal axis along
// the base circle's radius; at theta = 0 it points along the circle's tangent, away from its
// pair partner, and positive theta lifts its tip. The home
// pose has every crank at theta = 0 (horizontal), the platform level and centred above B's
// origin; the branch of each arm is the one that gives theta = 0 there.
struct SymmetricHexaParams {
  double base_radius_m = 0.25;
  double platform_radius_m = 0.15;
  double base_half_spacing_rad = 0.17453292519943295;      // 10 deg
  double platform_half_spacing_rad = 0.87266462599716477;  // 50 deg
  double crank_length_m = 0.10;
  double rod_length_m = 0.35;
  double crank_limit_rad = 1.2;  // symmetric travel +/- limit about theta = 0
};

// Builds the symmetric geometry; throws std::invalid_argument (naming the parameter) if the rods
// cannot reach the platform with horizontal cranks, and validates the result.
HexaGeometry make_symmetric_hexa_geometry(const SymmetricHexaParams& params = {});

// Configure-time check; throws std::invalid_argument "arms[i].field: expected ..., got ...".
// Checks unit and orthogonal crank axes, positive lengths, ordered limits inside [-pi, pi], an
// orthonormal home rotation, and that the home pose is reachable within the limits.
void validate(const HexaGeometry& geometry);

}  // namespace moth::drivers
