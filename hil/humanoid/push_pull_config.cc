#include "hil/humanoid/push_pull_config.h"

#include <algorithm>
#include <cmath>
#include <exception>
#include <numbers>
#include <utility>

#include "control/rbd/data.h"
#include "control/rbd/kinematics.h"
#include "control/rbd/urdf_loader.h"
#include "hil/config/vector_values.h"
#include "hil/humanoid/sole_rectangle.h"
#include "plant/ode/joint_servo.h"
#include "plant/ode/standing_pose.h"

namespace moth::hil {
namespace {

using config::Map;
using config::Range;
namespace ode = plant::ode;
namespace hum = control::humanoid;

void read_world(Map& w, ode::PushPullWorldModel& world, double& settle_s) {
  world.gravity_mps2 = w.number_or("gravity_mps2", world.gravity_mps2, Range::positive());
  settle_s = w.number_or("settle_s", settle_s, Range::closed(0.0, 10.0));
  if (auto f = w.map_if("friction")) {
    world.friction.mu_static = f->number_or("mu_static", 0.8, Range::positive());
    world.friction.mu_kinetic = f->number_or("mu_kinetic", 0.6, Range::positive());
    world.friction.slip_speed_threshold_mps =
        f->number_or("slip_speed_threshold_mps", 1e-3, Range::positive());
    if (f->error_count() == 0 && world.friction.mu_kinetic > world.friction.mu_static) {
      f->where("mu_kinetic").error("expected a number <= mu_static");
    }
    f->done();
  }
  if (auto s = w.map_if("stepper")) {
    ode::StepperModel& st = world.stepper;
    st.kind = s->choice_or("kind", "quick", {"quick", "exact"}) == "quick" ? ode::Stepper::kQuick
                                                                           : ode::Stepper::kExact;
    st.quick_iterations =
        static_cast<int>(s->integer_or("quick_iterations", st.quick_iterations, 1, 10000));
    st.quick_sor_w = s->number_or("quick_sor_w", st.quick_sor_w, Range::closed(0.1, 2.0));
    st.erp = s->number_or("erp", st.erp, Range::closed(0.0, 1.0));
    st.cfm = s->number_or("cfm", st.cfm, Range::non_negative());
    s->done();
  }
}

void read_object(Map& o, ode::ObjectModel& object) {
  config::read_vector<3>(o, "size_m", object.size_m, Range::positive());
  object.mass_kg = o.number("mass_kg", Range::positive());
}

void read_servo(Map& s, ode::ServoModel& servo) {
  servo.default_gain_Nm_per_rad = s.number_or("default_gain_Nm_per_rad", 3000.0, Range::positive());
  servo.damping_Nms_per_rad = s.number_or("damping_Nms_per_rad", 0.0, Range::non_negative());
  if (auto groups = s.list_if("groups")) {
    for (std::size_t i = 0; i < groups->size(); ++i) {
      Map g = groups->map_at(i);
      ode::ServoGroupGain group;
      group.joint_name_part = g.string("joint");
      group.gain_Nm_per_rad = g.number("gain_Nm_per_rad", Range::positive());
      group.damping_Nms_per_rad = g.number_or("damping_Nms_per_rad", 0.0, Range::non_negative());
      g.done();
      servo.groups.push_back(group);
    }
  }
}

// The crouch-and-reach posture, the same value on the left and right joint of each pair
// (soles flat: hip_pitch + knee + ankle_pitch = 0, checked by standing_pose).
void read_posture(Map& p, const control::rbd::Model& model, Eigen::VectorXd& q0) {
  q0 = Eigen::VectorXd::Zero(model.njoints);
  const std::pair<const char*, const char*> keys[] = {{"hip_pitch_rad", "hip_pitch"},
                                                      {"knee_rad", "knee"},
                                                      {"ankle_pitch_rad", "ankle_pitch"},
                                                      {"shoulder_pitch_rad", "shoulder_pitch"},
                                                      {"elbow_rad", "elbow"},
                                                      {"wrist_pitch_rad", "wrist_pitch"}};
  for (const auto& [key, joint] : keys) {
    const double value = p.number_or(key, 0.0, Range::closed(-3.2, 3.2));
    for (const char* side : {"l_", "r_"}) {
      const int j = control::rbd::joint_index(model, std::string(side) + joint);
      if (j < 0) {
        if (p.has(key)) p.where(key).error(std::string("the robot has no joint ") + side + joint);
        continue;
      }
      q0(j) = value;
    }
  }
}

void read_generator(Map& g, PushPullRobotConfig& robot, double period_s) {
  hum::GeneratorConfig& c = robot.generator;
  c.dt_s = period_s;
  const std::string kind = g.choice("kind", {"qp", "qp_no_joint_torque", "qp_friction_cone", "pd"});
  c.kind = kind == "qp"                   ? hum::GeneratorKind::kQp
           : kind == "qp_no_joint_torque" ? hum::GeneratorKind::kQpNoJointTorque
           : kind == "qp_friction_cone"   ? hum::GeneratorKind::kQpFrictionCone
                                          : hum::GeneratorKind::kPd;
  c.hand_virtual_mass_kg = g.number_or("hand_virtual_mass_kg", 4000.0, Range::positive());
  c.foot_virtual_mass_kg = g.number_or("foot_virtual_mass_kg", 4000.0, Range::positive());
  c.hand_ref_from_command = true;  // p_r = FK(phi_ref) + p_hand,off (§4.3.1)
  config::read_vector<3>(g, "hand_ref_offset_m", c.hand_ref_offset_m, Range::closed(-0.5, 0.5));
  c.torque_weight = g.number_or("torque_weight", c.torque_weight, Range::non_negative());
  c.hand_weight = g.number_or("hand_weight", c.hand_weight, Range::positive());
  c.posture_weight = g.number_or("posture_weight", c.posture_weight, Range::non_negative());
  c.no_torque_regularisation =
      g.number_or("no_torque_regularisation", c.no_torque_regularisation, Range::positive());
  c.friction_mu = g.number_or("friction_mu", c.friction_mu, Range::positive());
  c.friction_side_fraction =
      g.number_or("friction_side_fraction", c.friction_side_fraction, Range::closed(0.0, 0.99));
  c.hand_load_feedforward = g.boolean_or("hand_load_feedforward", c.hand_load_feedforward);
  const double kp = g.number_or("hand_kp_per_s2", 100.0, Range::positive());
  const double kv = g.number_or("hand_kv_per_s", 20.0, Range::non_negative());
  c.hand_kp_per_s2.setConstant(kp);
  c.hand_kv_per_s.setConstant(kv);
  const double acc = g.number_or("hand_acc_bound_m_s2", 2.0, Range::positive());
  c.hand_acc_x_min_m_s2 = c.hand_acc_z_min_m_s2 = -acc;
  c.hand_acc_x_max_m_s2 = c.hand_acc_z_max_m_s2 = acc;
  c.hold_constrained_hand_rows =
      g.boolean_or("hold_constrained_hand_rows", c.hold_constrained_hand_rows);
  c.limit_position_gain_per_s2 =
      g.number_or("limit_position_gain_per_s2", c.limit_position_gain_per_s2, Range::positive());
  c.limit_velocity_gain_per_s =
      g.number_or("limit_velocity_gain_per_s", c.limit_velocity_gain_per_s, Range::positive());
  c.limit_state = g.choice_or("limit_state", "reference", {"reference", "measured"}) == "reference"
                      ? hum::LimitState::kReference
                      : hum::LimitState::kMeasured;
  c.relaxed_slack_weight =
      g.number_or("relaxed_slack_weight", c.relaxed_slack_weight, Range::non_negative());
  c.fallback_damping_per_s = g.number_or("fallback_damping_per_s", c.fallback_damping_per_s,
                                         Range::closed(0.0, 1.0 / period_s));
  c.velocity_filter_hz =
      g.number_or("velocity_filter_hz", c.velocity_filter_hz, Range::non_negative());
  c.foot_bias_filter_hz =
      g.number_or("foot_bias_filter_hz", c.foot_bias_filter_hz, Range::non_negative());
  robot.velocity_from_reference =
      g.choice_or("joint_velocity", "measured", {"measured", "reference"}) == "reference";
  c.support_foot =
      g.choice_or("support_foot", "right", {"right", "left"}) == "right" ? hum::kRight : hum::kLeft;
  // The ankles' torque window (control/humanoid/sole_support.h): on when a margin is given.
  c.ankle_cop_window = g.has("ankle_cop_margin_m");
  c.cop_margin_m = g.number_or("ankle_cop_margin_m", c.cop_margin_m, Range::closed(0.0, 0.1));
  c.cop_min_normal_force_N =
      g.number_or("cop_min_normal_force_N", c.cop_min_normal_force_N, Range::positive());
}

// The soles' rectangles from the robot file: the centre-of-pressure metrics need them, the
// ankles' window cannot do without them (then a file without sole boxes, or a margin that
// leaves no rectangle, is an error at ankle_cop_margin_m).
void read_sole_support(Map& g, const control::rbd::Model& model, const std::string& urdf_path,
                       hum::GeneratorConfig& c) {
  try {
    for (std::size_t f = 0; f < 2; ++f) {
      c.sole_support[f] = sole_rectangle(model, urdf_path, c.sole_frames[f]);
    }
    c.sole_support_set = true;
  } catch (const std::exception& e) {
    if (c.ankle_cop_window) g.where("ankle_cop_margin_m").error(e.what());
    return;
  }
  if (!c.ankle_cop_window) return;
  for (std::size_t f = 0; f < 2; ++f) {
    const hum::SoleRectangle& s = c.sole_support[f];
    const double narrowest = std::min(s.x_max_m - s.x_min_m, s.y_max_m - s.y_min_m);
    if (2.0 * c.cop_margin_m >= narrowest) {
      g.where("ankle_cop_margin_m")
          .error("expected less than half the sole's narrowest side (" + c.sole_frames[f] + ": " +
                 std::to_string(narrowest) + " m), got " + std::to_string(c.cop_margin_m));
      return;
    }
  }
}

Eigen::Vector3d hand_in_world(const control::rbd::Model& model, const ode::RobotPlacementModel& r,
                              const std::string& hand) {
  const ode::StandingPose pose = ode::standing_pose(
      model, r.q0_rad, r.left_sole_frame, r.right_sole_frame, r.base_x_m, r.base_y_m, r.yaw_rad);
  control::rbd::Data data(model);
  Eigen::VectorXd q(model.nq);
  q.head<3>() = pose.p_WB;
  q.segment<4>(3) = pose.quat_WB.coeffs();
  q.tail(model.njoints) = r.q0_rad;
  control::rbd::forward_kinematics(model, data, q);
  return data.oMf[static_cast<std::size_t>(control::rbd::require_frame(model, hand))].p;
}

// One robot: its file, side of the box, posture, servo and generator; placed so that its hand
// points touch the box face it stands at, with a handle at each hand.
void read_robot(Map& r, const config::Document& doc, double period_s, PushPullScenarioModel& out) {
  PushPullRobotConfig robot;
  ode::RobotPlacementModel placement;
  robot.name = r.choice("name", {"push", "pull"});
  robot.role = robot.name == "push" ? PushPullRole::kPush : PushPullRole::kPull;
  placement.name = robot.name;
  const std::string urdf = r.string("urdf");
  const std::string side = r.choice("side", {"minus_x", "plus_x"});
  placement.base_y_m = r.number_or("y_m", 0.0, Range::closed(-10.0, 10.0));
  placement.yaw_rad = side == "minus_x" ? 0.0 : std::numbers::pi;
  const std::size_t before = r.error_count();
  control::rbd::Model model;
  bool loaded = false;
  if (!urdf.empty()) {
    placement.urdf_path = doc.resolve(urdf);
    try {
      model = control::rbd::load_urdf_file(placement.urdf_path);
      loaded = true;
    } catch (const std::exception& e) {
      r.where("urdf").error(std::string("expected a loadable robot file: ") + e.what());
    }
  }
  {
    Map p = r.map("posture");
    if (loaded) read_posture(p, model, placement.q0_rad);
    p.done();
  }
  {
    Map s = r.map("servo");
    read_servo(s, placement.servo);
    s.done();
  }
  {
    Map g = r.map("generator");
    read_generator(g, robot, period_s);
    if (loaded) read_sole_support(g, model, placement.urdf_path, robot.generator);
    g.done();
  }
  if (!loaded || r.error_count() != before) return;
  try {
    const ode::JointServo servo = ode::make_joint_servo(model, placement.servo);
    robot.generator.servo_gain_Nm_per_rad = servo.gain_Nm_per_rad;
    robot.generator.servo_damping_Nms_per_rad = servo.damping_Nms_per_rad;
    const double half = 0.5 * out.world.object.size_m.x();
    const double reach = hand_in_world(model, placement, "r_hand").x();
    placement.base_x_m = side == "minus_x" ? -half - reach : half - reach;
    const Eigen::Vector3d centre(0.0, 0.0, 0.5 * out.world.object.size_m.z());
    for (const char* hand : {"r_hand", "l_hand"}) {  // generator order: right, left
      const std::string handle = robot.name + "/" + hand;
      out.world.object.handles.push_back(
          ode::HandleModel{handle, hand_in_world(model, placement, hand) - centre});
      placement.grasps.push_back(ode::GraspModel{hand, handle, 0.0});
    }
  } catch (const std::exception& e) {
    r.where().error(std::string("cannot place the robot: ") + e.what());
    return;
  }
  out.world.robots.push_back(placement);
  out.robots.push_back(robot);
}

}  // namespace

const char* role_name(PushPullRole role) { return role == PushPullRole::kPush ? "push" : "pull"; }

PushPullScenarioModel read_push_pull(config::Map& root, const config::Document& doc,
                                     double period_s) {
  PushPullScenarioModel m;
  {
    Map w = root.map("world");
    read_world(w, m.world, m.settle_s);
    w.done();
  }
  {
    Map o = root.map("object");
    read_object(o, m.world.object);
    o.done();
  }
  config::List robots = root.list("robots");
  if (robots.present() && (robots.size() < 1 || robots.size() > 2)) {
    robots.where().error("expected one or two robots, got " + std::to_string(robots.size()));
    return m;
  }
  for (std::size_t i = 0; i < robots.size(); ++i) {
    Map r = robots.map_at(i);
    read_robot(r, doc, period_s, m);
    r.done();
  }
  if (m.robots.size() == 2 && m.robots[0].name == m.robots[1].name) {
    robots.where_at(1).error("expected robots named push and pull, got two named " +
                             m.robots[0].name);
  }
  return m;
}

}  // namespace moth::hil
