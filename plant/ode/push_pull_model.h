#pragma once
// What the push/pull world is made of (thesis "Massive object transportation by humanoid
// robots", §3.3 and §4.2-4.3): a flat floor, one box-shaped massive object with handles, one or
// two humanoids from URDF standing on the floor with joint servos (eq. 4.13), hands welded to
// the handles (§4.2.1: no slip between hand and object), Coulomb friction 0.8 / 0.6 on every
// floor contact (Tables 4.1-4.2), and the ODE stepper settings. Filled at configure (by the
// scenario config later), immutable afterwards.
#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "control/rbd/urdf_loader.h"

namespace moth::plant::ode {

// The same on floor-foot and floor-object contacts (thesis §3.3.1). ODE has one mu per
// contact, so each contact gets mu_static or mu_kinetic from its tangential slip speed at the
// start of the step (see friction.h for the threshold and the friction directions).
struct FrictionModel {
  double mu_static = 0.8;
  double mu_kinetic = 0.6;
  // Above this tangential speed at the contact point a contact is sliding (mu_kinetic along
  // the slip). 1 mm/s: far above the creep of a stuck ODE contact (a resting box: < 1e-5 m/s,
  // tested), and below mu_s g dt = 7.8 mm/s, the speed static friction removes in one 1 ms step,
  // so a body that slows under it stops instead of chattering between the two coefficients.
  double slip_speed_threshold_mps = 1e-3;
  // true: friction rows follow the load and the slip (friction.h). false: ODE's plain pyramid,
  // both rows mu along fixed axes (world x and y projected on the contact plane), kept to show
  // the anisotropy the alignment removes (tests/plant/ode).
  bool align_with_load = true;
};

enum class Stepper : std::uint8_t {
  kExact,  // dWorldStep: the dense LCP, the reference
  kQuick,  // dWorldQuickStep: projected Gauss-Seidel (SOR-LCP) with a fixed iteration count
};

// World and contact parameters of the ODE step (ERP/CFM in ODE's sense: the fraction of the
// constraint error corrected per step and the constraint force mixing, m/N per row).
struct StepperModel {
  Stepper kind = Stepper::kQuick;
  int quick_iterations = 50;
  double quick_sor_w = 1.3;
  double erp = 0.2;
  double cfm = 1e-9;
  double contact_surface_layer_m = 1e-4;  // penetration left uncorrected (no contact jitter)
  double contact_max_correcting_vel_mps = 0.1;
  int max_contacts_per_pair = 4;  // a box face on the floor has 4 corners
};

// A grasp point on the object, in the object frame (origin at the box centre, axes along its
// edges).
struct HandleModel {
  std::string name;
  Eigen::Vector3d position_O_m{Eigen::Vector3d::Zero()};
};

struct ObjectModel {
  Eigen::Vector3d size_m{0.6, 0.6, 0.8};  // box edges along the object x, y, z
  double mass_kg = 200.0;                 // Table 4.1; uniform density
  double x_m = 0.0;                       // centre over the floor; it rests on its bottom face
  double y_m = 0.0;
  double yaw_rad = 0.0;
  std::vector<HandleModel> handles;
};

// Joint servo gains of eq. 4.13, tau = P (phi_ref - phi), clamped at the URDF effort. A joint
// takes the gain (and damping) of the longest group part its name contains, else the
// defaults. The
// thesis' servo is proportional only; damping_Nms_per_rad (default 0) adds -D phi_dot for
// studies, it is not part of eq. 4.13.
struct ServoGroupGain {
  std::string joint_name_part;  // e.g. "wrist" for all wrist joints, "r_knee" for one joint
  double gain_Nm_per_rad = 0.0;
  double damping_Nms_per_rad = 0.0;
};
struct ServoModel {
  double default_gain_Nm_per_rad = 3000.0;
  std::vector<ServoGroupGain> groups;
  double damping_Nms_per_rad = 0.0;
};

// A hand welded to a handle: at start (weld_time_s <= 0) or when the world time reaches
// weld_time_s. The weld keeps the relative pose it finds, so the hand should be at the handle
// then: PushPullWorld reports the distance (hand_to_handle_at_weld_m).
struct GraspModel {
  std::string hand_frame;  // URDF link, e.g. "r_hand"
  std::string handle;      // HandleModel::name
  double weld_time_s = 0.0;
};

struct RobotPlacementModel {
  std::string name;  // for messages and logs
  std::string urdf_path;
  control::rbd::UrdfOptions urdf{};
  // Where it stands: the root (waist) origin's floor position and heading. The base
  // orientation is levelled so that the soles are flat, and its height puts the soles on the
  // floor, both from the rbd model's sole frames at q0.
  double base_x_m = 0.0;
  double base_y_m = 0.0;
  double yaw_rad = 0.0;
  Eigen::VectorXd q0_rad;  // initial joints (empty: the URDF zero pose); also the first phi_ref
  std::string left_sole_frame = "l_sole";
  std::string right_sole_frame = "r_sole";
  ServoModel servo;
  std::vector<GraspModel> grasps;
};

struct PushPullWorldModel {
  double gravity_mps2 = 9.81;
  FrictionModel friction;
  StepperModel stepper;
  bool with_object = true;
  ObjectModel object;
  // Height of the object's bottom face above the floor at start (0: resting on it; > 0 for an
  // object held by the hands, as in the weld tests).
  double object_lift_m = 0.0;
  std::vector<RobotPlacementModel> robots;
};

}  // namespace moth::plant::ode
