#include "hil/humanoid/push_pull_statics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "hil/humanoid/push_pull_tasks.h"

namespace moth::hil {
namespace {

namespace ode = plant::ode;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The support polygon's extreme along -drive_sign (where the hands' load tips the robot), from
// the corners of both soles' rectangles placed at their measured poses.
double tip_edge_x(const ode::RobotData& data, const control::humanoid::GeneratorConfig& config,
                  int drive_sign_x) {
  const ode::FootData* feet[2] = {&data.right_foot, &data.left_foot};  // sole_support order
  double edge = drive_sign_x > 0 ? std::numeric_limits<double>::infinity()
                                 : -std::numeric_limits<double>::infinity();
  for (std::size_t f = 0; f < 2; ++f) {
    const control::humanoid::SoleRectangle& s = config.sole_support[f];
    for (const double x : {s.x_min_m, s.x_max_m}) {
      for (const double y : {s.y_min_m, s.y_max_m}) {
        const Eigen::Vector3d corner_W =
            feet[f]->sole.p_W + feet[f]->sole.quat_W * Eigen::Vector3d(x, y, 0.0);
        edge = drive_sign_x > 0 ? std::min(edge, corner_W.x()) : std::max(edge, corner_W.x());
      }
    }
  }
  return edge;
}

}  // namespace

double tipping_force_N(const RobotStatics& robot, double hand_force_up_N) {
  return (robot.weight_N * robot.com_lever_m - hand_force_up_N * robot.hand_lever_m) /
         robot.hand_height_m;
}

PushPullStatics push_pull_statics(const PushPullShared& shared) {
  const ode::PushPullWorld& world = *shared.world;
  const ode::PushPullWorldModel& model = world.model();
  const double g = model.gravity_mps2;
  PushPullStatics out;
  out.mu_static = model.friction.mu_static;
  out.mu_kinetic = model.friction.mu_kinetic;
  out.object_weight_N = model.with_object ? model.object.mass_kg * g : 0.0;
  out.breakaway_force_N = out.mu_static * out.object_weight_N;
  out.sliding_force_N = out.mu_kinetic * out.object_weight_N;

  const auto n_robots = static_cast<double>(world.robot_count());
  for (std::size_t r = 0; r < world.robot_count(); ++r) {
    const ode::RobotData& data = world.robot_data(r);
    const control::humanoid::GeneratorConfig& config = shared.model.robots[r].generator;
    RobotStatics s;
    s.name = shared.model.robots[r].name;
    s.mass_kg = world.robot(r).total_mass_kg();
    s.weight_N = s.mass_kg * g;
    const double offset_x = config.hand_ref_offset_m.x();
    s.drive_sign_x = offset_x > 0.0 ? 1 : (offset_x < 0.0 ? -1 : 0);
    Eigen::Vector3d com_W, v_com_W;
    world.robot(r).center_of_mass(com_W, v_com_W);
    s.com_x_m = com_W.x();
    Eigen::Vector3d hand_W = Eigen::Vector3d::Zero();
    for (const ode::GraspData& grasp : data.grasps) hand_W += grasp.hand.p_W;
    if (!data.grasps.empty()) hand_W /= static_cast<double>(data.grasps.size());
    const double sole_z = 0.5 * (data.right_foot.sole.p_W.z() + data.left_foot.sole.p_W.z());
    s.hand_x_m = hand_W.x();
    s.hand_height_m = hand_W.z() - sole_z;
    if (s.drive_sign_x == 0 || !config.sole_support_set || data.grasps.empty() ||
        !(s.hand_height_m > 0.0)) {
      s.tip_edge_x_m = s.com_lever_m = s.hand_lever_m = s.tipping_force_N = kNaN;
      s.hand_moment_to_stand_Nm = kNaN;
    } else {
      s.tip_edge_x_m = tip_edge_x(data, config, s.drive_sign_x);
      // The load pushes the robot towards -drive_sign, so the edge lies on that side of the
      // centre of mass when the robot stands: the lever is positive.
      const double side = static_cast<double>(s.drive_sign_x);
      s.com_lever_m = side * (s.com_x_m - s.tip_edge_x_m);
      s.hand_lever_m = side * (s.hand_x_m - s.tip_edge_x_m);
      s.tipping_force_N = tipping_force_N(s, 0.0);
      const double share_N = out.breakaway_force_N / n_robots;
      s.hand_moment_to_stand_Nm =
          std::max(0.0, share_N * s.hand_height_m - s.weight_N * s.com_lever_m);
    }
    out.robots_weight_N += s.weight_N;
    out.max_object_mass_feet_hold_kg += s.mass_kg;  // the feet hold the robots' own mass
    out.robots.push_back(s);
  }
  out.feet_friction_N = out.mu_static * out.robots_weight_N;
  out.lift_for_friction_N = std::max(0.0, 0.5 * (out.object_weight_N - out.robots_weight_N));

  const double mu = out.mu_static;
  // At mu_s = 0 nothing has to start the object: no bound while the robot stands unloaded.
  bool any_without_figures = false;
  out.max_object_mass_to_stand_kg = std::numeric_limits<double>::infinity();
  for (const RobotStatics& s : out.robots) {
    out.tipping_force_N += s.tipping_force_N;  // NaN propagates: one robot without figures
    // A lift helps twice (less friction to beat, its weight on the hands restores) unless the
    // hands reach beyond the edge (a puller's, past its toes), where its weight tips: then only
    // as long as mu h + d_h > 0, and no lift is enough past that.
    const double need =
        mu * out.object_weight_N * s.hand_height_m - n_robots * s.weight_N * s.com_lever_m;
    const double gain = s.hand_lever_m + mu * s.hand_height_m;
    const double lift = std::isnan(s.tipping_force_N) ? kNaN
                        : need <= 0.0                 ? 0.0
                        : gain > 0.0                  ? need / gain
                                                      : std::numeric_limits<double>::infinity();
    out.lift_to_stand_N = std::isnan(lift) ? kNaN : std::max(out.lift_to_stand_N, lift);

    if (std::isnan(s.tipping_force_N)) any_without_figures = true;
    const double held_N = std::max(0.0, n_robots * s.tipping_force_N);
    const double mass_kg = mu > 0.0       ? held_N / (mu * g)
                           : held_N > 0.0 ? std::numeric_limits<double>::infinity()
                                          : 0.0;
    out.max_object_mass_to_stand_kg = std::min(out.max_object_mass_to_stand_kg, mass_kg);
  }
  if (any_without_figures) out.max_object_mass_to_stand_kg = kNaN;
  if (out.robots.empty()) {
    out.tipping_force_N = out.lift_to_stand_N = out.max_object_mass_to_stand_kg = kNaN;
  }
  out.feet_hold = out.feet_friction_N >= out.breakaway_force_N;
  out.robots_stand = out.lift_to_stand_N == 0.0;  // false when NaN
  return out;
}

