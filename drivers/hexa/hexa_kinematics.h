#pragma once
// Kinematics of the HEXA table (geometry and conventions: hexa_geometry.h). Every function here
// runs on the RT path: fixed-size Eigen types only, no allocation, no exceptions; failures are a
// HexaStatus naming the arm.
//
// Twist convention: t = [v; w], v the velocity of P's origin and w P's angular velocity, both
// in B. The FK increment and the finite-difference checks perturb the rotation on the left
// (in B): R_BP <- exp([dphi]x) R_BP.
#include <Eigen/Geometry>

#include "drivers/hexa/hexa_geometry.h"
#include "rt/core/status.h"

namespace moth::drivers {

enum class HexaError : std::uint8_t {
  kOk = 0,
  kUnreachable,   // the rod cannot reach the platform joint with any crank angle
  kCrankLimit,    // the solution lies outside [angle_min_rad, angle_max_rad]
  kSingular,      // a crank is aligned with its rod (IK/Jacobian) or FK's Jacobian is singular
  kNotConverged,  // FK did not meet the tolerance within its iteration budget
};

struct HexaStatus {
  HexaError error = HexaError::kOk;
  int arm = -1;  // the arm at fault, or -1 when the fault is not one arm's (FK)

  [[nodiscard]] bool ok() const { return error == HexaError::kOk; }
};

const char* to_string(HexaError error);
// "arm 3: unreachable (...)" into fixed storage: safe on the fault path.
void describe(const HexaStatus& status, rt::FaultText& out);

// Inverse kinematics, closed form per arm: pose -> crank angles (rad), in (-pi, pi]. On error
// `angles_rad` holds the arms solved before the failing one and is otherwise untouched.
HexaStatus inverse_kinematics(const HexaGeometry& geometry, const HexaPose& pose,
                              CrankAngles& angles_rad);

// One arm's closed-form solution for its platform joint at joint_B_m, with the arm's branch and
// limits. On error theta_rad is untouched.
HexaError solve_crank_angle(const HexaArm& arm, const Eigen::Vector3d& joint_B_m,
                            double& theta_rad);

// The crank's spherical joint (the rod's lower end) of arm i at angle theta, in B.
Eigen::Vector3d crank_tip_B_m(const HexaArm& arm, double theta_rad);

struct FkOptions {
  int max_iterations = 20;
  double tolerance_m = 1e-12;  // on the largest rod-length error ||c_i - p_i| - L_i|
  // A Newton step is scaled down to stay within these (damped Newton from far starts).
  double max_step_m = 0.05;
  double max_step_rad = 0.25;
};

struct FkResult {
  HexaStatus status;
  int iterations = 0;       // Newton steps taken
  double residual_m = 0.0;  // largest rod-length error at the returned (or last) estimate
};

// Forward kinematics by Newton on f_i(x) = |c_i(theta_i) - p_i(x)|^2 - L_i^2 = 0, warm-started
// from `pose_in_out`. On success the pose is replaced by the solution; on failure it is left as
// it was (so the next cycle's warm start is not a diverged estimate).
FkResult forward_kinematics(const HexaGeometry& geometry, const CrankAngles& angles_rad,
                            HexaPose& pose_in_out, const FkOptions& options = {});

// The 6x6 Jacobian J with crank rates = J * t (rad/s from t = [v m/s; w rad/s]), at a pose and
// its crank angles (as IK returned them). Row i: [d_i^T, (r_i x d_i)^T] / (a_i d_i . u_i'),
// d_i = c_i - p_i (rod, platform joint to crank tip), r_i = R_BP joint_P_m. kSingular names an
// arm whose crank is (nearly) aligned with its rod.
HexaStatus crank_rate_jacobian(const HexaGeometry& geometry, const HexaPose& pose,
                               const CrankAngles& angles_rad, HexaMatrix6& J_rate_from_twist);

// The platform twist from crank rates: solves J t = crank rates. kSingular when J is (nearly)
// singular (a parallel singularity: the platform gains a degree of freedom).
HexaStatus twist_from_crank_rates(const HexaMatrix6& J_rate_from_twist,
                                  const HexaVector6& crank_rates_radps, HexaVector6& twist);

}  // namespace moth::drivers
