#include "drivers/hexa/hexa_kinematics.h"

#include <Eigen/LU>
#include <cmath>

namespace moth::drivers {
namespace {

constexpr double kPi = 3.14159265358979323846;
// A Jacobian whose reciprocal condition estimate is below this is singular for our purpose:
// a step through it would amplify rounding errors by more than 1e12.
constexpr double kMinRcond = 1e-12;
// |d . u'| / |d| below this: the crank is aligned with its rod to within 1e-9 rad.
constexpr double kMinAlignment = 1e-9;

}  // namespace

const char* to_string(HexaError error) {
  switch (error) {
    case HexaError::kOk:
      return "ok";
    case HexaError::kUnreachable:
      return "unreachable: the rod cannot reach its platform joint";
    case HexaError::kCrankLimit:
      return "crank angle outside its limits";
    case HexaError::kSingular:
      return "singular configuration";
    case HexaError::kNotConverged:
      return "forward kinematics did not converge";
  }
  return "unknown";
}

void describe(const HexaStatus& status, rt::FaultText& out) {
  if (status.arm >= 0) {
    out.set("hexa arm %d: %s", status.arm, to_string(status.error));
  } else {
    out.set("hexa: %s", to_string(status.error));
  }
}

Eigen::Vector3d crank_tip_B_m(const HexaArm& arm, double theta_rad) {
  const Eigen::Vector3d e1 = arm.axis_B.cross(arm.zero_dir_B);
  return arm.pivot_B_m +
         arm.crank_length_m * (std::cos(theta_rad) * arm.zero_dir_B + std::sin(theta_rad) * e1);
}

HexaError solve_crank_angle(const HexaArm& arm, const Eigen::Vector3d& joint_B_m,
                            double& theta_rad) {
  // |w + a u(theta)|^2 = L^2 with w = b - p expands to M cos + N sin = K.
  const Eigen::Vector3d w = arm.pivot_B_m - joint_B_m;
  const Eigen::Vector3d e1 = arm.axis_B.cross(arm.zero_dir_B);
  const double a = arm.crank_length_m;
  const double M = 2.0 * a * w.dot(arm.zero_dir_B);
  const double N = 2.0 * a * w.dot(e1);
  const double K = arm.rod_length_m * arm.rod_length_m - w.squaredNorm() - a * a;
  const double R = std::hypot(M, N);
  // R = 0: the joint lies on the crank axis, every angle (or none) closes the arm.
  if (!(R > 0.0)) return R == 0.0 ? HexaError::kSingular : HexaError::kUnreachable;
  const double ratio = K / R;
  if (!(std::abs(ratio) <= 1.0)) return HexaError::kUnreachable;  // also catches NaN
  const double half_opening = std::acos(ratio);
  const double theta =
      std::atan2(N, M) + (arm.branch == CrankBranch::kPlus ? half_opening : -half_opening);
  const double wrapped = std::remainder(theta, 2.0 * kPi);  // in [-pi, pi]
  if (wrapped < arm.angle_min_rad || wrapped > arm.angle_max_rad) return HexaError::kCrankLimit;
  theta_rad = wrapped;
  return HexaError::kOk;
}

HexaStatus inverse_kinematics(const HexaGeometry& geometry, const HexaPose& pose,
                              CrankAngles& angles_rad) {
  for (int i = 0; i < kHexaArms; ++i) {
    const HexaArm& arm = geometry.arms[static_cast<std::size_t>(i)];
    const Eigen::Vector3d joint_B_m = pose.p_BP_m + pose.R_BP * arm.joint_P_m;
    double theta = 0.0;
    const HexaError error = solve_crank_angle(arm, joint_B_m, theta);
    if (error != HexaError::kOk) return {error, i};
    angles_rad[i] = theta;
  }
  return {};
}

FkResult forward_kinematics(const HexaGeometry& geometry, const CrankAngles& angles_rad,
                            HexaPose& pose_in_out, const FkOptions& options) {
  std::array<Eigen::Vector3d, kHexaArms> tip_B_m;
  for (int i = 0; i < kHexaArms; ++i) {
    tip_B_m[static_cast<std::size_t>(i)] =
        crank_tip_B_m(geometry.arms[static_cast<std::size_t>(i)], angles_rad[i]);
  }
  Eigen::Vector3d p_BP_m = pose_in_out.p_BP_m;
  // The rotation is carried as a unit quaternion, renormalised every step, so a warm start
  // reused for hours does not drift away from SO(3).
  Eigen::Quaterniond q_BP(pose_in_out.R_BP);
  q_BP.normalize();
  Eigen::Matrix3d R_BP = q_BP.toRotationMatrix();

  FkResult result;
  HexaVector6 f;
  HexaMatrix6 J;
  Eigen::PartialPivLU<HexaMatrix6> lu;
  for (int iteration = 0;; ++iteration) {
    double residual_m = 0.0;
    for (int i = 0; i < kHexaArms; ++i) {
      const HexaArm& arm = geometry.arms[static_cast<std::size_t>(i)];
      const Eigen::Vector3d r_B_m = R_BP * arm.joint_P_m;
      const Eigen::Vector3d d = tip_B_m[static_cast<std::size_t>(i)] - p_BP_m - r_B_m;
      f[i] = d.squaredNorm() - arm.rod_length_m * arm.rod_length_m;
      residual_m = std::fmax(residual_m, std::abs(d.norm() - arm.rod_length_m));
      // df/d(dp) = -2 d^T; df/d(dphi) = -2 (r x d)^T for R <- exp([dphi]x) R.
      J.block<1, 3>(i, 0) = -2.0 * d.transpose();
      J.block<1, 3>(i, 3) = -2.0 * r_B_m.cross(d).transpose();
    }
    result.iterations = iteration;
    result.residual_m = residual_m;
    if (!std::isfinite(residual_m)) {
      result.status = {HexaError::kNotConverged, -1};
      return result;
    }
    if (residual_m <= options.tolerance_m) {
      pose_in_out.p_BP_m = p_BP_m;
      pose_in_out.R_BP = R_BP;
      result.status = {};
      return result;
    }
    if (iteration >= options.max_iterations) break;
    lu.compute(J);
    if (!(lu.rcond() > kMinRcond)) {
      result.status = {HexaError::kSingular, -1};
      return result;
    }
    HexaVector6 step = lu.solve(-f);
    const double step_m = step.head<3>().norm();
    const double step_rad = step.tail<3>().norm();
    const double scale =
        std::fmin(1.0, std::fmin(options.max_step_m / step_m, options.max_step_rad / step_rad));
    if (scale < 1.0) step *= scale;
    p_BP_m += step.head<3>();
    const double angle = step.tail<3>().norm();
    if (angle > 0.0) {
      q_BP = Eigen::Quaterniond(Eigen::AngleAxisd(angle, step.tail<3>() / angle)) * q_BP;
      q_BP.normalize();
      R_BP = q_BP.toRotationMatrix();
    }
  }
  result.status = {HexaError::kNotConverged, -1};
  return result;
}

HexaStatus crank_rate_jacobian(const HexaGeometry& geometry, const HexaPose& pose,
                               const CrankAngles& angles_rad, HexaMatrix6& J_rate_from_twist) {
  for (int i = 0; i < kHexaArms; ++i) {
    const HexaArm& arm = geometry.arms[static_cast<std::size_t>(i)];
    const double theta = angles_rad[i];
    const Eigen::Vector3d e1 = arm.axis_B.cross(arm.zero_dir_B);
    const Eigen::Vector3d du_dtheta = -std::sin(theta) * arm.zero_dir_B + std::cos(theta) * e1;
    const Eigen::Vector3d r_B_m = pose.R_BP * arm.joint_P_m;
    const Eigen::Vector3d d = crank_tip_B_m(arm, theta) - pose.p_BP_m - r_B_m;
    // d/dt |d|^2 = 0: d . (a u' theta_dot) = d . (v + w x r) = d . v + (r x d) . w.
    const double alignment = d.dot(du_dtheta);
    if (!(std::abs(alignment) > kMinAlignment * d.norm())) return {HexaError::kSingular, i};
    const double denominator = arm.crank_length_m * alignment;
    J_rate_from_twist.block<1, 3>(i, 0) = d.transpose() / denominator;
    J_rate_from_twist.block<1, 3>(i, 3) = r_B_m.cross(d).transpose() / denominator;
  }
  return {};
}

HexaStatus twist_from_crank_rates(const HexaMatrix6& J_rate_from_twist,
                                  const HexaVector6& crank_rates_radps, HexaVector6& twist) {
  const Eigen::PartialPivLU<HexaMatrix6> lu(J_rate_from_twist);
  if (!(lu.rcond() > kMinRcond)) return {HexaError::kSingular, -1};
  twist = lu.solve(crank_rates_radps);
  return {};
}

}  // namespace moth::drivers