std::vector<ScenarioWarning> statics_warnings(const PushPullStatics& s) {
  const auto newtons = [](double f) { return std::to_string(std::lround(f)) + " N"; };
  std::vector<ScenarioWarning> out;
  if (!s.feet_hold) {
    out.push_back({kFeetCannotHold, "the robots' feet hold at most " + newtons(s.feet_friction_N) +
                                        " (mu_s of their weight) against the object's breakaway " +
                                        newtons(s.breakaway_force_N) + " unless they carry " +
                                        newtons(s.lift_for_friction_N) + " of it (moth statics)"});
  }
  if (!s.robots_stand && !std::isnan(s.lift_to_stand_N)) {
    const std::string remedy =
        s.lift_to_stand_N < s.object_weight_N
            ? "standing needs them to carry " + newtons(s.lift_to_stand_N) + " of it"
            : "no lift short of its weight lets them stand";
    double moment_Nm = 0.0;
    for (const RobotStatics& r : s.robots)
      moment_Nm = std::max(moment_Nm, r.hand_moment_to_stand_Nm);
    out.push_back({kRobotsTip, "the robots tip over their soles' edges at " +
                                   newtons(s.tipping_force_N) +
                                   " of hand load in all, below the object's breakaway " +
                                   newtons(s.breakaway_force_N) + "; " + remedy +
                                   "; without lift, the grasps would have to pass up to " +
                                   std::to_string(std::lround(moment_Nm)) +
                                   " N m of pitch moment per robot (moth statics)"});
  }
  return out;
}

}  // namespace moth::hil
