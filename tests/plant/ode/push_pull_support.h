#pragma once
// Scenes for the push/pull world tests and benchmarks: a box alone on the floor, one robot
// standing, and the two-robot scene of thesis §4.3 (a pushing robot on the -x side facing +x,
// a pulling robot on the +x side facing -x, both hands welded to handles placed where the
// hands are in the initial pose).
#include <Eigen/Core>
#include <string>
#include <utility>
#include <vector>

#include "control/rbd/data.h"
#include "control/rbd/kinematics.h"
#include "control/rbd/urdf_loader.h"
#include "plant/ode/push_pull_model.h"
#include "plant/ode/standing_pose.h"

namespace moth::plant::ode::testing {

inline std::string robot_path(const std::string& name) {
  return std::string(MOTH_SOURCE_DIR) + "/config/robots/" + name;
}

// Knees bent, arms reaching forward and down: soles parallel to the waist (hip + knee + ankle
// pitch = 0), so the robot stands flat.
inline Eigen::VectorXd crouch_reach_pose(const control::rbd::Model& model) {
  Eigen::VectorXd q = Eigen::VectorXd::Zero(model.njoints);
  const std::vector<std::pair<const char*, double>> joints = {
      {"hip_pitch", -0.3},      {"knee", 0.6},   {"ankle_pitch", -0.3},
      {"shoulder_pitch", -0.9}, {"elbow", -0.6}, {"wrist_pitch", 0.0}};
  for (const auto& [name, value] : joints) {
    for (const char* side : {"l_", "r_"}) {
      q(control::rbd::joint_index(model, std::string(side) + name)) = value;
    }
  }
  return q;
}

// Servo gains for the HRP-2 models, by the inertia each joint group moves: stiff legs and
// trunk (they carry the body), softer arms, light wrists, neck and grippers (a 0.15 kg gripper
// with 3000 N m/rad would oscillate at omega dt > 2 at 1 ms under the explicit servo).
// D = `damping_fraction` of the critical-ish value for the group's inertia scale.
inline ServoModel hrp2_servo(double damping_scale = 1.0) {
  ServoModel s;
  s.default_gain_Nm_per_rad = 3000.0;
  s.damping_Nms_per_rad = 10.0 * damping_scale;
  s.groups = {{"shoulder", 1000.0, 3.0 * damping_scale},
              {"elbow", 500.0, 2.0 * damping_scale},
              {"wrist", 100.0, 0.3 * damping_scale},
              {"gripper", 20.0, 0.03 * damping_scale},
              {"neck", 100.0, 0.5 * damping_scale}};
  return s;
}

inline PushPullWorldModel box_only_model(double mass_kg = 200.0) {
  PushPullWorldModel m;
  m.object.mass_kg = mass_kg;
  m.object.size_m = Eigen::Vector3d(0.6, 0.6, 0.8);
  return m;
}

inline RobotPlacementModel standing_robot(const std::string& urdf, double x, double y, double yaw) {
  RobotPlacementModel r;
  r.name = urdf;
  r.urdf_path = robot_path(urdf);
  r.base_x_m = x;
  r.base_y_m = y;
  r.yaw_rad = yaw;
  const control::rbd::Model model = control::rbd::load_urdf_file(r.urdf_path);
  r.q0_rad = crouch_reach_pose(model);
  r.servo = hrp2_servo();
  return r;
}

// Hand point of `hand` in world for a robot placed as `r`.
inline Eigen::Vector3d hand_in_world(const RobotPlacementModel& r, const std::string& hand) {
  const control::rbd::Model model = control::rbd::load_urdf_file(r.urdf_path);
  const StandingPose pose = standing_pose(model, r.q0_rad, r.left_sole_frame, r.right_sole_frame,
                                          r.base_x_m, r.base_y_m, r.yaw_rad);
  control::rbd::Data data(model);
  Eigen::VectorXd q(model.nq);
  q.head<3>() = pose.p_WB;
  q.segment<4>(3) = pose.quat_WB.coeffs();
  q.tail(model.njoints) = r.q0_rad;
  control::rbd::forward_kinematics(model, data, q);
  return data.oMf[static_cast<std::size_t>(control::rbd::frame_index(model, hand))].p;
}

// Two robots (HRP-2A pushing from -x, HRP-2 pulling from +x) and a box of `mass_kg`, hands
// welded at start to handles where the hands are.
inline PushPullWorldModel two_robot_model(double mass_kg = 200.0) {
  PushPullWorldModel m = box_only_model(mass_kg);
  const double half = 0.5 * m.object.size_m.x();
  RobotPlacementModel push = standing_robot("hrp2a.urdf", 0.0, 0.0, 0.0);
  RobotPlacementModel pull = standing_robot("hrp2.urdf", 0.0, 0.0, 3.14159265358979323846);
  // Reach of the hands ahead of the base origin, then stand so the hands touch the faces.
  const double reach = hand_in_world(push, "r_hand").x();
  push.base_x_m = -half - reach;
  const double reach_pull = -hand_in_world(pull, "r_hand").x();
  pull.base_x_m = half + reach_pull;
  const Eigen::Vector3d centre(0.0, 0.0, 0.5 * m.object.size_m.z());
  for (RobotPlacementModel* r : {&push, &pull}) {
    for (const char* hand : {"l_hand", "r_hand"}) {
      const std::string handle = r->name + "/" + hand;
      m.object.handles.push_back(HandleModel{handle, hand_in_world(*r, hand) - centre});
      r->grasps.push_back(GraspModel{hand, handle, 0.0});
    }
  }
  m.robots = {push, pull};
  return m;
}

}  // namespace moth::plant::ode::testing
